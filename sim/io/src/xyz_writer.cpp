// Extended XYZ (the convention of QUIP, ASE and OVITO): per frame a line with
// the particle count, a line of key=value pairs, then one line per particle.
// 2D runs in a 3D format: positions and velocities get z = 0, and the cell's
// third vector is one largest diameter thick, centred on z = 0 through Origin
// (OVITO reads it; ASE ignores it), periodic in x and y only (pbc="T T F"),
// and not along a side closed by walls, whose surfaces are keys of the
// comment line (wall_bottom=OFFSET in mm, wall_bottom_thermal=T).
// Positions are the run file's, x in [0, width), y = z in [0, height): the
// cell starts at the origin, so no shift (unlike GSD, docs/export.md). Lengths
// in millimetres, velocities in mm/s (trajectory_writer.hpp says why).
// Numbers carry 9 significant digits (single precision exactly, the run
// file's double to about 1e-9 relative); times the shortest text that reads
// back as the same double.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>

#include "trajectory_writers.hpp"

namespace granmovie::io::detail {
namespace {

// A species name as one whitespace-free column: blanks and quotes become '_',
// an empty name "species<k>".
std::string column_name(const std::string& name, std::size_t k) {
  if (name.empty()) return "species" + std::to_string(k);
  std::string out = name;
  for (char& c : out)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '"') c = '_';
  return out;
}

class XyzWriter final : public TrajectoryWriter {
 public:
  XyzWriter(TrajectoryFile file, const TrajectorySpecies& species)
      : path_(file.name()), species_(species), out_(std::move(file)) {
    for (std::size_t k = 0; k < species.names.size(); ++k) names_.push_back(column_name(species.names[k], k));
  }

  void add(const Frame& frame, std::uint64_t step) override {
    const std::size_t n = frame.size(), s = frame.species_radius.size();
    if (frame.species.size() != n || (!frame.velocity.empty() && frame.velocity.size() != n) ||
        (!frame.disk_radius.empty() && frame.disk_radius.size() != n) || (!frame.disk_mass.empty() && frame.disk_mass.size() != n))
      throw IoError(path_.string() + ": a frame's arrays differ in length");
    if (names_.size() != s || species_.masses.size() != s)
      throw IoError(path_.string() + ": " + std::to_string(s) + " species in the frame, " +
                    std::to_string(names_.size()) + " names and " + std::to_string(species_.masses.size()) +
                    " masses given");
    const bool velocities = frame.velocity.size() == n && n > 0;
    constexpr double mm = trajectory_millimetres_per_metre;
    double thickness = 0;
    thickness = 2 * frame.largest_radius() * mm;
    if (!(thickness > 0)) thickness = std::min(frame.box[0], frame.box[1]) * mm / 100;

    std::string text = std::to_string(n) + '\n';
    char time[64] = {};
    std::to_chars(time, time + sizeof time - 1, frame.time);
    char line[512];
    // A side closed by walls is not periodic; each wall's surface (how far
    // inside its box edge, mm, at the frame's time) is a key of its own.
    const auto present = [&](std::size_t side) { return side < frame.walls.size() && frame.walls[side].present; };
    const char* pbc_x = present(2) ? "F" : "T";
    const char* pbc_y = present(0) ? "F" : "T";
    std::snprintf(line, sizeof line,
                  "Lattice=\"%.9g 0 0 0 %.9g 0 0 0 %.9g\" Origin=\"0 0 %.9g\" pbc=\"%s %s F\" "
                  "Properties=species:S:1:pos:R:3%s:radius:R:1:mass:R:1 Time=%s Step=%llu",
                  frame.box[0] * mm, frame.box[1] * mm, thickness, -thickness / 2, pbc_x, pbc_y,
                  velocities ? ":velo:R:3" : "", time, static_cast<unsigned long long>(step));
    text += line;
    static constexpr const char* side_names[] = {"bottom", "top", "left", "right"};
    for (std::size_t side = 0; side < 4; ++side) {
      if (!present(side)) continue;
      std::snprintf(line, sizeof line, " wall_%s=%.9g", side_names[side], frame.walls[side].offset * mm);
      text += line;
      if (frame.walls[side].thermal) text += std::string(" wall_") + side_names[side] + "_thermal=T";
    }
    text += '\n';
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(frame.species[i]);
      if (frame.species[i] < 0 || k >= s) throw IoError(path_.string() + ": a species index out of range");
      int used = std::snprintf(line, sizeof line, "%s %.9g %.9g 0", names_[k].c_str(), frame.position[i][0] * mm,
                               frame.position[i][1] * mm);
      if (velocities)
        used += std::snprintf(line + used, sizeof line - static_cast<std::size_t>(used), " %.9g %.9g 0",
                              frame.velocity[i][0] * mm, frame.velocity[i][1] * mm);
      std::snprintf(line + used, sizeof line - static_cast<std::size_t>(used), " %.9g %.9g\n",
                    frame.radius(i) * mm, frame.disk_mass.empty() ? species_.masses[k] : frame.disk_mass[i]);
      text += line;
    }
    out_.write(text.data(), text.size());
    ++frames_;
  }

  void finish() override {
    out_.close();
  }

  std::size_t frames() const override { return frames_; }

 private:
  std::filesystem::path path_;
  TrajectorySpecies species_;
  std::vector<std::string> names_;
  TrajectoryFile out_;
  std::size_t frames_ = 0;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> make_xyz_writer(TrajectoryFile file, const TrajectorySpecies& species) {
  return std::make_unique<XyzWriter>(std::move(file), species);
}

}  // namespace granmovie::io::detail
