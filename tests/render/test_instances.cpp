// The CPU half of the renderer, without GL: which instances a frame becomes
// (disks, their periodic copies, bands), where, in which colour, and which
// frames are refused.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "disk_instances.hpp"
#include "frames.hpp"
#include "granmovie/render/error.hpp"

using namespace granmovie;
using render::detail::DiskInstances;
using render::detail::Instance;

namespace {

render::RenderStyle style(int w, int h) {
  render::RenderStyle s;
  s.width = w;
  s.height = h;
  s.species_color = {{10, 20, 30}, {40, 50, 60}};
  return s;
}

std::vector<Instance> disks_of(const DiskInstances& d) {
  std::vector<Instance> out;
  std::copy_if(d.instances.begin(), d.instances.end(), std::back_inserter(out), [](const Instance& i) { return i.kind == 0; });
  return out;
}

}  // namespace

TEST(Instances, OneDiskInsideIsOnePointAtItsPixel) {
  Frame f = test::empty_frame(2.0, 1.0);
  test::add_disk(f, 0.5, 0.25, 1);  // radius 0.05 m
  DiskInstances d;
  d.build(f, style(400, 200), 64.0f);
  ASSERT_EQ(d.point_count, 1u);
  const Instance& i = d.instances[0];
  EXPECT_FLOAT_EQ(i.a, 100.0f);              // x = 0.5 m * 200 px/m
  EXPECT_FLOAT_EQ(i.b, 200.0f - 50.0f);      // y from the top: 200 - 0.25 * 200
  EXPECT_FLOAT_EQ(i.c, 10.0f);               // 0.05 m * 200 px/m
  EXPECT_EQ(i.rgba[0], 40);
  EXPECT_EQ(i.rgba[2], 60);
  EXPECT_EQ(d.max_sprite_reach(), 11.0f);    // the radius and the 1 px edge
}

TEST(Instances, EdgeAndCornerDisksGetTheirPeriodicCopies) {
  Frame f = test::empty_frame(1.0, 1.0);
  test::add_disk(f, 0.01, 0.5, 0);   // across the left edge: 2 copies
  test::add_disk(f, 0.5, 0.99, 0);   // across the top: 2
  test::add_disk(f, 0.99, 0.01, 0);  // across the bottom-right corner: 4
  DiskInstances d;
  d.build(f, style(100, 100), 64.0f);
  const auto disks = disks_of(d);
  ASSERT_EQ(disks.size(), 8u);
  // The corner disk at (99, 99) px from the top-left is also drawn at
  // (-1, 99), (99, -1) and (-1, -1): off-image centres, so as quads.
  int corner_copies = 0;
  for (const auto& i : disks)
    if ((i.a == 99.0f || i.a == -1.0f) && (i.b == 99.0f || i.b == -1.0f)) ++corner_copies;
  EXPECT_EQ(corner_copies, 4);
  EXPECT_EQ(d.point_count, 3u);  // one centred in the image per disk
}

TEST(Instances, ReservoirLinesAndOutlineAreBands) {
  Frame f = test::edge_cases();
  auto s = style(400, 200);
  s.outline = render::Rgb{255, 0, 0};
  DiskInstances d;
  d.build(f, s, 64.0f);
  const auto bands = std::count_if(d.instances.begin(), d.instances.end(), [](const Instance& i) { return i.kind == 1; });
  EXPECT_EQ(bands, 2 + 4);  // two lines, four sides of the outline
  s.reservoir_width = 0;
  s.outline.reset();
  d.build(f, s, 64.0f);
  EXPECT_TRUE(std::none_of(d.instances.begin(), d.instances.end(), [](const Instance& i) { return i.kind == 1; }));
}

TEST(Instances, FramesThatCannotBeDrawnAreRefused) {
  DiskInstances d;
  Frame f = test::empty_frame(1.0, 1.0);
  test::add_disk(f, 0.5, 0.5, 2);  // only species 0 and 1 exist
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
  f.species = {-1};
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
  f.species = {0, 0};  // more indices than disks
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
  f = test::empty_frame(0.0, 1.0);
  EXPECT_THROW(d.build(f, style(64, 64), 64.0f), render::RenderError);
}

