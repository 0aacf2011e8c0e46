#pragma once
// FrameHistory: what drawing a sequence of frames (a movie, `render --all`,
// the snapshots and movie of a run) carries from one frame to the next, so
// that a colour means the same in every frame:
//   - the colour range, fixed at the first frame (the style's range, or the
//     first frame's own);
//   - the clusters' labels (cluster_colors = "label"): each cluster keeps
//     the label of the previous frame's cluster it shares most disks with;
//   - the profiles' running mean over the frames so far (the panel), and the
//     panel's axes, which only ever grow.
// Frames are expected in order, one history per style. A frame drawn twice
// in a row (a run's snapshot and its movie frame) counts once. Frames of one
// run list the disks in the same order, which is what clusters are matched by.

#include <array>
#include <memory>
#include <optional>

#include "granmovie/frame.hpp"
#include "granmovie/render/renderer.hpp"

namespace granmovie::render {

namespace detail {
struct HistoryState;
}

class FrameHistory {
 public:
  FrameHistory();
  ~FrameHistory();
  FrameHistory(const FrameHistory&) = delete;
  FrameHistory& operator=(const FrameHistory&) = delete;

  // Takes a frame into the history as drawing it would, without drawing:
  // for the frames before the first one drawn (`render --frame K`).
  void observe(const Frame& frame, const RenderStyle& style);
  // The colour range in use (set by the first frame), in the quantity's unit.
  std::optional<std::array<double, 2>> color_range() const;
  long long frames() const;  // distinct frames taken in

  detail::HistoryState& state() { return *state_; }

 private:
  std::unique_ptr<detail::HistoryState> state_;
};

// What a style needs of the frames before the one drawn, for that frame to
// look as it does in a sequence from the first frame: nothing, the first
// frame (an automatic colour range), or every frame (labels, running means).
enum class HistoryNeed { None, FirstFrame, EveryFrame };
HistoryNeed history_need(const RenderStyle& style);

}  // namespace granmovie::render
