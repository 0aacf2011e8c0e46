// The renderer: one OSMesa context, its own framebuffer, and two ways to
// reach the pixels — point sprites and quads (shaders.cpp) or the grid pass
// (grid_pass.hpp) — over the instances built on the CPU (disk_instances.hpp).

#include "granmovie/render/renderer.hpp"

#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <string>

#include "disk_instances.hpp"
#include "gl.hpp"
#include "granmovie/render/frame_history.hpp"
#include "grid_pass.hpp"
#include "history_state.hpp"
#include "osmesa_context.hpp"
#include "page.hpp"
#include "shaders.hpp"

namespace granmovie::render {
namespace {

using detail::Instance;

// The grid pass wins above one disk per 20 pixels (tools/bench/bench_render),
// if the disks are small: large ones make large cells and many candidates per pixel.
constexpr double grid_pixels_per_disk = 20.0;
constexpr double grid_max_reach = 4.0;  // px

// llvmpipe builds each frame's scene in memory it mallocs and frees again.
// With glibc's defaults the freed top of the heap goes back to the system
// after every frame and is faulted in again for the next, and each return
// flushes the TLBs of the cores the rasterizer threads run on: 1.3 to 2 ms of
// a 1,296-disk frame of 3 ms (bench_render, render alone, with the two
// settings below against without). So the heap keeps up to 64 MB of freed
// memory, and blocks up to 32 MB (a frame's buffers) come from the heap and
// are reused rather than mapped and unmapped each time. Process-wide, set
// once, before the first context, unless GLIBC_TUNABLES is set (a program's
// own tuning then stands); glibc has no way to read mallopt's settings, so
// one a program made with mallopt before its first renderer is overridden
// (renderer.hpp says so).
void keep_freed_memory_for_the_next_frame() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv("GLIBC_TUNABLES")) return;
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
  });
}

}  // namespace

struct Renderer::Impl {
  detail::OsmesaContext context;
  GLuint program = 0, vao = 0, vbo = 0;
  GLint size_uniform = -1, points_uniform = -1, antialias_uniform = -1;
  GLuint framebuffer = 0, colorbuffer = 0;  // our own target: OSMesa's window buffer misbehaves on resize
  int target_width = 0, target_height = 0;
  float max_point_size = 0;
  detail::GridPass grid;
  detail::DiskInstances disks;
  detail::PageDecorator page;

  Impl() {
    context.bind(1, 1);  // only to make the context current; drawing goes to our framebuffer
    program = detail::link_program(detail::disk_vertex_shader(), detail::disk_fragment_shader());
    size_uniform = glGetUniformLocation(program, "size");
    points_uniform = glGetUniformLocation(program, "points");
    antialias_uniform = glGetUniformLocation(program, "antialias");
    grid.create();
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

  // GL objects belong to this context: it is made current first (another
  // renderer on this thread may have made its own current since).
  ~Impl() {
    try {
      context.bind(1, 1);
    } catch (const RenderError&) {
      return;  // the context is gone with its objects; nothing to release
    }
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &colorbuffer);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    grid.destroy();
    glDeleteProgram(program);
  }

  void bind_target(int w, int h) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    if (w == target_width && h == target_height) return;
    glBindRenderbuffer(GL_RENDERBUFFER, colorbuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorbuffer);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError("renderer: cannot make a " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer");
    target_width = w;
    target_height = h;
  }

  bool use_grid(const RenderStyle& style, float reach) const {
    switch (style.disk_pass) {
      case DiskPass::Sprites: return false;
      case DiskPass::Grid: return true;
      case DiskPass::Automatic: break;
    }
    const double pixels = double(style.width) * double(style.height);
    return double(disks.point_count) * grid_pixels_per_disk >= pixels && reach <= grid_max_reach;
  }