TEST(Instances, SpeciesWithoutAColourGetTheDefault) {
  Frame f = test::empty_frame(1.0, 1.0);
  test::add_disk(f, 0.5, 0.5, 1);
  auto s = style(64, 64);
  s.species_color.resize(1);
  DiskInstances d;
  d.build(f, s, 64.0f);
  EXPECT_EQ(d.instances[0].rgba[0], render::RenderStyle::default_species_color(1).r);
}

// The cell-grid quantities against brute force over every pair (minimum
// image) on random frames: local area fractions to 1e-12, clusters the same
// partition of the disks, numbered 0 to groups - 1 with their sizes, and
// the same groups on one thread and on two; on the
// calling thread (trials 0-3) and with the rows of cells in two halves on two
// threads (4-7, as for large frames). Trials 8-11 are boxes of 2 to 5 cells
// a side, where every cell is at an edge of the grid or next to one (10-11
// with their rows on two threads); 12 and 13 hold so few disks that the
// cells (of 3 disks at the least) are one a side: 1 x 1, and 1 x 4 with its
// rows on two threads.
TEST(DiskValues, LocalAreaFractionAndClustersAgreeWithEveryPair) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 14; ++trial) {
    const bool two = (trial >= 4 && trial < 8) || trial == 10 || trial == 11 || trial == 13;
    const std::size_t two_threads_from = two ? 0 : render::detail::two_threads_from;
    const bool small = trial >= 8;
    Frame f;
    f.box = trial == 12   ? std::array<double, 2>{0.15, 0.15}
            : trial == 13 ? std::array<double, 2>{0.15, 0.9}
            : small       ? std::array<double, 2>{0.15 + 0.07 * (trial % 2), 0.15 + 0.14 * ((trial / 2) % 2)}
                          : std::array<double, 2>{1.0 + 0.3 * (trial % 4), 1.0};
    f.species_radius = {0.01, 0.02};
    std::uniform_real_distribution<double> ux(0, f.box[0]), uz(0, f.box[1]);
    const int disks = trial == 12 ? 5 : trial == 13 ? 10 : small ? 60 : 600;
    for (int i = 0; i < disks; ++i) {
      f.position.push_back({ux(rng), uz(rng)});
      f.species.push_back(i % 5 == 0 ? 1 : 0);
    }
    const auto image = [&](double d, double period) { return d - period * std::round(d / period); };
    const auto dist2 = [&](std::size_t i, std::size_t j) {
      const double dx = image(f.position[i][0] - f.position[j][0], f.box[0]);
      const double dz = image(f.position[i][1] - f.position[j][1], f.box[1]);
      return dx * dx + dz * dz;
    };
    const double R = 0.07, gap = 0.012;
    std::vector<double> laf;
    render::detail::local_area_fractions(f, R, laf, two_threads_from);
    render::detail::Clusters clusters, other_threads;
    render::detail::find_clusters(f, gap, clusters, two_threads_from);
    render::detail::find_clusters(f, gap, other_threads, two ? render::detail::two_threads_from : 0);
    EXPECT_EQ(clusters.group, other_threads.group) << "trial " << trial << ": one thread and two differ";
    std::vector<std::size_t> parent(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) parent[i] = i;
    const auto root = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i];
      return i;
    };
    for (std::size_t i = 0; i < f.size(); ++i) {
      double sum = 0;
      for (std::size_t j = 0; j < f.size(); ++j) {
        if (dist2(i, j) < R * R) sum += f.radius(j) * f.radius(j);
        const double reach = f.radius(i) + f.radius(j) + gap;
        if (j > i && dist2(i, j) < reach * reach) parent[root(j)] = root(i);
      }
      EXPECT_NEAR(laf[i], sum / (R * R), 1e-12) << "trial " << trial << ", disk " << i;
    }
    // The same partition: disks share a group exactly when they share a root.
    std::size_t largest = 0;
    std::vector<std::int32_t> members(clusters.size.size(), 0);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::int32_t g = clusters.group[i];
      ASSERT_TRUE(g >= 0 && g < static_cast<std::int32_t>(clusters.size.size())) << "trial " << trial << ", disk " << i;
      ++members[static_cast<std::size_t>(g)];
      largest = std::max<std::size_t>(largest, static_cast<std::size_t>(clusters.size[static_cast<std::size_t>(g)]));
      for (std::size_t j = i + 1; j < f.size(); ++j)
        ASSERT_EQ(clusters.group[i] == clusters.group[j], root(i) == root(j)) << "trial " << trial << ", disks " << i << ", " << j;
    }
    EXPECT_EQ(members, clusters.size) << "trial " << trial;
    EXPECT_EQ(std::count(members.begin(), members.end(), 0), 0) << "trial " << trial << ": a group without disks";
    // Each group of two or more lists its disks, each once; a disk alone is listed nowhere.
    ASSERT_EQ(clusters.first.size(), clusters.size.size() + 1) << "trial " << trial;
    std::vector<int> listed(f.size(), 0);
    for (std::size_t g = 0; g < clusters.size.size(); ++g) {
      const std::uint32_t from = clusters.first[g], to = clusters.first[g + 1];
      ASSERT_LE(from, to);
      ASSERT_LE(to, clusters.members.size());
      EXPECT_EQ(to - from, clusters.size[g] >= 2 ? static_cast<std::uint32_t>(clusters.size[g]) : 0u) << "group " << g;
      for (std::uint32_t k = from; k < to; ++k) {
        EXPECT_EQ(clusters.group[clusters.members[k]], static_cast<std::int32_t>(g)) << "trial " << trial;
        ++listed[clusters.members[k]];
      }
    }
    for (std::size_t i = 0; i < f.size(); ++i)
      EXPECT_EQ(listed[i], clusters.size[static_cast<std::size_t>(clusters.group[i])] >= 2 ? 1 : 0) << "disk " << i;
    // The groups with members are listed, in order.
    std::vector<std::uint32_t> clustered;
    for (std::size_t g = 0; g < clusters.size.size(); ++g)
      if (clusters.size[g] >= 2) clustered.push_back(static_cast<std::uint32_t>(g));
    EXPECT_EQ(clusters.clustered, clustered) << "trial " << trial;
    if (!small) {
      EXPECT_GT(largest, 3u) << "no cluster of more than 3: the test shows little";
    }
  }
}

