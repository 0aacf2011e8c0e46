#include "granmovie/analysis/rdf.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "granmovie/analysis/error.hpp"
#include "pair_scan.hpp"

namespace granmovie::analysis {
namespace {

std::vector<long long> disks_per_species(const Frame& f) {
  std::vector<long long> n(f.species_radius.size(), 0);
  for (const auto s : f.species) {
    if (s < 0 || static_cast<std::size_t>(s) >= n.size())
      throw AnalysisError("analysis: a disk of species " + std::to_string(s) + " in a frame of " +
                          std::to_string(n.size()) + " species");
    ++n[static_cast<std::size_t>(s)];
  }
  return n;
}

// integral from r0 to r1 of 2 pi r gamma(r) dr, gamma the set covariance
// above (rdf.hpp).
double shell_weight(const BoxGeometry& box, double r0, double r1) {
  const double wx = box.periodic_x ? 0 : 1, wz = box.periodic_z ? 0 : 1;
  const double c1 = 2 / std::numbers::pi * (wx * box.height + wz * box.width), c2 = wx * wz / std::numbers::pi;
  const auto p = [&](int k) { return std::pow(r1, k) - std::pow(r0, k); };
  return std::numbers::pi * box.area() * p(2) - 2 * std::numbers::pi / 3 * c1 * p(3) + std::numbers::pi / 2 * c2 * p(4);
}

}  // namespace

void RdfAccumulator::add(const Frame& f) {
  const BoxGeometry box = BoxGeometry::of(f);
  const std::size_t S = f.species_radius.size();
  if (sums_.frames == 0) {
    if (S == 0) throw AnalysisError("analysis: a frame without species");
    counts_ = disks_per_species(f);
    box_ = f.box;
    double largest = 0, smallest = f.species_radius[0];
    for (const double a : f.species_radius) largest = std::max(largest, a), smallest = std::min(smallest, a);
    double r_max = options_.r_max;
    if (r_max == 0) r_max = std::min(10 * largest, 0.999 * box.reach_limit());
    if (!(r_max > 0 && r_max < box.reach_limit()))
      throw AnalysisError("analysis: g(r) out to " + std::to_string(r_max) + " m: it must be positive and below " +
                          std::to_string(box.reach_limit()) + " m (half of each periodic side of the box)");
    const double width = options_.bin_width > 0 ? options_.bin_width : smallest / 10;
    if (!(width > 0 && std::isfinite(width))) throw AnalysisError("analysis: g(r)'s bin width must be a positive distance");
    const auto bins = static_cast<std::size_t>(std::ceil(r_max / width - 1e-9));
    if (bins > 1'000'000) throw AnalysisError("analysis: g(r) with " + std::to_string(bins) + " bins: at most 10^6");
    sums_.species = S;
    for (std::size_t k = 0; k <= bins; ++k) sums_.r_edges.push_back(static_cast<double>(k) * width);
    sums_.r_edges.back() = std::min(sums_.r_edges.back(), r_max);  // the last bin ends at r_max
    for (std::size_t k = 0; k < bins; ++k) sums_.r.push_back(0.5 * (sums_.r_edges[k] + sums_.r_edges[k + 1]));
    sums_.pairs.assign(S * S * bins, 0);
    expected_.assign(S * S * bins, 0.0);
  } else if (S != sums_.species || disks_per_species(f) != counts_ || f.box != box_) {
    throw AnalysisError("analysis: g(r) over frames of different disks or boxes (frame at t = " +
                        std::to_string(f.time) + " s)");
  }
  const std::size_t R = sums_.bins();
  const double r_max = sums_.r_edges.back(), inverse_width = 1 / (sums_.r_edges[1] - sums_.r_edges[0]);
  detail::PairScan scan(f, box, r_max);
  if (!scan.left_out().empty())
    throw AnalysisError("analysis: disk " + std::to_string(scan.left_out().front()) + " of the frame at t = " +
                        std::to_string(f.time) + " s has no finite position");
  std::int64_t* pairs = sums_.pairs.data();
  const std::int32_t* species = f.species.data();
  scan.for_each_pair([&](std::uint32_t i, std::uint32_t j, double dx, double dz) {
    const auto k = std::min(static_cast<std::size_t>(std::sqrt(dx * dx + dz * dz) * inverse_width), R - 1);
    const auto a = static_cast<std::size_t>(species[i]), b = static_cast<std::size_t>(species[j]);
    ++pairs[(a * S + b) * R + k];
    ++pairs[(b * S + a) * R + k];  // ordered pairs: both ways (twice into (a, a))
  });
  for (std::size_t a = 0; a < S; ++a)
    for (std::size_t b = 0; b < S; ++b) {
      const double partners = static_cast<double>(counts_[a]) * static_cast<double>(counts_[b] - (a == b ? 1 : 0));
      for (std::size_t k = 0; k < R; ++k)
        expected_[(a * S + b) * R + k] +=
            partners / (box.area() * box.area()) * shell_weight(box, sums_.r_edges[k], sums_.r_edges[k + 1]);
    }
  ++sums_.frames;
}

Rdf RdfAccumulator::result() const {
  if (sums_.frames == 0) throw AnalysisError("analysis: g(r) of no frame");
  Rdf out = sums_;
  out.g.resize(out.pairs.size());
  for (std::size_t k = 0; k < out.g.size(); ++k)
    out.g[k] = expected_[k] > 0 ? static_cast<double>(out.pairs[k]) / expected_[k] : 0.0;
  return out;
}

Rdf radial_distribution(const std::vector<Frame>& frames, RdfOptions options) {
  RdfAccumulator accumulator(options);
  for (const Frame& f : frames) accumulator.add(f);
  return accumulator.result();
}

}  // namespace granmovie::analysis
