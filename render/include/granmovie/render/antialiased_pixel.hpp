#pragma once
// Is a pixel part of an anti-aliased edge? The rule of pixelmatch (Mapbox),
// after V. Vyšniauskas, "Anti-aliased pixel and intensity slope detector"
// (2009), written anew here for opaque RGB images:
//
//  1. Among the pixel's 8 neighbours (a pixel on the image's border has fewer,
//     and counts as having one neighbour of its own luma already), more than
//     2 of exactly its luma means it sits in a flat area: not anti-aliased.
//  2. It must have both a darker and a brighter neighbour (luma Y of YIQ,
//     Y = 0.29889531 R + 0.58662247 G + 0.11448223 B); otherwise it is not
//     between two colours.
//  3. It is anti-aliased when its darkest or its brightest neighbour lies
//     inside a flat area in both images: that neighbour has 3 or more of its
//     own 8 neighbours of exactly its colour, in `image` and in `other` alike.
//     So the pixel is a blend between two solid regions, as the coverage of
//     an edge makes it, and a sub-pixel shift of that edge changes it alone.
//
// A pixel that differs between expected and actual is forgiven (Tolerance::
// antialias) when it is anti-aliased by this rule in either image. A disk
// moved by a whole pixel still fails: the pixels it uncovers are flat (rule 1).
//
// Cost: at most 9 x 9 pixel reads, done only for pixels that already differ.
// AntialiasedPixels answers the same for a pair of images from their luma
// and "inside a flat area" computed once per pixel (two planes a side): what
// compare_images uses, since a frame that moved differs in most of its pixels.

#include <cstdint>
#include <vector>

#include "granmovie/render/image.hpp"

namespace granmovie::render {

// (x, y) in `image`, with `other` the image it is compared with (same size).
bool antialiased_pixel(const Image& image, const Image& other, int x, int y);

// The rule for two images of one size, each pixel's luma and flatness
// computed once (on the first question).
class AntialiasedPixels {
 public:
  AntialiasedPixels(const Image& expected, const Image& actual) : images_{&expected, &actual} {}
  // antialiased_pixel(expected, actual, x, y) || antialiased_pixel(actual, expected, x, y)
  bool in_either(int x, int y);

 private:
  bool in(int side, int x, int y) const;
  void prepare();
  const Image* images_[2];
  std::vector<double> luma_[2];
  std::vector<std::uint8_t> flat_[2];
  bool prepared_ = false;
};

}  // namespace granmovie::render
