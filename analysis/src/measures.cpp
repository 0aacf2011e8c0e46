#include "granmovie/analysis/measures.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "granmovie/analysis/error.hpp"

namespace granmovie::analysis {
namespace {

double mean_of(const std::vector<double>& x) {
  double sum = 0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

// Without Bessel's correction, as numpy's std and var.
double variance_of(const std::vector<double>& x) {
  const double m = mean_of(x);
  double sum = 0;
  for (const double v : x) sum += (v - m) * (v - m);
  return sum / static_cast<double>(x.size());
}

}  // namespace

double segregation_strength(const std::vector<double>& small, const std::vector<double>& large) {
  if (small.empty() || small.size() != large.size())
    throw AnalysisError("analysis: segregation from density profiles of " + std::to_string(small.size()) + " and " +
                        std::to_string(large.size()) + " bins (expected two of one length, not 0)");
  std::vector<double> ratio(small.size());
  for (std::size_t k = 0; k < small.size(); ++k) ratio[k] = large[k] / std::max(small[k], 1e-12);
  return std::sqrt(variance_of(ratio)) / mean_of(ratio);
}

SpeciesPair small_and_large(const std::vector<double>& radius) {
  SpeciesPair p;
  for (std::size_t k = 0; k < radius.size(); ++k) {
    if (radius[k] < radius[p.small]) p.small = k;
    if (radius[k] >= radius[p.large]) p.large = k;
  }
  return p;
}

double cell_clustering(const Frame& f, std::size_t cells) {
  if (cells == 0) throw AnalysisError("analysis: clustering over a grid of 0 cells");
  const double width = f.box[0], height = f.box[1];
  if (!(width > 0 && height > 0)) throw AnalysisError("analysis: clustering in a box without area");
  std::vector<double> nu(cells * cells, 0.0);
  const auto last = static_cast<long long>(cells) - 1;
  for (std::size_t i = 0; i < f.size(); ++i) {
    // As claims.py: the index truncated toward zero, the last cell taking
    // the far edge.
    const long long ix = std::min(static_cast<long long>(f.position[i][0] / width * static_cast<double>(cells)), last);
    const long long iz = std::min(static_cast<long long>(f.position[i][1] / height * static_cast<double>(cells)), last);
    if (ix < 0 || iz < 0) throw AnalysisError("analysis: a disk outside the box (clustering)");
    const double a = f.radius(i);
    nu[static_cast<std::size_t>(iz) * cells + static_cast<std::size_t>(ix)] += std::numbers::pi * a * a;
  }
  const double cell_area = width * height / static_cast<double>(cells * cells);
  for (double& v : nu) v /= cell_area;
  const double m = mean_of(nu);
  return variance_of(nu) / (m * m);
}

Clustering ClusteringAccumulator::result() const {
  if (per_frame_.empty()) throw AnalysisError("analysis: clustering of no frame");
  Clustering c;
  c.per_frame = per_frame_;
  c.value = mean_of(per_frame_);
  c.error = std::sqrt(variance_of(per_frame_) / static_cast<double>(per_frame_.size()));
  return c;
}

}  // namespace granmovie::analysis
