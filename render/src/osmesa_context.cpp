#include "osmesa_context.hpp"

#include <GL/gl.h>

#include "granmovie/render/error.hpp"
#include <string>

namespace granmovie::render::detail {

OsmesaContext::OsmesaContext() {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core context (is libosmesa6 installed?)");
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(context_);
}

void OsmesaContext::bind(int width, int height) {
  if (width != width_ || height != height_) {
    buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
    width_ = width;
    height_ = height;
  }
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    throw RenderError("OSMesa: cannot make the context current on a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer");
}

}  // namespace granmovie::render::detail