  void render(const Frame& frame, const RenderStyle& style, Image& image, detail::HistoryState* history) {
    if (style.width < 1 || style.height < 1 || style.width > max_image_side || style.height > max_image_side)
      throw RenderError("renderer: image size " + std::to_string(style.width) + "x" + std::to_string(style.height) +
                        " is outside 1 to " + std::to_string(max_image_side) + " px");
    const detail::PageLayout layout = detail::page_layout(style, page.fonts());
    detail::check_frame(frame);
    detail::view_of(frame, style);  // its errors first, whichever thread builds the instances below
    // The instances, and with the grid pass its sort: what the frame's
    // geometry gives, on one thread at a time (GridPass::sort).
    bool gather = false;
    const auto geometry = [&](bool owners) {
      disks.build_geometry(frame, style, max_point_size, owners);
      const float reach = disks.max_sprite_reach();
      gather = disks.point_count > 0 && use_grid(style, reach);
      if (gather) grid.sort(disks, style, reach);
    };
    if (detail::DiskInstances::colors_alongside(frame, style)) {
      // The values coloured by on this thread (it keeps their scratch from
      // frame to frame), the geometry meanwhile on another, each disk's
      // index standing in for its colour until both are done: the values of
      // 10^6 disks take about as long as the geometry (tools/bench/bench_render).
      detail::in_two_parts(true, [&](int part) {
        if (part == 0) geometry(true);
        else disks.pick_colors(frame, style, history, false);
      });
      disks.paint(gather ? disks.point_count : 0);  // with the grid pass, its sorted copy holds the points' colours
      if (gather) grid.paint(disks);
    } else {
      disks.pick_colors(frame, style, history);
      geometry(false);
    }
    image.width = layout.width;
    image.height = layout.height;
    image.rgba.resize(static_cast<std::size_t>(layout.width) * static_cast<std::size_t>(layout.height) * 4);
    // The profiles panel (a copy of its fixed part and the curves: 0.5 ms of
    // a 1,296-disk frame of 3) drawn on another thread while the box is
    // drawn and read into its place: they share no pixel. The caption after.
    if (layout.panel.empty()) {
      draw_box(style, layout, gather, image);
      page.draw_margins(image, layout, style, frame, disks, history);
    } else {
      detail::in_two_parts(true, [&](int part) {
        if (part == 0) page.draw_margins(image, layout, style, frame, disks, history);
        else draw_box(style, layout, gather, image);  // GL on the calling thread, whose context is current
      });
    }
    page.draw_caption(image, layout, style, frame);
    if (history) history->done(frame);
  }

  // The disks (instances built, and sorted for the grid pass when gather)
  // drawn into the box area of `image` (sized for the page).
  void draw_box(const RenderStyle& style, const detail::PageLayout& layout, bool gather, Image& image) {
    context.bind(1, 1);  // another renderer on this thread may have made its own context current
    bind_target(style.width, style.height);
    glViewport(0, 0, style.width, style.height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Colour "over" the background; alpha stays 1 (src_a + dst_a (1 - src_a)).
    const auto over = [] { glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA); };
    over();
    const Rgb bg = style.background;
    glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const auto& instances = disks.instances;
    const std::size_t points = disks.point_count;
    if (gather) {
      grid.draw(style);
      over();
    }
    glUseProgram(program);
    glUniform2f(size_uniform, static_cast<float>(style.width), static_cast<float>(style.height));
    glUniform1i(antialias_uniform, style.antialias ? 1 : 0);
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    // With the grid pass, only the quads after the points are drawn from here.
    const std::size_t uploaded_from = gather ? points : 0;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>((instances.size() - uploaded_from) * sizeof(Instance)),
                 instances.data() + uploaded_from, GL_STREAM_DRAW);
    glEnable(GL_PROGRAM_POINT_SIZE);
    if (points > 0 && !gather) {
      glUniform1i(points_uniform, 1);
      for (GLuint k = 0; k < 3; ++k) glVertexAttribDivisor(k, 0);
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points));
    }
    if (instances.size() > points) {
      glUniform1i(points_uniform, 0);
      for (GLuint k = 0; k < 3; ++k) glVertexAttribDivisor(k, 1);
      glDrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(instances.size() - points),
                                        static_cast<GLuint>(points - uploaded_from));
    }
    // The box area straight into its place on the page, rows of the page's width.
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, layout.width == style.width ? 0 : layout.width);
    const std::size_t offset = (static_cast<std::size_t>(layout.box.y) * static_cast<std::size_t>(layout.width) +
                                static_cast<std::size_t>(layout.box.x)) * 4;
    glReadPixels(0, 0, style.width, style.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data() + offset);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
      throw RenderError("renderer: OpenGL error " + std::to_string(error));
  }
};

Renderer::Renderer() {
  keep_freed_memory_for_the_next_frame();
  impl_ = std::make_unique<Impl>();
}
Renderer::~Renderer() = default;
Image Renderer::render(const Frame& frame, const RenderStyle& style) {
  Image image;
  impl_->render(frame, style, image, nullptr);
  return image;
}
void Renderer::render(const Frame& frame, const RenderStyle& style, Image& image) {
  impl_->render(frame, style, image, nullptr);
}
void Renderer::render(const Frame& frame, const RenderStyle& style, Image& image, FrameHistory* history) {
  impl_->render(frame, style, image, history ? &history->state() : nullptr);
}

PageSize page_size(const RenderStyle& style) {
  detail::Fonts fonts;
  const detail::PageLayout layout = detail::page_layout(style, fonts);
  return {layout.width, layout.height};
}

}  // namespace granmovie::render
