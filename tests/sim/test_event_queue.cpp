// The calendar queue against a brute-force minimum under random updates:
// ties, infinities, decreasing times, times far beyond the calendar's year,
// shifts and rebuilds.
#include <gtest/gtest.h>

#include <algorithm>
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

// Every slot at a random time in [0, 1), the calendar fitted to them.
void fill(EventQueue& q, std::vector<double>& t, granmovie::sim::Rng& rng) {
  for (std::size_t s = 0; s < t.size(); ++s) q.update(s, t[s] = rng.uniform());
  q.rebuild();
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
  for (const bool deferred : {false, true})
  for (std::size_t slots : {1u, 2u, 3u, 7u, 64u, 1000u}) {
    EventQueue q(slots);
    q.defer_inserts(deferred);
    std::vector<double> t(slots);
    granmovie::sim::Rng rng(slots);
    fill(q, t, rng);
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

// Inserts into later buckets wait, pending, a few updates before they are
// linked in (EventQueue::update_deferred); a slot updated again while pending, or due
// before its bucket is linked, must still come out in order. Many slots with
// times a few event intervals ahead, as at large N, and the same slot moved
// again and again.
TEST(EventQueue, PendingInsertsKeepTheOrder) {
  const std::size_t slots = 5000;
  EventQueue q(slots);
  q.defer_inserts(true);
  std::vector<double> t(slots);
  granmovie::sim::Rng rng(17);
  fill(q, t, rng);
  double now = 0;
  for (int step = 0; step < 40000; ++step) {
    const std::size_t best = brute_force_min(t);
    ASSERT_EQ(q.top(), best) << "step " << step;
    ASSERT_EQ(q.top_time(), t[best]);
    now = t[best];
    // A few intervals ahead (interval 1 / slots), sometimes at once, now and
    // then far beyond the calendar's year (the overflow list), and the same
    // slot moved up to three times in a row.
    const int moves = 1 + static_cast<int>(3 * rng.uniform());
    for (int m = 0; m < moves; ++m) {
      const double u = rng.uniform();
      q.update(best, t[best] = now + (u < 0.05 ? 0.0 : u > 0.99 ? 1e3 * rng.uniform() : 10.0 * rng.uniform() / slots));
    }
    if (rng.uniform() < 0.5) {
      const auto other = static_cast<std::size_t>(rng.uniform() * static_cast<double>(slots));
      q.update(other, t[other] = now + (rng.uniform() < 0.1 ? inf : 3.0 * rng.uniform() / slots));
    }
    if (step % 10000 == 9999) {
      q.shift(now);
      for (auto& x : t) x -= now;
      now = 0;
    }
    if (step % 7000 == 6999) q.defer_inserts(step % 14000 != 6999);  // off and on again, pending ones linked in
  }
}

// peek: the slots due soon after the top, never the top itself, each once,
// each with a finite time; and (as the event loop's
// look-ahead needs) the next top is among the slots it showed a step before,
// most of the time.
TEST(EventQueue, PeekShowsSlotsDueSoonAfterTheTop) {
  const std::size_t slots = 20000;
  EventQueue q(slots);
  q.defer_inserts(true);
  std::vector<double> t(slots);
  granmovie::sim::Rng rng(23);
  fill(q, t, rng);
  std::vector<std::uint32_t> shown;
  int foreseen = 0;
  const int steps = 20000;
  for (int step = 0; step < steps; ++step) {
    const std::size_t top = q.top();
    const double now = q.top_time();
    if (std::find(shown.begin(), shown.end(), top) != shown.end()) ++foreseen;
    std::vector<std::uint32_t> out(8);
    const std::size_t k = q.peek(out.data(), out.size());
    ASSERT_LE(k, out.size());
    out.resize(k);
    for (std::size_t a = 0; a < k; ++a) {
      ASSERT_LT(out[a], slots);
      ASSERT_NE(out[a], top) << "step " << step;
      ASSERT_LT(t[out[a]], inf);
      for (std::size_t b = 0; b < a; ++b) ASSERT_NE(out[a], out[b]);
    }
    shown = out;
    q.update(top, t[top] = now + 2.0 * rng.uniform());
  }
  EXPECT_GT(static_cast<double>(foreseen) / steps, 0.6);
  // Nothing pending: nothing to show.
  EventQueue empty(4);
  std::uint32_t out[4];
  empty.top();
  EXPECT_EQ(empty.peek(out, 4), 0u);
}
