#pragma once
// What the commands that read run files share: the --set keys they accept
// (the look, never the physics: the frames are stored), a warning for
// incomplete files, and why a run has no frames.

#include <string>
#include <vector>

#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/renderer.hpp"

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
// The stored frame nearest to simulated time t (s); times must not be empty.
std::size_t nearest_frame(const std::vector<double>& times, double t);
// How many frames from the first must be taken into a history before frame
// `first` is drawn, so that it looks as it does in the run's movie: the first
// (an automatic colour range), all before it (cluster labels, the profiles'
// running mean), or none.
std::size_t history_frames_before(const render::RenderStyle& style, std::size_t first);

}  // namespace granmovie::tools
