#include "granmovie/render/movie_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

#include "granmovie/files/output_files.hpp"

namespace granmovie::render {
namespace {

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool is_gif(const std::filesystem::path& path) { return lower_extension(path) == ".gif"; }

// The movie's bytes go to a descriptor of our own (made new, never through a
// link or over a file already at the partial name: files::create_new_file)
// rather than through libav's file protocol, which opens by name. Seekable:
// MP4 and MOV go back to the start to write their index's size.
// FFmpeg 7 made the buffer const (FF_API_AVIO_WRITE_NONCONST).
#if LIBAVFORMAT_VERSION_MAJOR >= 61
using WriteBuffer = const std::uint8_t*;
#else
using WriteBuffer = std::uint8_t*;
#endif
int write_to_fd(void* opaque, WriteBuffer data, int size) {
  const int fd = *static_cast<const int*>(opaque);
  for (int done = 0; done < size;) {
    const ssize_t n = ::write(fd, data + done, static_cast<std::size_t>(size - done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return AVERROR(errno);
    done += static_cast<int>(n);
  }
  return size;
}

std::int64_t seek_fd(void* opaque, std::int64_t offset, int whence) {
  const int fd = *static_cast<const int*>(opaque);
  if (whence & AVSEEK_SIZE) {
    struct stat st {};
    return fstat(fd, &st) == 0 ? static_cast<std::int64_t>(st.st_size) : AVERROR(errno);
  }
  const off_t at = lseek(fd, static_cast<off_t>(offset), whence & ~AVSEEK_FORCE);
  return at < 0 ? AVERROR(errno) : static_cast<std::int64_t>(at);
}

}  // namespace

const std::vector<std::string>& movie_presets() {
  static const std::vector<std::string> presets{"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return presets;
}

const std::vector<std::string>& movie_tunes() {
  static const std::vector<std::string> tunes{"none", "film", "animation", "grain", "stillimage",
                                              "psnr", "ssim", "fastdecode", "zerolatency"};
  return tunes;
}

std::filesystem::path movie_partial_path(const std::filesystem::path& path) { return files::partial_name(path); }

const std::vector<std::string>& movie_containers() {
  static const std::vector<std::string> containers{".mp4", ".mkv", ".mov", ".gif"};
  return containers;
}

MovieContainer movie_container_of(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".gif") return {"GIF", 100};  // delays in centiseconds
  if (ext == ".mp4") return {"MP4", max_fps};
  if (ext == ".mkv") return {"Matroska (.mkv)", max_fps};
  if (ext == ".mov") return {"QuickTime (.mov)", max_fps};
  return {"a movie", max_fps};
}

void check_movie_options(const std::filesystem::path& path, const MovieOptions& o) {
  const std::string ext = lower_extension(path);
  const auto& containers = movie_containers();
  if (std::find(containers.begin(), containers.end(), ext) == containers.end())
    throw RenderError(path.string() + ": unknown movie container \"" + ext + "\" (expected .mp4, .mkv, .mov or .gif)");
  const MovieContainer container = movie_container_of(path);
  if (!(o.fps > 0 && o.fps <= container.max_fps)) {
    char got[32], most[32];
    std::snprintf(got, sizeof got, "%g", o.fps);
    std::snprintf(most, sizeof most, "%g", container.max_fps);
    throw RenderError(path.string() + ": fps must be in (0, " + most + "] for " + container.name + ", got " + got +
                      (container.max_fps < max_fps ? " (a GIF's frame delays are whole hundredths of a second; an .mp4 holds up to " +
                                                         std::to_string(static_cast<int>(max_fps)) + " fps)"
                                                   : std::string()));
  }
  if (o.crf < 0 || o.crf > max_crf) throw RenderError("crf must be in [0, 51], got " + std::to_string(o.crf));
  const auto& p = movie_presets();
  if (std::find(p.begin(), p.end(), o.preset) == p.end()) {
    std::string list;
    for (const auto& name : p) list += (list.empty() ? "" : ", ") + name;
    throw RenderError("unknown preset \"" + o.preset + "\" (expected one of " + list + ")");
  }
  const auto& t = movie_tunes();
  if (std::find(t.begin(), t.end(), o.tune) == t.end()) {
    std::string list;
    for (const auto& name : t) list += (list.empty() ? "" : ", ") + name;
    throw RenderError("unknown tune \"" + o.tune + "\" (expected one of " + list + ")");
  }
}

struct MovieEncoder::Impl {
  std::filesystem::path final_path, partial_path, closed_path;
  int width = 0, height = 0;          // of the images
  int coded_width = 0, coded_height = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  // GIF: each frame's own palette, made by libavfilter's palettegen and
  // applied by paletteuse (buffer -> split -> palettegen/paletteuse -> sink).
  AVFilterGraph* graph = nullptr;
  AVFilterContext* source = nullptr;
  AVFilterContext* sink = nullptr;
  AVFrame* rgba = nullptr;      // the image handed to the graph
  AVFrame* filtered = nullptr;  // a paletted frame from the graph
  std::vector<std::uint8_t> padded_rgba;
  long long count = 0;
  bool header_written = false, finished = false;
  files::UniqueFd fd;  // the partial file, written through io
  int fd_number = -1;  // what the callbacks are handed
  AVIOContext* io = nullptr;

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw RenderError(final_path.string() + ": " + what + ": " + av_error(code));
  }

  ~Impl() {
    avfilter_graph_free(&graph);
    av_frame_free(&rgba);
    av_frame_free(&filtered);
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    free_io();
    avformat_free_context(format);
  }

  void free_io() {
    if (!io) return;
    av_freep(&io->buffer);
    avio_context_free(&io);
    if (format) format->pb = nullptr;
  }

  // Flushes what libav holds and closes the file; fails with the reason.
  void close_file() {
    avio_flush(io);
    const int code = io->error;
    free_io();
    if (code < 0) fail("writing the file", code);
    if (const int error = fd.close(); error != 0) fail("closing the file", AVERROR(error));
  }

  // Sends one frame (or nullptr to drain) and writes every packet that comes out.
  void send(AVFrame* f) {
    int code = avcodec_send_frame(codec, f);
    if (code < 0) fail("encoding a frame", code);
    while (true) {
      code = avcodec_receive_packet(codec, packet);
      if (code == AVERROR(EAGAIN) || code == AVERROR_EOF) return;
      if (code < 0) fail("encoding a frame", code);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      code = av_interleaved_write_frame(format, packet);  // takes the packet's reference
      if (code < 0) fail("writing the movie", code);  // the reason is libav's (errno's, for a write)
    }
  }

  // The palette graph for a GIF of w x h RGBA frames.
  void make_palette_graph(const std::string& dither) {
    graph = avfilter_graph_alloc();
    rgba = av_frame_alloc();
    filtered = av_frame_alloc();
    if (!graph || !rgba || !filtered) throw RenderError(final_path.string() + ": out of memory");
    char args[200];
    std::snprintf(args, sizeof args, "video_size=%dx%d:pix_fmt=%d:time_base=%d/%d:pixel_aspect=1/1", coded_width,
                  coded_height, static_cast<int>(AV_PIX_FMT_RGBA), codec->time_base.num, codec->time_base.den);
    int code = avfilter_graph_create_filter(&source, avfilter_get_by_name("buffer"), "in", args, nullptr, graph);
    if (code < 0) fail("making the GIF palette filter (buffer)", code);
    code = avfilter_graph_create_filter(&sink, avfilter_get_by_name("buffersink"), "out", nullptr, nullptr, graph);
    if (code < 0) fail("making the GIF palette filter (buffersink)", code);
    const AVPixelFormat paletted = AV_PIX_FMT_PAL8;  // the sink's one format
    code = av_opt_set_bin(sink, "pix_fmts", reinterpret_cast<const std::uint8_t*>(&paletted), sizeof paletted,
                          AV_OPT_SEARCH_CHILDREN);
    if (code < 0) fail("making the GIF palette filter (pixel format)", code);
    AVFilterInOut* outputs = avfilter_inout_alloc();
    AVFilterInOut* inputs = avfilter_inout_alloc();
    if (!outputs || !inputs) {
      avfilter_inout_free(&outputs);
      avfilter_inout_free(&inputs);
      throw RenderError(final_path.string() + ": out of memory");
    }
    outputs->name = av_strdup("in");
    outputs->filter_ctx = source;
    inputs->name = av_strdup("out");
    inputs->filter_ctx = sink;
    // stats_mode=single: a palette of each frame's own colours; new=1: each
    // frame mapped with its own palette (the GIF's local colour tables).
    const std::string description =
        "split[a][b];[a]palettegen=stats_mode=single:reserve_transparent=0[p];[b][p]paletteuse=new=1:dither=" + dither;
    code = avfilter_graph_parse_ptr(graph, description.c_str(), &inputs, &outputs, nullptr);
    avfilter_inout_free(&outputs);
    avfilter_inout_free(&inputs);
    if (code < 0) fail("making the GIF palette filter", code);
    code = avfilter_graph_config(graph, nullptr);
    if (code < 0) fail("making the GIF palette filter", code);
  }

  // Every paletted frame the graph has ready, to the encoder.
  void drain_graph() {
    while (true) {
      const int code = av_buffersink_get_frame(sink, filtered);
      if (code == AVERROR(EAGAIN) || code == AVERROR_EOF) return;
      if (code < 0) fail("choosing a GIF palette", code);
      send(filtered);
      av_frame_unref(filtered);
    }
  }
};

MovieEncoder::MovieEncoder(const std::filesystem::path& path, int width, int height, const MovieOptions& options)
    : impl_(std::make_unique<Impl>()) {
  check_movie_options(path, options);
  // A movie needs a seekable regular file (its index is written at the end).
  std::filesystem::path target;
  try {
    target = files::output_target(path);
  } catch (const files::FileError& e) {
    throw RenderError(e.what());
  }
  auto& s = *impl_;
  s.final_path = target;
  s.partial_path = movie_partial_path(target);
  s.width = width;
  s.height = height;
  const bool gif = is_gif(path);
  // yuv420p subsamples chroma 2x2: pad odd sizes by one edge row or column.
  s.coded_width = gif ? width : width + (width & 1);
  s.coded_height = gif ? height : height + (height & 1);
  av_log_set_level(AV_LOG_ERROR);

  int code = avformat_alloc_output_context2(&s.format, nullptr, gif ? "gif" : nullptr, s.partial_path.c_str());
  if (code < 0 || !s.format) s.fail("choosing the container", code);
  const AVCodec* encoder = gif ? avcodec_find_encoder(AV_CODEC_ID_GIF) : avcodec_find_encoder_by_name("libx264");
  if (!encoder)
    throw RenderError(path.string() + ": this FFmpeg has no " + (gif ? "GIF" : "libx264") + " encoder");
  s.stream = avformat_new_stream(s.format, nullptr);
  s.codec = avcodec_alloc_context3(encoder);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (!s.stream || !s.codec || !s.frame || !s.packet) throw RenderError(path.string() + ": out of memory");
  const AVRational rate = av_d2q(options.fps, 100000);
  s.codec->width = s.coded_width;
  s.codec->height = s.coded_height;
  s.codec->time_base = av_inv_q(rate);
  s.codec->framerate = rate;
  const bool palette = gif && !options.gif_fixed_palette;
  s.codec->pix_fmt = palette ? AV_PIX_FMT_PAL8 : gif ? AV_PIX_FMT_RGB8 : AV_PIX_FMT_YUV420P;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* settings = nullptr;
  if (!gif) {
    av_dict_set(&settings, "preset", options.preset.c_str(), 0);
    av_dict_set(&settings, "crf", std::to_string(options.crf).c_str(), 0);
    if (options.tune != "none") av_dict_set(&settings, "tune", options.tune.c_str(), 0);
  }
  code = avcodec_open2(s.codec, encoder, &settings);
  av_dict_free(&settings);
  if (code < 0) s.fail("opening the encoder", code);
  code = avcodec_parameters_from_context(s.stream->codecpar, s.codec);
  if (code < 0) s.fail("setting the stream parameters", code);
  s.stream->time_base = s.codec->time_base;
  s.stream->avg_frame_rate = rate;

  if (palette) {
    s.make_palette_graph(options.gif_dither);
  } else {
    s.frame->format = s.codec->pix_fmt;
    s.frame->width = s.coded_width;
    s.frame->height = s.coded_height;
    code = av_frame_get_buffer(s.frame, 0);
    if (code < 0) s.fail("allocating a frame", code);
    s.scaler = sws_getContext(s.coded_width, s.coded_height, AV_PIX_FMT_RGBA, s.coded_width, s.coded_height,
                              s.codec->pix_fmt, SWS_POINT, nullptr, nullptr, nullptr);
    if (!s.scaler) throw RenderError(path.string() + ": cannot set up the colour conversion");
  }

  try {
    s.fd = files::create_new_file(s.partial_path);
  } catch (const files::FileError& e) {
    throw RenderError(e.what());
  }
  s.fd_number = s.fd.get();
  constexpr int buffer_size = 1 << 16;
  auto* buffer = static_cast<unsigned char*>(av_malloc(buffer_size));
  if (buffer) s.io = avio_alloc_context(buffer, buffer_size, 1, &s.fd_number, nullptr, write_to_fd, seek_fd);
  if (!s.io) {
    av_free(buffer);
    throw RenderError(path.string() + ": out of memory");
  }
  s.format->pb = s.io;
  s.format->flags |= AVFMT_FLAG_CUSTOM_IO;
  code = avformat_write_header(s.format, nullptr);
  if (code < 0) s.fail("writing the header", code);
  s.header_written = true;
}

// Unfinished (an exception, a stop): the movie is closed so that it plays up
// to its last frame, and keeps its ".partial" name. Never throws.
MovieEncoder::~MovieEncoder() {
  if (impl_ && impl_->header_written && !impl_->finished) {
    try {
      close(false);
    } catch (...) {
    }
  }
}

void MovieEncoder::add(const Image& image) {
  auto& s = *impl_;
  if (image.width != s.width || image.height != s.height)
    throw RenderError(s.final_path.string() + ": frame of " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " in a movie of " + std::to_string(s.width) + "x" +
                     std::to_string(s.height));
  const std::uint8_t* source = image.rgba.data();
  int stride = image.width * 4;
  if (s.coded_width != s.width || s.coded_height != s.height) {
    // Pad by repeating the last column and row.
    stride = s.coded_width * 4;
    s.padded_rgba.resize(static_cast<std::size_t>(stride) * static_cast<std::size_t>(s.coded_height));
    for (int y = 0; y < s.coded_height; ++y) {
      const int sy = std::min(y, s.height - 1);
      std::uint8_t* row = &s.padded_rgba[static_cast<std::size_t>(y) * static_cast<std::size_t>(stride)];
      std::memcpy(row, image.pixel(0, sy), static_cast<std::size_t>(s.width) * 4);
      if (s.coded_width > s.width) std::memcpy(row + s.width * 4, image.pixel(s.width - 1, sy), 4);
    }
    source = s.padded_rgba.data();
  }
  if (s.graph) {
    // The image itself, lent to the graph (which copies what it keeps).
    s.rgba->format = AV_PIX_FMT_RGBA;
    s.rgba->width = s.coded_width;
    s.rgba->height = s.coded_height;
    s.rgba->data[0] = const_cast<std::uint8_t*>(source);
    s.rgba->linesize[0] = stride;
    s.rgba->pts = s.count++;
    const int code = av_buffersrc_write_frame(s.source, s.rgba);
    s.rgba->data[0] = nullptr;
    if (code < 0) s.fail("choosing a GIF palette", code);
    s.drain_graph();
    return;
  }
  int code = av_frame_make_writable(s.frame);
  if (code < 0) s.fail("preparing a frame", code);
  const std::uint8_t* planes[1] = {source};
  const int strides[1] = {stride};
  if (sws_scale(s.scaler, planes, strides, 0, s.coded_height, s.frame->data, s.frame->linesize) != s.coded_height)
    throw RenderError(s.final_path.string() + ": converting a frame to the movie's colours failed");
  s.frame->pts = s.count++;
  s.send(s.frame);
}

std::filesystem::path MovieEncoder::finish() { return close(true); }
std::filesystem::path MovieEncoder::finish_partial() { return close(false); }

std::filesystem::path MovieEncoder::close(bool complete) {
  auto& s = *impl_;
  if (s.finished) return s.closed_path;
  s.finished = true;
  s.closed_path = s.partial_path;
  if (s.graph) {
    const int end = av_buffersrc_add_frame(s.source, nullptr);  // the end of the stream
    if (end < 0) s.fail("choosing a GIF palette", end);
    s.drain_graph();
  }
  s.send(nullptr);
  int code = av_write_trailer(s.format);
  if (code < 0) s.fail("writing the trailer", code);
  s.close_file();
  if (!complete) return s.partial_path;
  try {
    files::move_into_place(s.partial_path, s.final_path);
  } catch (const files::FileError& e) {
    throw RenderError(e.what());
  }
  s.closed_path = s.final_path;
  return s.final_path;
}

long long MovieEncoder::frames() const { return impl_->count; }
bool MovieEncoder::padded() const {
  return impl_->coded_width != impl_->width || impl_->coded_height != impl_->height;
}

}  // namespace granmovie::render
