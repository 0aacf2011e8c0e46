#include "profile_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "granmovie/sim/error.hpp"

namespace granmovie::sim {
namespace {

// Mean of block values and its standard error, sqrt(var / n) with var over n - 1.
double mean_and_error(const std::vector<double>& values, double& error) {
  const auto n = static_cast<double>(values.size());
  if (values.empty()) {
    error = std::numeric_limits<double>::quiet_NaN();
    return std::numeric_limits<double>::quiet_NaN();
  }
  double mean = 0;
  for (double v : values) mean += v;
  mean /= n;
  if (values.size() < 2) {
    error = std::numeric_limits<double>::quiet_NaN();
    return mean;
  }
  double var = 0;
  for (double v : values) var += (v - mean) * (v - mean);
  var /= (n - 1);
  error = std::sqrt(var / n);
  return mean;
}

}  // namespace

ProfileAccumulator::ProfileAccumulator(const ProfileSpec& spec, int species, double duration, double height)
    : species_(species), bins_(spec.bins), bins_per_metre_(spec.bins / height) {
  expected_samples_ = static_cast<std::int64_t>(std::floor(duration / spec.interval + 1e-9)) + 1;
  blocks_ = static_cast<int>(std::min<std::int64_t>(spec.blocks, expected_samples_));
  const std::size_t size = static_cast<std::size_t>(blocks_) * static_cast<std::size_t>(species_) * static_cast<std::size_t>(bins_);
  count_.assign(size, 0.0);
  energy_.assign(size, 0.0);
  block_samples_.assign(static_cast<std::size_t>(blocks_), 0);
  update_block();
}

void ProfileAccumulator::update_block() {
  block_ = static_cast<int>(std::min<std::int64_t>(blocks_ - 1, samples_ * blocks_ / expected_samples_));
}

void ProfileAccumulator::finish_sample() {
  ++block_samples_[static_cast<std::size_t>(block_)];
  ++samples_;
  update_block();
}

void ProfileAccumulator::restore(State state) {
  if (state.count.size() != count_.size() || state.energy.size() != energy_.size() ||
      state.block_samples.size() != block_samples_.size())
    throw SimulationError("ProfileAccumulator: the stored sums do not fit the scene's profiles");
  samples_ = state.samples;
  count_ = std::move(state.count);
  energy_ = std::move(state.energy);
  block_samples_ = std::move(state.block_samples);
  if (!state.rotational.empty() && state.rotational.size() != count_.size())
    throw SimulationError("ProfileAccumulator: the stored rotational sums do not fit the scene's profiles");
  rotational_ = std::move(state.rotational);
  update_block();
}

Profiles ProfileAccumulator::result(const std::vector<std::int64_t>& counts, double height) const {
  Profiles out;
  if (!active()) return out;
  const int S = species_, B = bins_;
  out.species = S;
  out.bins = B;
  out.samples = samples_;
  out.blocks = blocks_;
  for (int b = 0; b < B; ++b) out.z.push_back((b + 0.5) * height / B);
  out.density_blocks.assign(static_cast<std::size_t>(blocks_) * static_cast<std::size_t>(S) * static_cast<std::size_t>(B),
                            std::numeric_limits<double>::quiet_NaN());
  for (int k = 0; k < S; ++k) {
    const double nk = static_cast<double>(counts[static_cast<std::size_t>(k)]);
    for (int b = 0; b < B; ++b) {
      std::vector<double> density, temperature, rotational;
      double count = 0, energy_sum = 0, rotational_sum = 0;
      std::int64_t samples = 0;
      for (int blk = 0; blk < blocks_; ++blk) {
        const auto m = block_samples_[static_cast<std::size_t>(blk)];
        if (m == 0) continue;
        const std::size_t at = index(blk, k, b);
        density.push_back(count_[at] / (static_cast<double>(m) * nk) * B);
        out.density_blocks[at] = density.back();
        if (count_[at] > 0) temperature.push_back(energy_[at] / count_[at]);
        if (count_[at] > 0 && !rotational_.empty()) rotational.push_back(rotational_[at] / count_[at]);
        count += count_[at];
        energy_sum += energy_[at];
        if (!rotational_.empty()) rotational_sum += rotational_[at];
        samples += m;
      }
      double err = 0;
      mean_and_error(density, err);
      out.density.push_back(samples > 0 && nk > 0 ? count / (static_cast<double>(samples) * nk) * B
                                                  : std::numeric_limits<double>::quiet_NaN());
      out.density_error.push_back(err);
      mean_and_error(temperature, err);
      out.temperature.push_back(count > 0 ? energy_sum / count : std::numeric_limits<double>::quiet_NaN());
      out.temperature_error.push_back(err);
      if (!rotational_.empty()) {
        mean_and_error(rotational, err);
        out.rotational_temperature.push_back(count > 0 ? rotational_sum / count : std::numeric_limits<double>::quiet_NaN());
        out.rotational_temperature_error.push_back(err);
      }
    }
  }
  return out;
}

}  // namespace granmovie::sim
