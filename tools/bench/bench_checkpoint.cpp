// Checkpoint cost: bytes and milliseconds to save a simulation's state and
// write it as a checkpoint file (atomically, fsynced), and to read it back and
// restore, for the paper's scenes and for 10^6 disks; and the share of a run's
// time that takes at the default interval (300 s of wall time). Prints a
// table; asserts nothing.
//
//   build/bin/bench_checkpoint [--sizes 1000000] [--repeat R]

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "granmovie/io/checkpoint_file.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "granmovie/sim/simulation.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
using clock_type = std::chrono::steady_clock;

namespace {

double ms_since(clock_type::time_point t) { return 1e3 * std::chrono::duration<double>(clock_type::now() - t).count(); }

void measure(const std::string& name, const sim::Scene& scene, double run_for, int repeat, const test::TempDir& dir) {
  sim::Simulation simulation(scene);
  simulation.run_until(run_for);  // a state with history: predictions, blocks, series
  const auto path = dir / "bench.checkpoint";
  double save = 0, write = 0, read = 0, restore = 0;
  std::size_t bytes = 0;
  for (int k = 0; k < repeat; ++k) {
    auto t = clock_type::now();
    io::Checkpoint c;
    c.state = simulation.save_state();
    save += ms_since(t);
    bytes = c.state.size();
    t = clock_type::now();
    io::write_checkpoint(path, c);
    write += ms_since(t);
    t = clock_type::now();
    const io::Checkpoint back = io::read_checkpoint(path);
    read += ms_since(t);
    t = clock_type::now();
    auto restored = sim::Simulation::restore(scene, back.state);
    restore += ms_since(t);
  }
  const double total = (save + write) / repeat;
  std::printf("| %s | %zu | %.2f | %.1f | %.1f | %.1f | %.1f | %.4f %% |\n", name.c_str(), simulation.size(),
              static_cast<double>(bytes) / 1e6, save / repeat, write / repeat, read / repeat, restore / repeat,
              100 * total / 300e3);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::vector<long long> sizes{1000000};
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--repeat") && a + 1 < argc) repeat = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--sizes") && a + 1 < argc) {
      sizes.clear();
      for (char* tok = std::strtok(argv[++a], ","); tok; tok = std::strtok(nullptr, ",")) sizes.push_back(std::atoll(tok));
    } else {
      std::fprintf(stderr, "usage: bench_checkpoint [--sizes N,N,...] [--repeat R]\n");
      return 2;
    }
  }
  const test::TempDir dir("bench-checkpoint");
  std::printf("| scene | disks | state (MB) | save (ms) | write (ms) | read (ms) | restore (ms) | share of a run at 300 s |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const char* name : {"r0.99_T1", "r0.60_T1"}) {
    const auto file = scene::load_scene_file(std::string(GRANMOVIE_SOURCE_DIR "/assets/scenes/paper/") + name + ".toml");
    measure(name, file.physics, 2.5, repeat, dir);
  }
  for (const long long n : sizes) {
    sim::Scene s;
    s.width = s.height = 1.0;
    s.species.push_back({"disk", std::sqrt(0.2 / (static_cast<double>(n) * std::numbers::pi)), n, {}, {}});
    s.duration = 1e9;
    s.profiles = sim::ProfileSpec{80, 1e-3, 16};
    measure("elastic, area fraction 0.2", s, 2e-4, repeat, dir);
  }
}
