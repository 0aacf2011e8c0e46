// A run file's frame as a chosen initial state ([initial] state = "RUN.h5"):
// the frame's positions and velocities, its disks' species by name, read
// through RunReader (which checks the file against its stored scene).
#include "granmovie/io/run_reader.hpp"

namespace granmovie::io {

scene::StoredState read_run_state(const std::filesystem::path& run_file, std::optional<std::int64_t> frame) {
  const RunReader run(run_file);
  const std::size_t frames = run.frame_times().size();
  if (frames == 0) throw IoError(run_file.string() + ": the run stored no frames (no [frames] table), so it has no state to go on from");
  if (frame && static_cast<std::uint64_t>(*frame) >= frames)
    throw IoError(run_file.string() + ": frame " + std::to_string(*frame) + " does not exist (the run has " +
                  std::to_string(frames) + " frames, 0 to " + std::to_string(frames - 1) + ")");
  const Frame f = run.frame(frame ? static_cast<std::size_t>(*frame) : frames - 1);
  scene::StoredState out;
  out.state.position = f.position;
  out.state.velocity = f.velocity;
  out.state.species = f.species;
  out.state.angular_velocity = f.angular_velocity;  // rough disks: their spins go on too
  out.state.orientation = f.orientation;
  for (const auto& sp : run.scene().physics.species) out.species_names.push_back(sp.name);
  return out;
}

}  // namespace granmovie::io
