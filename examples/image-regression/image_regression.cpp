// image-regression EXPECTED.png ACTUAL.png [--diff DIFF.png] [--threshold LEVELS] [--max-bad-pixels N]
//
// A regression check of a figure against its golden image, the way a project
// that draws with granmovie would write one: granmovie::render reads both PNGs,
// compares them and draws where they differ. The verdict, the numbers printed
// and the difference image are those of `granmovie compare` with the same
// defaults (a channel may be off by 32 levels; no pixel may be off by more).
// Exit 0 when the images match, 1 when they differ, 2 on bad input.

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"

namespace render = granmovie::render;

namespace {

[[noreturn]] void usage(const std::string& message) {
  std::fprintf(stderr,
               "image-regression: %s\n"
               "usage: image-regression EXPECTED.png ACTUAL.png [--diff DIFF.png] [--threshold LEVELS] "
               "[--max-bad-pixels N]\n",
               message.c_str());
  std::exit(2);
}

long long number(const char* text, long long low, long long high, const std::string& option) {
  char* end = nullptr;
  const long long value = std::strtoll(text, &end, 10);
  if (end == text || *end != '\0' || value < low || value > high)
    usage(option + " " + text + ": expected a whole number from " + std::to_string(low) + " to " +
          std::to_string(high));
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  std::string expected_path, actual_path, diff_path;
  int threshold = 32;         // granmovie compare's defaults
  long long max_bad = 0;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    const bool has_value = k + 1 < argc;
    if (arg == "--diff" && has_value) {
      diff_path = argv[++k];
    } else if (arg == "--threshold" && has_value) {
      threshold = static_cast<int>(number(argv[++k], 0, 255, arg));
    } else if (arg == "--max-bad-pixels" && has_value) {
      max_bad = number(argv[++k], 0, 1LL << 40, arg);
    } else if (arg.rfind("--", 0) == 0) {
      usage("unknown option " + arg + (has_value ? "" : " (or a missing value)"));
    } else if (expected_path.empty()) {
      expected_path = arg;
    } else if (actual_path.empty()) {
      actual_path = arg;
    } else {
      usage("one golden and one image to check, not more");
    }
  }
  if (actual_path.empty()) usage("expected two PNG files");

  try {
    // The sizes from the headers first: images of different sizes are never decoded.
    const auto a = render::read_png_size(expected_path), b = render::read_png_size(actual_path);
    if (a != b) {
      std::fprintf(stderr, "image-regression: sizes differ: %s is %dx%d, %s is %dx%d\n", expected_path.c_str(),
                   a.width, a.height, actual_path.c_str(), b.width, b.height);
      return 2;
    }
    const render::Image expected = render::read_png(expected_path), actual = render::read_png(actual_path);
    const render::Comparison c = render::compare_images(expected, actual, threshold);
    std::printf("rms %.4f levels, max difference %d levels, %lld pixels off by more than %d levels (allowed %lld)\n",
                c.rms, c.max_difference, c.bad_pixels, threshold, max_bad);
    if (!diff_path.empty()) render::write_png(diff_path, render::difference_image(expected, actual, threshold));
    const bool match = c.bad_pixels <= max_bad;
    std::printf("%s\n", match ? "match" : "DIFFER");
    return match ? 0 : 1;
  } catch (const std::exception& e) {  // render::RenderError: a missing or unreadable file
    std::fprintf(stderr, "image-regression: %s\n", e.what());
    return 2;
  }
}
