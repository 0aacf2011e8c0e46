// The calendar queue against a brute-force minimum under random updates:
// ties, infinities, decreasing times, times far beyond the calendar's year,
// shifts and rebuilds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "granmovie/sim/event_queue.hpp"
#include "granmovie/sim/random.hpp"

using granmovie::sim::EventQueue;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

std::size_t brute_force_min(const std::vector<double>& t) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] < t[best]) best = k;
  return best;
}
}  // namespace

TEST(EventQueue, EmptySlotsAreInfinite) {
  EventQueue q(5);
  EXPECT_EQ(q.top_time(), inf);
  q.update(3, 2.0);
  EXPECT_EQ(q.top(), 3u);
  EXPECT_EQ(q.top_time(), 2.0);
  q.update(3, inf);
  EXPECT_EQ(q.top_time(), inf);
}

TEST(EventQueue, AgreesWithBruteForceLikeAnEventLoop) {
  // Pop the earliest, give it a later time (sometimes far later, sometimes
  // never), and now and then move another slot earlier or later, as the
  // simulation does.
  for (std::size_t slots : {1u, 2u, 3u, 7u, 64u, 1000u}) {
    EventQueue q(slots);
    std::vector<double> t(slots);
    granmovie::sim::Rng rng(slots);
    for (std::size_t s = 0; s < slots; ++s) q.update(s, t[s] = rng.uniform());
    q.rebuild();
    double now = 0;
    for (int step = 0; step < 30000; ++step) {
      const std::size_t best = brute_force_min(t);
      ASSERT_EQ(q.top_time(), t[best]) << "step " << step;
      if (!(t[best] < inf)) break;
      ASSERT_EQ(q.top(), best);
      ASSERT_GE(t[best], now);
      now = t[best];
      const double u = rng.uniform();
      // Coarse times make ties frequent: ties go to the lowest slot.
      double next = now + (u < 0.01 ? 1e6 * rng.uniform() : std::round(100 * rng.uniform()) / 100);
      if (u > 0.995) next = inf;
      q.update(best, t[best] = next);
      if (rng.uniform() < 0.3) {
        const auto other = static_cast<std::size_t>(rng.uniform() * static_cast<double>(slots));
        q.update(other, t[other] = now + rng.uniform());
      }
      if (step % 5000 == 4999) {
        q.shift(now);
        for (auto& x : t) x -= now;
        now = 0;
      }
      ASSERT_EQ(q.time(best), t[best]);
    }
  }
}
