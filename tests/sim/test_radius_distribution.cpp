// Radius distributions ([[species]] radius_distribution, radius_spread): the
// drawn radii against their laws (bounds, moments from an independent
// quadrature of the parent density, Kolmogorov-Smirnov against the cut law's
// CDF), masses that follow the radii, simulations of spread disks that keep
// them apart and go on to the bit from a checkpoint, scenes without a spread
// run to the bit as the build before spreads did, and every refusal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/initial_state.hpp"
#include "granmovie/sim/radius_distribution.hpp"
#include "granmovie/sim/simulation.hpp"

using namespace granmovie;
using sim::RadiusDistribution;

namespace {

const char* name_of(RadiusDistribution d) {
  switch (d) {
    case RadiusDistribution::Fixed: return "fixed";
    case RadiusDistribution::Uniform: return "uniform";
    case RadiusDistribution::Gaussian: return "gaussian";
    case RadiusDistribution::Lognormal: return "lognormal";
  }
  return "?";
}

double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi); }
double big_phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// The cut law as the documentation states it, written here on its own: the
// parent density (unnormalised) and its interval.
struct Reference {
  double lo, hi;
  std::function<double(double)> density;  // of the parent law, on [lo, hi]
  std::function<double(double)> cdf;      // of the cut law
};

Reference reference(RadiusDistribution d, double a, double s) {
  Reference r;
  if (d == RadiusDistribution::Uniform) {
    r.lo = a - std::sqrt(3.0) * s * a;
    r.hi = a + std::sqrt(3.0) * s * a;
    r.density = [](double) { return 1.0; };
    r.cdf = [r](double x) { return std::clamp((x - r.lo) / (r.hi - r.lo), 0.0, 1.0); };
  } else if (d == RadiusDistribution::Gaussian) {
    const double sigma = s * a;
    r.lo = std::max(a - 3 * sigma, 0.05 * a);
    r.hi = a + 3 * sigma;
    r.density = [a, sigma](double x) { return phi((x - a) / sigma); };
    const double lo = r.lo, hi = r.hi;
    r.cdf = [=](double x) {
      const double z = std::clamp(x, lo, hi);
      return (big_phi((z - a) / sigma) - big_phi((lo - a) / sigma)) / (big_phi((hi - a) / sigma) - big_phi((lo - a) / sigma));
    };
  } else {
    // ln a ~ N(mu, w^2) with E[a] = <a>, sd[a] / E[a] = s: w^2 = ln(1 + s^2), mu = ln <a> - w^2 / 2.
    const double w = std::sqrt(std::log(1 + s * s)), mu = std::log(a) - w * w / 2;
    r.lo = std::exp(mu - 3 * w);
    r.hi = std::exp(mu + 3 * w);
    r.density = [=](double x) { return phi((std::log(x) - mu) / w) / x; };
    r.cdf = [=](double x) {
      const double z = std::clamp((std::log(x) - mu) / w, -3.0, 3.0);
      return (big_phi(z) - big_phi(-3.0)) / (big_phi(3.0) - big_phi(-3.0));
    };
  }
  return r;
}

// Integral of f x^k times the density over [lo, hi] by composite Simpson.
double moment(const Reference& r, int k) {
  const int n = 20000;
  const double h = (r.hi - r.lo) / n;
  double norm = 0, sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = r.lo + i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    norm += w * r.density(x);
    sum += w * r.density(x) * std::pow(x, k);
  }
  return sum / norm;
}

sim::Scene one_species(RadiusDistribution d, double spread, std::int64_t count, std::uint64_t seed = 11) {
  sim::Scene s;
  s.width = s.height = 1.0;
  sim::SpeciesSpec sp;
  sp.name = "grains";
  sp.radius = 1e-3;
  sp.count = count;
  sp.radius_distribution = d;
  sp.radius_spread = spread;
  s.species.push_back(sp);
  s.seed = seed;
  return s;
}

const RadiusDistribution laws[] = {RadiusDistribution::Uniform, RadiusDistribution::Gaussian, RadiusDistribution::Lognormal};
const double spreads[] = {0.1, 0.3, 0.5};

}  // namespace

