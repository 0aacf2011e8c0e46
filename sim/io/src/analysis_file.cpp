#include "granmovie/io/analysis_file.hpp"

#include <algorithm>

#include "granmovie/files/output_files.hpp"
#include "granmovie/io/error.hpp"
#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

namespace {

// Everything of one run's analysis into `file` (the root or a group).
void write_analysis(hid_t file, const AnalysisFile& a, const std::string& context) {
  write_attribute(file, "run", a.run, context);
  write_attribute(file, "first_frame", static_cast<long long>(a.first_frame), context);
  write_attribute(file, "end_frame", static_cast<long long>(a.end_frame), context);
  const auto S = static_cast<hsize_t>(a.species.size()), F = static_cast<hsize_t>(a.frame_time.size());
  {
    Handle g = make_group(file, "species", context);
    write_strings(g, "name", a.species, context);
  }
  write_dataset(file, "frame_time", {F}, a.frame_time, context);
  if (a.rdf) {
    const analysis::Rdf& r = *a.rdf;
    Handle g = make_group(file, "rdf", context);
    const auto R = static_cast<hsize_t>(r.bins());
    write_dataset(g, "r", {R}, r.r, context);
    write_dataset(g, "r_edges", {R + 1}, r.r_edges, context);
    write_dataset(g, "g", {S, S, R}, r.g, context);
    write_dataset(g, "pairs", {S, S, R}, r.pairs, context);
    write_attribute(g, "frames", static_cast<long long>(r.frames), context);
  }
  if (a.clusters) {
    const analysis::ClusterStatistics& c = *a.clusters;
    Handle g = make_group(file, "clusters", context);
    write_attribute(g, "gap", a.cluster_gap, context);
    write_dataset(g, "count", {F}, c.count, context);
    write_dataset(g, "mean_size", {F}, c.mean_size, context);
    write_dataset(g, "largest", {F}, c.largest, context);
    write_dataset(g, "size_histogram", {F, static_cast<hsize_t>(c.largest_size())}, c.size_histogram, context);
  }
  if (a.msd) {
    const analysis::Msd& m = *a.msd;
    Handle g = make_group(file, "msd", context);
    write_dataset(g, "time", {F}, m.time, context);
    write_dataset(g, "value", {F, S}, m.value, context);
    write_attribute(g, "longest_step", m.longest_step, context);
    write_attribute(g, "longest_flight", m.longest_flight, context);
    write_attribute(g, "trusted", static_cast<long long>(m.trusted() ? 1 : 0), context);
  }
  if (a.velocities) {
    const analysis::VelocityDistributions& v = *a.velocities;
    Handle g = make_group(file, "velocities", context);
    const auto V = static_cast<hsize_t>(v.bins);
    write_attribute(g, "component", std::string("x"), context);
    write_dataset(g, "v", {S, V}, v.v, context);
    write_dataset(g, "density", {S, V}, v.density, context);
    write_dataset(g, "maxwellian", {S, V}, v.maxwellian, context);
    write_dataset(g, "mean", {S}, v.mean, context);
    write_dataset(g, "temperature", {S}, v.temperature, context);
    write_dataset(g, "kurtosis", {S}, v.kurtosis, context);
    write_dataset(g, "kurtosis_error", {S}, v.kurtosis_error, context);
    write_dataset(g, "samples", {S}, v.samples, context);
    write_dataset(g, "outside", {S}, v.outside, context);
  }
  if (a.measures) {
    const RunMeasures& m = *a.measures;
    Handle g = make_group(file, "measures", context);
    if (m.segregation) {
      write_attribute(g, "segregation", *m.segregation, context);
      write_attribute(g, "segregation_small", static_cast<long long>(m.segregation_species.small), context);
      write_attribute(g, "segregation_large", static_cast<long long>(m.segregation_species.large), context);
    }
    write_attribute(g, "clustering", m.clustering.value, context);
    write_attribute(g, "clustering_error", m.clustering.error, context);
    write_dataset(g, "clustering_per_frame", {static_cast<hsize_t>(m.clustering.per_frame.size())},
                  m.clustering.per_frame, context);
  }
}

// Writes into OUT.partial.h5 through `write`, then renames it onto OUT.
template <class Write>
void write_new_file(const std::filesystem::path& out, Write write) {
  const std::string context = out.string();
  std::filesystem::path target;
  try {
    target = files::output_target(out);
  } catch (const files::FileError& e) {
    throw IoError(e.what());
  }
  const std::filesystem::path partial = files::partial_name(target);
  files::RemoveUnlessRenamed cleanup(partial);
  {
    Handle file = create_file(partial, "granmovie-analysis", analysis_format_version, context);
    write(file, context);
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), context, "flush");
  }
  try {
    files::move_into_place(partial, target);
  } catch (const files::FileError& e) {
    throw IoError(context + ": " + e.what());
  }
  cleanup.renamed();
}

}  // namespace

void write_analysis_file(const std::filesystem::path& out, const AnalysisFile& a) {
  write_new_file(out, [&](hid_t file, const std::string& context) { write_analysis(file, a, context); });
}

void write_sweep_analysis_file(const std::filesystem::path& out, const SweepAnalysis& sweep) {
  write_new_file(out, [&](hid_t file, const std::string& context) {
    const auto P = static_cast<hsize_t>(sweep.overrides.size()), K = static_cast<hsize_t>(sweep.seeds.size() / std::max<std::size_t>(P, 1));
    write_attribute(file, "sweep", sweep.sweep, context);
    Handle points = make_group(file, "points", context);
    write_strings(points, "overrides", sweep.overrides, context);
    write_dataset(points, "seeds", {P, K}, sweep.seeds, context);
    write_dataset(points, "segregation", {P, K}, sweep.segregation, context);
    write_dataset(points, "clustering", {P, K}, sweep.clustering, context);
    const auto S = static_cast<hsize_t>(sweep.species.size());
    write_dataset(points, "kurtosis", {P, K, S}, sweep.kurtosis, context);
    write_dataset(points, "mean_cluster_size", {P, K}, sweep.mean_cluster_size, context);
    if (!sweep.rdf_r.empty()) {
      const auto R = static_cast<hsize_t>(sweep.rdf_r.size());
      write_dataset(points, "rdf_r", {R}, sweep.rdf_r, context);
      write_dataset(points, "rdf_g", {P, S, S, R}, sweep.rdf_g, context);
      write_dataset(points, "rdf_g_error", {P, S, S, R}, sweep.rdf_g_error, context);
    }
    Handle runs = make_group(file, "runs", context);
    for (const auto& [name, run] : sweep.runs) {
      Handle g = make_group(runs, name, context);
      write_analysis(g, run, context);
    }
  });
}

}  // namespace granmovie::io
