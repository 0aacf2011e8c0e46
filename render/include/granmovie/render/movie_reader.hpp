#pragma once
// Reads a movie back (libavformat/libavcodec): stream facts and, optionally,
// every frame decoded to RGBA. For checking written movies and comparing them
// with images.

#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/render/error.hpp"
#include "granmovie/render/image.hpp"

namespace granmovie::render {

struct MovieContents {
  std::string codec, pixel_format;
  int width = 0, height = 0;
  double fps = 0;
  double duration = 0;                // s, of the video stream
  long long frame_count = 0;          // decoded
  std::vector<Image> frames;          // empty unless decoded
};

// Throws RenderError on a missing or unreadable file.
MovieContents read_movie(const std::filesystem::path& path, bool decode_frames = true);

// Peak signal-to-noise ratio of b against a over RGB (dB; 99 when identical).
double psnr(const Image& a, const Image& b);

}  // namespace granmovie::render
