#pragma once
// RAII over an OSMesa context. Its own buffer only makes the context current:
// the renderer draws into a framebuffer object of its own, because OSMesa's
// window buffer stopped taking draws after a change of size.

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace granmovie::render::detail {

class OsmesaContext {
 public:
  OsmesaContext();  // an OpenGL 3.3+ core context; throws RenderError
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes the context current on a width x height RGBA buffer (reallocated when the size changes).
  void bind(int width, int height);

 private:
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
};

}  // namespace granmovie::render::detail
