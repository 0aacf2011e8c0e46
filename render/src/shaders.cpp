#include "shaders.hpp"

#include <string>

namespace granmovie::render::detail {
namespace {

#define GRANMOVIE_GLSL_VERSION "#version 330 core\n"

// A disk's coverage of a pixel: the one-pixel ramp clamp(r - d + 1/2, 0, 1)
// at distance d from its centre, or a hard edge without anti-aliasing. The
// ramp puts pi (r^2 + 1/12) of ink on the image for a disk of radius
// r >= 1/2 px, close to its area; below, pi (r + 1/2)^3 / 3, which does not
// vanish with r: a disk of 0.2 px would get 2.9 times its area. Sub-pixel
// disks are scaled to their area, so that dense frames of tiny disks keep
// their grey level (tools/bench/bench_render: the error against a
// supersampled frame).
const char* const coverage_function = R"(
float ink(float r) {
  return r >= 0.5 ? 1.0 : 3.0 * r * r / ((r + 0.5) * (r + 0.5) * (r + 0.5));
}
float disk_coverage(float r, float distance, int antialias) {
  float inside = r - distance;
  return antialias == 1 ? clamp(inside + 0.5, 0.0, 1.0) * ink(r) : (inside >= 0.0 ? 1.0 : 0.0);
}
)";

const char* const disk_vertex_body = R"(
layout(location = 0) in vec4 shape;
layout(location = 1) in vec4 color;
layout(location = 2) in float kind;
uniform vec2 size;
out vec4 v_shape;
out vec4 v_color;
flat out float v_kind;
uniform int points;
void main() {
  v_shape = shape;
  v_color = color;
  v_kind = kind;
  if (points == 1) {  // a disk as one point sprite covering its square
    gl_Position = vec4(shape.xy / size * 2.0 - 1.0, 0.0, 1.0);
    gl_PointSize = 2.0 * (shape.z + 1.0);
    return;
  }
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  vec2 lo, hi;
  if (kind < 0.5) {  // disk: centre (a, b), radius c; one pixel of margin for the edge
    lo = shape.xy - vec2(shape.z + 1.0);
    hi = shape.xy + vec2(shape.z + 1.0);
  } else if (kind < 1.5) {  // band: [a, c] x [b, d]
    lo = shape.xy - vec2(1.0);
    hi = shape.zw + vec2(1.0);
  } else {           // segment from (a, b) to (c, d), half-width kind - 2 (a rough disk's mark)
    float reach = kind - 2.0 + 1.0;
    lo = min(shape.xy, shape.zw) - vec2(reach);
    hi = max(shape.xy, shape.zw) + vec2(reach);
  }
  vec2 p = mix(lo, hi, corner);
  gl_Position = vec4(p / size * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* const disk_fragment_body = R"(
in vec4 v_shape;
in vec4 v_color;
flat in float v_kind;
uniform int antialias;
out vec4 out_color;
void main() {
  vec2 p = gl_FragCoord.xy;  // pixel centre
  float coverage;
  if (v_kind < 0.5) {
    coverage = disk_coverage(v_shape.z, distance(p, v_shape.xy), antialias);
  } else if (v_kind < 1.5) {
    vec2 inside = min(p - v_shape.xy, v_shape.zw - p) + 0.5;
    coverage = clamp(inside.x, 0.0, 1.0) * clamp(inside.y, 0.0, 1.0);
  } else {  // a segment with round ends, its edge anti-aliased over a pixel
    vec2 along = v_shape.zw - v_shape.xy;
    float s = clamp(dot(p - v_shape.xy, along) / max(dot(along, along), 1e-12), 0.0, 1.0);
    coverage = clamp(v_kind - 2.0 - distance(p, v_shape.xy + s * along) + 0.5, 0.0, 1.0);
  }
  if (coverage <= 0.0) discard;
  out_color = vec4(v_color.rgb, coverage);
}
)";

const char* const grid_vertex_body = R"(
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

// The disks centred in the pixel's cell and the 8 around it (cells no
// smaller than the largest reach, so no disk is missed), composited as the
// sum of their coverages (hard disks share a pixel only along a contact).
const char* const grid_fragment_body = R"(
uniform usamplerBuffer disks;   // per disk sorted by cell: x, y, radius (px, float bits), rgba8
uniform isamplerBuffer starts;  // per cell, row-major, and one past the last: first disk
uniform ivec2 grid;
uniform float cell;
uniform int antialias;
out vec4 out_color;
void main() {
  vec2 p = gl_FragCoord.xy;
  ivec2 c = clamp(ivec2(floor(p / cell)), ivec2(0), grid - 1);
  vec3 color = vec3(0.0);  // premultiplied: the sum of coverage x colour
  float alpha = 0.0;       // the sum of coverages
  int x0 = max(c.x - 1, 0), x1 = min(c.x + 1, grid.x - 1);
  for (int y = max(c.y - 1, 0); y <= min(c.y + 1, grid.y - 1); ++y) {
    int end = texelFetch(starts, y * grid.x + x1 + 1).r;  // the cells of a row are contiguous
    for (int k = texelFetch(starts, y * grid.x + x0).r; k < end; ++k) {
      uvec4 d = texelFetch(disks, k);
      float a = disk_coverage(uintBitsToFloat(d.z), distance(p, uintBitsToFloat(d.xy)), antialias);
      if (a > 0.0) {
        color += a * vec3(uvec3(d.w, d.w >> 8, d.w >> 16) & 255u) / 255.0;
        alpha += a;
      }
    }
  }
  if (alpha <= 0.0) discard;
  if (alpha > 1.0) {  // overlapping disks (not hard disks): their mean colour
    color /= alpha;
    alpha = 1.0;
  }
  out_color = vec4(color, alpha);
}
)";

}  // namespace

const char* disk_vertex_shader() {
  static const std::string source = std::string(GRANMOVIE_GLSL_VERSION) + disk_vertex_body;
  return source.c_str();
}
const char* disk_fragment_shader() {
  static const std::string source = std::string(GRANMOVIE_GLSL_VERSION) + coverage_function + disk_fragment_body;
  return source.c_str();
}
const char* grid_vertex_shader() {
  static const std::string source = std::string(GRANMOVIE_GLSL_VERSION) + grid_vertex_body;
  return source.c_str();
}
const char* grid_fragment_shader() {
  static const std::string source = std::string(GRANMOVIE_GLSL_VERSION) + coverage_function + grid_fragment_body;
  return source.c_str();
}

}  // namespace granmovie::render::detail
