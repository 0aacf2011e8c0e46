#include "grid_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "shaders.hpp"

namespace granmovie::render::detail {

void sort_into_cells(const DiskInstances& instances, float cell, int gx, int gy, std::vector<GridDisk>& sorted,
                     std::vector<GridDisk>& scratch, std::vector<std::int32_t>& starts) {
  const float inverse = 1.0f / cell;
  auto cell_of = [&](const GridDisk& d) {  // sprites lie inside the image
    const auto cx = static_cast<std::uint32_t>(std::min(static_cast<int>(d.x * inverse), gx - 1));
    const auto cy = static_cast<std::uint32_t>(std::min(static_cast<int>(d.y * inverse), gy - 1));
    return cy * static_cast<std::uint32_t>(gx) + cx;
  };
  const std::size_t cells = static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy);
  const std::size_t count = instances.point_count;
  sorted.resize(count);
  scratch.resize(count);
  starts.assign(cells + 1, 0);
  for (std::size_t i = 0; i < count; ++i) {
    const Instance& d = instances.instances[i];
    GridDisk& g = sorted[i];
    g.x = d.a;
    g.y = d.b;
    g.radius = d.c;
    std::memcpy(&g.rgba, d.rgba, 4);
    ++starts[cell_of(g) + 1];
  }
  for (std::size_t c = 1; c < starts.size(); ++c) starts[c] += starts[c - 1];
  constexpr int digit_bits = 11;
  std::array<std::uint32_t, (1u << digit_bits) + 1> counts{};
  for (int shift = 0; (cells - 1) >> shift > 0; shift += digit_bits) {
    counts.fill(0);
    const auto digit = [&](const GridDisk& g) { return (cell_of(g) >> shift) & ((1u << digit_bits) - 1); };
    for (const GridDisk& g : sorted) ++counts[digit(g) + 1];
    for (std::size_t k = 1; k < counts.size(); ++k) counts[k] += counts[k - 1];
    for (const GridDisk& g : sorted) scratch[counts[digit(g)]++] = g;
    sorted.swap(scratch);
  }
}

void GridPass::create() {
  program_ = link_program(grid_vertex_shader(), grid_fragment_shader());
  grid_uniform_ = glGetUniformLocation(program_, "grid");
  cell_uniform_ = glGetUniformLocation(program_, "cell");
  antialias_uniform_ = glGetUniformLocation(program_, "antialias");
  glUseProgram(program_);
  glUniform1i(glGetUniformLocation(program_, "disks"), 0);
  glUniform1i(glGetUniformLocation(program_, "starts"), 1);
  glGenVertexArrays(1, &vao_);
  disks_.create();
  starts_.create();
}

void GridPass::destroy() {
  disks_.destroy();
  starts_.destroy();
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
  vao_ = program_ = 0;
}

void GridPass::sort(const DiskInstances& instances, const RenderStyle& style, float reach) {
  // Cells as large as the largest reach: a disk can touch only pixels of its
  // cell and the 8 around it. (Cells half as large, searched 2 cells around,
  // were measured 25 % slower at 10^6 disks.)
  cell_ = std::max(1.0f, reach);
  gx_ = std::max(1, static_cast<int>(std::ceil(static_cast<float>(style.width) / cell_)));
  gy_ = std::max(1, static_cast<int>(std::ceil(static_cast<float>(style.height) / cell_)));
  sort_into_cells(instances, cell_, gx_, gy_, sorted_, scratch_, cell_starts_);
}

void GridPass::paint(const DiskInstances& instances) {
  const bool two = sorted_.size() >= two_threads_from;
  in_two_parts(two, [&](int part) {
    const auto [first, last] = part_of(part, sorted_.size(), two);
    for (std::size_t k = first; k < last; ++k)
      std::memcpy(&sorted_[k].rgba, instances.color_of_owner(sorted_[k].rgba).data(), 4);
  });
}

void GridPass::draw(const RenderStyle& style) {
  disks_.upload(sorted_, GL_RGBA32UI, GL_TEXTURE0);
  starts_.upload(cell_starts_, GL_R32I, GL_TEXTURE1);
  glUseProgram(program_);
  glUniform2i(grid_uniform_, gx_, gy_);
  glUniform1f(cell_uniform_, cell_);
  glUniform1i(antialias_uniform_, style.antialias ? 1 : 0);
  glBindVertexArray(vao_);
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

}  // namespace granmovie::render::detail
