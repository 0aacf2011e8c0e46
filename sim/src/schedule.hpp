#pragma once
// Schedule: the events that come from the clock rather than from particles —
// frames, profile samples, series samples and the end — each the k-th of its
// kind at warmup + k * interval (absolute s). Times are computed from k, never
// accumulated, so they do not drift however long the run, and events due at
// the same absolute time stay exactly equal. A kind the scene does not ask for
// is never due.

#include <array>
#include <cstdint>
#include <optional>

#include "granmovie/sim/collision.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

// In this order in the queue, so that at equal times frames and samples come before the end.
enum class Scheduled : std::uint8_t { Frame, Profile, Series, End, Count };
inline constexpr auto scheduled_kinds = static_cast<std::size_t>(Scheduled::Count);

class Schedule {
 public:
  Schedule() = default;
  explicit Schedule(const Scene& scene) : scene_(&scene), stop_at_(scene.end_time()) {}

  // Absolute time of the next event of a kind, or never.
  double next(Scheduled kind) const {
    if (kind == Scheduled::End) return stop_at_;
    const auto interval = interval_of(kind);
    if (!interval) return never;
    const double end = scene_->end_time();
    const double t = scene_->warmup + static_cast<double>(index_[static_cast<std::size_t>(kind)]) * *interval;
    // A last event within rounding of the end still counts.
    return t <= end * (1 + 1e-12) ? std::min(t, end) : never;
  }
  // The event of a kind happened: on to the next one. Returns its index.
  std::int64_t done(Scheduled kind) { return index_[static_cast<std::size_t>(kind)]++; }
  std::int64_t index(Scheduled kind) const { return index_[static_cast<std::size_t>(kind)]; }
  // The end of this stretch of the run (absolute s): the scene's end or earlier.
  void stop_at(double time) { stop_at_ = std::min(time, scene_->end_time()); }

  // For checkpoints.
  const std::array<std::int64_t, scheduled_kinds>& indices() const { return index_; }
  void restore(const std::array<std::int64_t, scheduled_kinds>& indices) { index_ = indices; }

 private:
  std::optional<double> interval_of(Scheduled kind) const {
    switch (kind) {
      case Scheduled::Frame: return scene_->frame_interval;
      case Scheduled::Profile: return scene_->profiles ? std::optional<double>(scene_->profiles->interval) : std::nullopt;
      case Scheduled::Series: return scene_->series_interval;
      default: return std::nullopt;
    }
  }

  const Scene* scene_ = nullptr;
  std::array<std::int64_t, scheduled_kinds> index_{};
  double stop_at_ = 0;
};

}  // namespace granmovie::sim
