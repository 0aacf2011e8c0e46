// Renderer speed: ms per frame at 1024^2 for 1,296 to 10^6 disks, with each
// disk pass (point sprites, the grid pass) and its RMS error against a
// 16x-supersampled frame, with the automatic choice, and render + PNG (our
// default: zlib level 1, run-length strategy, no filters; and libpng's
// default: level 6 with adaptive filters). Prints a table; asserts nothing.
// With --looks: instead, the cost of each colour mode, the colour bar and the
// profiles panel against the plain frame (colour by species, no margins) at
// 1,296 and 10^6 disks (or --disks), as frames of one sequence (a
// FrameHistory, as in a movie), each with its ratio to the plain frame of the
// same run: the looks drawn in turn, --repeat rounds of a few frames of each,
// each look's least time kept.
// The disks are in random order, or with --order z along a Z-order curve, as
// a simulation's runs store them.
// With --values: the per-disk values behind the local area fraction and the
// clusters alone (no GL), on one thread and on two, with the frame's disks
// in random order and along a Z-order curve.
//
//   build/bin/bench_render [--repeat K] [--looks [--order random|z] | --values] [--disks N,N,...]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "disk_values.hpp"
#include "spatial_order.hpp"
#include "granmovie/render/frame_history.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/sim/initial_state.hpp"
#include "temp_dir.hpp"

using namespace granmovie;
using bench::milliseconds;

namespace {

// Disks at area fraction 0.2 in a unit box: radius shrinks with N.
Frame random_frame(std::int64_t n) {
  sim::Scene scene;
  scene.width = scene.height = 1.0;
  const double a = std::sqrt(0.2 / (static_cast<double>(n) * std::numbers::pi));
  scene.species.push_back({"small", a, n - n / 10, {}, {}});
  scene.species.push_back({"large", 2 * a, n / 10, {}, {}});
  // Keep the paper's area fraction with 10 % large disks.
  const double scale = std::sqrt(0.2 / scene.area_fraction());
  for (auto& s : scene.species) s.radius *= scale;
  sim::Rng rng(1);
  const auto species = sim::species_list(scene);
  const auto r = sim::random_positions(scene, species, rng);
  Frame f;
  f.box = {1.0, 1.0};
  f.species = species;
  for (const auto& p : r) f.position.push_back({p.x(), p.y()});
  for (const auto& s : scene.species) f.species_radius.push_back(s.radius);
  f.reservoir_z = {0.1875, 0.6875};
  // Velocities (for speed and kinetic energy): Gaussian, unit variance per component.
  for (std::size_t i = 0; i < f.position.size(); ++i) f.velocity.push_back({rng.normal(), rng.normal()});
  f.species_mass = {1.0, 4.0};
  return f;
}

// The frame's disks renumbered along a Z-order curve over a 2^16 x 2^16
// grid of the box, as a simulation numbers them (and renumbers them at large
// N): disks near in space near in the file.
Frame in_z_order(const Frame& f) {
  std::vector<std::pair<std::uint64_t, std::size_t>> keys(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto cell = [](double u) { return static_cast<std::uint32_t>(std::clamp(u * 65536.0, 0.0, 65535.0)); };
    keys[i] = {sim::morton(cell(f.position[i][0] / f.box[0]), cell(f.position[i][1] / f.box[1])), i};
  }
  std::sort(keys.begin(), keys.end());
  Frame g = f;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    g.position[k] = f.position[keys[k].second];
    g.species[k] = f.species[keys[k].second];
    g.velocity[k] = f.velocity[keys[k].second];
  }
  return g;
}

