#include "granmovie/render/renderer.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "osmesa_context.hpp"

namespace granmovie::render {
namespace {

// One instance: a disk (kind 0: centre, radius in px) or an axis-aligned band
// (kind 1: x0, y0, x1, y1 in px), with its colour. 24 bytes.
struct Instance {
  float a, b, c, d;
  std::uint8_t rgba[4];
  float kind;
};

const char* vertex_source = R"(#version 330 core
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
  } else {           // band: [a, c] x [b, d]
    lo = shape.xy - vec2(1.0);
    hi = shape.zw + vec2(1.0);
  }
  vec2 p = mix(lo, hi, corner);
  gl_Position = vec4(p / size * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* fragment_source = R"(#version 330 core
in vec4 v_shape;
in vec4 v_color;
flat in float v_kind;
uniform int antialias;
out vec4 out_color;
// The one-pixel ramp puts pi (r^2 + 1/12) of ink on the image for a disk of
// radius r >= 1/2 px, close to its area; below, pi (r + 1/2)^3 / 3, which does
// not vanish with r: a disk of 0.2 px would get 2.9 times its area. Sub-pixel
// disks are scaled to their area, so that dense frames of tiny disks keep
// their grey level (tools/bench/bench_render: the error against a supersampled
// frame).
float ink(float r) {
  return r >= 0.5 ? 1.0 : 3.0 * r * r / ((r + 0.5) * (r + 0.5) * (r + 0.5));
}
void main() {
  vec2 p = gl_FragCoord.xy;  // pixel centre
  float coverage;
  if (v_kind < 0.5) {
    float inside = v_shape.z - distance(p, v_shape.xy);
    coverage = antialias == 1 ? clamp(inside + 0.5, 0.0, 1.0) * ink(v_shape.z) : (inside >= 0.0 ? 1.0 : 0.0);
  } else {
    vec2 inside = min(p - v_shape.xy, v_shape.zw - p) + 0.5;
    coverage = clamp(inside.x, 0.0, 1.0) * clamp(inside.y, 0.0, 1.0);
  }
  if (coverage <= 0.0) discard;
  out_color = vec4(v_color.rgb, coverage);
}
)";

// The grid pass, for many small disks: one full-image quad whose fragment
// shader gathers the disks centred in its cell and the 8 neighbouring cells
// (cells no smaller than the largest reach, so no disk is missed), computes
// each one's coverage exactly as above, and composites them in the order the
// disks were given (painter's order, as the sprites blend). Disks are sorted
// by cell on the CPU (a counting sort); a pixel keeps at most `max_layers`
// covering disks (hard disks touch at most a few pixels' worth).
const char* grid_vertex_source = R"(#version 330 core
void main() {
  vec2 corner = vec2(gl_VertexID & 1, gl_VertexID >> 1);
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* grid_fragment_source = R"(#version 330 core
uniform usamplerBuffer disks;   // per disk sorted by cell: x, y, radius (px, float bits), rgba8
uniform isamplerBuffer starts;  // per cell, row-major, and one past the last: first disk
uniform ivec2 grid;
uniform float cell;
uniform int antialias;
out vec4 out_color;
// The one-pixel ramp puts pi (r^2 + 1/12) of ink on the image for a disk of
// radius r >= 1/2 px, close to its area; below, pi (r + 1/2)^3 / 3, which does
// not vanish with r: a disk of 0.2 px would get 2.9 times its area. Sub-pixel
// disks are scaled to their area, so that dense frames of tiny disks keep
// their grey level (tools/bench/bench_render: the error against a supersampled
// frame).
float ink(float r) {
  return r >= 0.5 ? 1.0 : 3.0 * r * r / ((r + 0.5) * (r + 0.5) * (r + 0.5));
}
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
      float r = uintBitsToFloat(d.z);
      float inside = r - distance(p, uintBitsToFloat(d.xy));
      float a = antialias == 1 ? clamp(inside + 0.5, 0.0, 1.0) * ink(r) : (inside >= 0.0 ? 1.0 : 0.0);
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

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return shader;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("renderer: shader program does not link");
  return program;
}

// A disk of the grid pass, as the shader reads it (one RGBA32UI texel): x, y
// and radius in px as float bits, and the colour's four bytes.
struct GridDisk {
  float x, y, radius;
  std::uint32_t rgba;
};
static_assert(sizeof(GridDisk) == 16);

// A texture buffer: a GL buffer read by texelFetch.
struct TextureBuffer {
  GLuint buffer = 0, texture = 0;
  void create() {
    glGenBuffers(1, &buffer);
    glGenTextures(1, &texture);
  }
  void destroy() {
    glDeleteTextures(1, &texture);
    glDeleteBuffers(1, &buffer);
  }
  template <class T>
  void upload(const std::vector<T>& data, GLenum format, GLenum unit) {
    glBindBuffer(GL_TEXTURE_BUFFER, buffer);
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(std::max<std::size_t>(data.size(), 1) * sizeof(T)),
                 data.empty() ? nullptr : data.data(), GL_STREAM_DRAW);
    glActiveTexture(unit);
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
  }
};

