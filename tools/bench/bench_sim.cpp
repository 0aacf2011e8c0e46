// Simulator speed: collisions per second of wall time on one core, for elastic
// disks at area fraction 0.2 and N = 10^3 ... 10^6, and for the paper's scene
// at r = 0.9; plus the memory per particle. Prints a table; asserts nothing.
//
//   build/bin/bench_sim [--per-particle C] [--sizes 1000,10000,...] [--scene FILE | --no-scene]

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/simulation.hpp"

using namespace granmovie;

namespace {

double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

sim::Scene elastic_scene(std::int64_t n) {
  sim::Scene s;
  s.width = s.height = 1.0;
  s.species.push_back({"disk", std::sqrt(0.2 / (static_cast<double>(n) * std::numbers::pi)), n, {}});
  s.restitution = 1.0;
  s.duration = 1e9;
  return s;
}

struct Measurement {
  double collisions_per_second, events_per_second, bytes_per_particle;
};

// Runs until `collisions` collisions after a warm-up of one collision per particle.
Measurement measure(const sim::Scene& scene, double collisions) {
  const double before = resident_bytes();
  sim::Simulation simulation(scene);
  const double after = resident_bytes();
  const auto n = static_cast<double>(simulation.size());
  // Warm-up, then the timed part, both driven by simulated time in small steps.
  auto run_collisions = [&](double count) {
    const auto target = static_cast<std::int64_t>(static_cast<double>(simulation.stats().collisions) + count);
    double dt = 1e-3;
    while (simulation.stats().collisions < target) {
      const auto c0 = simulation.stats().collisions;
      simulation.run_until(simulation.time() + dt);
      const auto done = simulation.stats().collisions - c0;
      // Aim at about a tenth of the rest per step.
      if (done > 0) dt *= std::clamp(0.1 * static_cast<double>(target - c0) / static_cast<double>(done), 0.5, 4.0);
      else dt *= 4;
    }
  };
  run_collisions(n);
  const auto c0 = simulation.stats().collisions;
  const auto e0 = simulation.stats().events;
  const auto start = std::chrono::steady_clock::now();
  run_collisions(collisions);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {static_cast<double>(simulation.stats().collisions - c0) / wall,
          static_cast<double>(simulation.stats().events - e0) / wall, (after - before) / n};
}

}  // namespace

int main(int argc, char** argv) {
  double per_particle = 20;
  std::vector<std::int64_t> sizes{1000, 10000, 100000, 1000000};
  std::string scene_file = "assets/scenes/paper/r0.90_T1.toml";
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--per-particle") && a + 1 < argc) per_particle = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--scene") && a + 1 < argc) scene_file = argv[++a];
    else if (!std::strcmp(argv[a], "--no-scene")) scene_file.clear();
    else if (!std::strcmp(argv[a], "--sizes") && a + 1 < argc) {
      sizes.clear();
      for (char* tok = std::strtok(argv[++a], ","); tok; tok = std::strtok(nullptr, ",")) sizes.push_back(std::atoll(tok));
    } else {
      std::fprintf(stderr, "usage: bench_sim [--per-particle C] [--sizes N,N,...] [--scene FILE | --no-scene]\n");
      return 2;
    }
  }
  std::printf("| scene | N | collisions/s | events/s | bytes/particle |\n|---|---:|---:|---:|---:|\n");
  for (auto n : sizes) {
    const auto m = measure(elastic_scene(n), per_particle * static_cast<double>(n));
    std::printf("| elastic, area fraction 0.2 | %lld | %.3g | %.3g | %.0f |\n", static_cast<long long>(n),
                m.collisions_per_second, m.events_per_second, m.bytes_per_particle);
    std::fflush(stdout);
  }
  if (scene_file.empty()) return 0;
  try {
    sim::Scene paper = scene::load_scene_file(scene_file).physics;
    paper.duration = 1e9;
    paper.frame_interval.reset();  // the engine alone
    paper.profiles.reset();
    paper.series_interval.reset();
    const auto m = measure(paper, per_particle * 50 * static_cast<double>(paper.particle_count()));
    std::printf("| %s | %lld | %.3g | %.3g | %.0f |\n", scene_file.c_str(),
                static_cast<long long>(paper.particle_count()), m.collisions_per_second, m.events_per_second,
                m.bytes_per_particle);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim: %s\n", e.what());
    return 2;
  }
}
