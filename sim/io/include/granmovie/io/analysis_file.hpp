#pragma once
// The file of `granmovie analyze` (docs/analysis.md): what granmovie::analysis
// measured over a run's frames, as HDF5 datasets. Each group is written when
// it was measured. Written as OUT.partial and renamed when complete.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "granmovie/analysis/clusters.hpp"
#include "granmovie/analysis/measures.hpp"
#include "granmovie/analysis/msd.hpp"
#include "granmovie/analysis/rdf.hpp"
#include "granmovie/analysis/velocities.hpp"

namespace granmovie::io {

inline constexpr int analysis_format_version = 1;

struct RunMeasures {
  // S of the run's density profiles (the largest species over the smallest),
  // when it has profiles and two species of different sizes.
  std::optional<double> segregation;
  analysis::SpeciesPair segregation_species;
  analysis::Clustering clustering;
};

struct AnalysisFile {
  std::string run;                    // the run file analysed
  std::vector<std::string> species;   // [S] names
  std::int64_t first_frame = 0, end_frame = 0;  // frames [first, end) of the run
  std::vector<double> frame_time;     // [F] s
  double cluster_gap = 0;             // m
  std::optional<analysis::Rdf> rdf;
  std::optional<analysis::ClusterStatistics> clusters;
  std::optional<analysis::Msd> msd;
  std::optional<analysis::VelocityDistributions> velocities;
  std::optional<RunMeasures> measures;
};

// Throws IoError naming the file when it cannot be written (nothing is left
// at OUT then).
void write_analysis_file(const std::filesystem::path& out, const AnalysisFile& analysis);

// The analysis of a sweep's complete runs (docs/analysis.md): per point and
// seed ([P, K], NaN where a run is not complete) S, C, the mean cluster size
// over the frames and the kurtosis of v_x ([P, K, S]); per point g(r)'s mean
// over its seeds and their standard error ([P, S, S, R], when every run has
// the same bins); and each run's whole analysis in /runs/NAME (its folder's
// name).
struct SweepAnalysis {
  std::string sweep;                   // the sweep.h5 analysed
  std::vector<std::string> overrides;  // [P]
  std::vector<std::string> species;    // [S]
  std::vector<std::int64_t> seeds;     // [P, K]
  std::vector<double> segregation, clustering, mean_cluster_size;  // [P, K]
  std::vector<double> kurtosis;        // [P, K, S]
  std::vector<double> rdf_r;           // [R]; empty when the runs' bins differ
  std::vector<double> rdf_g, rdf_g_error;  // [P, S, S, R]
  std::vector<std::pair<std::string, AnalysisFile>> runs;
};
void write_sweep_analysis_file(const std::filesystem::path& out, const SweepAnalysis& sweep);

}  // namespace granmovie::io
