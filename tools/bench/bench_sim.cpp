// Simulator speed: collisions per second on one core, of wall time and of the
// thread's CPU time (on a shared machine the CPU rate is the steadier one; the
// two agree when the machine is quiet), and the memory per particle. Prints a
// table; asserts nothing.
//
//   build/bin/bench_sim [--gas one-size|mixture|both|walls|RULE,RULE,...] [--sizes 1296,12960,...]
//                       [--after C] [--window W] [--repeat K]
//
// Gases (no frames, no samples: the engine alone):
//   one-size  elastic disks of one size at area fraction 0.2 in a unit box;
//   mixture   the paper's mixture (size ratio 2, mass ratio 8, N_L / N = 120 /
//             1296, area fraction 0.2032) at r = 0.9 with its two reservoir
//             lines (T2/T1 = 1), the box scaled with N: at N = 1296 it is the
//             paper's scene assets/scenes/paper/r0.90_T1.toml;
//   walls     the mixture in a box closed by walls all round (r_w = 0.9) under
//             gravity g = 50 m/s^2 (a scale height T / m_S g of half the box),
//             its floor vibrating at f = 100 Hz, Gamma = A omega^2 / g = 2: the
//             walls + gravity gas, every new rule at once.
// --gas also takes a list of the mixture's variants, one rule added at a
// time, to price each: paper (the mixture as it is), static-walls (walls all round, no gravity), gravity
// (the periodic box under gravity), walls-gravity (both), vibrated (the walls
// gas above), thermal (walls all round, the floor and ceiling thermal at
// T = 1, no gravity), rough (rough disks, beta = 0.4), rough-friction (and
// Walton's friction, mu = 0.2).
// And one-size gases with a radius spread, LAW-S (LAW uniform, gaussian or
// lognormal, S = sigma_a / <a> in [0, 0.5]): the one-size gas with each
// disk's radius drawn, the mean radius scaled to keep the area fraction 0.2
// (the law's mean squared radius), masses ~ a^3; "lognormal-0" is the
// one-size gas itself. What a spread costs per collision: the cells sized by
// the largest disk drawn hold more neighbours for each scan.
// It links granmovie::sim alone (it runs under valgrind, which the render
// libraries' dependencies do not).
// The rate is sustained: measured over a window of W collisions per particle
// (default 20) after C per particle (default 1) have gone by, set-up not
// counted; --after 10 --window 20 is "from 10 to 30 collisions per particle".
// Per collision it also prints what the other events of the window were: cell
// crossings, reservoir line crossings and stale predictions (the cost of an
// event is mostly its scan of neighbours, so these say where a change of the
// cells or the lines moves the rate).
// --look-ahead D,D,... measures each case at each depth of the event loop's
// look-ahead (0: off; default: the engine's own choice), and the last column
// gives the shares of the window's particle events by how many links of
// their chain of loads the look-ahead had asked for when they came due (0:
// not foreseen; 4: the particle, its cells and partner, its candidates and
// the partner's cells, the partner's candidates).
// With --repeat K the whole list is measured K times over, interleaved (every
// gas and size once, then again), and a second table gives per gas and size
// the median of the K rates, the slowest and fastest, and the median's ratio
// to that of the first size: on a machine whose speed drifts, the medians of
// interleaved runs are what the targets are read from.
//
//   build/bin/bench_sim --memory-latency [--sizes N,N,...]
//
// prints instead the time of a load that depends on the one before (a chase
// through a random cycle of 64-byte lines) in a working set of 300 bytes per
// particle for each N, about what the engine holds: the floor under the time
// of an event whose reads of a particle, its cells and its neighbours each
// wait for the one before. Beside it, the same with 2 to 16 chains advanced
// in turn (how many misses the processor keeps in flight: what a look-ahead
// can overlap), on huge pages (madvise), and a chain whose addresses are
// known ahead, prefetched 0, 4 or 16 loads before use.

#include <malloc.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <random>
#include <optional>
#include <string>
#include <vector>

#include "granmovie/sim/radius_distribution.hpp"
#include "granmovie/sim/simulation.hpp"

using namespace granmovie;

