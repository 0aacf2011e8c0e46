// Homogeneous cooling against Haff's law, counted in collisions:
// T = T0 exp(-(1 - r^2) C / 2), C = 2 collisions / N (collisions per particle).
// In 2D with molecular chaos, a collision dissipates (1 - r^2) T on average.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "granmovie/sim/simulation.hpp"
#include "scenes.hpp"

using namespace granmovie;

namespace {

// Largest relative departure from Haff's law over the samples with C <= c_max.
double haff_departure(double restitution, double c_max, std::uint64_t seed, double* reached = nullptr) {
  sim::Scene scene = test::monodisperse(2000, 0.2, restitution, seed);
  scene.series_interval = 0.002;
  scene.duration = 1e9;
  sim::Simulation simulation(scene);
  const double t0 = simulation.kinetic_energy() / 2000.0;
  double worst = 0, c = 0;
  double t = 0;
  while (c < c_max) {
    t += 0.05;
    simulation.run_until(t);
    c = 2.0 * static_cast<double>(simulation.stats().collisions) / 2000.0;
  }
  const auto& s = simulation.series();
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    const double ck = 2.0 * static_cast<double>(s.collisions[k]) / 2000.0;
    if (ck > c_max) break;
    const double haff = t0 * std::exp(-(1 - restitution * restitution) * ck / 2);
    worst = std::max(worst, std::abs(s.temperature[k] / haff - 1));
  }
  if (reached) *reached = c;
  return worst;
}

}  // namespace

TEST(Cooling, HaffLawAtR099UpTo200CollisionsPerParticle) {
  const double worst = haff_departure(0.99, 200, 21);
  RecordProperty("max_relative_departure", std::to_string(worst));
  EXPECT_LT(worst, 0.02);
}

TEST(Cooling, ReportDepartureAtStrongDissipation) {
  // At r = 0.9 this box is larger than the shear-instability length: vortices
  // and clusters grow and a correct code leaves the law after some tens of
  // collisions per particle. Reported, not asserted against the law.
  for (double c_max : {10.0, 30.0, 60.0}) {
    const double worst = haff_departure(0.9, c_max, 22);
    std::cout << "[ report ] r = 0.9: max |T/T_Haff - 1| for C <= " << c_max << ": " << worst << '\n';
    RecordProperty("r0.9_C" + std::to_string(static_cast<int>(c_max)), std::to_string(worst));
    // Only a sanity bound: early on the gas is still homogeneous.
    if (c_max <= 10.0) {
      EXPECT_LT(worst, 0.05);
    }
  }
}
