#include "granmovie/io/sweep_merge.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <system_error>

#include "granmovie/analysis/measures.hpp"

#include "granmovie/files/output_files.hpp"
#include "granmovie/io/run_file_status.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/run_writer.hpp"
#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Mean and standard error over seeds, element by element: sums in seed order,
// so the result depends on the run files only.
struct SeedAverage {
  std::vector<double> sum, squares;
  std::vector<std::size_t> count;
  explicit SeedAverage(std::size_t size) : sum(size, 0.0), squares(size, 0.0), count(size, 0) {}
  void add(const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size() && i < sum.size(); ++i)
      if (std::isfinite(values[i])) {
        sum[i] += values[i];
        ++count[i];
      }
  }
  // Second pass for the spread, about the mean (no cancellation).
  void add_spread(const std::vector<double>& values) {
    for (std::size_t i = 0; i < values.size() && i < sum.size(); ++i)
      if (std::isfinite(values[i])) {
        const double d = values[i] - sum[i] / static_cast<double>(count[i]);
        squares[i] += d * d;
      }
  }
  void mean_into(std::vector<double>& out) const {
    for (std::size_t i = 0; i < sum.size(); ++i) out.push_back(count[i] > 0 ? sum[i] / static_cast<double>(count[i]) : nan);
  }
  void error_into(std::vector<double>& out) const {
    for (std::size_t i = 0; i < sum.size(); ++i) {
      const auto k = static_cast<double>(count[i]);
      out.push_back(count[i] > 1 ? std::sqrt(squares[i] / (k - 1) / k) : nan);
    }
  }
};

// Per-run scalars from the series: the time-averaged pressure and species
// temperatures, and collisions per particle per second over the recording.
struct RunScalars {
  std::vector<double> values;  // pressure, collision rate, then a temperature per species
};

RunScalars scalars_of(const sim::Series& series, std::size_t species, double particles) {
  RunScalars r;
  r.values.assign(2 + species, nan);
  const std::size_t m = series.time.size();
  if (m == 0) return r;
  double pressure = 0;
  for (double p : series.pressure) pressure += p;
  r.values[0] = pressure / static_cast<double>(m);
  if (m > 1 && series.time[m - 1] > series.time[0])
    r.values[1] = static_cast<double>(series.collisions[m - 1] - series.collisions[0]) /
                  (series.time[m - 1] - series.time[0]) / particles;
  for (std::size_t k = 0; k < species; ++k) {
    double t = 0;
    for (std::size_t j = 0; j < m; ++j) t += series.temperature[j * species + k];
    r.values[2 + k] = t / static_cast<double>(m);
  }
  return r;
}

// Rough disks: the time average of each species' <I w^2> over the series
// (NaN for a run without spins).
std::vector<double> rotational_mean(const sim::Series& series, std::size_t species) {
  std::vector<double> out(species, nan);
  const std::size_t m = series.time.size();
  if (m == 0 || series.rotational_temperature.size() != m * species) return out;
  for (std::size_t k = 0; k < species; ++k) {
    double t = 0;
    for (std::size_t j = 0; j < m; ++j) t += series.rotational_temperature[j * species + k];
    out[k] = t / static_cast<double>(m);
  }
  return out;
}

// /points/axes/KEY [P]: each point's value of each key its axes or
// [[points]] tables set ([set]'s where a point does not set it), as numbers
// when every value given is a TOML number (NaN where none is), else as their
// TOML text (strings keep their quotes, a scene is its path; empty where none).
void write_axes(hid_t points, const scene::SweepFile& sweep, const std::string& context) {
  Handle axes = make_group(points, "axes", context);
  const std::size_t P = sweep.points();
  std::vector<std::string> keys;
  for (const auto& axis : sweep.axes) keys.push_back(axis.key);
  for (const auto& point : sweep.listed)
    for (const auto& w : point.words)
      if (const std::string key = w.substr(0, w.find('=')); std::find(keys.begin(), keys.end(), key) == keys.end())
        keys.push_back(key);
  // Where a point does not set a key, [set]'s value, if it has one.
  std::vector<std::string> fixed(keys.size());
  for (const auto& w : sweep.set) {
    const std::size_t eq = w.find('=');
    const auto at = static_cast<std::size_t>(std::find(keys.begin(), keys.end(), w.substr(0, eq)) - keys.begin());
    if (at < keys.size()) fixed[at] = w.substr(eq + 1);
  }
  std::vector<std::vector<std::string>> text(keys.size(), std::vector<std::string>(P));
  for (std::size_t k = 0; k < keys.size(); ++k) std::fill(text[k].begin(), text[k].end(), fixed[k]);
  for (std::size_t p = 0; p < P; ++p)
    for (const auto& w : sweep.point_overrides(p)) {
      const std::size_t eq = w.find('=');
      const auto at = static_cast<std::size_t>(std::find(keys.begin(), keys.end(), w.substr(0, eq)) - keys.begin());
      text[at][p] = w.substr(eq + 1);
    }
  for (std::size_t k = 0; k < keys.size(); ++k) {
    std::vector<double> numbers(P, nan);
    bool numeric = keys[k] != "scene";
    for (std::size_t p = 0; p < P && numeric; ++p) {
      if (text[k][p].empty()) continue;
      std::string digits;
      for (const char c : text[k][p])
        if (c != '_') digits += c;  // TOML's 1_000
      const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), numbers[p]);
      numeric = error == std::errc() && end == digits.data() + digits.size();
    }
    if (numeric) write_dataset(axes, keys[k], {P}, numbers, context);
    else write_strings(axes, keys[k], text[k], context);
  }
}

}  // namespace

