#pragma once
// The structural similarity index (SSIM) of Wang, Bovik, Sheikh and
// Simoncelli, "Image quality assessment: from error visibility to structural
// similarity", IEEE Trans. Image Process. 13, 600-612 (2004), with the
// paper's parameters: an 11 x 11 circular-symmetric Gaussian window of
// standard deviation 1.5 px (normalised), K1 = 0.01, K2 = 0.03, L = 255
// (8-bit levels), so C1 = (K1 L)^2 and C2 = (K2 L)^2, and the population
// (not sample) variances inside the window:
//
//   SSIM(x, y) = (2 mu_x mu_y + C1)(2 sigma_xy + C2)
//              / ((mu_x^2 + mu_y^2 + C1)(sigma_x^2 + sigma_y^2 + C2)).
//
// Computed on each of R, G and B and averaged over the pixels whose whole
// window lies inside the image (5 px in from every border), then over the
// three channels: scikit-image's structural_similarity(..., channel_axis=2,
// gaussian_weights=True, sigma=1.5, use_sample_covariance=False,
// data_range=255) gives the same number (tests/cli/check_ssim.py).
// 1 for identical images; lower as structure differs.
//
// Cost: two passes of the 11-tap window over 5 products, 3 channels, in
// double precision (so that it is scikit-image's number to 1e-9), along rows
// that the compiler vectorizes (cloned for AVX2), nothing the size of the
// image allocated (a ring of 11 filtered rows): about 0.07 s of one core
// for 1024 x 1024 (tools/bench/regress_suite).

#include "granmovie/render/image.hpp"

namespace granmovie::render {

// The side of the window (px) and so the smallest image it applies to.
inline constexpr int ssim_window = 11;

// Mean SSIM of two images of one size, each side at least ssim_window px
// (throws RenderError otherwise).
double structural_similarity(const Image& a, const Image& b);

}  // namespace granmovie::render
