#pragma once
// RAII over an OSMesa context rendering into a buffer it owns.

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace granmovie::render::detail {

class OsmesaContext {
 public:
  OsmesaContext();  // an OpenGL 3.3+ core context; throws std::runtime_error
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes the context current on a width x height RGBA buffer (reallocated when the size changes).
  void bind(int width, int height);
  const std::uint8_t* pixels() const { return buffer_.data(); }  // rows from the bottom

 private:
  OSMesaContext context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
};

}  // namespace granmovie::render::detail
