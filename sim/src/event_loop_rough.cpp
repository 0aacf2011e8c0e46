// EventLoopOf compiled for rough disks that spin (Rules with rotation; its
// definitions: event_loop_of.hpp), in a unit of its own (see there).

#include "event_loop_of.hpp"

namespace granmovie::sim {

template struct EventLoopOf<Rules{false, false, true}>;
template struct EventLoopOf<Rules{true, false, true}>;
template struct EventLoopOf<Rules{false, true, true}>;
template struct EventLoopOf<Rules{true, true, true}>;

}  // namespace granmovie::sim
