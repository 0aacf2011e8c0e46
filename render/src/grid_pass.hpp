#pragma once
// GridPass: disks drawn by a per-pixel gather, for many small disks.
//
// One full-image quad whose fragment shader gathers the disks centred in its
// grid cell and the 8 around it (cells as large as the largest reach, so no
// disk is missed) and sums their coverages. The disks are sorted by cell on
// the CPU, by an LSD radix sort on the cell index, 11 bits a pass: its
// scatters go to 2048 streams at a time, where a direct counting sort
// scatters to every cell at once and misses the cache at 10^6 disks. Sprites
// cost about 0.33 us per disk in llvmpipe's vertex stage; this pass about
// 14 ms per 1024^2 image plus 0.05 us per disk (tools/bench/bench_render).

#include <cstdint>
#include <vector>

#include "disk_instances.hpp"
#include "gl.hpp"

namespace granmovie::render::detail {

// A disk as the shader reads it (one RGBA32UI texel): x, y and radius in px
// as float bits, and the colour's four bytes.
struct GridDisk {
  float x, y, radius;
  std::uint32_t rgba;
};
static_assert(sizeof(GridDisk) == 16);

// The sprite disks of `instances` sorted by cell of side `cell` (px) over a
// gx x gy grid; starts[c] is the first disk of cell c (row-major), starts[gx gy] the count.
void sort_into_cells(const DiskInstances& instances, float cell, int gx, int gy, std::vector<GridDisk>& sorted,
                     std::vector<GridDisk>& scratch, std::vector<std::int32_t>& starts);

class GridPass {
 public:
  void create();   // with a context current
  void destroy();  // with the same context current
  // The sprite disks of `instances`, the farthest reaching `reach` px, in
  // an image of style's size, sorted by cell for draw. No GL: on any thread.
  void sort(const DiskInstances& instances, const RenderStyle& style, float reach);
  // The sorted disks take their owners' colours: once, when sort was given
  // instances built with owners (DiskInstances::build_geometry) and their
  // colours have been picked since (DiskInstances::pick_colors).
  void paint(const DiskInstances& instances);
  // The sorted disks into the bound framebuffer of style's size. Leaves
  // blending premultiplied.
  void draw(const RenderStyle& style);

 private:
  GLuint program_ = 0, vao_ = 0;
  float cell_ = 1;
  int gx_ = 1, gy_ = 1;
  GLint grid_uniform_ = -1, cell_uniform_ = -1, antialias_uniform_ = -1;
  TextureBuffer disks_, starts_;
  std::vector<GridDisk> sorted_, scratch_;
  std::vector<std::int32_t> cell_starts_;
};

}  // namespace granmovie::render::detail