SweepMerge merge_sweep(const scene::SweepFile& sweep, const scene::SceneFile& shape, const SweepRunFiles& runs,
                       const std::filesystem::path& out, int workers, double wall_seconds) {
  quiet_errors();
  const std::size_t P = sweep.points(), K = sweep.seeds.size();
  const sim::Scene& first = shape.physics;
  const std::size_t S = first.species.size();
  const std::size_t B = first.profiles ? static_cast<std::size_t>(first.profiles->bins) : 0;

  SweepMerge merge;
  merge.runs = P * K;
  std::vector<std::int64_t> seeds;
  std::vector<std::string> overrides;
  std::vector<double> z, density, density_error, temperature, temperature_error, scalars, scalars_error;
  // Rough disks' <I w^2>: the profiles and the series' time average, where a
  // point's runs have them (an axis over beta may make some points smooth:
  // NaN there); written only when some run has them.
  std::vector<double> rotational, rotational_error, rotational_scalars, rotational_scalars_error;
  bool rotational_profiles = false, rotational_series = false;
  std::vector<std::int64_t> collisions(P * K, -1), complete(P * K, 0);
  std::int64_t total_collisions = 0;
  // Per run: the paper's measures, the collision rate and the TC model's
  // share of the collisions ([P, K], NaN where a run was not merged), and
  // the profiles ([P, K, S, B]), written point by point so that a sweep of
  // 10^6 runs never holds them all.
  std::vector<double> run_segregation(P * K, nan), run_clustering(P * K, nan), run_rate(P * K, nan),
      run_tc_share(P * K, nan);
  const analysis::SpeciesPair pair = analysis::small_and_large([&] {
    std::vector<double> radii;
    for (const auto& sp : first.species) radii.push_back(sp.radius);
    return radii;
  }());
  const bool segregation = B > 0 && first.species[pair.small].radius < first.species[pair.large].radius;

  const std::string context = out.string();
  std::filesystem::path partial = out;
  partial += ".partial";
  // A merge that cannot be finished (a full disk, a file size limit) leaves
  // no part of itself behind.
  files::RemoveUnlessRenamed cleanup(partial);
  {
    Handle file = create_file(partial, "granmovie-sweep", sweep_format_version, context);
    Handle points = make_group(file, "points", context);
    std::optional<Handle> profiles_group, density_runs, temperature_runs, rotational_runs;
    const std::vector<hsize_t> run_profile_dims{P, K, S, B};
    if (B > 0) {
      profiles_group = make_group(file, "profiles", context);
      density_runs = create_filled_dataset(*profiles_group, "density_runs", run_profile_dims, nan, context);
      temperature_runs = create_filled_dataset(*profiles_group, "temperature_runs", run_profile_dims, nan, context);
    }
    for (std::size_t p = 0; p < P; ++p) {
      std::vector<double> point_density(B > 0 ? K * S * B : 0, nan), point_temperature(B > 0 ? K * S * B : 0, nan),
          point_rotational(B > 0 ? K * S * B : 0, nan);
      std::string words;
      for (const auto& w : sweep.point_overrides(p)) words += (words.empty() ? "" : " ") + w;
      overrides.push_back(words);
      SeedAverage dens(S * B), temp(S * B), scal(2 + S), rot(S * B), rot_scal(S);
      // Two passes over the point's complete runs: the means, then the spread.
      std::vector<std::pair<std::size_t, std::filesystem::path>> merged;
      for (std::size_t k = 0; k < K; ++k) {
        const std::size_t r = p * K + k;
        seeds.push_back(sweep.seeds[k]);
        const SweepRunFile run_file = runs(r);
        const RunFileStatus status = run_file_status(run_file.path);
        if (status.kind == RunFileKind::Damaged)
          throw IoError(run_file.path.string() + ": a damaged run file (" + status.reason +
                        "): the sweep without --merge makes it anew");
        if (status.kind == RunFileKind::NotRunFile)
          throw IoError(run_file.path.string() + ": not a granmovie run file (" + status.reason +
                        "): remove it, and the sweep without --merge makes the run");
        if (status.kind != RunFileKind::Complete) continue;
        if (!status.complete_run_of(run_file.scene))
          throw IoError(run_file.path.string() + ": a run of another scene than the sweep's (the sweep file changed since "
                        "it was made): use another -o folder, or remove it");
        merged.emplace_back(r, run_file.path);
      }
      for (int pass = 0; pass < 2; ++pass)
        for (const auto& [r, path] : merged) {
          const RunReader run(path);
          const auto profiles = run.profiles();
          if (B > 0 && (profiles.bins != static_cast<int>(B) || profiles.species != static_cast<int>(S)))
            throw IoError(path.string() + ": its profiles do not have the sweep's shape");
          const sim::Series series = run.series();
          const RunScalars sc = scalars_of(series, S, static_cast<double>(run.particle_count()));
          const std::vector<double> rot_sc = rotational_mean(series, S);
          if (pass == 0) {
            const std::size_t k = r - p * K;
            if (B > 0) {
              std::copy(profiles.density.begin(), profiles.density.end(), point_density.begin() + static_cast<std::ptrdiff_t>(k * S * B));
              std::copy(profiles.temperature.begin(), profiles.temperature.end(),
                        point_temperature.begin() + static_cast<std::ptrdiff_t>(k * S * B));
              if (profiles.rotational_temperature.size() == S * B) {
                std::copy(profiles.rotational_temperature.begin(), profiles.rotational_temperature.end(),
                          point_rotational.begin() + static_cast<std::ptrdiff_t>(k * S * B));
                rotational_profiles = true;
              }
            }
            if (!series.rotational_temperature.empty()) rotational_series = true;
            if (segregation) {
              const auto row = [&](std::size_t sp) {
                return std::vector<double>(profiles.density.begin() + static_cast<std::ptrdiff_t>(sp * B),
                                           profiles.density.begin() + static_cast<std::ptrdiff_t>((sp + 1) * B));
              };
              run_segregation[r] = analysis::segregation_strength(row(pair.small), row(pair.large));
            }
            if (!run.frame_times().empty()) {
              analysis::ClusteringAccumulator c;
              for (std::size_t f = 0; f < run.frame_times().size(); ++f) c.add(run.frame(f));
              run_clustering[r] = c.result().value;
            }
            run_rate[r] = sc.values[1];
            const auto stats = run.stats();
            if (stats.collisions + stats.wall_collisions > 0)
              run_tc_share[r] = static_cast<double>(stats.tc_elastic) / static_cast<double>(stats.collisions + stats.wall_collisions);
            dens.add(profiles.density);
            temp.add(profiles.temperature);
            scal.add(sc.values);
            rot.add(profiles.rotational_temperature);
            rot_scal.add(rot_sc);
            if (z.empty()) z = profiles.z;
            collisions[r] = stats.collisions;
            complete[r] = 1;
            total_collisions += stats.collisions;
            ++merge.complete;
          } else {
            dens.add_spread(profiles.density);
            temp.add_spread(profiles.temperature);
            scal.add_spread(sc.values);
            rot.add_spread(profiles.rotational_temperature);
            rot_scal.add_spread(rot_sc);
          }
        }
      if (B > 0) {
        write_row(*density_runs, run_profile_dims, p, point_density, "profiles/density_runs", context);
        write_row(*temperature_runs, run_profile_dims, p, point_temperature, "profiles/temperature_runs", context);
        // Made at the first point with rough runs (the points before have none: NaN).
        if (rotational_profiles && !rotational_runs)
          rotational_runs =
              create_filled_dataset(*profiles_group, "rotational_temperature_runs", run_profile_dims, nan, context);
        if (rotational_runs)
          write_row(*rotational_runs, run_profile_dims, p, point_rotational, "profiles/rotational_temperature_runs",
                    context);
      }
      dens.mean_into(density);
      dens.error_into(density_error);
      temp.mean_into(temperature);
      temp.error_into(temperature_error);
      scal.mean_into(scalars);
      scal.error_into(scalars_error);
      rot.mean_into(rotational);
      rot.error_into(rotational_error);
      rot_scal.mean_into(rotational_scalars);
      rot_scal.error_into(rotational_scalars_error);
    }
    if (merge.complete == 0)
      throw IoError(out.string() + ": none of the sweep's " + std::to_string(merge.runs) +
                    " runs is complete: nothing to merge (no file written)");
    if (z.empty() && B > 0)
      for (std::size_t b = 0; b < B; ++b) z.push_back((static_cast<double>(b) + 0.5) * first.height / static_cast<double>(B));

    write_attribute(file, "sweep", sweep.text, context);
    write_attribute(file, "complete", static_cast<long long>(merge.complete == merge.runs ? 1 : 0), context);
    write_strings(points, "overrides", overrides, context);
    write_axes(points, sweep, context);
    write_dataset(points, "segregation", {P, K}, run_segregation, context);
    write_dataset(points, "clustering", {P, K}, run_clustering, context);
    write_dataset(points, "collision_rate", {P, K}, run_rate, context);
    write_dataset(points, "tc_elastic_share", {P, K}, run_tc_share, context);
    write_dataset(points, "seeds", {P, K}, seeds, context);
    write_dataset(points, "collisions", {P, K}, collisions, context);
    write_dataset(points, "complete", {P, K}, complete, context);
    Handle species = make_group(file, "species", context);
    std::vector<std::string> names;
    for (const auto& sp : first.species) names.push_back(sp.name);
    write_strings(species, "name", names, context);
    if (B > 0) {
      const Handle& g = *profiles_group;
      write_dataset(g, "z", {B}, z, context);
      write_dataset(g, "density", {P, S, B}, density, context);
      write_dataset(g, "density_error", {P, S, B}, density_error, context);
      write_dataset(g, "temperature", {P, S, B}, temperature, context);
      write_dataset(g, "temperature_error", {P, S, B}, temperature_error, context);
      if (rotational_profiles) {
        write_dataset(g, "rotational_temperature", {P, S, B}, rotational, context);
        write_dataset(g, "rotational_temperature_error", {P, S, B}, rotational_error, context);
      }
    }
    if (first.series_interval) {
      Handle g = make_group(file, "scalars", context);
      std::vector<double> pressure, pressure_error, rate, rate_error, temp, temp_error;
      for (std::size_t p = 0; p < P; ++p) {
        const std::size_t at = p * (2 + S);
        pressure.push_back(scalars[at]);
        pressure_error.push_back(scalars_error[at]);
        rate.push_back(scalars[at + 1]);
        rate_error.push_back(scalars_error[at + 1]);
        for (std::size_t k = 0; k < S; ++k) {
          temp.push_back(scalars[at + 2 + k]);
          temp_error.push_back(scalars_error[at + 2 + k]);
        }
      }
      write_dataset(g, "pressure", {P}, pressure, context);
      write_dataset(g, "pressure_error", {P}, pressure_error, context);
      write_dataset(g, "collision_rate", {P}, rate, context);
      write_dataset(g, "collision_rate_error", {P}, rate_error, context);
      write_dataset(g, "temperature", {P, S}, temp, context);
      write_dataset(g, "temperature_error", {P, S}, temp_error, context);
      if (rotational_series) {
        write_dataset(g, "rotational_temperature", {P, S}, rotational_scalars, context);
        write_dataset(g, "rotational_temperature_error", {P, S}, rotational_scalars_error, context);
      }
    }
    Handle stats = make_group(file, "stats", context);
    write_attribute(stats, "runs", static_cast<long long>(merge.complete), context);
    write_attribute(stats, "collisions", static_cast<long long>(total_collisions), context);
    write_attribute(stats, "wall_seconds", wall_seconds, context);
    write_attribute(stats, "workers", static_cast<long long>(workers), context);
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), context, "flush");
  }
  try {
    files::move_into_place(partial, files::output_target(out), true);
  } catch (const files::FileError& e) {
    throw IoError(context + ": " + e.what());
  }
  cleanup.renamed();
  merge.written = out;
  return merge;
}

}  // namespace granmovie::io
