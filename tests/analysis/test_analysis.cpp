// granmovie::analysis against what is known without it: g(r) of an ideal gas
// is 1; g at contact of equilibrated elastic hard disks is Henderson's; the
// clusters of hand-made frames; the MSD of free flight is v^2 t^2; Gaussian
// velocities have kurtosis 3; the measures S and C from their definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "granmovie/analysis/clusters.hpp"
#include "granmovie/analysis/error.hpp"
#include "granmovie/analysis/measures.hpp"
#include "granmovie/analysis/msd.hpp"
#include "granmovie/analysis/rdf.hpp"
#include "granmovie/analysis/velocities.hpp"
#include "granmovie/sim/simulation.hpp"
#include "../sim/scenes.hpp"

using namespace granmovie;

namespace {

// N points uniform in a W x H box, one species of radius a (a point gas: the
// radius only sets g(r)'s default range).
Frame uniform_points(std::size_t n, double width, double height, double radius, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0, width), uz(0, height);
  Frame f;
  f.box = {width, height};
  f.species_radius = {radius};
  f.species_mass = {1};
  for (std::size_t i = 0; i < n; ++i) {
    f.position.push_back({ux(rng), uz(rng)});
    f.species.push_back(0);
  }
  return f;
}

void close_all_sides(Frame& f) { f.walls.assign(4, Frame::Wall{true, 0, false, false}); }

// g against 1, bin by bin within 5 standard errors and over all bins
// within 4. In a periodic box every disk expects as many partners, and the
// pair count of a bin is Poisson to within its share of all pairs: the
// error of g is 1 / sqrt(unordered pairs expected). Where walls cut the
// shells, disks near them expect fewer, and pairs that share a disk are
// correlated beyond Poisson: there the error is the spread of independent
// frames' g (16 frames: a t distribution with 15 degrees of freedom exceeds
// 5 in 1.6e-4 of bins). The accumulated g is the mean of the frames' (each
// frame expects as many pairs).
void expect_ideal(const std::vector<Frame>& frames, analysis::RdfOptions options, bool poisson) {
  std::vector<analysis::Rdf> each;
  for (const Frame& f : frames) each.push_back(analysis::radial_distribution({f}, options));
  const analysis::Rdf all = analysis::radial_distribution(frames, options);
  ASSERT_EQ(all.species, 1u);
  const auto F = static_cast<double>(frames.size());
  const auto R = all.bins();
  std::vector<double> frame_means(frames.size(), 0.0);
  double poisson_variance_of_sum = 0;
  for (std::size_t k = 0; k < R; ++k) {
    double mean = 0, var = 0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
      mean += each[f].at(0, 0, k) / F;
      frame_means[f] += each[f].at(0, 0, k) / static_cast<double>(R);
    }
    for (std::size_t f = 0; f < frames.size(); ++f) var += (each[f].at(0, 0, k) - mean) * (each[f].at(0, 0, k) - mean) / (F - 1);
    const double expected_pairs = static_cast<double>(all.pairs[k]) / 2 / all.at(0, 0, k);  // unordered, for g = 1
    const double error = poisson ? 1 / std::sqrt(expected_pairs) : std::sqrt(var / F);
    poisson_variance_of_sum += 1 / expected_pairs;
    EXPECT_NEAR(all.at(0, 0, k), mean, 1e-12);
    EXPECT_NEAR(all.at(0, 0, k), 1.0, 5 * error) << "bin " << k << " at r = " << all.r[k];
  }
  double mean = 0, var = 0;
  for (const double m : frame_means) mean += m / F;
  for (const double m : frame_means) var += (m - mean) * (m - mean) / (F - 1);
  const double error = poisson ? std::sqrt(poisson_variance_of_sum) / static_cast<double>(R) : std::sqrt(var / F);
  EXPECT_NEAR(mean, 1.0, 4 * error);
}

}  // namespace

TEST(Rdf, IdealGasInAPeriodicBoxIsOne) {
  std::vector<Frame> frames;
  for (std::uint64_t s = 1; s <= 8; ++s) frames.push_back(uniform_points(20000, 1.0, 0.5, 0.002, s));
  const analysis::Rdf rdf = analysis::radial_distribution(frames);
  EXPECT_EQ(rdf.frames, 8u);
  EXPECT_NEAR(rdf.r_edges.back(), 0.02, 1e-12);  // 5 diameters
  EXPECT_EQ(rdf.bins(), 100u);                   // a twentieth of a diameter each
  expect_ideal(frames, {}, true);
}