// A damaged frame's disks whose positions are not finite are placed in no
// cell: their local area fraction is NaN, and each is a group of its own,
// numbered after the others; the other disks are as without them.
TEST(DiskValues, DisksAtPositionsNotFiniteStandAlone) {
  Frame f = test::empty_frame(1.0, 1.0);
  f.species_radius = {0.01, 0.02};
  test::add_disk(f, 0.5, 0.5, 0);
  test::add_disk(f, std::numeric_limits<double>::quiet_NaN(), 0.5, 0);
  test::add_disk(f, 0.515, 0.5, 0);  // touches disk 0 (gap 0.005 above the radii's 0.02)
  test::add_disk(f, 0.2, std::numeric_limits<double>::infinity(), 1);
  test::add_disk(f, 0.9, 0.1, 1);
  for (const std::size_t from : {std::size_t{0}, render::detail::two_threads_from}) {
    std::vector<double> laf;
    render::detail::local_area_fractions(f, 0.1, laf, from);
    ASSERT_EQ(laf.size(), 5u);
    EXPECT_TRUE(std::isnan(laf[1]) && std::isnan(laf[3]));
    EXPECT_NEAR(laf[0], 2 * 0.01 * 0.01 / (0.1 * 0.1), 1e-12);
    EXPECT_NEAR(laf[4], 0.02 * 0.02 / (0.1 * 0.1), 1e-12);
    render::detail::Clusters c;
    render::detail::find_clusters(f, 0.005, c, from);
    ASSERT_EQ(c.group.size(), 5u);
    ASSERT_EQ(c.size.size(), 4u);
    EXPECT_EQ(c.group[0], c.group[2]);
    EXPECT_EQ(c.size[static_cast<std::size_t>(c.group[0])], 2);
    EXPECT_NE(c.group[4], c.group[0]);
    EXPECT_EQ(c.size[static_cast<std::size_t>(c.group[4])], 1);
    // The two not placed come last, in the frame's order.
    EXPECT_EQ(c.group[1], 2);
    EXPECT_EQ(c.group[3], 3);
    EXPECT_EQ(c.size[2], 1);
    EXPECT_EQ(c.size[3], 1);
    // Only the pair's disks are listed, in its group's range.
    ASSERT_EQ(c.members.size(), 2u);
    const auto pair = static_cast<std::size_t>(c.group[0]);
    EXPECT_EQ(c.first[pair + 1] - c.first[pair], 2u);
    EXPECT_EQ(std::min(c.members[0], c.members[1]), 0u);
    EXPECT_EQ(std::max(c.members[0], c.members[1]), 2u);
    EXPECT_EQ(c.first.size(), 5u);
    EXPECT_EQ(c.first.back(), 2u);
    EXPECT_EQ(c.clustered, std::vector<std::uint32_t>{static_cast<std::uint32_t>(pair)});
    render::detail::Clusters without;
    render::detail::find_clusters(f, 0.005, without, from, false);
    EXPECT_EQ(without.group, c.group);
    EXPECT_TRUE(without.members.empty() && without.first.empty() && without.clustered.empty());
  }
}

