#include "granmovie/io/sweep_merge.hpp"

#include <cmath>
#include <limits>
#include <system_error>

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
  std::vector<std::int64_t> collisions(P * K, -1), complete(P * K, 0);
  std::int64_t total_collisions = 0;
  for (std::size_t p = 0; p < P; ++p) {
    std::string words;
    for (const auto& w : sweep.point_overrides(p)) words += (words.empty() ? "" : " ") + w;
    overrides.push_back(words);
    SeedAverage dens(S * B), temp(S * B), scal(2 + S);
    // Two passes over the point's complete runs: the means, then the spread.
    std::vector<std::pair<std::size_t, std::filesystem::path>> merged;
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t r = p * K + k;
      seeds.push_back(sweep.seeds[k]);
      const SweepRunFile file = runs(r);
      const RunFileStatus status = run_file_status(file.path);
      if (status.kind == RunFileKind::Damaged)
        throw IoError(file.path.string() + ": a damaged run file (" + status.reason +
                      "): the sweep without --merge makes it anew");
      if (status.kind == RunFileKind::NotRunFile)
        throw IoError(file.path.string() + ": not a granmovie run file (" + status.reason +
                      "): remove it, and the sweep without --merge makes the run");
      if (status.kind != RunFileKind::Complete) continue;
      if (!status.complete_run_of(file.scene))
        throw IoError(file.path.string() + ": a run of another scene than the sweep's (the sweep file changed since "
                      "it was made): use another -o folder, or remove it");
      merged.emplace_back(r, file.path);
    }
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& [r, path] : merged) {
        const RunReader run(path);
        const auto profiles = run.profiles();
        if (B > 0 && (profiles.bins != static_cast<int>(B) || profiles.species != static_cast<int>(S)))
          throw IoError(path.string() + ": its profiles do not have the sweep's shape");
        const RunScalars sc = scalars_of(run.series(), S, static_cast<double>(run.particle_count()));
        if (pass == 0) {
          dens.add(profiles.density);
          temp.add(profiles.temperature);
          scal.add(sc.values);
          if (z.empty()) z = profiles.z;
          const auto stats = run.stats();
          collisions[r] = stats.collisions;
          complete[r] = 1;
          total_collisions += stats.collisions;
          ++merge.complete;
        } else {
          dens.add_spread(profiles.density);
          temp.add_spread(profiles.temperature);
          scal.add_spread(sc.values);
        }
      }
    dens.mean_into(density);
    dens.error_into(density_error);
    temp.mean_into(temperature);
    temp.error_into(temperature_error);
    scal.mean_into(scalars);
    scal.error_into(scalars_error);
  }
  if (merge.complete == 0)
    throw IoError(out.string() + ": none of the sweep's " + std::to_string(merge.runs) +
                  " runs is complete: nothing to merge (no file written)");
  if (z.empty() && B > 0)
    for (std::size_t b = 0; b < B; ++b) z.push_back((static_cast<double>(b) + 0.5) * first.height / static_cast<double>(B));

  const std::string context = out.string();
  std::filesystem::path partial = out;
  partial += ".partial";
  // A merge that cannot be finished (a full disk, a file size limit) leaves
  // no part of itself behind.
  files::RemoveUnlessRenamed cleanup(partial);
  {
    Handle file = create_file(partial, "granmovie-sweep", sweep_format_version, context);
    write_attribute(file, "sweep", sweep.text, context);
    write_attribute(file, "complete", static_cast<long long>(merge.complete == merge.runs ? 1 : 0), context);
    Handle points = make_group(file, "points", context);
    write_strings(points, "overrides", overrides, context);
    write_dataset(points, "seeds", {P, K}, seeds, context);
    write_dataset(points, "collisions", {P, K}, collisions, context);
    write_dataset(points, "complete", {P, K}, complete, context);
    Handle species = make_group(file, "species", context);
    std::vector<std::string> names;
    for (const auto& sp : first.species) names.push_back(sp.name);
    write_strings(species, "name", names, context);
    if (B > 0) {
      Handle g = make_group(file, "profiles", context);
      write_dataset(g, "z", {B}, z, context);
      write_dataset(g, "density", {P, S, B}, density, context);
      write_dataset(g, "density_error", {P, S, B}, density_error, context);
      write_dataset(g, "temperature", {P, S, B}, temperature, context);
      write_dataset(g, "temperature_error", {P, S, B}, temperature_error, context);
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
