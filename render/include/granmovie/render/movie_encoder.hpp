#pragma once
// MovieEncoder: images to a movie file with FFmpeg's libraries.
//
// The container follows the file name: ".mp4" (and ".mkv", ".mov") hold H.264
// from libx264 in yuv420p; ".gif" an animated GIF (each frame with its own
// 256-colour palette, for slides and web pages). yuv420p needs even sizes: an odd width or height
// is padded by one column or row repeating the edge, and the padding is
// reported by padded(). The file is written as "<stem>.partial<ext>" and
// renamed by finish() only: a failed or stopped encode (finish_partial(), or
// the destructor) leaves a movie that plays up to its last frame under the
// ".partial" name, never a complete-looking one. No libav type appears here.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "granmovie/render/error.hpp"
#include "granmovie/render/image.hpp"

namespace granmovie::render {

// Defaults: ultrafast at CRF 18 encodes about 190 frames/s of 1024^2 paper
// frames at 37 dB PSNR; slower presets make smaller files at lower speed
// (tools/bench/bench_movie, README "Movies").
struct MovieOptions {
  double fps = 30;
  int crf = 18;                     // H.264 constant rate factor, 0 (lossless) .. 51
  std::string preset = "ultrafast"; // libx264 preset
  std::string tune = "none";        // libx264 tune, or "none"
  // GIF: each frame's own 256-colour palette (libavfilter's palettegen and
  // paletteuse, with this dither), or the fixed 3-3-2 palette of earlier
  // versions (for comparison: docs/performance.md, Movies).
  bool gif_fixed_palette = false;
  std::string gif_dither = "none";
};

// What a movie may be: the libx264 presets, fastest first; the containers
// (lower-case file extensions); frame rate and CRF ranges.
const std::vector<std::string>& movie_presets();
// "none" and libx264's tunes: "film", "animation", "grain", "stillimage",
// "psnr", "ssim", "fastdecode", "zerolatency".
const std::vector<std::string>& movie_tunes();
const std::vector<std::string>& movie_containers();
inline constexpr double max_fps = 240;
inline constexpr int max_crf = 51;
// The container a movie's name chooses and the highest frame rate it holds:
// a GIF's frame delays are whole hundredths of a second, so 100 fps at most;
// MP4, MOV (time base 1/fps) and Matroska (1 ms ticks) hold every rate up
// to max_fps. A name of no known container: "a movie", max_fps.
struct MovieContainer {
  std::string name;  // "GIF", "MP4", "Matroska (.mkv)", "QuickTime (.mov)"
  double max_fps = 0;
};
MovieContainer movie_container_of(const std::filesystem::path& path);
// Throws RenderError naming the problem (fps, crf, preset, tune, container).
void check_movie_options(const std::filesystem::path& path, const MovieOptions& options);

// Where an unfinished movie is: "dir/clip.mp4" -> "dir/clip.partial.mp4".
std::filesystem::path movie_partial_path(const std::filesystem::path& path);

class MovieEncoder {
 public:
  MovieEncoder(const std::filesystem::path& path, int width, int height, const MovieOptions& options = {});
  ~MovieEncoder();  // closes an unfinished movie under its ".partial" name (errors swallowed)
  MovieEncoder(const MovieEncoder&) = delete;
  MovieEncoder& operator=(const MovieEncoder&) = delete;

  void add(const Image& image);  // same size as given at construction
  // Drains the encoder, writes the trailer, renames to the final name.
  std::filesystem::path finish();
  // The same, keeping the ".partial" name (a stopped run). Returns that path.
  std::filesystem::path finish_partial();
  long long frames() const;
  bool padded() const;

 private:
  std::filesystem::path close(bool complete);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::render
