// EventLoopOf compiled for smooth disks (its definitions: event_loop_of.hpp),
// and make_event_loop, which picks the loop of a scene's Rules.

#include "event_loop_of.hpp"

namespace granmovie::sim {

template struct EventLoopOf<Rules{false, false, false}>;
template struct EventLoopOf<Rules{true, false, false}>;
template struct EventLoopOf<Rules{false, true, false}>;
template struct EventLoopOf<Rules{true, true, false}>;
// Rough disks: compiled in event_loop_rough.cpp.
extern template struct EventLoopOf<Rules{false, false, true}>;
extern template struct EventLoopOf<Rules{true, false, true}>;
extern template struct EventLoopOf<Rules{false, true, true}>;
extern template struct EventLoopOf<Rules{true, true, true}>;

namespace {

template <bool Walls, bool Gravity, class Make>
std::unique_ptr<EventLoop> for_rotation(const Scene& s, Make& make) {
  if (s.has_rotation()) return make.template operator()<Rules{Walls, Gravity, true}>();
  return make.template operator()<Rules{Walls, Gravity, false}>();
}

template <class Make>
std::unique_ptr<EventLoop> for_rules(const Scene& s, Make&& make) {
  if (s.has_walls()) {
    if (s.has_gravity()) return for_rotation<true, true>(s, make);
    return for_rotation<true, false>(s, make);
  }
  if (s.has_gravity()) return for_rotation<false, true>(s, make);
  return for_rotation<false, false>(s, make);
}

}  // namespace

std::unique_ptr<EventLoop> make_event_loop(const Scene& s, std::vector<Vector2d> position,
                                           std::vector<Vector2d> velocity, std::vector<std::int32_t> species,
                                           std::vector<double> radius) {
  return for_rules(s, [&]<Rules R>() -> std::unique_ptr<EventLoop> {
    return std::make_unique<EventLoopOf<R>>(s, std::move(position), std::move(velocity), std::move(species),
                                            std::move(radius));
  });
}

std::unique_ptr<EventLoop> make_restored_event_loop(const Scene& s) {
  return for_rules(s, [&]<Rules R>() -> std::unique_ptr<EventLoop> {
    return std::make_unique<EventLoopOf<R>>(s, EventLoop::Restored{});
  });
}

}  // namespace granmovie::sim
