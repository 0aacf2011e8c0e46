// [[species]] radius_distribution and radius_spread: a species whose disks'
// radii are drawn (sim/radius_distribution.hpp), and what the box must then
// hold — its largest possible disk.
#include <string>

#include "granmovie/sim/radius_distribution.hpp"
#include "scene_tables.hpp"

namespace granmovie::scene {

using sim::RadiusDistribution;

void read_radius_distribution(TableReader& r, sim::SpeciesSpec& s, bool state_given) {
  const std::string names = "\"fixed\", \"uniform\", \"gaussian\" or \"lognormal\"";
  if (auto name = r.string("radius_distribution", names)) {
    if (*name == "fixed") s.radius_distribution = RadiusDistribution::Fixed;
    else if (*name == "uniform") s.radius_distribution = RadiusDistribution::Uniform;
    else if (*name == "gaussian") s.radius_distribution = RadiusDistribution::Gaussian;
    else if (*name == "lognormal") s.radius_distribution = RadiusDistribution::Lognormal;
    else r.fail_at(r.node("radius_distribution"), "radius_distribution", "expected " + names + ", got \"" + *name + "\"");
  }
  const bool drawn = s.radius_distribution != RadiusDistribution::Fixed;
  const std::string spread = "a relative spread sigma_a / <a> in [0, 0.5]";
  if (drawn) r.require("radius_spread", spread + " (with radius_distribution, radius is the mean)");
  const auto given = r.number("radius_spread", spread, [](double v) { return v >= 0 && v <= 0.5; });
  // A spread of fixed radii is a contradiction, refused rather than ignored:
  // it would silently run another scene than the one meant.
  if (given && !drawn)
    r.fail_at(r.node("radius_spread"), "radius_spread",
              "expected no spread for fixed radii (radius_distribution = \"fixed\", the default): set radius_distribution "
              "to \"uniform\", \"gaussian\" or \"lognormal\", or remove radius_spread");
  s.radius_spread = given.value_or(0.0);
  if (drawn && state_given)
    r.fail_at(r.node("radius_distribution"), "radius_distribution",
              "[initial] state gives every disk with its species' radius: expected radius_distribution = \"fixed\"");
}

// The largest disk a spread can draw must fit the box as a fixed radius must
// (check_fit: every side at least 4 x the largest radius), and the masses of
// its smallest and largest disks must be representable as a species' mass
// must be (check_representable: [1e-100, 1e100] mass units); said at the
// spread that makes them so.
void check_size_spread_fit(TableReader& top, const sim::Scene& scene) {
  const double need_side = std::min(scene.width, scene.height) / 4;
  const toml::array* species = top.node("species")->as_array();
  for (std::size_t k = 0; k < scene.species.size(); ++k) {
    const auto& sp = scene.species[k];
    if (!sp.has_spread()) continue;
    const sim::RadiusLaw law = sim::radius_law(sp);
    TableReader r(*species->get(k)->as_table(), "species[" + std::to_string(k) + "]", top.source());
    const double m = scene.species_mass(k);
    if (m >= 1e-100 && m <= 1e100)  // else check_representable says it of the mean
      for (const double a : {law.lo, law.hi}) {
        const double disk = scene.disk_mass(k, a);
        if (!(disk >= 1e-100 && disk <= 1e100))
          r.fail_at(r.node("radius_spread"), "radius_spread",
                    "a disk of radius " + format_number(a) + " m, which this spread can draw, has mass " +
                        format_number(disk) + ", outside [1e-100, 1e100] mass units: choose units in which masses are closer to 1");
      }
    const double largest = law.hi;
    if (largest <= need_side || sp.radius > need_side) continue;  // fits, or check_fit says it of the mean
    r.fail_at(r.node("radius_spread"), "radius_spread",
              "the largest disk this spread can draw has radius " + format_number(largest) +
                  " m, and the box's sides must be at least 4 x the largest radius (" + format_number(4 * largest) +
                  " m; the box is " + format_number(scene.width) + " x " + format_number(scene.height) +
                  " m): expected a smaller spread, a smaller radius or a larger box");
  }
}

}  // namespace granmovie::scene
