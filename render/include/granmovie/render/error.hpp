#pragma once
// RenderError: every failure of granmovie::render (OpenGL, PNG files, movies,
// fonts), with the library's own message and the file it concerns.

#include <stdexcept>

namespace granmovie::render {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granmovie::render
