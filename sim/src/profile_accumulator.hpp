#pragma once
// ProfileAccumulator: the density and temperature profiles of each species
// over horizontal bins, summed sample by sample in blocks of consecutive
// samples, so that the standard errors come from block averaging (the blocks
// are stored too, so a reader can re-block and check them against the
// correlation time).

#include <cstdint>
#include <vector>

#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

class ProfileAccumulator {
 public:
  ProfileAccumulator() = default;  // inactive: the scene has no [profiles]
  // The samples expected over the recording (duration, s) fix the blocks.
  ProfileAccumulator(const ProfileSpec& spec, int species, double duration, double height);

  bool active() const { return bins_ > 0; }
  // One sample: add() for every particle (z in [0, height), m), then finish_sample().
  void add(std::int32_t species, double z, double kinetic_energy) {
    const int bin = std::min(bins_ - 1, static_cast<int>(z * bins_per_metre_));
    const std::size_t at = index(block_, species, bin);
    count_[at] += 1.0;
    energy_[at] += kinetic_energy;
  }
  // Rough disks: I w^2 of a particle at z (after its add()), for the
  // rotational temperature profile; the first call makes room for it.
  void add_rotation(std::int32_t species, double z, double i_omega2) {
    if (rotational_.empty()) rotational_.assign(count_.size(), 0.0);
    const int bin = std::min(bins_ - 1, static_cast<int>(z * bins_per_metre_));
    rotational_[index(block_, species, bin)] += i_omega2;
  }
  void finish_sample();
  std::int64_t samples() const { return samples_; }

  // Density <n_k(bin)> / N_k * bins and temperature <m v^2 / 2> with their
  // block errors; counts: the particles of each species.
  Profiles result(const std::vector<std::int64_t>& counts, double height) const;

  // For checkpoints: the sums as they are.
  struct State {
    std::int64_t samples = 0;
    std::vector<double> count, energy;
    std::vector<std::int64_t> block_samples;
    std::vector<double> rotational;  // rough disks only (else empty)
  };
  State state() const { return {samples_, count_, energy_, block_samples_, rotational_}; }
  void restore(State state);

 private:
  std::size_t index(int block, int k, int bin) const {
    return (static_cast<std::size_t>(block) * static_cast<std::size_t>(species_) + static_cast<std::size_t>(k)) *
               static_cast<std::size_t>(bins_) +
           static_cast<std::size_t>(bin);
  }
  void update_block();

  int species_ = 0, bins_ = 0, blocks_ = 0;
  double bins_per_metre_ = 0;
  std::int64_t expected_samples_ = 0, samples_ = 0;
  int block_ = 0;  // of the sample being taken
  std::vector<double> count_, energy_;       // [block][species][bin]
  std::vector<double> rotational_;           // [block][species][bin], sum of I w^2; rough disks only
  std::vector<std::int64_t> block_samples_;  // [block]
};

}  // namespace granmovie::sim
