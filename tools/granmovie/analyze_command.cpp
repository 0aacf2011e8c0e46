// granmovie analyze RUN.h5|SWEEP.h5 -o OUT.h5 [--csv DIR] [--frames K:L] [--rdf] [--clusters] [--msd] [--velocities] [--measures]
// Measurements over a run's stored frames (granmovie::analysis), as arrays in
// an HDF5 file (docs/analysis.md) and, with --csv, as tables: the radial
// distribution function per species pair, cluster statistics, the mean
// squared displacement, velocity distributions against the Maxwellian, and
// the paper's measures S and C. Without a measurement flag, all of them.
// The frames are read one at a time: a run of any length fits in memory.

#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "granmovie/analysis/clusters.hpp"
#include "granmovie/analysis/measures.hpp"
#include "granmovie/analysis/msd.hpp"
#include "granmovie/analysis/rdf.hpp"
#include "granmovie/analysis/velocities.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/analysis_file.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/sweep_reader.hpp"
#include "run_files.hpp"
#include "text_output.hpp"

namespace granmovie::tools {
namespace {

struct AnalyzeOptions {
  std::string run, output, csv, frames;
  bool rdf = false, clusters = false, msd = false, velocities = false, measures = false;
  double rdf_max = 0, rdf_bin_width = 0, cluster_gap = 0;
  bool any() const { return rdf || clusters || msd || velocities || measures; }
};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

// The tables of --csv DIR, one per measurement, in long form (one value a row).
void write_tables(const std::filesystem::path& dir, const io::AnalysisFile& a) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UsageError("--csv " + dir.string() + ": cannot make the folder: " + error.message());
  const std::size_t S = a.species.size();
  if (a.rdf) {
    std::string t = "species_a,species_b,r_m,g,pairs\n";
    for (std::size_t i = 0; i < S; ++i)
      for (std::size_t j = 0; j < S; ++j)
        for (std::size_t k = 0; k < a.rdf->bins(); ++k)
          t += a.species[i] + "," + a.species[j] + "," + number(a.rdf->r[k]) + "," + number(a.rdf->at(i, j, k)) + "," +
               std::to_string(a.rdf->pairs[(i * S + j) * a.rdf->bins() + k]) + "\n";
    write_text_file(dir / "rdf.csv", t);
  }
  if (a.clusters) {
    std::string t = "frame,time_s,clusters,mean_size,largest\n";
    for (std::size_t f = 0; f < a.frame_time.size(); ++f)
      t += std::to_string(a.first_frame + static_cast<std::int64_t>(f)) + "," + number(a.frame_time[f]) + "," +
           std::to_string(a.clusters->count[f]) + "," + number(a.clusters->mean_size[f]) + "," +
           std::to_string(a.clusters->largest[f]) + "\n";
    write_text_file(dir / "clusters.csv", t);
  }
  if (a.msd) {
    std::string t = "frame,time_s,species,msd_m2\n";
    for (std::size_t f = 0; f < a.msd->time.size(); ++f)
      for (std::size_t s = 0; s < S; ++s)
        t += std::to_string(a.first_frame + static_cast<std::int64_t>(f)) + "," + number(a.msd->time[f]) + "," +
             a.species[s] + "," + number(a.msd->value[f * S + s]) + "\n";
    write_text_file(dir / "msd.csv", t);
  }
  if (a.velocities) {
    std::string t = "species,vx_m_per_s,density,maxwellian\n";
    const std::size_t V = a.velocities->bins;
    for (std::size_t s = 0; s < S; ++s)
      for (std::size_t k = 0; k < V; ++k)
        t += a.species[s] + "," + number(a.velocities->v[s * V + k]) + "," + number(a.velocities->density[s * V + k]) +
             "," + number(a.velocities->maxwellian[s * V + k]) + "\n";
    write_text_file(dir / "velocities.csv", t);
  }
  if (a.measures || a.velocities) {
    std::string t = "measure,species,value,error\n";
    if (a.measures) {
      if (a.measures->segregation)
        t += "segregation," + a.species[a.measures->segregation_species.large] + "/" +
             a.species[a.measures->segregation_species.small] + "," + number(*a.measures->segregation) + ",\n";
      t += "clustering,," + number(a.measures->clustering.value) + "," + number(a.measures->clustering.error) + "\n";
    }
    if (a.velocities)
      for (std::size_t s = 0; s < S; ++s) {
        t += "temperature_x," + a.species[s] + "," + number(a.velocities->temperature[s]) + ",\n";
        t += "kurtosis_x," + a.species[s] + "," + number(a.velocities->kurtosis[s]) + "," +
             number(a.velocities->kurtosis_error[s]) + "\n";
      }
    write_text_file(dir / "measures.csv", t);
  }
}

// One run's analysis (the frames --frames selects); `command` names the run
// in warnings.
io::AnalysisFile analyze_run(const AnalyzeOptions& o, const std::string& path) {
  const auto range = parse_range(o.frames.empty() ? ":" : o.frames);  // checked by the option already
  io::RunReader run(path);
  warn_if_incomplete("analyze", run, path);
  const auto& times = run.frame_times();
  if (times.empty()) throw UsageError(path + ": " + no_frames_reason(run));
  const auto [first, end] = select_frames(*range, o.frames, times.size());
  const auto& physics = run.scene().physics;

  io::AnalysisFile a;
  a.run = path;
  for (const auto& s : physics.species) a.species.push_back(s.name);
  a.first_frame = static_cast<std::int64_t>(first);
  a.end_frame = static_cast<std::int64_t>(end);
  double smallest = physics.species.front().radius;
  for (const auto& s : physics.species) smallest = std::min(smallest, s.radius);
  // The renderer's gap when the run's scene sets none: a tenth of the
  // smallest radius (render/src/disk_instances.cpp).
  a.cluster_gap = o.cluster_gap > 0 ? o.cluster_gap : run.scene().style.cluster_gap.value_or(0.1 * smallest);

  std::optional<analysis::RdfAccumulator> rdf;
  if (o.rdf) rdf.emplace(analysis::RdfOptions{o.rdf_max, o.rdf_bin_width});
  std::optional<analysis::ClusterAccumulator> clusters;
  if (o.clusters) clusters.emplace(a.cluster_gap);
  std::optional<analysis::MsdAccumulator> msd;
  if (o.msd) msd.emplace();
  std::optional<analysis::VelocityAccumulator> velocities;
  if (o.velocities) velocities.emplace();
  std::optional<analysis::ClusteringAccumulator> clustering;
  if (o.measures) clustering.emplace();
  for (std::size_t k = first; k < end; ++k) {
    const Frame f = run.frame(k);
    a.frame_time.push_back(f.time);
    if (rdf) rdf->add(f);
    if (clusters) clusters->add(f);
    if (msd) msd->add(f);
    if (velocities) velocities->add(f);
    if (clustering) clustering->add(f);
  }
  if (rdf) a.rdf = rdf->result();
  if (clusters) a.clusters = clusters->result();
  if (msd) {
    a.msd = msd->result();
    if (!a.msd->trusted())
      report("analyze", "warning: " + path + ": the MSD assumes every disk moves less than half a periodic side "
                        "between frames; the longest step was " + number(a.msd->longest_step) +
                        " and the longest flight " + number(a.msd->longest_flight) +
                        " of half a side: store frames more often (/msd/trusted = 0)");
  }
  if (velocities) a.velocities = velocities->result();
  if (clustering) {
    io::RunMeasures m;
    m.clustering = clustering->result();
    std::vector<double> radii;
    for (const auto& s : physics.species) radii.push_back(s.radius);
    m.segregation_species = analysis::small_and_large(radii);
    const sim::Profiles p = run.profiles();
    const auto [small, large] = m.segregation_species;
    if (p.bins > 0 && radii[small] < radii[large]) {
      const auto B = static_cast<std::size_t>(p.bins);
      const auto row = [&](std::size_t s) {
        return std::vector<double>(p.density.begin() + static_cast<std::ptrdiff_t>(s * B),
                                   p.density.begin() + static_cast<std::ptrdiff_t>((s + 1) * B));
      };
      m.segregation = analysis::segregation_strength(row(small), row(large));
    }
    a.measures = m;
  }
  return a;
}

// A sweep's merge: every complete run analysed, and per point what its seeds
// give (io::SweepAnalysis).
int analyze_sweep(const AnalyzeOptions& o) {
  const io::SweepProfiles merge = io::read_sweep_profiles(o.run);
  const std::size_t P = merge.points, K = merge.seeds, S = merge.species;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  io::SweepAnalysis out;
  out.sweep = o.run;
  out.overrides = merge.overrides;
  out.species = merge.species_name;
  out.seeds = merge.seed;
  out.segregation.assign(P * K, nan);
  out.clustering.assign(P * K, nan);
  out.mean_cluster_size.assign(P * K, nan);
  out.kurtosis.assign(P * K * S, nan);
  bool same_bins = o.rdf;
  std::vector<std::vector<const analysis::Rdf*>> rdfs(P);
  for (std::size_t p = 0; p < P; ++p)
    for (std::size_t k = 0; k < K; ++k) {
      if (merge.complete[p * K + k] != 1) continue;
      const std::filesystem::path file = merge.run_file(o.run, p, k);
      io::AnalysisFile a = analyze_run(o, file.string());
      if (a.measures) {
        out.segregation[p * K + k] = a.measures->segregation.value_or(nan);
        out.clustering[p * K + k] = a.measures->clustering.value;
      }
      if (a.clusters) {
        double sum = 0;
        for (const double m : a.clusters->mean_size) sum += m;
        out.mean_cluster_size[p * K + k] = sum / static_cast<double>(a.clusters->mean_size.size());
      }
      if (a.velocities)
        for (std::size_t s = 0; s < S && s < a.velocities->kurtosis.size(); ++s)
          out.kurtosis[(p * K + k) * S + s] = a.velocities->kurtosis[s];
      out.runs.emplace_back(file.parent_path().filename().string(), std::move(a));
    }
  if (out.runs.empty()) throw UsageError(o.run + ": the sweep has no complete run to analyse");
  // g(r) per point: the mean over its seeds and their standard error, when
  // every run has the first one's bins.
  for (const auto& [name, a] : out.runs)
    same_bins = same_bins && a.rdf && a.rdf->r_edges == out.runs.front().second.rdf->r_edges && a.rdf->species == S;
  if (same_bins) {
    out.rdf_r = out.runs.front().second.rdf->r;
    const std::size_t R = out.rdf_r.size(), per_point = S * S * R;
    out.rdf_g.assign(P * per_point, nan);
    out.rdf_g_error.assign(P * per_point, nan);
    std::size_t at = 0;
    for (std::size_t p = 0; p < P; ++p) {
      std::vector<const analysis::Rdf*> seeds;
      for (std::size_t k = 0; k < K; ++k)
        if (merge.complete[p * K + k] == 1) seeds.push_back(&*out.runs[at++].second.rdf);
      if (seeds.empty()) continue;
      const auto n = static_cast<double>(seeds.size());
      for (std::size_t i = 0; i < per_point; ++i) {
        double mean = 0, spread = 0;
        for (const auto* r : seeds) mean += r->g[i] / n;
        for (const auto* r : seeds) spread += (r->g[i] - mean) * (r->g[i] - mean);
        out.rdf_g[p * per_point + i] = mean;
        if (seeds.size() > 1) out.rdf_g_error[p * per_point + i] = std::sqrt(spread / (n - 1) / n);
      }
    }
  }
  io::write_sweep_analysis_file(o.output, out);
  return 0;
}

int analyze(AnalyzeOptions o) {
  if (!o.any()) o.rdf = o.clusters = o.msd = o.velocities = o.measures = true;
  files::CommandFiles checked;
  checked.input("the run file", o.run);
  checked.output("-o", o.output);
  checked.check();
  if (io::is_sweep_file(o.run)) {
    if (!o.csv.empty()) throw UsageError("--csv: the tables are of one run; a sweep's analysis is its HDF5 file");
    return analyze_sweep(o);
  }
  const io::AnalysisFile a = analyze_run(o, o.run);
  io::write_analysis_file(o.output, a);
  if (!o.csv.empty()) write_tables(o.csv, a);
  return 0;
}

}  // namespace

