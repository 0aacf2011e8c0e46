#pragma once
// OpenGL through OSMesa, for the renderer's own files: the headers, and small
// helpers that turn GL's status queries into RenderError.

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>
#include <vector>

namespace granmovie::render::detail {

// A linked program of a vertex and a fragment shader; throws RenderError with GL's log.
GLuint link_program(const char* vertex_source, const char* fragment_source);

// A texture buffer: a GL buffer that a shader reads with texelFetch.
class TextureBuffer {
 public:
  void create();
  void destroy();  // with the owning context current
  // Uploads data (at least one element's room) and binds it to texture unit `unit` as `format`.
  void upload(const void* data, std::size_t bytes, GLenum format, GLenum unit);
  template <class T>
  void upload(const std::vector<T>& data, GLenum format, GLenum unit) {
    upload(data.empty() ? nullptr : data.data(), data.size() * sizeof(T), format, unit);
  }

 private:
  GLuint buffer_ = 0, texture_ = 0;
};

}  // namespace granmovie::render::detail
