#include "granmovie/sim/radius_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "granmovie/sim/error.hpp"

namespace granmovie::sim {
namespace {

// How many standard deviations of the parent law the Gaussian and the
// log-normal keep on each side, and the Gaussian's floor (of <a>).
constexpr double cut = 3.0;
constexpr double gaussian_floor = 0.05;

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }
double normal_pdf(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi); }

double lognormal_sigma(double spread) { return std::sqrt(std::log1p(spread * spread)); }

// A rejection draw keeps at least Phi(3) - Phi(-1.9) = 0.97 of the parent's
// draws (the floor at s = 0.5 sits 1.9 sigma below the mean): a thousand
// misses in a row mean a broken law, not bad luck.
constexpr int max_rejections = 1000;

[[noreturn]] void rejected(const RadiusLaw& law) {
  std::ostringstream msg;
  msg << "radius law with mean " << law.mean_radius << " m and spread " << law.spread << " drew no radius in ["
      << law.lo << ", " << law.hi << "] m in " << max_rejections << " tries";
  throw SimulationError(msg.str());
}

}  // namespace

RadiusLaw radius_law(const SpeciesSpec& species) {
  RadiusLaw law;
  law.kind = species.radius_distribution;
  law.mean_radius = species.radius;
  law.spread = species.radius_spread;
  const double a = species.radius, s = species.radius_spread;
  law.lo = law.hi = a;
  if (!species.has_spread()) {
    law.kind = RadiusDistribution::Fixed;
    law.spread = 0;
    return law;
  }
  switch (law.kind) {
    case RadiusDistribution::Fixed: break;
    case RadiusDistribution::Uniform:
      law.lo = a * (1 - std::numbers::sqrt3 * s);
      law.hi = a * (1 + std::numbers::sqrt3 * s);
      break;
    case RadiusDistribution::Gaussian:
      law.lo = a * std::max(1 - cut * s, gaussian_floor);
      law.hi = a * (1 + cut * s);
      break;
    case RadiusDistribution::Lognormal: {
      const double sigma = lognormal_sigma(s), mu = std::log(a) - 0.5 * sigma * sigma;
      law.lo = std::exp(mu - cut * sigma);
      law.hi = std::exp(mu + cut * sigma);
      break;
    }
  }
  return law;
}

double RadiusLaw::mean() const {
  const double a = mean_radius, s = spread;
  switch (kind) {
    case RadiusDistribution::Fixed:
    case RadiusDistribution::Uniform: return a;
    case RadiusDistribution::Gaussian: {
      // Truncated normal on [alpha, beta] (in parent sigmas):
      // mean = mu + sigma (phi(alpha) - phi(beta)) / (Phi(beta) - Phi(alpha)).
      const double sigma = s * a, alpha = (lo - a) / sigma, beta = (hi - a) / sigma;
      return a + sigma * (normal_pdf(alpha) - normal_pdf(beta)) / (normal_cdf(beta) - normal_cdf(alpha));
    }
    case RadiusDistribution::Lognormal: {
      // E[X^k] of exp(mu + sigma Z), Z cut to [-c, c]:
      // exp(k mu + k^2 sigma^2 / 2) (Phi(c - k sigma) - Phi(-c - k sigma)) / (Phi(c) - Phi(-c)).
      const double sigma = lognormal_sigma(s);
      return a * (normal_cdf(cut - sigma) - normal_cdf(-cut - sigma)) / (normal_cdf(cut) - normal_cdf(-cut));
    }
  }
  return a;
}

double RadiusLaw::mean_square() const {
  const double a = mean_radius, s = spread;
  switch (kind) {
    case RadiusDistribution::Fixed: return a * a;
    case RadiusDistribution::Uniform: return a * a * (1 + s * s);
    case RadiusDistribution::Gaussian: {
      // Truncated normal: var = sigma^2 [1 + (alpha phi(alpha) - beta phi(beta)) / Z - ((phi(alpha) - phi(beta)) / Z)^2].
      const double sigma = s * a, alpha = (lo - a) / sigma, beta = (hi - a) / sigma;
      const double z = normal_cdf(beta) - normal_cdf(alpha);
      const double shift = (normal_pdf(alpha) - normal_pdf(beta)) / z;
      const double variance = sigma * sigma * (1 + (alpha * normal_pdf(alpha) - beta * normal_pdf(beta)) / z - shift * shift);
      const double m = a + sigma * shift;
      return variance + m * m;
    }
    case RadiusDistribution::Lognormal: {
      // k = 2 of the moments above: exp(2 mu + 2 sigma^2) = <a>^2 (1 + s^2).
      const double sigma = lognormal_sigma(s);
      return a * a * (1 + s * s) * (normal_cdf(cut - 2 * sigma) - normal_cdf(-cut - 2 * sigma)) /
             (normal_cdf(cut) - normal_cdf(-cut));
    }
  }
  return a * a;
}

double RadiusLaw::draw(Rng& rng) const {
  switch (kind) {
    case RadiusDistribution::Fixed: return mean_radius;
    case RadiusDistribution::Uniform: return lo + (hi - lo) * rng.uniform();
    case RadiusDistribution::Gaussian:
      for (int attempt = 0; attempt < max_rejections; ++attempt) {
        const double a = mean_radius * (1 + spread * rng.normal());
        if (a >= lo && a <= hi) return a;
      }
      rejected(*this);
    case RadiusDistribution::Lognormal: {
      const double sigma = lognormal_sigma(spread), mu = std::log(mean_radius) - 0.5 * sigma * sigma;
      for (int attempt = 0; attempt < max_rejections; ++attempt) {
        const double z = rng.normal();
        if (std::abs(z) <= cut) return std::clamp(std::exp(mu + sigma * z), lo, hi);
      }
      rejected(*this);
    }
  }
  return mean_radius;
}

std::vector<double> draw_radii(const Scene& scene, const std::vector<std::int32_t>& species) {
  std::vector<RadiusLaw> laws;
  for (const auto& s : scene.species) laws.push_back(radius_law(s));
  Rng rng(scene.seed ^ radius_stream);
  std::vector<double> radius(species.size());
  for (std::size_t i = 0; i < species.size(); ++i) radius[i] = laws.at(static_cast<std::size_t>(species[i])).draw(rng);
  return radius;
}

double drawn_area_fraction(const Scene& scene, const std::vector<double>& radius) {
  double covered = 0;
  for (const double a : radius) covered += std::numbers::pi * a * a;
  return covered / (scene.width * scene.height);
}

}  // namespace granmovie::sim
