// granmovie::analysis timed: g(r), clusters, the MSD and the paper's C over
// frames of the sizes users analyse, and g(r) of one frame of 10^6 disks.
//   bench_analysis [--repeat N]
// Frames are random non-overlapping-free points (positions uniform in the
// box) at the paper's mixture's area fraction, 0.2; the costs depend on the
// disks per cell, not on their arrangement. Prints the median milliseconds.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <string>

#include "bench_common.hpp"
#include "granmovie/analysis/clusters.hpp"
#include "granmovie/analysis/measures.hpp"
#include "granmovie/analysis/msd.hpp"
#include "granmovie/analysis/rdf.hpp"
#include "granmovie/analysis/velocities.hpp"

using namespace granmovie;

namespace {

// N disks of the paper's two sizes (1 large in 10) in a square box at area fraction 0.2.
Frame mixture(std::size_t n, std::uint64_t seed, double time = 0) {
  const double a_small = 2.5e-4, a_large = 5e-4;
  const double area = static_cast<double>(n) * std::numbers::pi * (0.9 * a_small * a_small + 0.1 * a_large * a_large) / 0.2;
  Frame f;
  f.time = time;
  f.box = {std::sqrt(area), std::sqrt(area)};
  f.species_radius = {a_small, a_large};
  f.species_mass = {1, 4};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, f.box[0]);
  std::normal_distribution<double> v(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    f.position.push_back({u(rng), u(rng)});
    f.velocity.push_back({v(rng), v(rng)});
    f.species.push_back(i % 10 == 0 ? 1 : 0);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--repeat") == 0 && k + 1 < argc) repeat = std::stoi(argv[++k]);

  // A run of the quickstart clustering scene's size: 301 frames of 1,296 disks.
  std::vector<Frame> run;
  for (int k = 0; k <= 300; ++k) run.push_back(mixture(1296, static_cast<std::uint64_t>(k) + 1, 0.02 * k));
  const auto time_all = [&](const char* name, auto per_run) {
    std::printf("%-44s %9.1f ms\n", name, bench::milliseconds(repeat, per_run));
  };
  time_all("g(r), 301 frames x 1,296 disks", [&] { analysis::radial_distribution(run); });
  time_all("clusters, 301 frames x 1,296 disks", [&] {
    analysis::ClusterAccumulator c(2.5e-5);
    for (const Frame& f : run) c.add(f);
    c.result();
  });
  time_all("MSD, 301 frames x 1,296 disks", [&] { analysis::mean_squared_displacement(run); });
  time_all("velocities, 301 frames x 1,296 disks", [&] {
    analysis::VelocityAccumulator v;
    for (const Frame& f : run) v.add(f);
    v.result();
  });
  time_all("C (20 x 20 cells), 301 frames x 1,296 disks", [&] {
    analysis::ClusteringAccumulator c;
    for (const Frame& f : run) c.add(f);
    c.result();
  });
  const Frame big = mixture(1'000'000, 99);
  time_all("g(r), 1 frame x 10^6 disks", [&] {
    analysis::RdfAccumulator r;
    r.add(big);
    r.result();
  });
  time_all("clusters, 1 frame x 10^6 disks", [&] { analysis::find_clusters(big, 2.5e-5); });
  return 0;
}
