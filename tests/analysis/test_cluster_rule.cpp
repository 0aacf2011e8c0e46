// One contact rule (granmovie/analysis/contact_rule.hpp): the renderer's
// colour by cluster and analysis::find_clusters find the same clusters in a
// random frame of the paper's mixture, dense enough for clusters of every
// size, on the renderer's one-thread and two-thread paths.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "disk_values.hpp"
#include "granmovie/analysis/clusters.hpp"

using namespace granmovie;

TEST(ClusterRule, RendererAndAnalysisFindTheSameClusters) {
  std::mt19937_64 rng(17);
  Frame f;
  f.box = {0.14, 0.1};  // the disks, grown by half the gap, cover 0.43 of it: below percolation
  f.species_radius = {2.5e-4, 5e-4};
  std::uniform_real_distribution<double> ux(0, f.box[0]), uz(0, f.box[1]);
  for (int i = 0; i < 20000; ++i) {
    f.position.push_back({ux(rng), uz(rng)});
    f.species.push_back(i % 10 == 0 ? 1 : 0);
  }
  const double gap = 5e-5;
  const analysis::FrameClusters ours = analysis::find_clusters(f, gap);
  ASSERT_GT(ours.largest(), 10);  // clusters of many sizes
  ASSERT_LT(ours.largest(), 20000);
  for (const std::size_t two_from : {std::size_t{1} << 40, std::size_t{0}}) {
    render::detail::Clusters theirs;
    render::detail::find_clusters(f, gap, theirs, two_from, false);
    ASSERT_EQ(theirs.size.size(), ours.size.size());
    // The same partition: each renderer group maps to one cluster, one to one.
    std::map<std::int32_t, std::int32_t> to_ours, to_theirs;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto [a, fresh_a] = to_ours.emplace(theirs.group[i], ours.cluster[i]);
      const auto [b, fresh_b] = to_theirs.emplace(ours.cluster[i], theirs.group[i]);
      ASSERT_EQ(a->second, ours.cluster[i]) << "disk " << i;
      ASSERT_EQ(b->second, theirs.group[i]) << "disk " << i;
    }
  }
}

namespace {

// The same partition of the disks (the numbering aside).
void expect_same_partition(const std::vector<std::int32_t>& a, const std::vector<std::int32_t>& b) {
  ASSERT_EQ(a.size(), b.size());
  std::map<std::int32_t, std::int32_t> a_to_b, b_to_a;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a_to_b.emplace(a[i], b[i]).first->second, b[i]) << "disk " << i;
    ASSERT_EQ(b_to_a.emplace(b[i], a[i]).first->second, a[i]) << "disk " << i;
  }
}

// A box with walls at the sides given (bottom, top, left, right).
Frame walled_frame(std::array<bool, 4> sides) {
  Frame f;
  f.box = {0.01, 0.008};
  f.species_radius = {2.5e-4};
  f.walls.resize(4);
  for (std::size_t k = 0; k < 4; ++k) f.walls[k].present = sides[k];
  return f;
}

}  // namespace

// Walls close sides: two disks touching only through a walled side (each
// against its wall) are two clusters, for the renderer as for
// find_clusters; through a periodic side they are one.
TEST(ClusterRule, WallsCloseTheSidesTheyStandOn) {
  const double gap = 5e-5, a = 2.5e-4;
  for (const bool walls_left_right : {true, false}) {
    Frame f = walled_frame({!walls_left_right, !walls_left_right, walls_left_right, walls_left_right});
    // Disks 0, 1: a pair across x = 0 (wrapped 2a + gap/2 apart); 2, 3: across z = 0.
    f.position = {{a, 0.004}, {f.box[0] - a - gap / 2, 0.004}, {0.005, a}, {0.005, f.box[1] - a - gap / 2}};
    f.species.assign(4, 0);
    const analysis::FrameClusters ours = analysis::find_clusters(f, gap);
    render::detail::Clusters theirs;
    render::detail::find_clusters(f, gap, theirs, std::size_t{1} << 40, false);
    expect_same_partition(theirs.group, ours.cluster);
    // Walls left and right: x is closed, z periodic; else the other way.
    EXPECT_EQ(ours.cluster[0] == ours.cluster[1], !walls_left_right);
    EXPECT_EQ(ours.cluster[2] == ours.cluster[3], walls_left_right);
    EXPECT_EQ(ours.size.size(), 3u);
  }
  // Walls all round: nothing wraps; without walls (a periodic box) both pairs do.
  for (const bool closed : {true, false}) {
    Frame f = walled_frame({closed, closed, closed, closed});
    if (!closed) f.walls.clear();
    f.position = {{a, 0.004}, {f.box[0] - a - gap / 2, 0.004}, {0.005, a}, {0.005, f.box[1] - a - gap / 2}};
    f.species.assign(4, 0);
    render::detail::Clusters theirs;
    render::detail::find_clusters(f, gap, theirs, std::size_t{1} << 40, false);
    expect_same_partition(theirs.group, analysis::find_clusters(f, gap).cluster);
    EXPECT_EQ(theirs.size.size(), closed ? 4u : 2u);
  }
}

// A dense random frame in a box walled left and right (a channel) and in one
// walled on all sides: the same clusters on the renderer's one-thread and
// two-thread paths as find_clusters.
TEST(ClusterRule, RendererAndAnalysisAgreeWithWalls) {
  for (const std::array<bool, 4> sides : {std::array<bool, 4>{false, false, true, true}, std::array<bool, 4>{true, true, true, true},
                                          std::array<bool, 4>{true, false, false, false}}) {
    std::mt19937_64 rng(23);
    Frame f = walled_frame(sides);
    f.box = {0.07, 0.05};
    f.species_radius = {2.5e-4, 5e-4};
    std::uniform_real_distribution<double> ux(0, f.box[0]), uz(0, f.box[1]);
    for (int i = 0; i < 5000; ++i) {
      f.position.push_back({ux(rng), uz(rng)});
      f.species.push_back(i % 10 == 0 ? 1 : 0);
    }
    const double gap = 5e-5;
    const analysis::FrameClusters ours = analysis::find_clusters(f, gap);
    ASSERT_GT(ours.largest(), 10);
    for (const std::size_t two_from : {std::size_t{1} << 40, std::size_t{0}}) {
      render::detail::Clusters theirs;
      render::detail::find_clusters(f, gap, theirs, two_from, false);
      expect_same_partition(theirs.group, ours.cluster);
    }
  }
}
