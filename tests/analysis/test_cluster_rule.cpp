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
