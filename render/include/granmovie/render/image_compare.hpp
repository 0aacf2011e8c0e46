#pragma once
// Image comparison for regression tests of figures.
//
// A pixel is "bad" when any of its channels differs by more than `threshold`
// levels. Anti-aliasing and driver differences move edge pixels by a few
// levels; a disk moved or resized by one pixel changes its whole rim by far
// more, which a global RMS would average away, so the verdict is a count of
// bad pixels, not the RMS (both are reported).

#include "granmovie/render/image.hpp"

namespace granmovie::render {

struct Comparison {
  bool same_size = true;
  double rms = 0;            // over all channels, levels
  int max_difference = 0;    // levels
  long long bad_pixels = 0;  // pixels with a channel off by more than the threshold
};

Comparison compare_images(const Image& expected, const Image& actual, int threshold);
// Where they differ: the expected image faded, bad pixels in red, smaller
// differences in orange.
Image difference_image(const Image& expected, const Image& actual, int threshold);

}  // namespace granmovie::render