namespace {

double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

sim::Scene one_size(std::int64_t n) {
  sim::Scene s;
  s.width = s.height = 1.0;
  s.species.push_back({"disk", std::sqrt(0.2 / (static_cast<double>(n) * std::numbers::pi)), n, {}, {}});
  s.restitution = 1.0;
  s.duration = 1e9;
  return s;
}

// The paper's mixture, N disks in the paper's proportions and area fraction.
sim::Scene mixture(std::int64_t n) {
  sim::Scene s;
  const auto large = std::max<std::int64_t>(1, n * 120 / 1296);
  s.species.push_back({"small", 2.5e-4, n - large, {}, {}});
  s.species.push_back({"large", 5.0e-4, large, {}, {}});
  const double covered = std::numbers::pi * (static_cast<double>(n - large) * 2.5e-4 * 2.5e-4 +
                                             static_cast<double>(large) * 5e-4 * 5e-4);
  s.width = s.height = std::sqrt(covered / 0.2032);
  s.restitution = 0.9;
  s.tc = 1e-5;
  s.reservoirs.push_back({s.height * 15.0 / 80.0, 1.0, sim::SignMode::Random, {}});
  s.reservoirs.push_back({s.height * 55.0 / 80.0, 1.0, sim::SignMode::Random, {}});
  s.duration = 1e9;
  return s;
}

// The mixture with one or more of the rules beyond the paper's box.
sim::Scene mixture_with(std::int64_t n, const std::string& rules) {
  sim::Scene s = mixture(n);
  if (rules == "paper") return s;
  if (rules == "rough" || rules == "rough-friction") {  // rough disks: beta = 0.4 (and Walton's mu = 0.2)
    s.tangential_restitution = 0.4;
    if (rules == "rough-friction") s.friction = 0.2;
    return s;
  }
  const bool walls = rules != "gravity", gravity = rules == "gravity" || rules == "walls-gravity" || rules == "vibrated";
  if (walls) {
    s.boundary_x = s.boundary_z = sim::Boundary::Walls;
    for (auto& w : s.walls) w = sim::WallSpec{0.9, 0, 0, 0, {}};
  }
  if (gravity) s.gravity = {0, -50.0};
  if (rules == "vibrated") {
    const double omega = 2 * std::numbers::pi * 100;
    s.walls[0] = sim::WallSpec{0.9, 2 * 50.0 / (omega * omega), 100.0, 0.0, {}};
  }
  if (rules == "thermal") s.walls[0] = s.walls[1] = sim::WallSpec{1.0, 0, 0, 0, 1.0};
  return s;
}

// LAW-S: the law and the spread, or nullopt for another name.
std::optional<std::pair<sim::RadiusDistribution, double>> size_rule(const std::string& r) {
  const auto dash = r.find('-');
  if (dash == std::string::npos) return std::nullopt;
  const std::string law = r.substr(0, dash);
  char* end = nullptr;
  const double spread = std::strtod(r.c_str() + dash + 1, &end);
  if (*end != '\0' || end == r.c_str() + dash + 1 || !(spread >= 0 && spread <= 0.5)) return std::nullopt;
  if (law == "uniform") return std::pair{sim::RadiusDistribution::Uniform, spread};
  if (law == "gaussian") return std::pair{sim::RadiusDistribution::Gaussian, spread};
  if (law == "lognormal") return std::pair{sim::RadiusDistribution::Lognormal, spread};
  return std::nullopt;
}

sim::Scene spread_gas(std::int64_t n, sim::RadiusDistribution law, double spread) {
  sim::Scene s = one_size(n);
  auto& sp = s.species.front();
  sp.radius_distribution = law;
  sp.radius_spread = spread;
  // <a^2> of the law is (its radius)^2 times a factor of the spread alone.
  sp.radius *= sp.radius / std::sqrt(sim::radius_law(sp).mean_square());
  return s;
}

bool is_rule(const std::string& r) {
  return size_rule(r) || r == "paper" || r == "rough" || r == "rough-friction" || r == "static-walls" || r == "gravity" || r == "walls-gravity" || r == "vibrated" || r == "thermal";
}

struct Measurement {
  double collisions_per_second, collisions_per_cpu_second, events_per_second, bytes_per_particle;
  // Per collision, over the window: what the other events were.
  double cell_crossings, line_crossings, stale_events, wall_contacts;
  // The look-ahead (Simulation::set_look_ahead): the shares of the window's
  // particle events by how many links of theirs it had asked for (0: not
  // foreseen).
  std::vector<double> by_links;
};

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Runs until `target` collisions in small steps of simulated time.
void run_collisions(sim::Simulation& simulation, double count) {
  const auto target = static_cast<std::int64_t>(static_cast<double>(simulation.stats().collisions) + count);
  double dt = 1e-4;
  while (simulation.stats().collisions < target) {
    const auto c0 = simulation.stats().collisions;
    simulation.run_until(simulation.time() + dt);
    const auto done = simulation.stats().collisions - c0;
    // Aim at about a tenth of the rest per step.
    if (done > 0) dt *= std::clamp(0.1 * static_cast<double>(target - c0) / static_cast<double>(done), 0.5, 4.0);
    else dt *= 4;
  }
}

Measurement measure(const sim::Scene& scene, double after, double window, int depth) {
  malloc_trim(0);  // memory freed by the previous measurement back to the system
  const double before = resident_bytes();
  sim::Simulation simulation(scene);
  if (depth >= 0) simulation.set_look_ahead(static_cast<std::size_t>(depth));
  const double after_setup = resident_bytes();
  const auto n = static_cast<double>(simulation.size());
  run_collisions(simulation, after * n);
  const sim::RunStats s0 = simulation.stats();
  const auto c0 = s0.collisions;
  const auto e0 = s0.events;
  const std::vector<std::int64_t> a0 = simulation.look_ahead_events();
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  run_collisions(simulation, window * n);
  const double cpu = thread_cpu_seconds() - cpu_start;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const sim::RunStats& s1 = simulation.stats();
  const auto collisions = static_cast<double>(s1.collisions - c0);
  const std::vector<std::int64_t> a1 = simulation.look_ahead_events();
  double events = 0;
  const std::size_t L = a1.size();
  for (std::size_t k = 0; k < L; ++k) events += static_cast<double>(a1[k] - a0[k]);
  std::vector<double> by_links;
  for (std::size_t k = 0; k < L; ++k)
    by_links.push_back(events > 0 ? static_cast<double>(a1[k] - a0[k]) / events : 0.0);
  auto per_collision = [&](std::int64_t before_count, std::int64_t after_count) {
    return static_cast<double>(after_count - before_count) / collisions;
  };
  return {collisions / wall,
          collisions / cpu,
          static_cast<double>(s1.events - e0) / wall,
          (after_setup - before) / n,
          per_collision(s0.cell_crossings, s1.cell_crossings),
          per_collision(s0.reservoir_crossings, s1.reservoir_crossings),
          per_collision(s0.stale_events, s1.stale_events),
          per_collision(s0.wall_collisions, s1.wall_collisions),
          by_links};
}

void print(const char* gas, std::int64_t n, const Measurement& m) {
  std::printf("| %s | %lld | %.3g | %.3g | %.3g | %.2f / %.3f / %.2f / %.3f | %.0f |", gas, static_cast<long long>(n),
              m.collisions_per_second, m.collisions_per_cpu_second, m.events_per_second, m.cell_crossings,
              m.line_crossings, m.stale_events, m.wall_contacts, m.bytes_per_particle);
  for (std::size_t k = 0; k < m.by_links.size(); ++k) std::printf("%s%.2f", k ? " / " : " ", m.by_links[k]);
  std::printf(" |\n");
  std::fflush(stdout);
}

// ns per load in a working set of `bytes`, each load a random 64-byte line
// of it (one per line: no two loads share a line), in `chains` independent
// chains of dependent loads advanced in turn: with 1, the latency of one
// load; with more, how many misses the processor keeps in flight at once
// (what the event loop's look-ahead can hope to overlap). `huge`: the set on
// transparent huge pages (fewer TLB misses).
double dependent_load_ns(std::size_t bytes, std::size_t chains = 1, bool huge = false) {
  const std::size_t lines = std::max<std::size_t>(2, bytes / 64);
  const std::size_t size = lines * 64;
  auto* memory = static_cast<std::uint64_t*>(std::aligned_alloc(1 << 21, (size + (1 << 21) - 1) & ~std::size_t{(1 << 21) - 1}));
  if (huge) madvise(memory, size, MADV_HUGEPAGE);
  std::vector<std::uint32_t> order(lines);
  for (std::size_t k = 0; k < lines; ++k) order[k] = static_cast<std::uint32_t>(k);
  std::mt19937_64 random(1);
  std::shuffle(order.begin() + 1, order.end(), random);  // one cycle through every line
  for (std::size_t k = 0; k < lines; ++k) memory[order[k] * 8] = std::uint64_t{order[(k + 1) % lines]} * 8;
  std::uint64_t at = 0;
  for (std::size_t k = 0; k < lines; ++k) at = memory[at];  // every line touched once before the timing
  // The chains start evenly spaced along the cycle.
  std::array<std::uint64_t, 16> heads{};
  for (std::size_t c = 0; c < chains; ++c) heads[c] = std::uint64_t{order[c * lines / chains]} * 8;
  const std::size_t steps = 20'000'000 / chains;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < steps; ++k)
    for (std::size_t c = 0; c < chains; ++c) heads[c] = memory[heads[c]];
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  std::uint64_t sum = 0;
  for (std::size_t c = 0; c < chains; ++c) sum += heads[c];
  volatile std::uint64_t keep = sum;  // the chase is not optimised away
  (void)keep;
  std::free(memory);
  return ns / static_cast<double>(steps * chains);
}

