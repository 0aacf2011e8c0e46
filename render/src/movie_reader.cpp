#include "granmovie/render/movie_reader.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <memory>

#include "granmovie/render/movie_encoder.hpp"

namespace granmovie::render {
namespace {

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace
namespace {

struct Closer {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
  void operator()(AVPacket* p) const { av_packet_free(&p); }
  void operator()(AVFrame* f) const { av_frame_free(&f); }
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
template <class T>
using Owned = std::unique_ptr<T, Closer>;

}  // namespace

MovieContents read_movie(const std::filesystem::path& path, bool decode_frames) {
  AVFormatContext* raw = nullptr;
  if (avformat_open_input(&raw, path.c_str(), nullptr, nullptr) < 0) throw RenderError(path.string() + ": cannot open the movie");
  Owned<AVFormatContext> format(raw);
  if (avformat_find_stream_info(format.get(), nullptr) < 0) throw RenderError(path.string() + ": no stream information");
  const int index = av_find_best_stream(format.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) throw RenderError(path.string() + ": no video stream");
  AVStream* stream = format->streams[index];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!codec) throw RenderError(path.string() + ": no decoder for its codec");
  MovieContents m;
  m.codec = codec->name;
  const char* pixel = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  m.pixel_format = pixel ? pixel : "";
  m.width = stream->codecpar->width;
  m.height = stream->codecpar->height;
  m.fps = av_q2d(stream->avg_frame_rate);
  if (stream->duration != AV_NOPTS_VALUE) m.duration = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
  Owned<AVCodecContext> ctx(avcodec_alloc_context3(codec));
  avcodec_parameters_to_context(ctx.get(), stream->codecpar);
  if (avcodec_open2(ctx.get(), codec, nullptr) < 0) throw RenderError(path.string() + ": cannot open the decoder");
  Owned<AVPacket> packet(av_packet_alloc());
  Owned<AVFrame> frame(av_frame_alloc());
  Owned<SwsContext> sws;
  auto take = [&] {
    while (avcodec_receive_frame(ctx.get(), frame.get()) == 0) {
      ++m.frame_count;
      if (!decode_frames) continue;
      Image img(frame->width, frame->height);
      sws.reset(sws_getCachedContext(sws.release(), frame->width, frame->height,
                                     static_cast<AVPixelFormat>(frame->format), frame->width, frame->height,
                                     AV_PIX_FMT_RGBA, SWS_POINT | SWS_ACCURATE_RND, nullptr, nullptr, nullptr));
      if (!sws) throw RenderError(path.string() + ": cannot convert its frames to RGBA");
      std::uint8_t* planes[1] = {img.rgba.data()};
      const int strides[1] = {img.width * 4};
      if (sws_scale(sws.get(), frame->data, frame->linesize, 0, frame->height, planes, strides) != frame->height)
        throw RenderError(path.string() + ": converting a frame to RGBA failed");
      m.frames.push_back(std::move(img));
    }
  };
  int code = 0;
  while ((code = av_read_frame(format.get(), packet.get())) >= 0) {
    const int sent = packet->stream_index == index ? avcodec_send_packet(ctx.get(), packet.get()) : 0;
    av_packet_unref(packet.get());
    if (sent < 0 && sent != AVERROR(EAGAIN)) throw RenderError(path.string() + ": a damaged packet: " + av_error(sent));
    take();
  }
  if (code != AVERROR_EOF) throw RenderError(path.string() + ": reading the movie failed: " + av_error(code));
  if ((code = avcodec_send_packet(ctx.get(), nullptr)) < 0)
    throw RenderError(path.string() + ": draining the decoder failed: " + av_error(code));
  take();
  return m;
}

double psnr(const Image& a, const Image& b) {
  double sum = 0;
  std::size_t count = 0;
  const int w = std::min(a.width, b.width), h = std::min(a.height, b.height);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k) {
        const double d = static_cast<double>(a.pixel(x, y)[k]) - static_cast<double>(b.pixel(x, y)[k]);
        sum += d * d;
        ++count;
      }
  const double mse = count ? sum / static_cast<double>(count) : 0;
  return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

}  // namespace granmovie::render
