#include "granmovie/analysis/velocities.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "granmovie/analysis/error.hpp"

namespace granmovie::analysis {
namespace {

constexpr std::size_t bin_count = 121;
constexpr double half_range = 6;  // standard deviations

// Mean, variance and kurtosis from the sums of v^0 .. v^4.
struct Moments {
  double mean = 0, variance = 0, kurtosis = 0;
};
Moments moments(const double sum[5]) {
  const double n = sum[0], m1 = sum[1] / n, m2 = sum[2] / n, m3 = sum[3] / n, m4 = sum[4] / n;
  Moments out;
  out.mean = m1;
  out.variance = m2 - m1 * m1;
  const double central4 = m4 - 4 * m1 * m3 + 6 * m1 * m1 * m2 - 3 * m1 * m1 * m1 * m1;
  out.kurtosis = out.variance > 0 ? central4 / (out.variance * out.variance) : 0.0;
  return out;
}

}  // namespace

void VelocityAccumulator::add(const Frame& f) {
  const std::size_t S = f.species_radius.size();
  if (f.velocity.size() != f.size())
    throw AnalysisError("analysis: velocity distributions need the disks' velocities; the frame at t = " +
                        std::to_string(f.time) + " s has none");
  if (f.species_mass.size() != S) throw AnalysisError("analysis: velocity distributions need the species' masses");
  std::vector<Species> frame(S);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double v = f.velocity[i][0];
    double* s = frame[static_cast<std::size_t>(f.species[i])].sum;
    s[0] += 1, s[1] += v, s[2] += v * v, s[3] += v * v * v, s[4] += v * v * v * v;
  }
  if (!started_) {
    species_.assign(S, {});
    for (std::size_t a = 0; a < S; ++a) {
      species_[a].mass = f.species_mass[a];
      if (frame[a].sum[0] == 0) continue;
      const Moments m = moments(frame[a].sum);
      const double sd = std::sqrt(std::max(m.variance, 0.0));
      species_[a].width = 2 * half_range * sd / bin_count;
      species_[a].low = m.mean - half_range * sd;
      species_[a].counts.assign(bin_count, 0);
    }
    started_ = true;
  } else if (S != species_.size()) {
    throw AnalysisError("analysis: velocity distributions over frames of different species");
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    Species& s = species_[static_cast<std::size_t>(f.species[i])];
    if (!(s.width > 0)) continue;
    const double at = (f.velocity[i][0] - s.low) / s.width;
    if (at >= 0 && at < static_cast<double>(bin_count)) ++s.counts[static_cast<std::size_t>(at)];
  }
  for (std::size_t a = 0; a < S; ++a) {
    for (int k = 0; k < 5; ++k) species_[a].sum[k] += frame[a].sum[k];
    if (frame[a].sum[0] > 0) species_[a].frame_kurtosis.push_back(moments(frame[a].sum).kurtosis);
  }
}

VelocityDistributions VelocityAccumulator::result() const {
  if (!started_) throw AnalysisError("analysis: velocity distributions of no frame");
  VelocityDistributions out;
  out.species = species_.size();
  out.bins = bin_count;
  for (const Species& s : species_) {
    const bool any = s.sum[0] > 0 && s.width > 0;
    const Moments m = any ? moments(s.sum) : Moments{};
    out.mean.push_back(m.mean);
    out.temperature.push_back(s.mass * m.variance);
    out.kurtosis.push_back(m.kurtosis);
    double mean_k = 0, var_k = 0;
    const auto frames = static_cast<double>(s.frame_kurtosis.size());
    for (const double k : s.frame_kurtosis) mean_k += k / frames;
    for (const double k : s.frame_kurtosis) var_k += (k - mean_k) * (k - mean_k) / std::max(frames - 1, 1.0);
    out.kurtosis_error.push_back(frames > 1 ? std::sqrt(var_k / frames) : 0.0);
    const auto total = static_cast<std::int64_t>(s.sum[0]);
    std::int64_t inside = 0;
    const double sd = std::sqrt(std::max(m.variance, 0.0));
    for (std::size_t k = 0; k < bin_count; ++k) {
      const double left = s.low + static_cast<double>(k) * s.width, right = left + s.width;
      const std::int64_t c = any ? s.counts[k] : 0;
      inside += c;
      out.v.push_back(left + 0.5 * s.width);
      out.density.push_back(any ? static_cast<double>(c) / (static_cast<double>(total) * s.width) : 0.0);
      // The Gaussian's mass in the bin over its width.
      const auto cdf = [&](double v) { return 0.5 * std::erfc(-(v - m.mean) / (sd * std::numbers::sqrt2)); };
      out.maxwellian.push_back(any && sd > 0 ? (cdf(right) - cdf(left)) / s.width : 0.0);
    }
    out.samples.push_back(total);
    out.outside.push_back(total - inside);
  }
  return out;
}

}  // namespace granmovie::analysis
