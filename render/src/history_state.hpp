#pragma once
// What a FrameHistory holds (frame_history.hpp), for the renderer's own files.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "granmovie/frame.hpp"
#include "profiles.hpp"

namespace granmovie::render::detail {

struct HistoryState {
  long long frames = 0;  // distinct frames taken in
  double last_time = std::numeric_limits<double>::quiet_NaN();
  std::optional<std::array<double, 2>> range;  // the colour range, fixed at the first frame
  std::vector<std::int64_t> labels;            // per disk: its cluster's label in the last frame (-1: none)
  std::int64_t next_label = 0;
  ProfileSums sums;                            // the profiles over the frames so far
  double density_axis = 0, temperature_axis = 0;  // the panel's axes (grow only)

  // The frame drawn last, again (a run's snapshot and its movie frame).
  bool is_repeat(const Frame& f) const { return frames > 0 && f.time == last_time; }
  void done(const Frame& f) {
    if (is_repeat(f)) return;
    ++frames;
    last_time = f.time;
  }
};

}  // namespace granmovie::render::detail
