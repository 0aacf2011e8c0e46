#pragma once
// Clusters: the groups of disks connected by contacts, a contact as
// contact_rule.hpp defines it (centres nearer than a_i + a_j + gap, minimum
// image along periodic sides, never across a wall), the rule of the
// renderer's colour by cluster. A disk alone is a cluster of size 1.

#include <cstdint>
#include <vector>

#include "granmovie/frame.hpp"

namespace granmovie::analysis {

struct FrameClusters {
  std::vector<std::int32_t> cluster;  // per disk: its cluster, numbered by first disk (frame order)
  std::vector<std::int64_t> size;     // per cluster: its number of disks
  std::int64_t largest() const;
  double mean_size() const;           // disks per cluster (disks alone included): N / clusters
};

// gap (m) > 0. AnalysisError when 2 largest radii + gap reaches half a
// periodic side, or a position is not finite.
FrameClusters find_clusters(const Frame& frame, double gap);

// Per frame: the number of clusters, their mean and largest size, and how
// many clusters of each size there are.
struct ClusterStatistics {
  std::vector<double> time;           // [F] s
  std::vector<std::int64_t> count;    // [F]
  std::vector<double> mean_size;      // [F]
  std::vector<std::int64_t> largest;  // [F]
  // [F, L] row-major, L the largest size of any frame: size_histogram[f * L
  // + s - 1] clusters of s disks in frame f.
  std::vector<std::int64_t> size_histogram;
  std::int64_t largest_size() const;  // L
};

class ClusterAccumulator {
 public:
  explicit ClusterAccumulator(double gap) : gap_(gap) {}
  void add(const Frame& frame);
  ClusterStatistics result() const;

 private:
  double gap_;
  ClusterStatistics stats_;
  std::vector<std::vector<std::int64_t>> histograms_;  // per frame, up to its largest size
};

}  // namespace granmovie::analysis
