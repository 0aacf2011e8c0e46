#pragma once
// Reads a movie back with libavformat/libavcodec for the tests: stream facts
// and decoded frames as RGBA images.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "granmovie/render/image.hpp"

namespace granmovie::test {

struct MovieFacts {
  std::string codec, pixel_format;
  int width = 0, height = 0;
  double duration = 0;  // s, of the stream
  double fps = 0;
  std::vector<render::Image> frames;  // decoded, RGBA
};

inline MovieFacts probe_movie(const std::string& path, bool decode = true) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error("cannot open " + path);
  if (avformat_find_stream_info(format, nullptr) < 0) throw std::runtime_error("no stream info in " + path);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) throw std::runtime_error("no video stream in " + path);
  AVStream* stream = format->streams[index];
  MovieFacts facts;
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  facts.codec = codec ? codec->name : "?";
  facts.pixel_format = av_get_pix_fmt_name(static_cast<AVPixelFormat>(stream->codecpar->format));
  facts.width = stream->codecpar->width;
  facts.height = stream->codecpar->height;
  facts.fps = av_q2d(stream->avg_frame_rate);
  if (stream->duration != AV_NOPTS_VALUE) facts.duration = static_cast<double>(stream->duration) * av_q2d(stream->time_base);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(ctx, stream->codecpar);
  avcodec_open2(ctx, codec, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto take = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      if (!decode) {
        facts.frames.emplace_back();
        continue;
      }
      render::Image img(frame->width, frame->height);
      sws = sws_getCachedContext(sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                 frame->width, frame->height, AV_PIX_FMT_RGBA, SWS_POINT | SWS_ACCURATE_RND, nullptr,
                                 nullptr, nullptr);
      std::uint8_t* planes[1] = {img.rgba.data()};
      const int strides[1] = {img.width * 4};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, planes, strides);
      facts.frames.push_back(std::move(img));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) avcodec_send_packet(ctx, packet);
    av_packet_unref(packet);
    take();
  }
  avcodec_send_packet(ctx, nullptr);
  take();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&ctx);
  avformat_close_input(&format);
  return facts;
}

// Peak signal-to-noise ratio of b against a over RGB, dB.
inline double psnr(const render::Image& a, const render::Image& b) {
  double sum = 0;
  std::size_t count = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int k = 0; k < 3; ++k) {
        const double d = static_cast<double>(a.pixel(x, y)[k]) - static_cast<double>(b.pixel(x, y)[k]);
        sum += d * d;
        ++count;
      }
  const double mse = sum / static_cast<double>(count);
  return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : 99.0;
}

}  // namespace granmovie::test