// ns per load of a chain of dependent loads whose addresses are known
// ahead (a list), each prefetched `distance` loads before it is needed:
// what software prefetching recovers of the latency on this machine.
double prefetched_load_ns(std::size_t bytes, std::size_t distance) {
  const std::size_t lines = std::max<std::size_t>(2, bytes / 64);
  std::vector<std::uint64_t> memory(lines * 8, 0);
  std::vector<std::uint32_t> order(lines);
  for (std::size_t k = 0; k < lines; ++k) order[k] = static_cast<std::uint32_t>(k * 8);
  std::mt19937_64 random(2);
  std::shuffle(order.begin(), order.end(), random);
  volatile std::uint64_t zero_source = 0;
  const std::uint64_t zero = zero_source;  // unknown to the compiler: the loads stay dependent
  std::uint64_t value = 0;
  for (std::size_t k = 0; k < lines; ++k) value += memory[order[k]];
  const std::size_t steps = std::min<std::size_t>(lines, 4'000'000);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < steps; ++k) {
    if (distance > 0 && k + distance < steps) __builtin_prefetch(&memory[order[k + distance]]);
    value = memory[order[k] + (value & zero)];
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  volatile std::uint64_t keep = value;
  (void)keep;
  return ns / static_cast<double>(steps);
}

}  // namespace

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

