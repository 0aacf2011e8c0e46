#include "granmovie/io/run_reader.hpp"

#include <fcntl.h>
#include <sys/file.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <limits>

#include "granmovie/files/output_files.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/sim/radius_distribution.hpp"
#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

struct RunReader::Impl {
  std::string context;
  Handle file;
  scene::SceneFile scene;
  std::string stored_scene;
  bool complete = false;
  hsize_t particles = 0, species_count = 0;
  std::vector<std::int32_t> species;
  // Each disk's radius (m) and mass, in a scene with a radius spread (else empty).
  std::vector<double> disk_radius, disk_mass;
  std::vector<double> frame_times;

  // The per-frame datasets hold [F, N, 2] doubles in chunks no larger than the
  // writer makes (about 4 MiB; a claim of more is a damaged file, and reading
  // it would allocate the claim), stored as 8-byte numbers (HDF5 1.10 reads a
  // chunk at the size its stored type claims, past the end of a shorter one).
  // rank 3: [F,N,2] (positions, velocities); rank 2: [F,N] (spins).
  void check_frames(const char* name, int rank = 3) const {
    if (rank == 3) expect_dims(file, name, {frame_times.size(), particles, 2}, context);
    else expect_dims(file, name, {frame_times.size(), particles}, context);
    Handle set = dataset_handle(H5Dopen2(file, name, H5P_DEFAULT), context, name);
    Handle type = type_handle(H5Dget_type(set), context, name);
    if (H5Tget_size(type) != sizeof(double))
      throw IoError(context + ": " + name + " is not stored as 8-byte numbers (a damaged file)");
    Handle plist = plist_handle(H5Dget_create_plist(set), context, name);
    if (H5Pget_layout(plist) == H5D_CHUNKED) {
      hsize_t chunk[3] = {0, 0, 1};
      // Chunk sides are 32-bit, so their product is taken in doubles: it cannot wrap around.
      if (H5Pget_chunk(plist, rank, chunk) != rank ||
          static_cast<double>(chunk[0]) * static_cast<double>(chunk[1]) * static_cast<double>(chunk[2]) * sizeof(double) >
              static_cast<double>(hsize_t{1} << 26))
        throw IoError(context + ": " + name + " has chunks larger than any run file's (a damaged file)");
    }
  }
};

namespace {

// True while a writer holds the file: HDF5 locks a file it writes for its
// lifetime (flock, exclusive), so a shared lock cannot be had (H5Fopen would
// fail with just "Resource temporarily unavailable").
bool being_written(const std::filesystem::path& path) {
  files::UniqueFd fd(open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (!fd) return false;
  if (flock(fd.get(), LOCK_SH | LOCK_NB) == 0) return false;
  return errno == EWOULDBLOCK;
}
// A time as people read it, with the digits that tell two frames apart.
std::string seconds(double t) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g s", t);
  return text;
}
}  // namespace