TEST(RadiusLaws, DrawnRadiiStayWithinTheCuts) {
  for (const auto d : laws)
    for (const double s : spreads) {
      const sim::Scene scene = one_species(d, s, 100000);
      const Reference ref = reference(d, 1e-3, s);
      const sim::RadiusLaw law = sim::radius_law(scene.species[0]);
      EXPECT_NEAR(law.lo, ref.lo, 1e-15) << name_of(d) << " " << s;
      EXPECT_NEAR(law.hi, ref.hi, 1e-15) << name_of(d) << " " << s;
      const auto radii = sim::draw_radii(scene, sim::species_list(scene));
      const auto [lo, hi] = std::minmax_element(radii.begin(), radii.end());
      EXPECT_GE(*lo, ref.lo) << name_of(d) << " " << s;
      EXPECT_LE(*hi, ref.hi) << name_of(d) << " " << s;
      EXPECT_NEAR(scene.largest_disk_radius(), ref.hi, 1e-15);
      EXPECT_NEAR(scene.smallest_disk_radius(), ref.lo, 1e-15);
    }
}

// The closed forms (truncated normal and log-normal moments) against a
// quadrature of the density as documented.
TEST(RadiusLaws, ClosedFormMomentsMatchQuadrature) {
  for (const auto d : laws)
    for (const double s : spreads) {
      const sim::Scene scene = one_species(d, s, 1);
      const Reference ref = reference(d, 1e-3, s);
      const sim::RadiusLaw law = sim::radius_law(scene.species[0]);
      EXPECT_NEAR(law.mean() / moment(ref, 1), 1.0, 1e-9) << name_of(d) << " " << s;
      EXPECT_NEAR(law.mean_square() / moment(ref, 2), 1.0, 1e-9) << name_of(d) << " " << s;
    }
  // What the documentation promises in numbers: the uniform law's mean and
  // sigma exact; the Gaussian's cut symmetric up to s = 0.95 / 3 (mean exact,
  // sigma 0.98658 of s <a>); the floor at s = 0.5 lifts its mean; the
  // log-normal's cut lowers its mean by 0.33 % at s = 0.5.
  const auto sd_over_mean = [](const sim::RadiusLaw& l) { return std::sqrt(l.mean_square() - l.mean() * l.mean()) / l.mean(); };
  EXPECT_NEAR(sd_over_mean(sim::radius_law(one_species(RadiusDistribution::Uniform, 0.4, 1).species[0])), 0.4, 1e-12);
  const sim::RadiusLaw g = sim::radius_law(one_species(RadiusDistribution::Gaussian, 0.3, 1).species[0]);
  EXPECT_NEAR(g.mean(), 1e-3, 1e-15);
  EXPECT_NEAR(sd_over_mean(g) / 0.3, 0.98658, 1e-5);
  EXPECT_GT(sim::radius_law(one_species(RadiusDistribution::Gaussian, 0.5, 1).species[0]).mean(), 1.004e-3);
  EXPECT_NEAR(sim::radius_law(one_species(RadiusDistribution::Lognormal, 0.5, 1).species[0]).mean() / 1e-3, 0.9967, 1e-4);
}

// 10^5 radii of each law: the sample mean and variance within 4 standard
// errors of the cut law's, and the Kolmogorov-Smirnov distance to its CDF
// below the 0.1 % critical value 1.95 / sqrt(n).
TEST(RadiusLaws, DrawnRadiiFollowTheirLaw) {
  const std::int64_t n = 100000;
  for (const auto d : laws)
    for (const double s : spreads) {
      const sim::Scene scene = one_species(d, s, n, 23);
      const Reference ref = reference(d, 1e-3, s);
      std::vector<double> radii = sim::draw_radii(scene, sim::species_list(scene));
      double mean = 0, m2 = 0, m4 = 0;
      for (const double a : radii) mean += a;
      mean /= static_cast<double>(n);
      for (const double a : radii) {
        m2 += (a - mean) * (a - mean);
        m4 += std::pow(a - mean, 4);
      }
      m2 /= static_cast<double>(n - 1);
      m4 /= static_cast<double>(n);
      const double want_mean = moment(ref, 1), want_var = moment(ref, 2) - want_mean * want_mean;
      EXPECT_LT(std::abs(mean - want_mean), 4 * std::sqrt(want_var / static_cast<double>(n))) << name_of(d) << " " << s;
      EXPECT_LT(std::abs(m2 - want_var), 4 * std::sqrt((m4 - m2 * m2) / static_cast<double>(n))) << name_of(d) << " " << s;
      std::sort(radii.begin(), radii.end());
      double distance = 0;
      for (std::size_t i = 0; i < radii.size(); ++i) {
        const double f = ref.cdf(radii[i]);
        distance = std::max({distance, std::abs(f - static_cast<double>(i) / n), std::abs(f - static_cast<double>(i + 1) / n)});
      }
      EXPECT_LT(distance, 1.95 / std::sqrt(static_cast<double>(n))) << name_of(d) << " " << s;
    }
}