TEST(Rdf, IdealGasInAWalledBoxIsOneWithTheWindowCorrection) {
  // r_max a fifth of the side: without the correction the far bins would
  // fall by (2 r / pi)(W + H) / (W H), 25 % at r = 0.2.
  std::vector<Frame> frames;
  for (std::uint64_t s = 1; s <= 16; ++s) {
    frames.push_back(uniform_points(4000, 1.0, 1.0, 0.002, s));
    close_all_sides(frames.back());
  }
  expect_ideal(frames, {0.2, 0.01}, false);
  // The correction mattered: the pairs of the last bin are 25 % fewer than
  // a periodic box of this area would hold.
  const analysis::Rdf rdf = analysis::radial_distribution(frames, {0.2, 0.01});
  const double r0 = rdf.r_edges[rdf.bins() - 1], r1 = rdf.r_edges.back();
  const double periodic = 16 * 4000.0 * 3999.0 * std::numbers::pi * (r1 * r1 - r0 * r0);
  EXPECT_NEAR(static_cast<double>(rdf.pairs[rdf.bins() - 1]) / periodic, 1 - 2 * 0.195 * 2 / std::numbers::pi + 0.195 * 0.195 / std::numbers::pi, 0.02);
}

TEST(Rdf, SpeciesPairsAreSymmetricAndReachIsChecked) {
  Frame f = uniform_points(3000, 1.0, 1.0, 0.002, 7);
  f.species_radius = {0.002, 0.004};
  for (std::size_t i = 0; i < f.size(); i += 3) f.species[i] = 1;
  const analysis::Rdf rdf = analysis::radial_distribution({f});
  ASSERT_EQ(rdf.species, 2u);
  for (std::size_t k = 0; k < rdf.bins(); ++k) EXPECT_EQ(rdf.at(0, 1, k), rdf.at(1, 0, k));
  EXPECT_THROW(analysis::radial_distribution({f}, {0.6, 0}), analysis::AnalysisError);  // beyond half the box
}

