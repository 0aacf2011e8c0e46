#pragma once
// Small helpers shared by the tests.
#include <cmath>
#include <functional>
#include <vector>

#include "granmovie/sim/simulation.hpp"

namespace granmovie::test {

struct Estimate {
  double mean = 0, error = 0;  // error: standard error of the mean
};

// Mean and standard error of (assumed independent) samples.
inline Estimate estimate(const std::vector<double>& x) {
  const auto n = static_cast<double>(x.size());
  Estimate e;
  for (double v : x) e.mean += v;
  e.mean /= n;
  double var = 0;
  for (double v : x) var += (v - e.mean) * (v - e.mean);
  e.error = std::sqrt(var / (n - 1) / n);
  return e;
}

// Block averaging: the samples are cut into `blocks` consecutive blocks whose
// means are nearly independent even when neighbouring samples are correlated.
inline Estimate block_estimate(const std::vector<double>& x, std::size_t blocks) {
  std::vector<double> means;
  const std::size_t size = x.size() / blocks;
  for (std::size_t b = 0; b < blocks; ++b) {
    double m = 0;
    for (std::size_t k = b * size; k < (b + 1) * size; ++k) m += x[k];
    means.push_back(m / static_cast<double>(size));
  }
  return estimate(means);
}

inline sim::RunCallbacks on_frame(std::function<void(const Frame&)> f) {
  sim::RunCallbacks c;
  c.frame = std::move(f);
  return c;
}

}  // namespace granmovie::test
