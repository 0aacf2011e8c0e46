#pragma once
// Image comparison for regression tests of figures (docs/image-regression.md).
//
// A pixel is "bad" when any of its channels differs by more than `threshold`
// levels. Anti-aliasing and driver differences move edge pixels by a few
// levels; a disk moved or resized by one pixel changes its whole rim by far
// more, which a global RMS would average away, so the verdict is a count of
// bad pixels against a budget, not the RMS (both are reported).
//
// Two further tolerances, each off unless asked for:
//  - antialias: a bad pixel that is an anti-aliased edge pixel in either image
//    (pixelmatch's rule, antialiased_pixel.hpp) is not counted, but reported;
//  - min_ssim: the mean structural similarity (Wang et al. 2004,
//    structural_similarity.hpp) must reach this floor as well.
// Several goldens may be valid for one image (another driver, another
// platform): the image matches when it matches any one of them.

#include <cstddef>
#include <optional>
#include <vector>

#include "granmovie/render/image.hpp"

namespace granmovie::render {

struct Tolerance {
  int threshold = 32;               // levels a channel may differ by (0 to 255)
  long long max_bad_pixels = 0;     // bad pixels allowed
  bool antialias = false;           // bad pixels on anti-aliased edges do not count
  std::optional<double> min_ssim;   // structural similarity floor, in [-1, 1]
};

struct Comparison {
  bool same_size = true;
  double rms = 0;                    // over all channels, levels
  int max_difference = 0;            // levels
  long long bad_pixels = 0;          // pixels with a channel off by more than the threshold (and counted)
  long long antialiased_pixels = 0;  // off by more than the threshold, but anti-aliased edges (antialias only)
  std::optional<double> ssim;        // mean structural similarity (computed when min_ssim is set)
  bool match = false;                // the verdict under the tolerance it was compared with
};

// The bad pixels at `threshold`, every one counted (no antialias, no SSIM);
// `match` is whether there are none.
Comparison compare_images(const Image& expected, const Image& actual, int threshold);
// The comparison and verdict under a whole tolerance. Images of different
// sizes never match.
Comparison compare_images(const Image& expected, const Image& actual, const Tolerance& tolerance);

// An image compared with each of several valid goldens.
struct GoldenVerdict {
  std::vector<Comparison> comparisons;  // one per golden, in their order
  std::optional<std::size_t> matched;   // the first golden it matches
  std::size_t closest = 0;  // the golden matched, else the one with the fewest bad pixels (same size first)
  bool match() const { return matched.has_value(); }
};
GoldenVerdict compare_with_goldens(const std::vector<Image>& goldens, const Image& actual, const Tolerance& tolerance);

// Where they differ: the expected image faded, bad pixels in red, smaller
// differences in orange.
Image difference_image(const Image& expected, const Image& actual, int threshold);
// The same, with the pixels that antialias forgave in yellow.
Image difference_image(const Image& expected, const Image& actual, const Tolerance& tolerance);

}  // namespace granmovie::render