RunReader::RunReader(const std::filesystem::path& path, const std::vector<std::string>& overrides)
    : impl_(std::make_unique<Impl>()) {
  quiet_errors();
  auto& s = *impl_;
  s.context = path.string();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw IoError(s.context + ": no such file");
  // A FIFO would block the read until a writer came; a folder or device is no run.
  if (const std::string kind = files::special_kind(path); !kind.empty())
    throw IoError(s.context + ": not a regular file (" + kind + "); a run file is an HDF5 file");
  if (being_written(path))
    throw IoError(s.context + ": being written by another granmovie run (it holds the file's lock); wait for the run "
                  "to end, or read a copy");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw IoError(s.context + ": not an HDF5 file");
  s.file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), s.context,
                       "starts as an HDF5 file but cannot be opened (truncated or damaged?)");
  if (H5Aexists(s.file, "format") <= 0 || read_string_attribute(s.file, "format", s.context) != "granmovie-run")
    throw IoError(s.context + ": not a granmovie run file (no format = \"granmovie-run\")");
  if (H5Aexists(s.file, "format_version") <= 0) throw IoError(s.context + ": no format_version attribute");
  const auto version = read_integer_attribute(s.file, "format_version", s.context);
  if (version != format_version)
    throw IoError(s.context + ": format_version " + std::to_string(version) + " is not supported (expected " +
                  std::to_string(format_version) + ")");
  s.complete = H5Aexists(s.file, "complete") > 0 && read_integer_attribute(s.file, "complete", s.context) == 1;
  if (H5Aexists(s.file, "scene") <= 0) throw IoError(s.context + ": no stored scene (attribute scene)");
  s.stored_scene = read_string_attribute(s.file, "scene", s.context);
  s.scene = scene::parse_scene(s.stored_scene, s.context + " (stored scene)", overrides);
  const sim::Scene& physics = s.scene.physics;
  // The scene fixes N and the species: every dataset is checked against them.
  s.particles = static_cast<hsize_t>(physics.particle_count());
  s.species_count = physics.species.size();
  s.species = read_dataset<std::int32_t>(s.file, "particles/species", {s.particles}, s.context);
  std::vector<hsize_t> per_species(s.species_count, 0);
  for (const std::int32_t k : s.species) {
    if (k < 0 || static_cast<hsize_t>(k) >= s.species_count)
      throw IoError(s.context + ": particles/species holds index " + std::to_string(k) + ", but the scene has " +
                    std::to_string(s.species_count) + " species");
    ++per_species[static_cast<std::size_t>(k)];
  }
  for (std::size_t k = 0; k < s.species_count; ++k)
    if (per_species[k] != static_cast<hsize_t>(physics.species[k].count))
      throw IoError(s.context + ": particles/species holds " + std::to_string(per_species[k]) + " disks of species " +
                    physics.species[k].name + ", the scene " + std::to_string(physics.species[k].count));
  // Drawn radii: read, each within its species' law, its mass its radius's.
  if (physics.has_size_spread()) {
    s.disk_radius = read_dataset<double>(s.file, "particles/radius", {s.particles}, s.context);
    s.disk_mass = read_dataset<double>(s.file, "particles/mass", {s.particles}, s.context);
    for (std::size_t i = 0; i < s.disk_radius.size(); ++i) {
      const auto k = static_cast<std::size_t>(s.species[i]);
      const sim::RadiusLaw law = sim::radius_law(physics.species[k]);
      const double a = s.disk_radius[i], m = s.disk_mass[i];
      if (!(a >= law.lo && a <= law.hi))
        throw IoError(s.context + ": particles/radius of disk " + std::to_string(i) + " is " + std::to_string(a) +
                      " m, outside its species' radius law");
      if (!(m > 0 && std::isfinite(m)))
        throw IoError(s.context + ": particles/mass of disk " + std::to_string(i) + " is not a positive number");
    }
  }
  if (exists(s.file, "frames/time")) {
    const auto dims = dataset_dims(s.file, "frames/time", s.context);
    if (dims.size() != 1) throw IoError(s.context + ": frames/time is not one-dimensional");
    s.frame_times = read_dataset<double>(s.file, "frames/time", dims, s.context);
    // Frames are written in time order; `--time` and the movies' captions
    // rely on it.
    for (std::size_t k = 0; k < s.frame_times.size(); ++k) {
      if (!std::isfinite(s.frame_times[k]))
        throw IoError(s.context + ": frames/time of frame " + std::to_string(k) + " is not a finite number");
      if (k > 0 && s.frame_times[k] < s.frame_times[k - 1])
        throw IoError(s.context + ": frames/time goes back at frame " + std::to_string(k) + " (" +
                      seconds(s.frame_times[k]) + " after " + seconds(s.frame_times[k - 1]) + ")");
    }
    s.check_frames("frames/position");
    s.check_frames("frames/velocity");
    if (physics.has_rotation()) {
      s.check_frames("frames/angular_velocity", 2);
      s.check_frames("frames/orientation", 2);
    }
  }
}

RunReader::~RunReader() = default;

const scene::SceneFile& RunReader::scene() const { return impl_->scene; }
bool RunReader::complete() const { return impl_->complete; }
std::size_t RunReader::particle_count() const { return impl_->species.size(); }
const std::vector<double>& RunReader::frame_times() const { return impl_->frame_times; }
const std::string& RunReader::stored_scene() const { return impl_->stored_scene; }
bool RunReader::has(const std::string& name) const { return exists(impl_->file, name); }