Command add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "Measure a run's frames: g(r), clusters, MSD, velocity distributions, the paper's S and C (HDF5, CSV)");
  cmd->add_option("run", o->run, "Run file (HDF5), or a sweep's sweep.h5 (its complete runs, per point)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Analysis file (HDF5; docs/analysis.md)")->required();
  cmd->add_option("--csv", o->csv, "Also write the tables rdf.csv, clusters.csv, msd.csv, velocities.csv, measures.csv into this folder");
  cmd->add_option("--frames", o->frames,
                  "Frames K to L-1 as K:L, a Python slice (either end may be left out; negative from the end; default: all)")
      ->check(frame_range_check);
  cmd->add_flag("--rdf", o->rdf, "The radial distribution function per species pair (/rdf)");
  cmd->add_flag("--clusters", o->clusters, "Cluster statistics per frame (/clusters)");
  cmd->add_flag("--msd", o->msd, "The mean squared displacement per species (/msd)");
  cmd->add_flag("--velocities", o->velocities, "Distributions of v_x per species against the Maxwellian (/velocities)");
  cmd->add_flag("--measures", o->measures, "The paper's segregation S and clustering C (/measures)");
  cmd->add_option("--rdf-max", o->rdf_max, "g(r) out to this distance (m; default 5 largest diameters, within half the box)")
      ->check(positive_number());
  cmd->add_option("--rdf-bin-width", o->rdf_bin_width, "g(r)'s bin width (m; default a twentieth of the smallest diameter)")
      ->check(positive_number());
  cmd->add_option("--cluster-gap", o->cluster_gap,
                  "Contact gap of clusters (m; default the run's render.cluster_gap, else a tenth of the smallest radius)")
      ->check(positive_number());
  return [o] { return analyze(*o); };
}

}  // namespace granmovie::tools