// The two-thread steps' parts: both run, the first on another thread; a part
// that splits again (on either thread) gets a helper of its own rather than
// waiting on a busy one; an exception of either part reaches the caller
// once both are done; a borrower left by an exception waits for its task
// before the helper serves another; and a forked child's steps run on
// helpers of its own.
TEST(InTwoParts, NestedSplitsExceptionsAndAForkedChild) {
  using render::detail::in_two_parts;
  using namespace std::chrono_literals;
  const auto split_twice = [] {
    std::vector<int> done(4, 0);
    std::thread::id ids[2];
    in_two_parts(true, [&](int part) {
      ids[part] = std::this_thread::get_id();
      in_two_parts(true, [&](int inner) { done[static_cast<std::size_t>(2 * part + inner)] = 1; });
    });
    return std::count(done.begin(), done.end(), 1) == 4 && ids[0] != ids[1];
  };
  for (int round = 0; round < 50; ++round) ASSERT_TRUE(split_twice()) << "round " << round;
  for (const int throwing : {0, 1}) {
    bool other_done = false;
    EXPECT_THROW(in_two_parts(true,
                              [&](int part) {
                                if (part == throwing) throw std::runtime_error("a part");
                                std::this_thread::sleep_for(20ms);
                                other_done = true;
                              }),
                 std::runtime_error);
    EXPECT_TRUE(other_done) << "part " << throwing << " threw and the other had not finished";
  }
  bool late = false;
  try {
    render::detail::BorrowedHelper helper;
    helper.start([&] {
      std::this_thread::sleep_for(50ms);
      late = true;
    });
    throw std::runtime_error("the borrower");
  } catch (const std::runtime_error&) {
  }
  EXPECT_TRUE(late) << "the borrower left before its task was done";
  bool first = false;
  in_two_parts(true, [&](int part) {
    if (part == 0) first = true;
  });
  EXPECT_TRUE(first) << "the helper handed back served the next split wrongly";
  EXPECT_TRUE(split_twice()) << "after the exceptions";
  // (A child that ends by exit() is not tried here: other libraries of this
  // process, OpenGL's, do not survive that in a forked child.)
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(split_twice() ? 0 : 1);
  int status = 0;
  ASSERT_TRUE(test::finished_within(child, 20, status)) << "the child's parts hang";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the forked child's parts";
}