int main(int argc, char** argv) {
  double after = 1, window = 20;
  int repeat = 1;
  std::vector<std::int64_t> sizes{1296, 12960, 129600, 1000000};
  std::string gas = "both";
  bool latency = false;
  std::vector<int> depths{-1};  // -1: the engine's own choice
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--memory-latency")) latency = true;
    else if (!std::strcmp(argv[a], "--after") && a + 1 < argc) after = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--window") && a + 1 < argc) window = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--per-particle") && a + 1 < argc) window = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--gas") && a + 1 < argc) gas = argv[++a];
    else if (!std::strcmp(argv[a], "--repeat") && a + 1 < argc) repeat = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--look-ahead") && a + 1 < argc) {
      depths.clear();
      for (char* tok = std::strtok(argv[++a], ","); tok; tok = std::strtok(nullptr, ",")) depths.push_back(std::atoi(tok));
    }
    else if (!std::strcmp(argv[a], "--sizes") && a + 1 < argc) {
      sizes.clear();
      for (char* tok = std::strtok(argv[++a], ","); tok; tok = std::strtok(nullptr, ",")) sizes.push_back(std::atoll(tok));
    } else {
      std::fprintf(stderr,
                   "usage: bench_sim [--gas one-size|mixture|both|walls|RULE,...] [--sizes N,N,...] [--after C] "
                   "[--window W] "
                   "[--repeat K] [--look-ahead D,D,...]\n       bench_sim --memory-latency [--sizes N,N,...]\n");
      return 2;
    }
  }
  if (latency) {
    // One chain is the latency; more chains show how many misses overlap;
    // a chain whose addresses are known ahead, prefetched d loads before
    // use, shows what software prefetching recovers.
    const std::array<std::size_t, 5> chains{1, 2, 4, 8, 16};
    const std::array<std::size_t, 3> distances{0, 4, 16};
    std::printf("| N | working set (300 bytes a particle) | pages |");
    for (auto c : chains) std::printf(" %zu chain%s |", c, c > 1 ? "s" : "");
    for (auto d : distances) std::printf(" list, prefetched %zu ahead |", d);
    std::printf("\n|---:|---:|---|");
    for (std::size_t k = 0; k < chains.size() + distances.size(); ++k) std::printf("---:|");
    std::printf("\n");
    for (auto n : sizes)
      for (const bool huge : {false, true}) {
        const auto bytes = static_cast<std::size_t>(n) * 300;
        std::printf("| %lld | %.1f MB | %s |", static_cast<long long>(n), static_cast<double>(bytes) / 1e6,
                    huge ? "huge (madvise)" : "4 KiB");
        for (auto c : chains) std::printf(" %.1f |", dependent_load_ns(bytes, c, huge));
        for (auto d : distances) {
          if (huge) std::printf(" |");
          else std::printf(" %.1f |", prefetched_load_ns(bytes, d));
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    std::printf("\n(ns per load)\n");
    return 0;
  }
  // The mixture's variants asked for (--gas walls is the vibrated one).
  std::vector<std::string> rules;
  if (gas == "walls") rules.push_back("vibrated");
  if (gas != "one-size" && gas != "mixture" && gas != "both" && gas != "walls") {
    std::string list = gas;
    for (char* tok = std::strtok(list.data(), ","); tok; tok = std::strtok(nullptr, ",")) rules.push_back(tok);
    for (const auto& r : rules)
      if (!is_rule(r)) {
        std::fprintf(stderr,
                     "bench_sim: --gas must be one-size, mixture, both, walls or a list of static-walls, gravity, "
                     "walls-gravity, vibrated, thermal, paper, LAW-S (uniform, gaussian, lognormal; S in [0, 0.5])\n");
        return 2;
      }
  }
  if (repeat < 1) {
    std::fprintf(stderr, "bench_sim: --repeat must be 1 or more\n");
    return 2;
  }
  std::printf("collisions per particle: %g before, %g measured\n\n", after, window);
  std::printf("| gas | N | collisions/s | collisions/CPU-s | events/s | per collision: cell / line crossings / stale "
              "/ wall contacts | bytes/particle | events by links fetched ahead: 0 / 1 / 2 / 3 / 4 |\n|---|---:|---:|---:|---:|---:|---:|---:|\n");
  struct Case {
    std::string gas;
    std::int64_t n;
    bool mixed;
    std::string rule;  // a variant of the mixture, or empty
    int depth;
    std::vector<double> rates;
  };
  std::vector<Case> cases;
  const bool depth_asked = depths != std::vector<int>{-1};
  for (auto n : sizes)
    for (const int depth : depths) {
      if (depth < -1 || depth > 8) {
        std::fprintf(stderr, "bench_sim: --look-ahead takes depths from 0 to 8\n");
        return 2;
      }
      const std::string ahead = depth_asked ? ", look-ahead " + std::to_string(depth) : "";
      if (rules.empty()) {
        if (gas != "mixture") cases.push_back({"one size, area fraction 0.2" + ahead, n, false, "", depth, {}});
        if (gas != "one-size") cases.push_back({"paper mixture, r = 0.9" + ahead, n, true, "", depth, {}});
      }
      for (const auto& r : rules)
        cases.push_back({(size_rule(r) ? "one size, " : "mixture, ") + r + ahead, n, true, r, depth, {}});
    }
  for (int round = 0; round < repeat; ++round)
    for (Case& c : cases) {
      const auto sized = size_rule(c.rule);
      const sim::Scene scene = sized            ? spread_gas(c.n, sized->first, sized->second)
                               : !c.rule.empty() ? mixture_with(c.n, c.rule)
                               : c.mixed         ? mixture(c.n)
                                                 : one_size(c.n);
      const Measurement m = measure(scene, after, window, c.depth);
      print(c.gas.c_str(), c.n, m);
      c.rates.push_back(m.collisions_per_second);
    }
  if (repeat == 1) return 0;
  std::printf("\n| gas | N | median collisions/s (%d runs) | slowest | fastest | median / median at N = %lld |\n"
              "|---|---:|---:|---:|---:|---:|\n",
              repeat, static_cast<long long>(sizes.front()));
  for (const Case& c : cases) {
    const auto first = std::find_if(cases.begin(), cases.end(), [&](const Case& d) { return d.gas == c.gas; });
    std::printf("| %s | %lld | %.4g | %.4g | %.4g | %.3f |\n", c.gas.c_str(), static_cast<long long>(c.n), median(c.rates),
                *std::min_element(c.rates.begin(), c.rates.end()), *std::max_element(c.rates.begin(), c.rates.end()),
                median(c.rates) / median(first->rates));
  }
}
