#pragma once
// What the commands that read run files share: the --set keys they accept
// (the look, never the physics: the frames are stored), a warning for
// incomplete files, and why a run has no frames.

#include <string>
#include <vector>

#include "granmovie/io/run_reader.hpp"

namespace granmovie::tools {

// Throws UsageError for a --set key that would change more than the look
// (render.*, species.NAME.color, title, output.layout, and for a movie the
// caption: output.overlay, output.overlay_position, output.overlay_opacity),
// or that the command would ignore (a figure's size and title come from its
// --size and --labels).
enum class LookCommand { Render, Figure, Movie };
void check_look_overrides(const std::vector<std::string>& overrides, LookCommand command);
// "granmovie COMMAND: warning: FILE is incomplete ..." for a stopped or failed run's file.
void warn_if_incomplete(const std::string& command, const io::RunReader& run, const std::string& path);
// Why a run file holds no frames.
std::string no_frames_reason(const io::RunReader& run);

}  // namespace granmovie::tools
