#include "granmovie/render/frame_history.hpp"

#include "disk_instances.hpp"
#include "history_state.hpp"
#include "page.hpp"

namespace granmovie::render {

FrameHistory::FrameHistory() : state_(std::make_unique<detail::HistoryState>()) {}
FrameHistory::~FrameHistory() = default;

void FrameHistory::observe(const Frame& frame, const RenderStyle& style) {
  detail::check_frame(frame);
  if (style.by_property()) {
    detail::DiskInstances disks;
    disks.pick_colors(frame, style, state_.get());
  }
  if (style.layout == Layout::FrameAndProfiles) {
    detail::ProfileSums one, mean;
    detail::take_in_profiles(frame, style, state_.get(), one, mean);
  }
  state_->done(frame);
}

std::optional<std::array<double, 2>> FrameHistory::color_range() const { return state_->range; }
long long FrameHistory::frames() const { return state_->frames; }

HistoryNeed history_need(const RenderStyle& style) {
  if (style.by_label() || style.layout == Layout::FrameAndProfiles) return HistoryNeed::EveryFrame;
  if (style.by_property() && !style.range) return HistoryNeed::FirstFrame;
  return HistoryNeed::None;
}

}  // namespace granmovie::render