namespace {

std::vector<Instance> bands_of(const DiskInstances& d) {
  std::vector<Instance> out;
  std::copy_if(d.instances.begin(), d.instances.end(), std::back_inserter(out), [](const Instance& i) { return i.kind == 1; });
  return out;
}

}  // namespace

TEST(Instances, WallsAreBandsFromTheirEdgeToTheirSurface) {
  // 2 x 1 m at 400 x 200 px: 200 px/m. The floor 0.1 m up (20 px), the
  // ceiling static (a wall_width band at the top edge), the reservoir line off.
  Frame f = test::walled_bed(0.1, false, false);
  auto s = style(400, 200);
  s.reservoir_width = 0;
  s.wall_width = 3;
  DiskInstances d;
  d.build(f, s, 64.0f);
  auto bands = bands_of(d);
  ASSERT_EQ(bands.size(), 2u);
  // Bands are [a, c] x [b, d] with y from the top: the floor from y = 180 to 200.
  EXPECT_FLOAT_EQ(bands[0].a, 0.0f);
  EXPECT_FLOAT_EQ(bands[0].c, 400.0f);
  EXPECT_FLOAT_EQ(bands[0].b, 180.0f);
  EXPECT_FLOAT_EQ(bands[0].d, 200.0f);
  EXPECT_EQ(bands[0].rgba[0], s.wall_color.r);
  EXPECT_FLOAT_EQ(bands[1].b, 0.0f);  // the ceiling: 3 px inside the top edge
  EXPECT_FLOAT_EQ(bands[1].d, 3.0f);
  // A floor at its box edge: still wall_width thick, inside the image.
  f = test::walled_bed(0.0, true, true);
  d.build(f, s, 64.0f);
  bands = bands_of(d);
  ASSERT_EQ(bands.size(), 4u);
  EXPECT_FLOAT_EQ(bands[0].b, 197.0f);
  EXPECT_FLOAT_EQ(bands[0].d, 200.0f);
  EXPECT_EQ(bands[0].rgba[0], s.thermal_wall_color.r);  // a thermal floor is told apart
  EXPECT_EQ(bands[0].rgba[1], s.thermal_wall_color.g);
  EXPECT_EQ(bands[1].rgba[0], s.wall_color.r);
  // Left and right walls: columns at x in [0, 3] and [397, 400].
  EXPECT_FLOAT_EQ(bands[2].a, 0.0f);
  EXPECT_FLOAT_EQ(bands[2].c, 3.0f);
  EXPECT_FLOAT_EQ(bands[3].a, 397.0f);
  EXPECT_FLOAT_EQ(bands[3].c, 400.0f);
  EXPECT_FLOAT_EQ(bands[3].b, 0.0f);
  EXPECT_FLOAT_EQ(bands[3].d, 200.0f);
  // wall_width 0: not drawn; a frame without walls has no wall bands.
  s.wall_width = 0;
  d.build(f, s, 64.0f);
  EXPECT_TRUE(bands_of(d).empty());
  s.wall_width = 3;
  f.walls.clear();
  d.build(f, s, 64.0f);
  EXPECT_TRUE(bands_of(d).empty());
}

TEST(Instances, WallsInEveryTiledImage) {
  Frame f = test::walled_bed(0.05, false, false);
  auto s = style(400, 400);
  s.reservoir_width = 0;
  s.tile = {1, 2};  // two images of the box, one above the other: 200 px/m
  DiskInstances d;
  d.build(f, s, 64.0f);
  const auto bands = bands_of(d);
  ASSERT_EQ(bands.size(), 4u);  // a floor and a ceiling in each image
  std::vector<std::pair<float, float>> spans;
  for (const auto& b : bands) spans.emplace_back(b.b, b.d);
  std::sort(spans.begin(), spans.end());
  // From the top: the upper image's ceiling [0, 2], its floor [190, 200];
  // the lower image's ceiling [200, 202], its floor [390, 400].
  EXPECT_EQ(spans, (std::vector<std::pair<float, float>>{{0, 2}, {190, 200}, {200, 202}, {390, 400}}));
}
