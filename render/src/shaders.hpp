#pragma once
// The renderer's GLSL programs (OpenGL 3.3 core), as source text.
//  - disks and bands: one instance per disk (a point sprite, or a quad when
//    too large for a point or centred outside the image) or per axis-aligned
//    band (reservoir lines, the box outline), coverage computed per fragment;
//  - the grid pass: one full-image quad whose fragments gather the disks of
//    their grid cell and the 8 around it (grid_pass.hpp).
// Both compute a disk's coverage with the same ink() (shaders.cpp).

namespace granmovie::render::detail {

const char* disk_vertex_shader();
const char* disk_fragment_shader();
const char* grid_vertex_shader();
const char* grid_fragment_shader();

}  // namespace granmovie::render::detail