TEST(RadiusLaws, SameSeedSameRadiiAndNoSpreadDrawsNothing) {
  const sim::Scene a = one_species(RadiusDistribution::Gaussian, 0.2, 1000, 5);
  const sim::Scene other = one_species(RadiusDistribution::Gaussian, 0.2, 1000, 6);
  const auto species = sim::species_list(a);
  EXPECT_EQ(sim::draw_radii(a, species), sim::draw_radii(a, species));
  EXPECT_NE(sim::draw_radii(a, species), sim::draw_radii(other, species));
  for (const auto d : {RadiusDistribution::Fixed, RadiusDistribution::Uniform, RadiusDistribution::Lognormal}) {
    const sim::Scene none = one_species(d, 0.0, 100);
    EXPECT_FALSE(none.has_size_spread());
    for (const double r : sim::draw_radii(none, sim::species_list(none))) EXPECT_EQ(r, 1e-3);
  }
}

// A mixture of a fixed species and a spread one, with its mass given: each
// disk's mass is the species' mass at the mean radius times (a / <a>)^3; the
// disks start apart, an elastic run keeps them apart and keeps its energy
// and momentum (the cell grid holds the largest disk drawn).
TEST(SpreadSimulation, MassesFollowRadiiAndElasticRunsConserve) {
  sim::Scene s;
  s.width = s.height = 0.03;
  s.species.push_back({"fixed", 2.5e-4, 300, {}, {}});
  sim::SpeciesSpec spread{"spread", 4e-4, 200, 2.0};
  spread.radius_distribution = RadiusDistribution::Lognormal;
  spread.radius_spread = 0.5;
  s.species.push_back(spread);
  s.restitution = 1.0;
  s.duration = 0.05;
  s.seed = 4;
  sim::Simulation run(s);
  const Frame start = run.frame();
  ASSERT_EQ(start.disk_radius.size(), start.size());
  double largest = 0;
  for (std::size_t i = 0; i < run.size(); ++i) {
    const double a = run.radius(i);
    EXPECT_EQ(a, start.disk_radius[i]);
    if (start.species[i] == 0) {
      EXPECT_EQ(a, 2.5e-4);
      EXPECT_EQ(run.mass(i), 1.0);
    } else {
      EXPECT_NEAR(run.mass(i), 2.0 * std::pow(a / 4e-4, 3), 1e-12 * run.mass(i));
      largest = std::max(largest, a);
    }
    EXPECT_EQ(run.mass(i), start.disk_mass[i]);
  }
  EXPECT_GT(largest, 1.5 * 4e-4);  // a wide spread: the cells must hold such disks
  EXPECT_GE(run.min_contact_ratio(), 1.0);
  const double energy = run.kinetic_energy();
  const Eigen::Vector2d momentum = run.momentum();
  ASSERT_EQ(run.run(), sim::RunStatus::Completed);
  EXPECT_GT(run.stats().collisions, 20000);
  EXPECT_EQ(run.stats().overlaps, 0);
  EXPECT_GE(run.min_contact_ratio(), 1.0 - 1e-9);
  EXPECT_NEAR(run.kinetic_energy() / energy, 1.0, 1e-9);
  EXPECT_LT((run.momentum() - momentum).norm(), 1e-9 * std::sqrt(energy * 500));
}