// ms per frame of each look, and its ratio to the plain frame's.
void looks(render::Renderer& renderer, int repeat, const std::vector<std::int64_t>& sizes, bool z_order) {
  struct Look {
    const char* name;
    render::RenderStyle style;
  };
  std::vector<Look> list;
  render::RenderStyle plain;  // 1024 x 1024, colour by species
  list.push_back({"plain (species, no margins)", plain});
  const auto by = [&](const char* name, render::ColorBy mode, bool bar) {
    render::RenderStyle s = plain;
    s.color_by = mode;
    s.colorbar = bar;
    list.push_back({name, s});
  };
  by("speed", render::ColorBy::Speed, false);
  by("kinetic_energy", render::ColorBy::KineticEnergy, false);
  by("local_area_fraction", render::ColorBy::LocalAreaFraction, false);
  by("cluster (size)", render::ColorBy::Cluster, false);
  {
    render::RenderStyle s = plain;
    s.color_by = render::ColorBy::Cluster;
    s.cluster_colors = render::ClusterColors::Label;
    list.push_back({"cluster (label)", s});
  }
  by("speed + colour bar", render::ColorBy::Speed, true);
  {
    render::RenderStyle s = plain;
    s.layout = render::Layout::FrameAndProfiles;
    list.push_back({"species + profiles panel", s});
    s.panel = render::Panel::DensityAndTemperature;
    list.push_back({"species + panel with temperature", s});
  }
  // On a shared machine: the looks taken in turn, round after round, and each
  // look's fastest frame kept (the least disturbed by other work). Each turn
  // is a run of frames of one look, as a movie draws them, and its first frame
  // is not counted: it finds the caches full of the look before, which a
  // movie's frames never do.
  constexpr int run_of_frames = 4;
  std::printf("| disks | look | ms per frame (least of %d rounds of %d frames) | ratio to plain |\n|---:|---|---:|---:|\n",
              repeat, run_of_frames - 1);
  for (std::int64_t n : sizes) {
    Frame frame = z_order ? in_z_order(random_frame(n)) : random_frame(n);
    std::vector<render::FrameHistory> histories(list.size());
    std::vector<double> least(list.size(), 1e300);
    std::vector<render::Image> images(list.size());  // one per look: no look reallocates another's pages
    for (int round = 0; round <= repeat; ++round)  // round 0 warms up
      for (std::size_t k = 0; k < list.size(); ++k)
        for (int f = 0; f < run_of_frames; ++f) {
          frame.time += 0.02;  // a new frame of the sequence: the history takes each in
          const auto start = std::chrono::steady_clock::now();
          renderer.render(frame, list[k].style, images[k], &histories[k]);
          const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
          if (round > 0 && f > 0) least[k] = std::min(least[k], ms);
        }
    for (std::size_t k = 0; k < list.size(); ++k)
      std::printf("| %lld | %s | %.1f | %.2f |\n", static_cast<long long>(n), list[k].name, least[k], least[k] / least[0]);
    std::fflush(stdout);
  }
}

