// The tournament tree against a brute-force minimum under random updates.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "granmovie/sim/event_queue.hpp"
#include "granmovie/sim/random.hpp"

using granmovie::sim::EventQueue;

TEST(EventQueue, EmptySlotsAreInfinite) {
  EventQueue q(5);
  EXPECT_EQ(q.top_time(), std::numeric_limits<double>::infinity());
  q.update(3, 2.0);
  EXPECT_EQ(q.top(), 3u);
  EXPECT_EQ(q.top_time(), 2.0);
}

TEST(EventQueue, AgreesWithBruteForce) {
  for (std::size_t slots : {1u, 2u, 3u, 7u, 64u, 1000u}) {
    EventQueue q(slots);
    std::vector<double> t(slots, std::numeric_limits<double>::infinity());
    granmovie::sim::Rng rng(slots);
    for (int step = 0; step < 20000; ++step) {
      const auto s = static_cast<std::size_t>(rng.uniform() * static_cast<double>(slots));
      // Coarse times make ties frequent: ties go to the lowest slot.
      const double time = rng.uniform() < 0.05 ? std::numeric_limits<double>::infinity()
                                                : std::floor(rng.uniform() * 50);
      q.update(s, time);
      t[s] = time;
      std::size_t best = 0;
      for (std::size_t k = 1; k < slots; ++k)
        if (t[k] < t[best]) best = k;
      ASSERT_EQ(q.top_time(), t[best]);
      if (t[best] < std::numeric_limits<double>::infinity()) {
        ASSERT_EQ(q.top(), best);
      }
      ASSERT_EQ(q.time(s), time);
    }
    q.shift(10.0);
    for (std::size_t k = 0; k < slots; ++k) EXPECT_EQ(q.time(k), t[k] - 10.0);
  }
}
