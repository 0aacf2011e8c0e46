#pragma once
// The laws a species' radii are drawn from ([[species]] radius_distribution),
// each set by the species' mean radius <a> (`radius`) and relative spread
// s = sigma_a / <a> (`radius_spread`, in [0, 0.5]), each bounded so that the
// largest disk — what the box and the cell grid must hold — is known before
// anything is drawn:
//   uniform    on [<a> (1 - sqrt(3) s), <a> (1 + sqrt(3) s)]: mean and sigma exact.
//   gaussian   N(<a>, (s <a>)^2) cut at +-3 sigma and never below 0.05 <a>: up to
//              s = 0.95 / 3 the cut is symmetric (mean exact, sigma 0.9866 of
//              s <a>); above, the floor lifts the mean (closed forms below).
//   lognormal  exp(mu + sigma_ln Z), sigma_ln^2 = ln(1 + s^2), mu = ln <a> - sigma_ln^2 / 2
//              (the parent's mean <a> and relative sigma s), Z cut at +-3.
// Each cut law's mean and mean square are in closed form (truncated normal
// and log-normal moments; docs/model.md).

#include <cstdint>
#include <vector>

#include "granmovie/sim/random.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::sim {

struct RadiusLaw {
  RadiusDistribution kind = RadiusDistribution::Fixed;
  double mean_radius = 0;   // m, <a> of the parent law (the species' radius)
  double spread = 0;        // sigma_a / <a> of the parent law
  double lo = 0, hi = 0;    // m, every drawn radius in [lo, hi]

  // Of the radii as drawn (the cut law), m and m^2.
  double mean() const;
  double mean_square() const;
  // One radius (m) from rng; the species' radius itself without a spread
  // (nothing drawn).
  double draw(Rng& rng) const;
};

RadiusLaw radius_law(const SpeciesSpec& species);

// The stream the radii are drawn from: the scene's seed, apart from the
// placement's and the velocities' stream (a scene without a spread draws
// nothing from it, so its run is what it was before spreads existed).
inline constexpr std::uint64_t radius_stream = 0x6a09e667f3bcc908ULL;

// One radius per disk (m), in the order of `species` (a species index per
// disk): drawn for the species with a spread, species by species in that
// order, from Rng(seed ^ radius_stream).
std::vector<double> draw_radii(const Scene& scene, const std::vector<std::int32_t>& species);

// The disks' drawn area over the box's.
double drawn_area_fraction(const Scene& scene, const std::vector<double>& radius);

}  // namespace granmovie::sim