// ms (least of `repeat`) of the local area fractions and the clusters at
// their default reach (4 largest radii; a tenth of the smallest radius), and
// of the clusters at a gap of one smallest radius: in this gas, whose disks
// seldom touch, the default gap leaves nearly every disk alone, and the wider
// one makes the groups of a clustering gas (the union's work).
void values(int repeat, const std::vector<std::int64_t>& sizes) {
  std::printf("| disks | order | threads | local area fractions (ms) | clusters (ms) | clusters, gap = a_small (ms) |\n"
              "|---:|---|---:|---:|---:|---:|\n");
  std::vector<std::string> groups;
  for (std::int64_t n : sizes) {
    const Frame random = random_frame(n), spatial = in_z_order(random);
    const double largest = random.species_radius[1], smallest = random.species_radius[0];
    for (const auto& [frame, name] : {std::pair<const Frame*, const char*>{&random, "random"}, {&spatial, "Z-order"}})
      for (int threads : {1, 2}) {
        const std::size_t from = threads == 1 ? ~std::size_t{0} : 0;
        std::vector<double> fractions;
        render::detail::Clusters clusters, wide;
        double laf = 1e300, cl = 1e300, cl_wide = 1e300;
        for (int k = 0; k <= repeat; ++k) {  // k = 0 warms up
          const auto t0 = std::chrono::steady_clock::now();
          render::detail::local_area_fractions(*frame, 4 * largest, fractions, from);
          const auto t1 = std::chrono::steady_clock::now();
          render::detail::find_clusters(*frame, 0.1 * smallest, clusters, from);
          const auto t2 = std::chrono::steady_clock::now();
          render::detail::find_clusters(*frame, smallest, wide, from);
          const auto t3 = std::chrono::steady_clock::now();
          if (k == 0) continue;
          laf = std::min(laf, std::chrono::duration<double, std::milli>(t1 - t0).count());
          cl = std::min(cl, std::chrono::duration<double, std::milli>(t2 - t1).count());
          cl_wide = std::min(cl_wide, std::chrono::duration<double, std::milli>(t3 - t2).count());
        }
        std::printf("| %lld | %s | %d | %.2f | %.2f | %.2f |\n", static_cast<long long>(n), name, threads, laf, cl, cl_wide);
        std::fflush(stdout);
        if (frame == &random && threads == 1)
          groups.push_back(std::to_string(n) + " disks: " + std::to_string(clusters.size.size()) + " groups at the default gap, " +
                           std::to_string(wide.size.size()) + " at a_small");
      }
  }
  for (const auto& line : groups) std::printf("\n%s", line.c_str());
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 10;
  bool by_look = false, by_value = false, z_order = false;
  std::vector<std::int64_t> look_sizes{1296, 1000000};
  const auto usage = [] {
    std::fprintf(stderr, "usage: bench_render [--repeat K] [--looks [--order random|z] | --values] [--disks N,N,...]\n");
    return 2;
  };
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--repeat") && k + 1 < argc) {
      repeat = std::atoi(argv[++k]);
    } else if (!std::strcmp(argv[k], "--looks")) {
      by_look = true;
    } else if (!std::strcmp(argv[k], "--values")) {
      by_value = true;
    } else if (!std::strcmp(argv[k], "--order") && k + 1 < argc) {
      const char* order = argv[++k];
      if (std::strcmp(order, "random") && std::strcmp(order, "z")) return usage();
      z_order = !std::strcmp(order, "z");
    } else if (!std::strcmp(argv[k], "--disks") && k + 1 < argc) {
      look_sizes.clear();
      for (const char* p = argv[++k]; *p;) {
        char* end = nullptr;
        const long long n = std::strtoll(p, &end, 10);
        if (end == p || n < 1 || (*end && *end != ',')) return usage();
        look_sizes.push_back(n);
        p = *end ? end + 1 : end;
      }
    } else {
      return usage();
    }
  }
  if (repeat < 1 || (by_look && by_value)) return usage();
  if (by_value) {
    values(repeat, look_sizes);
    return 0;
  }
  render::Renderer renderer;
  if (by_look) {
    looks(renderer, repeat, look_sizes, z_order);
    return 0;
  }
  render::RenderStyle style;  // 1024 x 1024
  const granmovie::test::TempDir scratch("bench-render");
  const auto path = scratch / "bench.png";
  std::printf("| disks | sprites (ms) | grid pass (ms) | RMS error, sprites (levels) | RMS error, grid pass (levels) "
              "| render, automatic (ms) | render + PNG default (ms) | PNG bytes | render + PNG level 6 (ms) | PNG bytes |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::int64_t n : {1296LL, 10000LL, 30000LL, 100000LL, 300000LL, 1000000LL}) {
    const Frame frame = random_frame(n);
    render::RenderStyle sprites = style, grid = style, big = style;
    sprites.disk_pass = render::DiskPass::Sprites;
    grid.disk_pass = render::DiskPass::Grid;
    // The reference: drawn 4x larger with hard edges, 16 samples per pixel
    // (the same with either pass: hard-edged disks that do not overlap cover
    // each sample at most once).
    big.width = big.height = 4 * style.width;
    big.antialias = false;
    big.reservoir_width = 4 * style.reservoir_width;
    const render::Image reference = bench::downsample(renderer.render(frame, big), 4);
    render::Image a, b;
    const double sprite_ms = milliseconds(repeat, [&] { renderer.render(frame, sprites, a); });
    const double grid_ms = milliseconds(repeat, [&] { renderer.render(frame, grid, b); });
    const double sprite_error = render::compare_images(reference, a, 255).rms;
    const double grid_error = render::compare_images(reference, b, 255).rms;
    render::Image image;  // reused, as in the movie pipeline
    const double render_ms = milliseconds(repeat, [&] { renderer.render(frame, style, image); });
    render::PngOptions fast, slow;
    slow.compression = 6;
    slow.filters = true;
    slow.run_length = false;
    const double fast_ms = milliseconds(repeat, [&] {
      renderer.render(frame, style, image);
      render::write_png(path, image, fast);
    });
    const auto fast_bytes = std::filesystem::file_size(path);
    const double slow_ms = milliseconds(repeat, [&] {
      renderer.render(frame, style, image);
      render::write_png(path, image, slow);
    });
    const auto slow_bytes = std::filesystem::file_size(path);
    std::printf("| %lld | %.1f | %.1f | %.2f | %.2f | %.1f | %.1f | %ju | %.1f | %ju |\n", static_cast<long long>(n),
                sprite_ms, grid_ms, sprite_error, grid_error, render_ms, fast_ms, static_cast<std::uintmax_t>(fast_bytes),
                slow_ms, static_cast<std::uintmax_t>(slow_bytes));
    std::fflush(stdout);
  }
  std::filesystem::remove(path);
}
