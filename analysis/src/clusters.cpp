#include "granmovie/analysis/clusters.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "granmovie/analysis/contact_rule.hpp"
#include "granmovie/analysis/error.hpp"
#include "pair_scan.hpp"

namespace granmovie::analysis {
namespace {

// Disjoint sets: a root links to the lesser root (so roots are the sets'
// first disks), finds halve their paths.
std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::int64_t FrameClusters::largest() const { return size.empty() ? 0 : *std::max_element(size.begin(), size.end()); }

double FrameClusters::mean_size() const {
  return size.empty() ? 0.0 : static_cast<double>(cluster.size()) / static_cast<double>(size.size());
}

FrameClusters find_clusters(const Frame& f, double gap) {
  if (!(gap > 0)) throw AnalysisError("analysis: the cluster gap must be a positive distance (m)");
  double largest = 0;
  for (const double a : f.species_radius) largest = std::max(largest, a);
  const BoxGeometry box = BoxGeometry::of(f);
  double reach = 0;
  contact_reach(largest, largest, gap, reach);
  detail::PairScan scan(f, box, reach);
  if (!scan.left_out().empty())
    throw AnalysisError("analysis: disk " + std::to_string(scan.left_out().front()) + " of the frame at t = " +
                        std::to_string(f.time) + " s has no finite position");
  const std::size_t n = f.size();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  scan.for_each_pair([&](std::uint32_t i, std::uint32_t j, double dx, double dz) {
    double pair_reach = 0;
    bool touch = false;
    contact_reach(f.radius(i), f.radius(j), gap, pair_reach);
    in_contact(dx, dz, pair_reach, touch);
    if (!touch) return;
    const std::uint32_t a = find_root(parent, i), b = find_root(parent, j);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  });
  FrameClusters out;
  out.cluster.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t root = find_root(parent, static_cast<std::uint32_t>(i));
    if (root == i) {
      out.cluster[i] = static_cast<std::int32_t>(out.size.size());
      out.size.push_back(0);
    } else {
      out.cluster[i] = out.cluster[root];  // the root, the set's first disk, came before
    }
    ++out.size[static_cast<std::size_t>(out.cluster[i])];
  }
  return out;
}

std::int64_t ClusterStatistics::largest_size() const {
  return largest.empty() ? 0 : *std::max_element(largest.begin(), largest.end());
}

void ClusterAccumulator::add(const Frame& f) {
  const FrameClusters c = find_clusters(f, gap_);
  stats_.time.push_back(f.time);
  stats_.count.push_back(static_cast<std::int64_t>(c.size.size()));
  stats_.mean_size.push_back(c.mean_size());
  stats_.largest.push_back(c.largest());
  std::vector<std::int64_t> histogram(static_cast<std::size_t>(c.largest()), 0);
  for (const auto s : c.size) ++histogram[static_cast<std::size_t>(s - 1)];
  histograms_.push_back(std::move(histogram));
}

ClusterStatistics ClusterAccumulator::result() const {
  ClusterStatistics out = stats_;
  const auto L = static_cast<std::size_t>(out.largest_size());
  out.size_histogram.assign(histograms_.size() * L, 0);
  for (std::size_t f = 0; f < histograms_.size(); ++f)
    std::copy(histograms_[f].begin(), histograms_[f].end(), out.size_histogram.begin() + static_cast<std::ptrdiff_t>(f * L));
  return out;
}

}  // namespace granmovie::analysis
