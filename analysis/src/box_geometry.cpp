#include "granmovie/analysis/box_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "granmovie/analysis/error.hpp"

namespace granmovie::analysis {

BoxGeometry BoxGeometry::of(const Frame& frame) {
  BoxGeometry box;
  box.width = frame.box[0];
  box.height = frame.box[1];
  if (!(box.width > 0 && box.height > 0 && std::isfinite(box.width) && std::isfinite(box.height)))
    throw AnalysisError("analysis: the frame's box (" + std::to_string(box.width) + " x " + std::to_string(box.height) +
                        " m) has no positive finite area");
  // Frame::walls: bottom, top, left, right, or empty for a periodic box.
  if (frame.walls.size() == 4) {
    box.periodic_z = !(frame.walls[0].present || frame.walls[1].present);
    box.periodic_x = !(frame.walls[2].present || frame.walls[3].present);
  }
  return box;
}

double BoxGeometry::reach_limit() const {
  return std::min(periodic_x ? 0.5 * width : width, periodic_z ? 0.5 * height : height);
}

}  // namespace granmovie::analysis
