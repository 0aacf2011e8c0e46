#include "granmovie/io/run_file_status.hpp"

#include <system_error>

#include "granmovie/io/run_reader.hpp"
#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

namespace {

RunFileStatus status(RunFileKind kind, std::string reason = {}, std::string scene = {}) {
  return {kind, std::move(scene), std::move(reason)};
}

// The datasets a complete run of its scene holds, each readable whole: what
// the sweep's merge and the plots read. Empty when they are, else the reason.
std::string missing_results(const RunReader& run) {
  const sim::Scene& scene = run.scene().physics;
  if (scene.frame_interval && !run.has("frames/time")) return "no /frames";
  if (scene.profiles && !run.has("profiles/density")) return "no /profiles";
  if (scene.series_interval && !run.has("series/time")) return "no /series";
  if (!run.has("stats")) return "no /stats";
  run.profiles();  // shapes and counts, checked against the scene (IoError naming the dataset)
  run.series();
  return {};
}

}  // namespace

RunFileStatus run_file_status(const std::filesystem::path& path) {
  std::error_code error;
  const auto found = std::filesystem::status(path, error);
  if (!std::filesystem::exists(found)) {
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(path, error)))
      return status(RunFileKind::NotRunFile, "a symbolic link to nothing");
    return status(RunFileKind::Missing);
  }
  if (!std::filesystem::is_regular_file(found)) return status(RunFileKind::NotRunFile, "not a regular file");
  quiet_errors();
  if (H5Fis_hdf5(path.c_str()) <= 0) return status(RunFileKind::NotRunFile, "not an HDF5 file");
  // The header first: whose file it is, and its scene.
  std::string scene;
  bool complete = false;
  try {
    Handle file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path.string(), "open");
    if (H5Aexists(file, "format") <= 0 || read_string_attribute(file, "format", path.string()) != "granmovie-run")
      return status(RunFileKind::NotRunFile, "an HDF5 file of another program (no format = \"granmovie-run\")");
    if (H5Aexists(file, "scene") > 0) scene = read_string_attribute(file, "scene", path.string());
    complete = H5Aexists(file, "complete") > 0 && read_integer_attribute(file, "complete", path.string()) == 1;
  } catch (const IoError&) {
    return status(RunFileKind::Damaged, "an HDF5 file that cannot be opened (truncated or damaged)");
  }
  // Then the whole file, as its readers will read it.
  try {
    const RunReader run(path);
    if (!complete) return status(RunFileKind::Incomplete, {}, scene);
    if (std::string reason = missing_results(run); !reason.empty()) return status(RunFileKind::Damaged, reason, scene);
  } catch (const std::exception& e) {
    return status(RunFileKind::Damaged, e.what(), scene);
  }
  return status(RunFileKind::Complete, {}, scene);
}

}  // namespace granmovie::io