TEST(SpreadSimulation, CheckpointGoesOnToTheBit) {
  sim::Scene s = one_species(RadiusDistribution::Gaussian, 0.4, 400, 9);
  s.width = s.height = 0.03;
  s.species[0].radius = 3e-4;
  s.restitution = 0.9;
  s.duration = 0.04;
  s.tc = 1e-5;
  sim::Simulation whole(s);
  ASSERT_EQ(whole.run(), sim::RunStatus::Completed);
  sim::Simulation first(s);
  first.run_until(0.015);
  const auto restored = sim::Simulation::restore(s, first.save_state());
  ASSERT_EQ(restored->run(), sim::RunStatus::Completed);
  EXPECT_EQ(restored->frame().position, whole.frame().position);
  EXPECT_EQ(restored->frame().disk_radius, whole.frame().disk_radius);
  EXPECT_EQ(restored->stats().collisions, whole.stats().collisions);
  // A state whose radii another law could not draw is refused.
  sim::Scene narrower = s;
  narrower.species[0].radius_spread = 0.1;
  EXPECT_THROW(sim::Simulation::restore(narrower, first.save_state()), sim::SimulationError);
}

// A spread species placed in a region (the intruders of a bed): every disk,
// its own radius, wholly inside; the largest placed first.
TEST(SpreadSimulation, RegionHoldsEachDiskWhole) {
  sim::Scene s = one_species(RadiusDistribution::Uniform, 0.5, 150, 2);
  s.width = 0.04;
  s.height = 0.08;
  s.boundary_z = sim::Boundary::Walls;
  s.walls[0] = s.walls[1] = sim::WallSpec{};
  s.species[0].radius = 8e-4;
  s.species[0].region = std::array<double, 4>{0.0, 0.0, 0.04, 0.02};
  const sim::InitialState state = sim::make_initial_state(s);
  for (std::size_t i = 0; i < state.position.size(); ++i) {
    const double a = state.radius[i];
    EXPECT_GE(state.position[i].y() - a, 0.0);
    EXPECT_LE(state.position[i].y() + a, 0.02);
  }
}

// Scenes without a spread run exactly as the build before spreads existed:
// frames, collisions and events recorded from that build (granmovie run
// SCENE --set run.duration=0.05; the last frame's bits).
namespace {

struct Recorded {
  const char* scene;
  double last_time, x_first, z_last, vx_middle;
  std::int64_t collisions, events;
};

const char* dense_mixture = R"(title = "dense"
[box]
width = 0.01
height = 0.01
[[species]]
name = "a"
radius = 2.5e-4
count = 300
[[species]]
name = "b"
radius = 4e-4
count = 20
[[species]]
name = "empty"
radius = 6e-4
count = 0
[collisions]
restitution = 0.9
[initial]
seed = 5
[run]
duration = 0.01
[frames]
interval = 0.002
[profiles]
bins = 10
interval = 0.001
[series]
interval = 0.002
)";

void expect_recorded(const scene::SceneFile& file, const Recorded& want) {
  Frame last;
  sim::Simulation run(file.physics);
  sim::RunCallbacks callbacks;
  callbacks.frame = [&](const Frame& f) { last = f; };
  ASSERT_EQ(run.run(callbacks), sim::RunStatus::Completed);
  const std::size_t n = last.size();
  EXPECT_TRUE(last.disk_radius.empty()) << want.scene;
  EXPECT_EQ(last.time, want.last_time) << want.scene;
  EXPECT_EQ(last.position[0][0], want.x_first) << want.scene;
  EXPECT_EQ(last.position[n - 1][1], want.z_last) << want.scene;
  EXPECT_EQ(last.velocity[n / 2][0], want.vx_middle) << want.scene;
  EXPECT_EQ(run.stats().collisions, want.collisions) << want.scene;
  EXPECT_EQ(run.stats().events, want.events) << want.scene;
}

}  // namespace

TEST(NoSpread, RunsAsTheBuildBeforeSpreads) {
  const std::filesystem::path scenes = GRANMOVIE_SCENES;
  const std::vector<std::string> shorter{"run.duration=0.05"};
  expect_recorded(scene::load_scene_file(scenes / "tests/small_mixture.toml", shorter),
                  {"small_mixture", 0x1.70a3d70a3d70ap-4, 0x1.51ef657468a15p-10, 0x1.928524b00be01p-7,
                   0x1.20be103a933c8p+0, 32253, 82302});
  // Walls, gravity, a vibrating floor and an intruder placed in a region.
  expect_recorded(scene::load_scene_file(scenes / "walls/brazil_nut.toml", shorter),
                  {"brazil_nut", 0x1.147ae147ae148p-1, 0x1.2def983252a9dp-10, 0x1.c121bd6c767fbp-7,
                   0x1.070dbe3a3ad64p-7, 269782, 351608});
  // A dense start (compression above area fraction 0.5) and an empty species
  // larger than the others (which still sizes the cells).
  expect_recorded(scene::parse_scene(dense_mixture, "dense", shorter),
                  {"dense", 0x1.999999999999ap-5, 0x1.41b290cc54888p-11, 0x1.1e1f31c45a2e9p-7,
                   -0x1.31b9bec8e7965p-7, 17332, 22613});
}