// Sprites cost about 0.33 us per disk in llvmpipe's vertex stage; the grid
// pass about 14 ms per 1024^2 image plus 0.05 us per disk: the grid wins above
// one disk per 20 pixels (measured by tools/bench/bench_render), if the disks
// are small (large ones make large cells and many candidates per pixel).
constexpr double grid_pixels_per_disk = 20.0;
constexpr double grid_max_reach = 4.0;  // px

}  // namespace

struct Renderer::Impl {
  detail::OsmesaContext context;
  GLuint program = 0, vao = 0, vbo = 0;
  GLuint grid_program = 0, grid_vao = 0;
  GLint grid_uniform = -1, cell_uniform = -1, grid_antialias_uniform = -1;
  TextureBuffer disk_texture, start_texture;
  std::vector<GridDisk> sorted, scratch;
  std::vector<std::int32_t> starts;
  GLuint framebuffer = 0, colorbuffer = 0;  // our own target: OSMesa's window buffer misbehaves on resize
  int target_width = 0, target_height = 0;
  GLint size_uniform = -1, points_uniform = -1, antialias_uniform = -1;
  float max_point_size = 0;
  std::size_t point_count = 0;  // instances [0, point_count) are drawn as points
  std::vector<Instance> instances, large;

  Impl() {
    context.bind(1, 1);  // only to make the context current; drawing goes to our framebuffer
    program = link(vertex_source, fragment_source);
    grid_program = link(grid_vertex_source, grid_fragment_source);
    grid_uniform = glGetUniformLocation(grid_program, "grid");
    cell_uniform = glGetUniformLocation(grid_program, "cell");
    grid_antialias_uniform = glGetUniformLocation(grid_program, "antialias");
    glUseProgram(grid_program);
    glUniform1i(glGetUniformLocation(grid_program, "disks"), 0);
    glUniform1i(glGetUniformLocation(grid_program, "starts"), 1);
    glGenVertexArrays(1, &grid_vao);
    disk_texture.create();
    start_texture.create();
    size_uniform = glGetUniformLocation(program, "size");
    points_uniform = glGetUniformLocation(program, "points");
    antialias_uniform = glGetUniformLocation(program, "antialias");
    GLfloat range[2] = {0, 0};
    glGetFloatv(GL_POINT_SIZE_RANGE, range);
    max_point_size = range[1];
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const auto stride = static_cast<GLsizei>(sizeof(Instance));
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Instance, a)));
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Instance, rgba)));
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Instance, kind)));
    for (GLuint k = 0; k < 3; ++k) {
      glEnableVertexAttribArray(k);
      glVertexAttribDivisor(k, 1);
    }
    glGenFramebuffers(1, &framebuffer);
    glGenRenderbuffers(1, &colorbuffer);
  }

  void bind_target(int w, int h) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    if (w == target_width && h == target_height) return;
    glBindRenderbuffer(GL_RENDERBUFFER, colorbuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorbuffer);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("renderer: cannot make a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer");
    target_width = w;
    target_height = h;
  }

  ~Impl() {
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &colorbuffer);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteVertexArrays(1, &grid_vao);
    disk_texture.destroy();
    start_texture.destroy();
    glDeleteProgram(grid_program);
    glDeleteProgram(program);
  }

  static Instance band(double x0, double y0, double x1, double y1, Rgb c) {
    return {static_cast<float>(x0), static_cast<float>(y0), static_cast<float>(x1), static_cast<float>(y1),
            {c.r, c.g, c.b, 255}, 1.0f};
  }

  void build(const Frame& frame, const RenderStyle& style) {
    instances.clear();
    instances.reserve(frame.size() + frame.size() / 8 + 16);
    const double w = style.width, h = style.height;
    const double sx = w / frame.box[0], sy = h / frame.box[1];
    // Shapes are placed with y counted from the image's top (y = h - z * sy):
    // GL's row 0 is then the image's top row and glReadPixels fills the
    // image in order, with no flip.
    // One radius scale for both axes (the geometric mean): disks stay round
    // when the image aspect matches the box, as it should.
    const double sr = std::sqrt(sx * sy);
    for (std::size_t i = 0; i < frame.size(); ++i) {
      const double x = frame.position[i][0] * sx, y = h - frame.position[i][1] * sy;
      const double r = frame.radius(i) * sr;
      const Rgb c = frame.species_color[static_cast<std::size_t>(frame.species[i])];
      const double reach = r + 1.0;  // the anti-aliased edge reaches one pixel further
      // Periodic copies on every side the disk (or its edge) touches.
      const int x_shifts[2] = {0, x - reach < 0 ? 1 : (x + reach > w ? -1 : 0)};
      const int y_shifts[2] = {0, y - reach < 0 ? 1 : (y + reach > h ? -1 : 0)};
      const bool sprite = 2.0 * reach <= max_point_size;
      for (int a = 0; a < (x_shifts[1] ? 2 : 1); ++a)
        for (int b = 0; b < (y_shifts[1] ? 2 : 1); ++b) {
          const double cx = x + x_shifts[a] * w, cy = y + y_shifts[b] * h;
          // GL drops a point whose centre lies outside the image: such copies are quads.
          const bool inside = cx >= 0 && cx < w && cy >= 0 && cy < h;
          (sprite && inside ? instances : large)
              .push_back({static_cast<float>(cx), static_cast<float>(cy), static_cast<float>(r), 0.0f,
                          {c.r, c.g, c.b, 255}, 0.0f});
        }
    }
    // Disks that fit a point sprite are drawn as points (one vertex each, the
    // cheapest primitive for llvmpipe at large N); larger ones, and the bands,
    // as instanced quads after them.
    point_count = instances.size();
    instances.insert(instances.end(), large.begin(), large.end());
    large.clear();
    if (style.reservoir_width > 0) {
      const double half = 0.5 * style.reservoir_width;
      for (double z : frame.reservoir_z) {
        const double y = h - z * sy;
        for (double shift : {0.0, h, -h})
          if (y + shift + half + 1 > 0 && y + shift - half - 1 < h)
            instances.push_back(band(-1, y + shift - half, w + 1, y + shift + half, style.reservoir_color));
      }
    }
    if (style.outline && style.outline_width > 0) {
      const double t = style.outline_width;
      const Rgb c = *style.outline;
      instances.push_back(band(0, 0, w, t, c));
      instances.push_back(band(0, h - t, w, h, c));
      instances.push_back(band(0, 0, t, h, c));
      instances.push_back(band(w - t, 0, w, h, c));
    }
  }

  float max_sprite_reach() const {
    float reach = 0;
    for (std::size_t i = 0; i < point_count; ++i) reach = std::max(reach, instances[i].c + 1.0f);
    return reach;
  }

  bool use_grid(const RenderStyle& style, float reach) const {
    switch (style.disk_pass) {
      case DiskPass::sprites: return false;
      case DiskPass::grid: return true;
      case DiskPass::automatic: break;
    }
    const double pixels = double(style.width) * double(style.height);
    return double(point_count) * grid_pixels_per_disk >= pixels && reach <= grid_max_reach;
  }

  // The sprite disks [0, point_count), the farthest reaching `reach` px,
  // through the grid pass.
  void draw_grid(const RenderStyle& style, float reach) {
    // Cells as large as the largest reach: a disk can touch only pixels of its
    // cell and the 8 around it. (Cells half as large, searched 2 cells around,
    // were measured 25 % slower at 10^6 disks.)
    const float cell = std::max(1.0f, reach);
    const int gx = std::max(1, static_cast<int>(std::ceil(static_cast<float>(style.width) / cell)));
    const int gy = std::max(1, static_cast<int>(std::ceil(static_cast<float>(style.height) / cell)));
    // Disks sorted by cell: an LSD radix sort on the cell index, 11 bits a
    // pass, whose scatters go to 2048 streams at a time (a direct counting
    // sort scatters to every cell at once and misses the cache at 10^6 disks).
    const float inverse = 1.0f / cell;
    auto cell_of = [&](const GridDisk& d) {  // sprites lie inside the image
      const auto cx = static_cast<std::uint32_t>(std::min(static_cast<int>(d.x * inverse), gx - 1));
      const auto cy = static_cast<std::uint32_t>(std::min(static_cast<int>(d.y * inverse), gy - 1));
      return cy * static_cast<std::uint32_t>(gx) + cx;
    };
    const std::size_t cells = static_cast<std::size_t>(gx) * static_cast<std::size_t>(gy);
    sorted.resize(point_count);
    scratch.resize(point_count);
    starts.assign(cells + 1, 0);
    for (std::size_t i = 0; i < point_count; ++i) {
      const Instance& d = instances[i];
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
    disk_texture.upload(sorted, GL_RGBA32UI, GL_TEXTURE0);
    start_texture.upload(starts, GL_R32I, GL_TEXTURE1);
    glUseProgram(grid_program);
    glUniform2i(grid_uniform, gx, gy);
    glUniform1f(cell_uniform, cell);
    glUniform1i(grid_antialias_uniform, style.antialias ? 1 : 0);
    glBindVertexArray(grid_vao);
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }

  void render(const Frame& frame, const RenderStyle& style, Image& image) {
    if (style.width < 1 || style.height < 1) throw std::invalid_argument("renderer: image size must be positive");
    if (!(frame.box[0] > 0 && frame.box[1] > 0)) throw std::invalid_argument("renderer: frame has no box");
    build(frame, style);
    context.bind(1, 1);  // another renderer on this thread may have made its own context current
    bind_target(style.width, style.height);
    glViewport(0, 0, style.width, style.height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Colour "over" the background; alpha stays 1 (src_a + dst_a (1 - src_a)).
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    const Rgb bg = style.background;
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program);
    glUniform2f(size_uniform, static_cast<float>(style.width), static_cast<float>(style.height));
    glUniform1i(antialias_uniform, style.antialias ? 1 : 0);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)), instances.data(),
                 GL_STREAM_DRAW);
    glEnable(GL_PROGRAM_POINT_SIZE);
    if (const float reach = max_sprite_reach(); point_count > 0 && use_grid(style, reach)) {
      draw_grid(style, reach);
      glUseProgram(program);
      glBindVertexArray(vao);
      glBindBuffer(GL_ARRAY_BUFFER, vbo);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    } else if (point_count > 0) {
      glUniform1i(points_uniform, 1);
      glVertexAttribDivisor(0, 0);
      glVertexAttribDivisor(1, 0);
      glVertexAttribDivisor(2, 0);
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(point_count));
    }
    if (instances.size() > point_count) {
      glUniform1i(points_uniform, 0);
      for (GLuint k = 0; k < 3; ++k) glVertexAttribDivisor(k, 1);
      glDrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(instances.size() - point_count),
                                        static_cast<GLuint>(point_count));
    }
    image.width = style.width;
    image.height = style.height;
    image.rgba.resize(static_cast<std::size_t>(style.width) * static_cast<std::size_t>(style.height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, style.width, style.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
      throw std::runtime_error("renderer: OpenGL error " + std::to_string(error));
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;
Image Renderer::render(const Frame& frame, const RenderStyle& style) {
  Image image;
  impl_->render(frame, style, image);
  return image;
}
void Renderer::render(const Frame& frame, const RenderStyle& style, Image& image) { impl_->render(frame, style, image); }

void blit(Image& dst, const Image& src, int x, int y) {
  for (int row = 0; row < src.height; ++row) {
    const int ty = y + row;
    if (ty < 0 || ty >= dst.height) continue;
    for (int col = 0; col < src.width; ++col) {
      const int tx = x + col;
      if (tx < 0 || tx >= dst.width) continue;
      std::memcpy(dst.pixel(tx, ty), src.pixel(col, row), 4);
    }
  }
}

}  // namespace granmovie::render
