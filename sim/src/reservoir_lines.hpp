#pragma once
// ReservoirLines: the heat-reservoir lines of a scene, the band each particle
// is in, and the reservoir rule (Eqs. 2-4) applied at a crossing and near a
// line after a collision.
//
// Lines are tracked like cells: each particle knows its band (the gap
// between two consecutive lines, wrapping), so a particle sitting on a line is
// never ambiguous and a crossing is the exit from a band. A gap longer than
// half the box is split by a passive line, so that a band's two ends can
// always be told apart under periodic wrapping (a particle's height relative
// to its band's centre is then unambiguous). Without reservoirs there are no
// lines, no bands and no line events at all.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "granmovie/sim/random.hpp"
#include "granmovie/sim/scene.hpp"
#include "periodic_box.hpp"
#include "granmovie/sim/prefetch.hpp"

namespace granmovie::sim {

class ReservoirLines {
 public:
  ReservoirLines() = default;
  // Lines of the scene's reservoirs; the particles at heights z (m) placed in their bands.
  ReservoirLines(const Scene& scene, const std::vector<double>& z);

  bool empty() const { return lines_.empty(); }
  std::int32_t band(std::size_t particle) const { return band_[particle]; }
  void prefetch(std::size_t particle) const {
    if (!band_.empty()) prefetch_line(&band_[particle]);
  }

  // Time (s) until a particle at height z moving at vz != 0 leaves its band.
  // Inline: every prediction of a crossing asks it.
  double time_to_exit(std::size_t particle, double z, double vz) const {
    // Height relative to the centre of the band, unambiguous under wrapping
    // because no band is longer than half the box.
    const Band& b = band_shape_[static_cast<std::size_t>(band_[particle])];
    const double rel = PeriodicBox::minimum_image(z - b.centre, height_);
    return vz > 0 ? (b.half - rel) / vz : (rel + b.half) / -vz;
  }

  // Where a particle at height z is in its band: its height relative to the
  // band's centre and the band's half height (m); it leaves the band when
  // the first reaches +-half (under gravity, first_exit of parabolic_flight.hpp).
  struct Place {
    double height, half;
  };
  Place place(std::size_t particle, double z) const {
    const Band& b = band_shape_[static_cast<std::size_t>(band_[particle])];
    return {PeriodicBox::minimum_image(z - b.centre, height_), b.half};
  }

  // Particle i leaves its band through its upper (up) or lower line, with
  // velocity v. A passive line changes only its band and returns nothing; a
  // reservoir line applies Eq. (2) and returns the new velocity (the particle
  // is in the band beyond when that velocity carries it through).
  std::optional<Eigen::Vector2d> cross(std::size_t particle, bool up, const Eigen::Vector2d& v, double mass, Rng& rng);

  // Eq. (2) after a collision, for a particle at height z closer than a
  // reservoir's collision band to its line (the nearest such line wins).
  std::optional<Eigen::Vector2d> kick_near_line(double z, const Eigen::Vector2d& v, double mass, Rng& rng) const;

  // For checkpoints.
  const std::vector<std::int32_t>& bands() const { return band_; }
  void restore_bands(std::vector<std::int32_t> bands) { band_ = std::move(bands); }
  // Particle order[k] is particle k from now on.
  void renumber(const std::vector<std::int32_t>& order) {
    if (band_.empty()) return;
    std::vector<std::int32_t> bands(band_.size());
    for (std::size_t k = 0; k < order.size(); ++k) bands[k] = band_[static_cast<std::size_t>(order[k])];
    band_ = std::move(bands);
  }

 private:
  struct Line {
    double z;       // m
    int reservoir;  // index into the scene's reservoirs; -1 for a passive line
  };
  std::int32_t band_of(double z) const;
  // Eqs. (2)-(4) of reservoir j: the one place the rule is applied.
  Eigen::Vector2d kick(std::size_t reservoir, const Eigen::Vector2d& v, double mass, Rng& rng) const;

  std::vector<ReservoirSpec> reservoirs_;
  std::vector<double> collision_band_;  // m, per reservoir
  double height_ = 0;                   // m
  std::vector<Line> lines_;             // sorted by z
  struct Band {
    double centre, half;  // m: the middle of band b (lines b and b + 1) and half its height
  };
  std::vector<Band> band_shape_;        // per band
  std::vector<std::int32_t> band_;      // per particle: band b lies between lines b and b + 1 (wrapping)
};

}  // namespace granmovie::sim