// An elastic hard-disk gas at area fraction nu, equilibrated: g at contact
// (extrapolated from the first bins above sigma = 2a by a straight line)
// against Henderson's equation of state, g(sigma) = (1 - 7 nu / 16) / (1 - nu)^2
// (D. Henderson, Mol. Phys. 30, 971 (1975)), which is within 1 % of
// simulations up to nu = 0.3. Tolerance 2.5 %: that, the statistics of 300
// frames of 2,000 disks (0.4 %), and the extrapolation over a bin.
TEST(Rdf, ContactValueOfElasticHardDisksIsHendersons) {
  const double nu = 0.25;
  sim::Scene scene = test::monodisperse(2000, nu, 1.0, 11);
  sim::Simulation simulation(scene);
  const double a = scene.species[0].radius, sigma = 2 * a;
  // Equilibrate: 50 collisions per disk (at T = 1 the collision rate is
  // about 40 per disk per unit time here).
  double t = 0;
  while (simulation.stats().collisions < 100'000) simulation.run_until(t += 0.05);
  analysis::RdfAccumulator rdf({3 * sigma, sigma / 50});
  for (int k = 0; k < 300; ++k) {
    simulation.run_until(t += 0.05);  // about 2 collisions per disk apart
    rdf.add(simulation.frame());
  }
  const analysis::Rdf g = rdf.result();
  // No pair closer than contact.
  for (std::size_t k = 0; g.r_edges[k + 1] <= sigma * (1 - 1e-9); ++k) EXPECT_EQ(g.pairs[k], 0) << "bin " << k;
  // A least-squares line through the 6 bins from contact on, at sigma.
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (std::size_t k = 0; k < g.bins() && n < 6; ++k) {
    if (g.r_edges[k] < sigma * (1 - 1e-9)) continue;
    const double x = g.r[k] - sigma, y = g.at(0, 0, k);
    sx += x, sy += y, sxx += x * x, sxy += x * y, n += 1;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), contact = (sy - slope * sx) / n;
  const double henderson = (1 - 7 * nu / 16) / ((1 - nu) * (1 - nu));
  RecordProperty("g_contact", std::to_string(contact) + " (Henderson " + std::to_string(henderson) + ")");
  EXPECT_NEAR(contact, henderson, 0.025 * henderson);
  // Far from contact the gas is uniform: g -> 1 within 3 %.
  EXPECT_NEAR(g.at(0, 0, g.bins() - 1), 1.0, 0.03);
}

namespace {

Frame disks(std::vector<std::array<double, 2>> at, double width, double height, double radius) {
  Frame f;
  f.box = {width, height};
  f.species_radius = {radius};
  f.position = std::move(at);
  f.species.assign(f.position.size(), 0);
  return f;
}

}  // namespace

TEST(Clusters, HandMadeFrame) {
  // Radius 0.5, gap 0.1: a contact is a centre distance below 1.1.
  Frame f = disks({{2, 2},
                   {3.05, 2},
                   {4.1, 2},    // a chain of three (1.05 apart)
                   {6, 6},
                   {7.2, 6},    // 1.2 apart: two alone
                   {0.2, 8},
                   {9.3, 8},    // 0.9 apart across the periodic side x = 0 = 10
                   {5, 0.3}},   // alone
                  10, 10, 0.5);
  const analysis::FrameClusters c = analysis::find_clusters(f, 0.1);
  ASSERT_EQ(c.cluster.size(), 8u);
  EXPECT_EQ(c.size.size(), 5u);
  EXPECT_EQ(c.cluster[0], c.cluster[1]);
  EXPECT_EQ(c.cluster[1], c.cluster[2]);
  EXPECT_NE(c.cluster[3], c.cluster[4]);
  EXPECT_EQ(c.cluster[5], c.cluster[6]);
  EXPECT_EQ(c.size[static_cast<std::size_t>(c.cluster[0])], 3);
  EXPECT_EQ(c.size[static_cast<std::size_t>(c.cluster[5])], 2);
  EXPECT_EQ(c.largest(), 3);
  EXPECT_DOUBLE_EQ(c.mean_size(), 8.0 / 5.0);
  // Walls along x: the pair across x = 0 is two disks apart.
  f.walls.assign(4, Frame::Wall{});
  f.walls[2].present = f.walls[3].present = true;
  const analysis::FrameClusters walled = analysis::find_clusters(f, 0.1);
  EXPECT_EQ(walled.size.size(), 6u);
  EXPECT_NE(walled.cluster[5], walled.cluster[6]);
  // The statistics of two frames.
  analysis::ClusterAccumulator stats(0.1);
  stats.add(f);
  f.walls.clear();
  stats.add(f);
  const analysis::ClusterStatistics s = stats.result();
  EXPECT_EQ(s.count, (std::vector<std::int64_t>{6, 5}));
  EXPECT_EQ(s.largest, (std::vector<std::int64_t>{3, 3}));
  // Clusters of 1, 2 and 3 disks: walled five alone and a chain of three;
  // periodic three alone, the pair across x = 0 and the chain.
  EXPECT_EQ(s.size_histogram, (std::vector<std::int64_t>{5, 0, 1, 3, 1, 1}));
}

TEST(Clusters, ALatticeWithinTheGapIsOneCluster) {
  // A square lattice of spacing 1.05 in a periodic box: every disk touches 4.
  std::vector<std::array<double, 2>> at;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) at.push_back({1.05 * i, 1.05 * j});
  const Frame f = disks(at, 21, 21, 0.5);
  EXPECT_EQ(analysis::find_clusters(f, 0.1).size.size(), 1u);
  EXPECT_EQ(analysis::find_clusters(f, 0.01).size.size(), 400u);  // 1.05 > 1.01: none touch
}

TEST(Msd, FreeFlightIsVSquaredTSquared) {
  // Disks flying freely through a periodic box, frames 0.01 s apart (each
  // step at most 0.05 of a side): MSD_a(t) = <|v|^2>_a t^2.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1), speed(-5, 5);
  Frame f0;
  f0.box = {1, 1};
  f0.species_radius = {0.001, 0.002};
  std::vector<std::array<double, 2>> start;
  for (int i = 0; i < 200; ++i) {
    start.push_back({u(rng), u(rng)});
    f0.velocity.push_back({speed(rng), speed(rng) * (i % 2 ? 0.5 : 1)});
    f0.species.push_back(i % 2);
  }
  double v2[2] = {0, 0};
  for (int i = 0; i < 200; ++i) v2[i % 2] += (f0.velocity[i][0] * f0.velocity[i][0] + f0.velocity[i][1] * f0.velocity[i][1]) / 100;
  analysis::MsdAccumulator msd;
  for (int k = 0; k <= 200; ++k) {
    Frame f = f0;
    f.time = 0.01 * k;
    f.position.clear();
    for (int i = 0; i < 200; ++i) {
      const double x = start[i][0] + f0.velocity[i][0] * f.time, z = start[i][1] + f0.velocity[i][1] * f.time;
      f.position.push_back({x - std::floor(x), z - std::floor(z)});
    }
    msd.add(f);
  }
  const analysis::Msd m = msd.result();
  ASSERT_EQ(m.time.size(), 201u);
  for (std::size_t k = 0; k < m.time.size(); k += 20)
    for (std::size_t s = 0; s < 2; ++s) EXPECT_NEAR(m.value[k * 2 + s], v2[s] * m.time[k] * m.time[k], 1e-9 * (1 + m.value[k * 2 + s]));
  EXPECT_GT(m.value.back(), 1.0);  // farther than the box: unwrapped
  EXPECT_TRUE(m.trusted());
  EXPECT_LT(m.longest_step, 0.11);
  // Frames 0.2 s apart: a disk at 5 m/s could fly a whole side: not trusted.
  analysis::MsdAccumulator sparse;
  Frame a = f0, b = f0;
  a.position = start;
  b.position = start;
  b.time = 0.2;
  sparse.add(a);
  sparse.add(b);
  EXPECT_FALSE(sparse.result().trusted());
}

