#pragma once
// Checkpoint files: what `granmovie run --resume` continues from
// (docs/checkpoints.md). HDF5: attributes naming the program, the scene (its
// text, after --set) and how far the run file got, and the simulation's state
// as bytes, both under a Fletcher-32 checksum (the attributes as a copy,
// dataset "attributes", which must equal them). Written atomically — a new file,
// flushed to disk, then renamed over the old one — so a kill while writing
// leaves the previous checkpoint whole.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "granmovie/io/error.hpp"

namespace granmovie::io {

inline constexpr int checkpoint_format_version = 2;  // 2: the attributes' copy under a checksum

struct Checkpoint {
  std::string program_version;  // of the program that wrote it (set by write_checkpoint)
  std::string scene;            // the scene text of the run, with its overrides
  std::uint64_t frames = 0;     // frames in the run file when it was written
  std::int64_t resumes = 0;     // how often the run was resumed before
  double wall_seconds = 0;      // of the run so far, for the record
  // The simulation had reached its end, and a picture (movie, snapshot)
  // failed: a resume makes the pictures and marks the run complete.
  bool finished = false;
  std::vector<std::byte> state; // Simulation::save_state()
};

// Throws IoError. For tests, GRANMOVIE_TEST_KILL_IN_CHECKPOINT=1 kills the
// process (SIGKILL) halfway through the write.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);
// Throws IoError for a missing, damaged, truncated or foreign file, or one
// written by another format version.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace granmovie::io
