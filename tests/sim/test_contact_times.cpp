// contact_times (sim/src/contact_times.hpp), the vector kernel of every
// prediction, against contact_time, bit for bit: the event loop's results
// stay the same bits as with the scalar loop it replaced. Batches of every
// length from 0 to 13 exercise the four-lane loop (AVX2, on processors that
// have it) and its last, partly filled four, and, as processors without AVX2
// compute them (contact_times_without_avx2), the two-lane loop (SSE2) and the
// scalar tail; the cases cover receding, missing, touching,
// overlapping and resting pairs, pairs across the periodic edges, and
// candidates whose local clocks lag.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "contact_times.hpp"

using namespace granmovie::sim;

namespace {

Kinematics disk(double x, double z, double vx, double vz, double t, double radius) {
  Kinematics k{};
  k.r = {x, z};
  k.v = {vx, vz};
  k.t = t;
  k.radius = radius;
  return k;
}

// What the scalar loop computed: contact_time of a with b brought to now.
double reference(const Kinematics& a, const Kinematics& b, double now, const PeriodicBox& box) {
  const Eigen::Vector2d dr = box.minimum_image(a.r - (b.r + b.v * (now - b.t)));
  return contact_time(dr, a.v - b.v, a.radius + b.radius);
}

void expect_same_bits(const Kinematics& a, const std::vector<Kinematics>& kin, const std::vector<std::int32_t>& ids,
                      double now, const PeriodicBox& box) {
  // contact_times as this processor runs it, and as one without AVX2 does.
  for (const auto run : {contact_times, contact_times_without_avx2}) {
    std::vector<double> times(ids.size(), -1.0);
    run(a, kin.data(), ids, now, box, times.data());
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const double expected = reference(a, kin[static_cast<std::size_t>(ids[k])], now, box);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(times[k]), std::bit_cast<std::uint64_t>(expected))
          << (run == contact_times ? "" : "without AVX2: ") << "candidate " << k << " of " << ids.size() << ": "
          << times[k] << " against " << expected;
    }
  }
}

}  // namespace

TEST(ContactTimes, SameBitsAsContactTimeForEveryBatchLength) {
  const PeriodicBox box{1.0, 0.7};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-1.0, 1.0);
  int hits = 0, overlaps = 0, misses = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double now = 0.25 * unit(rng);
    // Near an edge half of the time, so that minimum images wrap both ways.
    const double ax = trial % 2 ? 0.02 * unit(rng) : unit(rng);
    const Kinematics a = disk(ax, 0.7 * unit(rng), speed(rng), speed(rng), now, trial % 3 ? 0.01 : 0.02);
    std::vector<Kinematics> kin;
    std::vector<std::int32_t> ids;
    const auto length = static_cast<std::size_t>(trial % 14);
    for (std::size_t k = 0; k < length; ++k) {
      const double lag = unit(rng) < 0.5 ? 0.0 : 0.05 * unit(rng);
      Kinematics b = disk(ax + 0.1 * speed(rng), a.r.y() + 0.1 * speed(rng), speed(rng), speed(rng), now - lag,
                          unit(rng) < 0.5 ? 0.01 : 0.02);
      b.r = box.wrap(b.r);
      if (k % 5 == 3) b.v = a.v;                      // at rest relative to a
      if (k % 7 == 6) b.r = a.r + Eigen::Vector2d(0.015, 0.0) - b.v * (now - b.t);  // overlapping now
      kin.push_back(b);
      ids.push_back(static_cast<std::int32_t>(kin.size() - 1));
      const double t = reference(a, b, now, box);
      if (t == 0.0) ++overlaps;
      else if (t < never) ++hits;
      else ++misses;
    }
    expect_same_bits(a, kin, ids, now, box);
  }
  // The cases the kernel must get right all came up.
  EXPECT_GT(hits, 1000);
  EXPECT_GT(overlaps, 100);
  EXPECT_GT(misses, 1000);
}

TEST(ContactTimes, ItselfAndIndicesInAnyOrder) {
  const PeriodicBox box{1.0, 1.0};
  std::vector<Kinematics> kin{disk(0.5, 0.5, 0.1, 0.0, 0.0, 0.01), disk(0.6, 0.5, -0.1, 0.0, 0.0, 0.01),
                              disk(0.5, 0.2, 0.0, 0.0, 0.0, 0.01), disk(0.5, 0.9, 0.1, -1.0, 0.0, 0.01)};
  // The disk itself recedes from itself (b = 0): never, in every lane.
  std::vector<double> times(5);
  const std::vector<std::int32_t> ids{0, 3, 1, 0, 2};
  contact_times(kin[0], kin.data(), ids, 0.0, box, times.data());
  EXPECT_EQ(times[0], never);
  EXPECT_EQ(times[3], never);
  EXPECT_DOUBLE_EQ(times[2], (0.1 - 0.02) / 0.2);  // head on: the gap closes at 0.2
  EXPECT_DOUBLE_EQ(times[1], (0.4 - 0.02) / 1.0);  // falling onto it from above
  EXPECT_EQ(times[4], never);                      // at rest beside its path
  expect_same_bits(kin[0], kin, ids, 0.0, box);
}

TEST(ContactTimes, UnderGravitySameBitsAsTheScalarLoopForEveryBatchLength) {
  // The gravity kernel (AVX2 where the processor has it) against its scalar
  // loop, bit for bit, with candidates whose clocks lag (they are brought to
  // now on their parabolas) and boxes closed along a side (infinite period).
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-1.0, 1.0);
  int hits = 0;
  for (const PeriodicBox box : {PeriodicBox{1.0, 0.7}, PeriodicBox{1.0, std::numeric_limits<double>::infinity()}})
    for (int trial = 0; trial < 2000; ++trial) {
      const Eigen::Vector2d g(0.3 * speed(rng), -9.81 * unit(rng));
      const double now = unit(rng);
      const Kinematics a = disk(unit(rng), 0.7 * unit(rng), speed(rng), speed(rng), now, 0.02 + 0.02 * unit(rng));
      const std::size_t count = static_cast<std::size_t>(trial % 14);
      std::vector<Kinematics> kin{a};
      std::vector<std::int32_t> ids;
      for (std::size_t k = 0; k < count; ++k) {
        // Near a, so that many pairs meet.
        kin.push_back(disk(a.r.x() + 0.2 * speed(rng), a.r.y() + 0.2 * speed(rng), speed(rng), speed(rng),
                           now - 0.1 * unit(rng), 0.02 + 0.02 * unit(rng)));
        ids.push_back(static_cast<std::int32_t>(k + 1));
      }
      std::vector<double> fast(count, -1.0), slow(count, -2.0);
      contact_times_under_gravity(kin[0], kin.data(), ids, now, box, g, fast.data());
      contact_times_under_gravity_scalar(kin[0], kin.data(), ids, now, box, g, slow.data());
      for (std::size_t k = 0; k < count; ++k) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(fast[k]), std::bit_cast<std::uint64_t>(slow[k])) << k << " of " << count;
        if (slow[k] < never) ++hits;
      }
    }
  EXPECT_GT(hits, 1000);
}