TEST(Velocities, GaussianComponentsHaveKurtosisThree) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0, 1);
  analysis::VelocityAccumulator acc;
  for (int k = 0; k < 20; ++k) {
    Frame f = uniform_points(5000, 1, 1, 0.001, 100 + static_cast<std::uint64_t>(k));
    f.species_mass = {2};
    for (std::size_t i = 0; i < f.size(); ++i) f.velocity.push_back({0.3 * normal(rng) + 0.1, normal(rng)});
    acc.add(f);
  }
  const analysis::VelocityDistributions v = acc.result();
  // 10^5 samples: the kurtosis's standard error is sqrt(24 / n) = 0.015.
  EXPECT_NEAR(v.kurtosis[0], 3.0, 0.06);
  // A frame's kurtosis has a standard error of sqrt(24 / 5000) = 0.069; the
  // mean of 20 frames 0.0155.
  EXPECT_NEAR(v.kurtosis_error[0], 0.0155, 0.008);
  EXPECT_NEAR(v.mean[0], 0.1, 0.005);
  EXPECT_NEAR(v.temperature[0], 2 * 0.09, 0.004);  // m s^2
  double mass = 0, largest_gap = 0;
  for (std::size_t k = 0; k < v.bins; ++k) {
    const double width = v.v[1] - v.v[0];
    mass += v.density[k] * width;
    largest_gap = std::max(largest_gap, std::abs(v.density[k] - v.maxwellian[k]) / v.maxwellian[v.bins / 2]);
  }
  EXPECT_NEAR(mass, 1.0, 1e-3);  // 6 standard deviations each side hold all but 2e-9
  EXPECT_LT(largest_gap, 0.05);
}

TEST(Measures, SegregationAndClusteringFromTheirDefinitions) {
  // rho_L / rho_S alternates 1 and 3: mean 2, std 1, S = 0.5.
  EXPECT_DOUBLE_EQ(analysis::segregation_strength({1, 1, 1, 1}, {1, 3, 1, 3}), 0.5);
  EXPECT_DOUBLE_EQ(analysis::segregation_strength({2, 2}, {1, 1}), 0.0);
  EXPECT_THROW(analysis::segregation_strength({1}, {1, 2}), analysis::AnalysisError);
  const auto pair = analysis::small_and_large({2.5e-4, 5e-4});
  EXPECT_EQ(pair.small, 0u);
  EXPECT_EQ(pair.large, 1u);
  // One disk in a 2 x 2 grid: nu = (4 p, 0, 0, 0) with p its area over the
  // box: mean p, variance 3 p^2, C = 3.
  const Frame one = disks({{0.1, 0.1}}, 1, 1, 0.05);
  EXPECT_NEAR(analysis::cell_clustering(one, 2), 3.0, 1e-12);
  // Equal disks, one per cell: C = 0.
  const Frame even = disks({{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}}, 1, 1, 0.05);
  EXPECT_NEAR(analysis::cell_clustering(even, 2), 0.0, 1e-12);
  analysis::ClusteringAccumulator c(2);
  c.add(one);
  c.add(even);
  const analysis::Clustering r = c.result();
  EXPECT_NEAR(r.value, 1.5, 1e-12);
  EXPECT_NEAR(r.error, 1.5 / std::sqrt(2.0), 1e-12);  // std (ddof 0) 1.5 over sqrt(2)
}
