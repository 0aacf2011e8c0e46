#include "granmovie/io/run_reader.hpp"

#include "granmovie/io/run_writer.hpp"
#include "granmovie/scene/scene_file.hpp"
#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

struct RunReader::Impl {
  std::string context;
  Handle file;
  sim::Scene scene;
  std::string scene_text;
  bool complete = false;
  std::vector<std::int32_t> species;
  std::vector<double> frame_times;
};

RunReader::RunReader(const std::filesystem::path& path, const std::vector<std::string>& overrides)
    : impl_(std::make_unique<Impl>()) {
  quiet_errors();
  auto& s = *impl_;
  s.context = path.string();
  if (!std::filesystem::exists(path)) throw IoError(s.context + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw IoError(s.context + ": not an HDF5 file");
  try {
    s.file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), s.context, "cannot open");
    if (!H5Aexists(s.file, "format") || read_string_attribute(s.file, "format", s.context) != "granmovie-run")
      throw IoError(s.context + ": not a granmovie run file (no format = \"granmovie-run\")");
    const auto version = read_integer_attribute(s.file, "format_version", s.context);
    if (version != format_version)
      throw IoError(s.context + ": format_version " + std::to_string(version) + " is not supported (expected " +
                    std::to_string(format_version) + ")");
    s.complete = H5Aexists(s.file, "complete") > 0 && read_integer_attribute(s.file, "complete", s.context) == 1;
    s.scene_text = read_string_attribute(s.file, "scene", s.context);
    s.scene = scene::parse_scene(s.scene_text, s.context + " (stored scene)", overrides);
    s.species = read_dataset<std::int32_t>(s.file, "particles/species", s.context);
    if (exists(s.file, "frames/time")) s.frame_times = read_dataset<double>(s.file, "frames/time", s.context);
  } catch (const scene::SceneError&) {
    throw;
  } catch (const IoError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw IoError(e.what());
  }
}

RunReader::~RunReader() = default;

const sim::Scene& RunReader::scene() const { return impl_->scene; }
const std::string& RunReader::scene_text() const { return impl_->scene_text; }
bool RunReader::complete() const { return impl_->complete; }
std::size_t RunReader::particle_count() const { return impl_->species.size(); }
const std::vector<double>& RunReader::frame_times() const { return impl_->frame_times; }

Frame RunReader::frame(std::size_t index) const {
  const auto& s = *impl_;
  if (index >= s.frame_times.size())
    throw IoError(s.context + ": frame " + std::to_string(index) + " does not exist (the run has " +
                  std::to_string(s.frame_times.size()) + " frames)");
  const hsize_t n = s.species.size();
  Frame f;
  f.time = s.frame_times[index];
  f.box = {s.scene.width, s.scene.height};
  f.species = s.species;
  for (const auto& sp : s.scene.species) {
    f.species_radius.push_back(sp.radius);
    f.species_color.push_back(sp.color);
  }
  for (const auto& r : s.scene.reservoirs) f.reservoir_z.push_back(r.z);
  f.title = s.scene.title;
  auto read_slab = [&](const char* name, std::vector<std::array<double, 2>>& out) {
    try {
      Handle set = dataset_handle(H5Dopen2(s.file, name, H5P_DEFAULT), s.context, name);
      Handle space = space_handle(H5Dget_space(set), s.context, name);
      const hsize_t start[3] = {index, 0, 0}, count[3] = {1, n, 2};
      check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), s.context, name);
      Handle memory = space_handle(H5Screate_simple(3, count, nullptr), s.context, name);
      out.resize(n);
      if (n > 0) check(H5Dread(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, out.data()->data()), s.context, name);
    } catch (const std::runtime_error& e) {
      throw IoError(e.what());
    }
  };
  read_slab("frames/position", f.position);
  read_slab("frames/velocity", f.velocity);
  return f;
}

sim::Profiles RunReader::profiles() const {
  const auto& s = *impl_;
  sim::Profiles p;
  if (!exists(s.file, "profiles/density")) return p;
  try {
    const auto dims = dataset_dims(s.file, "profiles/density", s.context);
    p.species = static_cast<int>(dims.at(0));
    p.bins = static_cast<int>(dims.at(1));
    p.z = read_dataset<double>(s.file, "profiles/z", s.context);
    p.density = read_dataset<double>(s.file, "profiles/density", s.context);
    p.density_error = read_dataset<double>(s.file, "profiles/density_error", s.context);
    p.temperature = read_dataset<double>(s.file, "profiles/temperature", s.context);
    p.temperature_error = read_dataset<double>(s.file, "profiles/temperature_error", s.context);
    if (exists(s.file, "profiles/density_blocks"))  // absent from files written before it was added
      p.density_blocks = read_dataset<double>(s.file, "profiles/density_blocks", s.context);
    Handle g = group_handle(H5Gopen2(s.file, "profiles", H5P_DEFAULT), s.context, "profiles");
    p.samples = read_integer_attribute(g, "samples", s.context);
    p.blocks = static_cast<int>(read_integer_attribute(g, "blocks", s.context));
  } catch (const std::runtime_error& e) {
    throw IoError(e.what());
  }
  return p;
}

sim::Series RunReader::series() const {
  const auto& s = *impl_;
  sim::Series out;
  out.species = static_cast<int>(s.scene.species.size());
  if (!exists(s.file, "series/time")) return out;
  try {
    out.time = read_dataset<double>(s.file, "series/time", s.context);
    out.temperature = read_dataset<double>(s.file, "series/temperature", s.context);
    out.collisions = read_dataset<std::int64_t>(s.file, "series/collisions", s.context);
    out.pressure = read_dataset<double>(s.file, "series/pressure", s.context);
  } catch (const std::runtime_error& e) {
    throw IoError(e.what());
  }
  return out;
}

}  // namespace granmovie::io
