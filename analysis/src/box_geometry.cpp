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
  const Periodic sides = periodic(frame);
  box.periodic_x = sides.x;
  box.periodic_z = sides.z;
  return box;
}

BoxGeometry::Periodic BoxGeometry::periodic(const Frame& frame) {
  Periodic out;
  // Frame::walls: bottom, top, left, right, or empty for a periodic box.
  if (frame.walls.size() == 4) {
    out.z = !(frame.walls[0].present || frame.walls[1].present);
    out.x = !(frame.walls[2].present || frame.walls[3].present);
  }
  return out;
}

double BoxGeometry::reach_limit() const {
  return std::min(periodic_x ? 0.5 * width : width, periodic_z ? 0.5 * height : height);
}

}  // namespace granmovie::analysis