sim::RunStats RunReader::stats() const {
  const auto& s = *impl_;
  sim::RunStats stats;
  if (!exists(s.file, "stats")) return stats;
  Handle g = group_handle(H5Gopen2(s.file, "stats", H5P_DEFAULT), s.context, "stats");
  const auto counter = [&](const char* name, std::int64_t& value) {
    if (H5Aexists(g, name) > 0) value = read_integer_attribute(g, name, s.context);
  };
  counter("collisions", stats.collisions);
  counter("events", stats.events);
  counter("cell_crossings", stats.cell_crossings);
  counter("reservoir_crossings", stats.reservoir_crossings);
  counter("band_kicks", stats.band_kicks);
  counter("stale_events", stats.stale_events);
  counter("overlaps", stats.overlaps);
  counter("tc_elastic", stats.tc_elastic);
  if (H5Aexists(g, "wall_seconds") > 0) stats.wall_seconds = read_double_attribute(g, "wall_seconds", s.context);
  return stats;
}

Frame RunReader::frame(std::size_t index) const {
  const auto& s = *impl_;
  if (index >= s.frame_times.size())
    throw IoError(s.context + ": frame " + std::to_string(index) + " does not exist (the run has " +
                  std::to_string(s.frame_times.size()) + " frames)");
  const sim::Scene& physics = s.scene.physics;
  const hsize_t n = s.particles;
  Frame f;
  f.time = s.frame_times[index];
  f.box = {physics.width, physics.height};
  f.species = s.species;
  f.disk_radius = s.disk_radius;
  f.disk_mass = s.disk_mass;
  for (const auto& sp : physics.species) f.species_radius.push_back(sp.radius);
  for (std::size_t k = 0; k < physics.species.size(); ++k) f.species_mass.push_back(physics.species_mass(k));
  for (const auto& r : physics.reservoirs) f.reservoir_z.push_back(r.z);
  f.walls = physics.frame_walls(f.time);  // from the stored scene: where they are at the frame's time
  auto read_slab = [&](const char* name, std::vector<std::array<double, 2>>& out) {
    Handle set = dataset_handle(H5Dopen2(s.file, name, H5P_DEFAULT), s.context, name);
    Handle space = space_handle(H5Dget_space(set), s.context, name);
    const hsize_t start[3] = {index, 0, 0}, count[3] = {1, n, 2};
    check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), s.context, name);
    Handle memory = space_handle(H5Screate_simple(3, count, nullptr), s.context, name);
    out.resize(n);
    if (n > 0) check(H5Dread(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, out.data()->data()), s.context, name);
  };
  read_slab("frames/position", f.position);
  read_slab("frames/velocity", f.velocity);
  if (physics.has_rotation()) {
    // Rough disks: their spins, per disk.
    auto read_row = [&](const char* name, std::vector<double>& out) {
      Handle set = dataset_handle(H5Dopen2(s.file, name, H5P_DEFAULT), s.context, name);
      Handle space = space_handle(H5Dget_space(set), s.context, name);
      const hsize_t start[2] = {index, 0}, count[2] = {1, n};
      check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), s.context, name);
      Handle memory = space_handle(H5Screate_simple(2, count, nullptr), s.context, name);
      out.resize(n);
      if (n > 0) check(H5Dread(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, out.data()), s.context, name);
    };
    read_row("frames/angular_velocity", f.angular_velocity);
    read_row("frames/orientation", f.orientation);
    for (const auto& sp : physics.species) f.species_inertia.push_back(sp.inertia);
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(f.angular_velocity[i]) || !std::isfinite(f.orientation[i]))
        throw IoError(s.context + ": frames/angular_velocity or frames/orientation of frame " + std::to_string(index) +
                      " holds a value that is not finite (disk " + std::to_string(i) + ")");
  }
  // A damaged file is refused, never drawn wrong: positions inside the box,
  // velocities finite (they colour disks by speed and energy).
  const auto where = [&](const char* name, std::size_t disk, const char* what) {
    return IoError(s.context + ": " + name + " of frame " + std::to_string(index) + " holds " + what + " (disk " +
                   std::to_string(disk) + ")");
  };
  for (std::size_t i = 0; i < f.position.size(); ++i) {
    const auto& p = f.position[i];
    if (!(p[0] >= 0 && p[0] <= physics.width && p[1] >= 0 && p[1] <= physics.height))
      throw where("frames/position", i, "a disk outside the box");
  }
  for (std::size_t i = 0; i < f.velocity.size(); ++i)
    if (!std::isfinite(f.velocity[i][0]) || !std::isfinite(f.velocity[i][1]))
      throw where("frames/velocity", i, "a velocity that is not finite");
  return f;
}

