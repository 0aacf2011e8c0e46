// The reservoir rule, Eqs. (2)-(4): the redrawn speeds follow the distribution
// of the Box-Muller construction (Rayleigh with <v_T^2> = 2T/m), the direction
// is kept up to the sign, and the sign follows the mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "granmovie/sim/thermostat.hpp"

using Eigen::Vector2d;
using namespace granmovie::sim;

TEST(Thermostat, SpeedHistogramMatchesBoxMuller) {
  // Reference: draw (vx, vy) literally by Eqs. (3)-(4) with an independent
  // stream and compare both samples with the exact Rayleigh law by chi-square.
  const double T = 2.5, m = 8.0, vbar = std::sqrt(2 * T / m);
  Rng rng(11), reference(12);
  const int n = 200000, bins = 40;
  const double top = 3.5 * vbar;
  std::vector<double> ours(bins, 0), literal(bins, 0);
  double sum_v2 = 0;
  for (int i = 0; i < n; ++i) {
    const double v = thermal_kick(Vector2d(0.3, -0.4), T, m, SignMode::Keep, rng).norm();
    sum_v2 += v * v;
    const double r1 = reference.uniform(), r2 = reference.uniform_open_zero();
    const double vx = std::sqrt(-vbar * vbar * std::log(r2)) * std::cos(2 * std::numbers::pi * r1);
    const double vy = std::sqrt(-vbar * vbar * std::log(r2)) * std::sin(2 * std::numbers::pi * r1);
    const double u = std::sqrt(vx * vx + vy * vy);
    if (v < top) ours[static_cast<int>(v / top * bins)] += 1;
    if (u < top) literal[static_cast<int>(u / top * bins)] += 1;
  }
  auto chi2 = [&](const std::vector<double>& h) {
    double c = 0;
    for (int b = 0; b < bins; ++b) {
      const double lo = top * b / bins, hi = top * (b + 1) / bins;
      const double p = std::exp(-lo * lo / (vbar * vbar)) - std::exp(-hi * hi / (vbar * vbar));
      c += (h[b] - n * p) * (h[b] - n * p) / (n * p);
    }
    return c;
  };
  // 40 bins: chi-square has 40 degrees of freedom; P(chi2 > 73.4) = 0.001.
  EXPECT_LT(chi2(ours), 73.4);
  EXPECT_LT(chi2(literal), 73.4);
  // <m v^2 / 2> = T, within 4 standard errors (v^2 is exponential: relative sd 1).
  EXPECT_NEAR(0.5 * m * sum_v2 / n, T, 4 * T / std::sqrt(n));
}

TEST(Thermostat, DirectionKeptAndSignByMode) {
  Rng rng(3);
  const Vector2d v(0.6, 0.8);
  int reversed = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Vector2d w = thermal_kick(v, 1.0, 1.0, SignMode::Random, rng);
    const double cross = v.x() * w.y() - v.y() * w.x();
    ASSERT_NEAR(cross, 0.0, 1e-12 * (1 + w.norm()));
    if (w.dot(v) < 0) ++reversed;
    EXPECT_GT(thermal_kick(v, 1.0, 1.0, SignMode::Keep, rng).dot(v), 0);
    EXPECT_LT(thermal_kick(v, 1.0, 1.0, SignMode::Reverse, rng).dot(v), 0);
  }
  // Binomial(n, 1/2): 4 standard deviations.
  EXPECT_NEAR(reversed, n / 2, 4 * std::sqrt(n / 4.0));
}

TEST(Thermostat, ParticleAtRestGetsAUniformDirection) {
  Rng rng(5);
  const int n = 40000, sectors = 8;
  std::vector<int> count(sectors, 0);
  for (int i = 0; i < n; ++i) {
    const Vector2d w = thermal_kick(Vector2d::Zero(), 1.0, 1.0, SignMode::Random, rng);
    ASSERT_GT(w.norm(), 0);
    const double angle = std::atan2(w.y(), w.x()) + std::numbers::pi;
    count[std::min(sectors - 1, static_cast<int>(angle / (2 * std::numbers::pi) * sectors))]++;
  }
  for (int c : count) EXPECT_NEAR(c, n / sectors, 5 * std::sqrt(n / sectors));
}
