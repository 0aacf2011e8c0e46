#pragma once
// What the commands that read run files share: the --set keys they accept
// (the look, never the physics: the frames are stored), a warning for
// incomplete files, why a run has no frames, the --frames slice, and tables
// written whole.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/scene/look_overrides.hpp"

namespace granmovie::tools {

// Throws UsageError for a --set key that would change more than the look, or
// that the command would ignore (scene::look_override_problem).
void check_look_overrides(const std::vector<std::string>& overrides, scene::LookUse use);
// "granmovie COMMAND: warning: FILE is incomplete ..." for a stopped or failed run's file.
void warn_if_incomplete(const std::string& command, const io::RunReader& run, const std::string& path);
// Why a run file holds no frames.
std::string no_frames_reason(const io::RunReader& run);
// The stored frame nearest to simulated time t (s), named `what` in the
// message that refuses a time outside the frames (UsageError).
std::size_t nearest_frame(const std::vector<double>& times, double t, const std::string& what);
// How many frames from the first must be taken into a history before frame
// `first` is drawn, so that it looks as it does in the run's movie: the first
// (an automatic colour range), all before it (cluster labels, the profiles'
// running mean), or none.
std::size_t history_frames_before(const render::RenderStyle& style, std::size_t first);

// --frames K:L: frames K to L - 1, as a Python slice; either end may be left
// out, a negative index counts from the end (-1 is the last frame), and a
// lone K is frame K alone.
struct FrameRange {
  std::optional<long long> first, end;
  bool single = false;
};
std::optional<long long> parse_index(const std::string& text);
std::optional<FrameRange> parse_range(const std::string& text);  // nullopt: not a slice
// The message of a --frames option's check (empty when TEXT is a slice).
std::string frame_range_check(const std::string& text);
// Frames [first, end) of COUNT that RANGE selects, as Python resolves a
// slice (the ends clamped); UsageError naming --frames TEXT when it selects
// none, or names a lone frame that does not exist.
std::pair<std::size_t, std::size_t> select_frames(const FrameRange& range, const std::string& text, std::size_t count);


}  // namespace granmovie::tools