sim::Profiles RunReader::profiles() const {
  const auto& s = *impl_;
  sim::Profiles p;
  if (!exists(s.file, "profiles/density")) return p;
  const auto dims = dataset_dims(s.file, "profiles/density", s.context);
  if (dims.size() != 2 || dims[0] != s.species_count || dims[1] == 0 ||
      dims[1] > static_cast<hsize_t>(std::numeric_limits<int>::max()))  // bins are an int
    throw IoError(s.context + ": profiles/density is not [species, bins] with the scene's " +
                  std::to_string(s.species_count) + " species");
  const hsize_t S = dims[0], B = dims[1];
  p.species = static_cast<int>(S);
  p.bins = static_cast<int>(B);
  p.z = read_dataset<double>(s.file, "profiles/z", {B}, s.context);
  p.density = read_dataset<double>(s.file, "profiles/density", {S, B}, s.context);
  p.density_error = read_dataset<double>(s.file, "profiles/density_error", {S, B}, s.context);
  p.temperature = read_dataset<double>(s.file, "profiles/temperature", {S, B}, s.context);
  p.temperature_error = read_dataset<double>(s.file, "profiles/temperature_error", {S, B}, s.context);
  Handle g = group_handle(H5Gopen2(s.file, "profiles", H5P_DEFAULT), s.context, "profiles");
  p.samples = read_integer_attribute(g, "samples", s.context);
  const long long blocks = read_integer_attribute(g, "blocks", s.context);
  // Checked before it is narrowed to an int (2^32 + 16 blocks must not read as 16).
  if (blocks < 0 || blocks > std::numeric_limits<int>::max() || p.samples < 0)
    throw IoError(s.context + ": profiles has a negative or impossible count of blocks or samples");
  p.blocks = static_cast<int>(blocks);
  if (exists(s.file, "profiles/density_blocks"))  // absent from files written before it was added
    p.density_blocks =
        read_dataset<double>(s.file, "profiles/density_blocks", {static_cast<hsize_t>(p.blocks), S, B}, s.context);
  if (exists(s.file, "profiles/rotational_temperature")) {  // rough disks only
    p.rotational_temperature = read_dataset<double>(s.file, "profiles/rotational_temperature", {S, B}, s.context);
    p.rotational_temperature_error =
        read_dataset<double>(s.file, "profiles/rotational_temperature_error", {S, B}, s.context);
  }
  return p;
}

sim::Series RunReader::series() const {
  const auto& s = *impl_;
  sim::Series out;
  out.species = static_cast<int>(s.species_count);
  if (!exists(s.file, "series/time")) return out;
  const auto dims = dataset_dims(s.file, "series/time", s.context);
  if (dims.size() != 1) throw IoError(s.context + ": series/time is not one-dimensional");
  const hsize_t M = dims[0];
  out.time = read_dataset<double>(s.file, "series/time", {M}, s.context);
  out.temperature = read_dataset<double>(s.file, "series/temperature", {M, s.species_count}, s.context);
  out.collisions = read_dataset<std::int64_t>(s.file, "series/collisions", {M}, s.context);
  out.pressure = read_dataset<double>(s.file, "series/pressure", {M}, s.context);
  // Absent from runs without walls or gravity, and from files written before them.
  if (exists(s.file, "series/wall_collisions")) {
    out.wall_collisions = read_dataset<std::int64_t>(s.file, "series/wall_collisions", {M, sim::wall_sides}, s.context);
    out.wall_work = read_dataset<double>(s.file, "series/wall_work", {M, sim::wall_sides}, s.context);
  }
  if (exists(s.file, "series/potential_energy"))
    out.potential_energy = read_dataset<double>(s.file, "series/potential_energy", {M}, s.context);
  if (exists(s.file, "series/rotational_temperature"))
    out.rotational_temperature =
        read_dataset<double>(s.file, "series/rotational_temperature", {M, s.species_count}, s.context);
  return out;
}

}  // namespace granmovie::io