// Every refusal names the file, the line and the key.
namespace {

// Lines: 1 [box], 2-3 its sides, 4 [[species]], 5 name, 6 count, 7... the keys.
std::string error_of(const std::string& species_keys) {
  const std::string text = "[box]\nwidth = 0.02\nheight = 0.02\n[[species]]\nname = \"g\"\ncount = 2\n" + species_keys +
                           "\n[run]\nduration = 0.1\n";
  try {
    scene::parse_scene(text, "s.toml");
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(SpreadRefusals, NameFileLineAndKey) {
  EXPECT_EQ(error_of("radius = 1e-4\nradius_distribution = \"gaussian\"\nradius_spread = 0.6"),
            "s.toml:9: species[0].radius_spread: expected a relative spread sigma_a / <a> in [0, 0.5], got 0.6");
  EXPECT_EQ(error_of("radius = 1e-4\nradius_distribution = \"uniform\"\nradius_spread = -0.1"),
            "s.toml:9: species[0].radius_spread: expected a relative spread sigma_a / <a> in [0, 0.5], got -0.1");
  EXPECT_EQ(error_of("radius = 1e-4\nradius_distribution = \"weibull\"\nradius_spread = 0.1"),
            "s.toml:8: species[0].radius_distribution: expected \"fixed\", \"uniform\", \"gaussian\" or \"lognormal\", "
            "got \"weibull\"");
  EXPECT_NE(error_of("radius = 1e-4\nradius_spread = 0.1").find("s.toml:8: species[0].radius_spread: expected no spread for "
                                                               "fixed radii"),
            std::string::npos);
  EXPECT_NE(error_of("radius = 1e-4\nradius_distribution = \"fixed\"\nradius_spread = 0.1")
                .find("s.toml:9: species[0].radius_spread: expected no spread for fixed radii"),
            std::string::npos);
  EXPECT_NE(error_of("radius = 1e-4\nradius_distribution = \"lognormal\"").find("species[0].radius_spread: missing"),
            std::string::npos);
  // The mean fits (4 x 4e-3 m < 0.02 m), the largest Gaussian disk (4e-3 x 2.2) does not.
  EXPECT_NE(error_of("radius = 4e-3\nradius_distribution = \"gaussian\"\nradius_spread = 0.4")
                .find("s.toml:9: species[0].radius_spread: the largest disk this spread can draw has radius 0.0088 m"),
            std::string::npos);
  EXPECT_EQ(error_of("radius = 4e-3\nradius_distribution = \"gaussian\"\nradius_spread = 0.05"), "(accepted)");
  // The mean disk's mass 1e98 is representable, the largest uniform disk's
  // (1.866^10 of it) is not.
  const std::string heavy = error_of(
      "radius = 1e-4\nradius_distribution = \"uniform\"\nradius_spread = 0.5\nmass = 1e98\n[collisions]\nmass_exponent = 10");
  EXPECT_NE(heavy.find("s.toml:9: species[0].radius_spread: a disk of radius 0.000186603 m"), std::string::npos) << heavy;
  EXPECT_NE(heavy.find("outside [1e-100, 1e100] mass units"), std::string::npos) << heavy;
  EXPECT_EQ(error_of("radius = 1e-4\nradius_distribution = \"uniform\"\nradius_spread = 0.5\nmass = 1e96\n[collisions]\n"
                     "mass_exponent = 10"),
            "(accepted)");
  EXPECT_NE(error_of("radius = 1e-4\nradius_distribution = \"uniform\"\nradius_spread = \"wide\"")
                .find("s.toml:9: species[0].radius_spread: expected a relative spread"),
            std::string::npos);
}
