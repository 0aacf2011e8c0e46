#include "granmovie/io/sweep_reader.hpp"

#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

bool is_sweep_file(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  quiet_errors();
  if (H5Fis_hdf5(path.c_str()) <= 0) return false;
  try {
    Handle file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path.string(), "open");
    return H5Aexists(file, "format") > 0 && read_string_attribute(file, "format", path.string()) == "granmovie-sweep";
  } catch (const IoError&) {
    return false;
  }
}

std::filesystem::path SweepProfiles::run_file(const std::filesystem::path& sweep_file, std::size_t p, std::size_t k) const {
  const std::size_t digits = std::to_string(std::max<std::size_t>(points, 2) - 1).size();
  std::string point = std::to_string(p);
  point.insert(0, digits - point.size(), '0');
  return sweep_file.parent_path() / "runs" / ("p" + point + "-s" + std::to_string(seed[p * seeds + k])) / "run.h5";
}

SweepProfiles read_sweep_profiles(const std::filesystem::path& path) {
  const std::string context = path.string();
  if (!is_sweep_file(path)) throw IoError(context + ": not a granmovie sweep file (no format = \"granmovie-sweep\")");
  Handle file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), context, "open");
  SweepProfiles s;
  const auto dims = dataset_dims(file, "points/seeds", context);
  if (dims.size() != 2) throw IoError(context + ": points/seeds is not [points, seeds]");
  s.points = dims[0];
  s.seeds = dims[1];
  s.overrides = read_strings(file, "points/overrides", s.points, context);
  s.seed = read_dataset<std::int64_t>(file, "points/seeds", {s.points, s.seeds}, context);
  s.complete = read_dataset<std::int64_t>(file, "points/complete", {s.points, s.seeds}, context);
  const auto names = dataset_dims(file, "species/name", context);
  if (names.size() != 1) throw IoError(context + ": species/name is not [species]");
  s.species = names[0];
  s.species_name = read_strings(file, "species/name", s.species, context);
  if (exists(file, "profiles/z")) {
    const auto z = dataset_dims(file, "profiles/z", context);
    if (z.size() != 1) throw IoError(context + ": profiles/z is not [bins]");
    s.bins = z[0];
    s.z = read_dataset<double>(file, "profiles/z", {s.bins}, context);
    const std::vector<hsize_t> shape{s.points, s.species, s.bins};
    s.density = read_dataset<double>(file, "profiles/density", shape, context);
    s.density_error = read_dataset<double>(file, "profiles/density_error", shape, context);
    s.temperature = read_dataset<double>(file, "profiles/temperature", shape, context);
    s.temperature_error = read_dataset<double>(file, "profiles/temperature_error", shape, context);
  }
  return s;
}

}  // namespace granmovie::io
