#include "granmovie/io/run_writer.hpp"

#include "granmovie/files/output_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <system_error>

#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

std::string program_version() { return GRANMOVIE_VERSION; }

namespace {

// /walls: the walls' parameters, [4] each in the order bottom, top, left,
// right (docs/run-file.md); absent walls have present = 0 and zeros.
void write_walls(hid_t file, const sim::Scene& scene, const std::string& context) {
  Handle g = make_group(file, "walls", context);
  std::vector<std::int32_t> present(sim::wall_sides, 0);
  std::vector<double> restitution(sim::wall_sides, 0), amplitude(sim::wall_sides, 0), frequency(sim::wall_sides, 0),
      phase(sim::wall_sides, 0), temperature(sim::wall_sides, 0);
  for (std::size_t k = 0; k < sim::wall_sides; ++k) {
    const auto& w = scene.walls[k];
    if (!w) continue;
    present[k] = 1;
    restitution[k] = w->restitution;
    amplitude[k] = w->amplitude;
    frequency[k] = w->frequency;
    phase[k] = w->phase;
    temperature[k] = w->temperature.value_or(0.0);
  }
  write_dataset(g, "present", {sim::wall_sides}, present, context);
  write_dataset(g, "restitution", {sim::wall_sides}, restitution, context);
  write_dataset(g, "amplitude", {sim::wall_sides}, amplitude, context);
  write_dataset(g, "frequency", {sim::wall_sides}, frequency, context);
  write_dataset(g, "phase", {sim::wall_sides}, phase, context);
  write_dataset(g, "temperature", {sim::wall_sides}, temperature, context);
}

}  // namespace

struct RunWriter::Impl {
  std::filesystem::path final_path, partial_path;
  std::string context;  // the file name, for messages
  std::size_t particles = 0;
  Handle file;
  Handle frame_time, frame_position, frame_velocity;
  // Rough disks only: [F,N] angular velocity (rad/s) and orientation (rad).
  Handle frame_angular_velocity, frame_orientation;
  hsize_t frames = 0;
  bool finished = false;
  bool broken = false;  // a write failed: the file stays as its last flush left it

  void close() noexcept {
    if (broken) {
      // Closing would flush metadata that refers to data never written (a
      // full disk), leaving a file HDF5 cannot open; as it is on disk, the
      // file holds every frame up to the last flush.
      for (Handle* h : {&frame_time, &frame_position, &frame_velocity, &frame_angular_velocity, &frame_orientation, &file})
        h->release();
      return;
    }
    frame_angular_velocity.reset();
    frame_orientation.reset();
    frame_time.reset();
    frame_position.reset();
    frame_velocity.reset();
    file.reset();
  }

  Handle create_frames(const char* name, int rank, hsize_t n, hsize_t chunk_rows) {
    const hsize_t dims[3] = {0, n, 2}, max[3] = {H5S_UNLIMITED, n, 2}, chunk[3] = {chunk_rows, std::max<hsize_t>(n, 1), 2};
    Handle space = space_handle(H5Screate_simple(rank, dims, max), context, name);
    Handle plist = plist_handle(H5Pcreate(H5P_DATASET_CREATE), context, name);
    check(H5Pset_chunk(plist, rank, chunk), context, name);
    return dataset_handle(H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT), context,
                          std::string("create ") + name);
  }

  void append(const Handle& dataset, int rank, const double* data, const char* name) {
    const hsize_t size[3] = {frames + 1, particles, 2};
    check(H5Dset_extent(dataset, size), context, std::string("extend ") + name);
    Handle space = space_handle(H5Dget_space(dataset), context, name);
    const hsize_t start[3] = {frames, 0, 0}, count[3] = {1, particles, 2};
    check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), context, name);
    Handle memory = space_handle(H5Screate_simple(rank, count, nullptr), context, name);
    check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, data), context,
          std::string("write ") + name);
  }

  void write(const Frame& frame);

  // Through a symbolic link to its target (never replacing the link); never
  // over a folder or a special file (an HDF5 file needs a regular file).
  void set_paths(const std::filesystem::path& path) {
    try {
      final_path = files::output_target(path);
    } catch (const files::FileError& e) {
      throw IoError(std::string(e.what()) + " (a run file needs one)");
    }
    partial_path = final_path;
    partial_path += ".partial";
    context = path.string();
  }
};

RunWriter::RunWriter(const std::filesystem::path& path, const scene::SceneFile& file,
                     const std::vector<std::int32_t>& species, const std::vector<double>& drawn_radius,
                     const std::vector<double>& drawn_mass)
    : impl_(std::make_unique<Impl>()) {
  const sim::Scene& scene = file.physics;
  quiet_errors();
  auto& s = *impl_;
  s.set_paths(path);
  s.particles = species.size();
  s.file = create_file(s.partial_path, "granmovie-run", format_version, s.context);
  write_attribute(s.file, "scene", file.text, s.context);
  write_attribute(s.file, "complete", 0LL, s.context);

  const std::size_t S = scene.species.size();
  std::vector<std::string> names;
  std::vector<double> radius, mass;
  for (std::size_t k = 0; k < S; ++k) {
    names.push_back(scene.species[k].name);
    radius.push_back(scene.species[k].radius);
    mass.push_back(scene.species_mass(k));
  }
  Handle box = make_group(s.file, "box", s.context);
  write_dataset(box, "size", {2}, std::vector<double>{scene.width, scene.height}, s.context);
  Handle sp = make_group(s.file, "species", s.context);
  write_strings(sp, "name", names, s.context);
  write_dataset(sp, "radius", {S}, radius, s.context);
  write_dataset(sp, "mass", {S}, mass, s.context);
  Handle particles = make_group(s.file, "particles", s.context);
  write_dataset(particles, "species", {species.size()}, species, s.context);
  // Each disk's radius and mass, so a reader needs no species table.
  std::vector<double> disk_radius, disk_mass;
  disk_radius.reserve(species.size());
  disk_mass.reserve(species.size());
  if ((!drawn_radius.empty() && drawn_radius.size() != species.size()) ||
      (!drawn_mass.empty() && drawn_mass.size() != species.size()))
    throw IoError(s.context + ": disk radii or masses for another number of disks");
  for (std::size_t i = 0; i < species.size(); ++i) {
    const auto kind = static_cast<std::size_t>(species[i]);
    disk_radius.push_back(!drawn_radius.empty() ? drawn_radius[i] : kind < S ? radius[kind] : 0.0);
    disk_mass.push_back(!drawn_mass.empty() ? drawn_mass[i] : kind < S ? mass[kind] : 0.0);
  }
  write_dataset(particles, "radius", {species.size()}, disk_radius, s.context);
  write_dataset(particles, "mass", {species.size()}, disk_mass, s.context);
  if (scene.has_walls()) write_walls(s.file, scene, s.context);
  if (scene.has_rotation()) {
    // q per species, and each disk's moment of inertia I = q m a^2 (mass-unit m^2).
    std::vector<double> q, moment;
    for (const auto& kind : scene.species) q.push_back(kind.inertia);
    for (std::size_t i = 0; i < species.size(); ++i) {
      const auto kind = static_cast<std::size_t>(species[i]);
      moment.push_back(kind < S ? q[kind] * disk_mass[i] * disk_radius[i] * disk_radius[i] : 0.0);
    }
    write_dataset(sp, "inertia", {S}, q, s.context);
    write_dataset(particles, "moment_of_inertia", {species.size()}, moment, s.context);
  }
  if (scene.has_gravity())
    write_dataset(box, "gravity", {2}, std::vector<double>{scene.gravity[0], scene.gravity[1]}, s.context);
  Handle res = make_group(s.file, "reservoirs", s.context);
  std::vector<double> z, temperature;
  for (const auto& r : scene.reservoirs) {
    z.push_back(r.z);
    temperature.push_back(r.temperature);
  }
  write_dataset(res, "z", {z.size()}, z, s.context);
  write_dataset(res, "temperature", {temperature.size()}, temperature, s.context);

  if (scene.frame_interval) {
    Handle frames = make_group(s.file, "frames", s.context);
    // About 4 MiB per chunk of positions, at least one frame, and no more
    // frames than the run makes (a short run's chunk would be mostly empty).
    const auto expected = static_cast<hsize_t>(std::floor(scene.duration / *scene.frame_interval + 1e-9)) + 1;
    const hsize_t rows = std::clamp<hsize_t>((hsize_t{1} << 22) / (16 * std::max<std::size_t>(s.particles, 1)), 1, expected);
    s.frame_time = s.create_frames("frames/time", 1, 0, std::min<hsize_t>(1024, expected));
    s.frame_position = s.create_frames("frames/position", 3, s.particles, rows);
    s.frame_velocity = s.create_frames("frames/velocity", 3, s.particles, rows);
    if (scene.has_rotation()) {
      s.frame_angular_velocity = s.create_frames("frames/angular_velocity", 2, s.particles, rows);
      s.frame_orientation = s.create_frames("frames/orientation", 2, s.particles, rows);
    }
  }
  check(H5Fflush(s.file, H5F_SCOPE_GLOBAL), s.context, "flush");
}

RunWriter::RunWriter(const std::filesystem::path& path, const scene::SceneFile& file, const Resume& resume)
    : impl_(std::make_unique<Impl>()) {
  quiet_errors();
  auto& s = *impl_;
  s.set_paths(path);
  s.particles = static_cast<std::size_t>(file.physics.particle_count());
  std::error_code error;
  // The partial file is this run's own, never a file a link there points to.
  const auto partial = std::filesystem::symlink_status(s.partial_path, error);
  if (std::filesystem::is_symlink(partial))
    throw IoError(s.partial_path.string() + ": a symbolic link, not the run's partial file; the run cannot be resumed from it");
  if (!std::filesystem::is_regular_file(partial))
    throw IoError(s.partial_path.string() + ": missing, so the run cannot be resumed from its checkpoint");
  s.file = file_handle(H5Fopen(s.partial_path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), s.context,
                       "cannot open " + s.partial_path.string() + " to resume");
  if (H5Aexists(s.file, "scene") <= 0 || read_string_attribute(s.file, "scene", s.context) != file.text)
    throw IoError(s.partial_path.string() + ": holds another scene than the checkpoint's");
  // What the stop wrote at the end is written again at the end.
  for (const char* group : {"profiles", "series", "stats"})
    if (exists(s.file, group)) check(H5Ldelete(s.file, group, H5P_DEFAULT), s.context, std::string("remove ") + group);
  if (H5Aexists(s.file, "complete") > 0) check(H5Adelete(s.file, "complete"), s.context, "complete");
  write_attribute(s.file, "complete", 0LL, s.context);
  if (H5Aexists(s.file, "resumes") > 0) check(H5Adelete(s.file, "resumes"), s.context, "resumes");
  write_attribute(s.file, "resumes", static_cast<long long>(resume.resumes), s.context);
  if (file.physics.frame_interval) {
    // Frames written after the checkpoint are made again: cut back to it.
    s.frame_time = dataset_handle(H5Dopen2(s.file, "frames/time", H5P_DEFAULT), s.context, "open frames/time");
    s.frame_position = dataset_handle(H5Dopen2(s.file, "frames/position", H5P_DEFAULT), s.context, "open frames/position");
    s.frame_velocity = dataset_handle(H5Dopen2(s.file, "frames/velocity", H5P_DEFAULT), s.context, "open frames/velocity");
    const auto stored = dataset_dims(s.file, "frames/time", s.context);
    if (stored.size() != 1 || stored[0] < resume.frames)
      throw IoError(s.partial_path.string() + ": holds " + std::to_string(stored.empty() ? 0 : stored[0]) +
                    " frames, fewer than the " + std::to_string(resume.frames) +
                    " its checkpoint was written after (the file was cut or replaced since): the run cannot go on "
                    "from this checkpoint");
    s.frames = resume.frames;
    const hsize_t one[1] = {s.frames}, three[3] = {s.frames, s.particles, 2};
    check(H5Dset_extent(s.frame_time, one), s.context, "cut frames/time");
    check(H5Dset_extent(s.frame_position, three), s.context, "cut frames/position");
    check(H5Dset_extent(s.frame_velocity, three), s.context, "cut frames/velocity");
    if (file.physics.has_rotation()) {
      s.frame_angular_velocity = dataset_handle(H5Dopen2(s.file, "frames/angular_velocity", H5P_DEFAULT), s.context,
                                                "open frames/angular_velocity");
      s.frame_orientation =
          dataset_handle(H5Dopen2(s.file, "frames/orientation", H5P_DEFAULT), s.context, "open frames/orientation");
      const hsize_t two[2] = {s.frames, s.particles};
      check(H5Dset_extent(s.frame_angular_velocity, two), s.context, "cut frames/angular_velocity");
      check(H5Dset_extent(s.frame_orientation, two), s.context, "cut frames/orientation");
    }
  }
  check(H5Fflush(s.file, H5F_SCOPE_GLOBAL), s.context, "flush");
}

RunWriter::~RunWriter() { close(); }

void RunWriter::sync() {
  auto& s = *impl_;
  if (s.broken || s.file.get() < 0) return;
  check(H5Fflush(s.file, H5F_SCOPE_GLOBAL), s.context, "flush");
  void* handle = nullptr;
  check(H5Fget_vfd_handle(s.file, H5P_DEFAULT, &handle), s.context, "file handle");
  if (handle && fsync(*static_cast<int*>(handle)) != 0)
    throw IoError(s.context + ": cannot flush to disk: " + std::strerror(errno));
}

void RunWriter::close() noexcept {
  if (impl_) impl_->close();
}

const std::filesystem::path& RunWriter::partial_path() const { return impl_->partial_path; }
std::size_t RunWriter::frames() const { return impl_->frames; }

void RunWriter::write_frame(const Frame& frame) {
  auto& s = *impl_;
  if (s.broken) throw IoError(s.context + ": an earlier write failed");
  if (!s.frame_time.get() || s.file.get() < 0) throw IoError(s.context + ": the run file has no frames group");
  try {
    s.write(frame);
  } catch (const IoError& e) {
    s.broken = true;
    // The system's reason when HDF5 reported one ("No space left on device",
    // "File too large", already in the message); without one, the likeliest
    // is guessed.
    throw IoError(std::string(e.what()) + (e.reason.empty() ? " (is the disk full?)" : "") + "; " +
                      s.partial_path.string() + " keeps the " + std::to_string(s.frames) + " frames written before",
                  e.reason);
  }
}

void RunWriter::Impl::write(const Frame& frame) {
  auto& s = *this;
  if (frame.size() != s.particles) throw IoError(s.context + ": frame has the wrong number of particles");
  const hsize_t one[1] = {s.frames + 1};
  check(H5Dset_extent(s.frame_time, one), s.context, "extend frames/time");
  {
    Handle space = space_handle(H5Dget_space(s.frame_time), s.context, "frames/time");
    const hsize_t start[1] = {s.frames}, count[1] = {1};
    check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), s.context, "frames/time");
    Handle memory = space_handle(H5Screate_simple(1, count, nullptr), s.context, "frames/time");
    check(H5Dwrite(s.frame_time, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, &frame.time), s.context,
          "write frames/time");
  }
  s.append(s.frame_position, 3, frame.position.data()->data(), "frames/position");
  std::vector<std::array<double, 2>> zero;
  const auto* velocity = frame.velocity.size() == s.particles ? &frame.velocity : nullptr;
  if (!velocity) {
    zero.assign(s.particles, {0.0, 0.0});
    velocity = &zero;
  }
  s.append(s.frame_velocity, 3, velocity->data()->data(), "frames/velocity");
  if (s.frame_orientation.get() >= 0) {
    if (frame.angular_velocity.size() != s.particles || frame.orientation.size() != s.particles)
      throw IoError(s.context + ": a frame of rough disks without their spins");
    s.append(s.frame_angular_velocity, 2, frame.angular_velocity.data(), "frames/angular_velocity");
    s.append(s.frame_orientation, 2, frame.orientation.data(), "frames/orientation");
  }
  // Flushed frame by frame, so that after a failed write (a full disk) the
  // file on disk is complete up to the last frame written.
  check(H5Fflush(s.file, H5F_SCOPE_LOCAL), s.context, "flush");
  ++s.frames;
}

std::filesystem::path RunWriter::finish(const sim::Profiles& profiles, const sim::Series& series,
                                        const sim::RunStats& stats, bool complete) {
  auto& s = *impl_;
  if (s.finished) throw IoError(s.context + ": finished twice");
  s.finished = true;
  if (profiles.bins > 0) {
    Handle g = make_group(s.file, "profiles", s.context);
    const std::size_t S = static_cast<std::size_t>(profiles.species), B = static_cast<std::size_t>(profiles.bins);
    write_dataset(g, "z", {B}, profiles.z, s.context);
    write_dataset(g, "density", {S, B}, profiles.density, s.context);
    write_dataset(g, "density_error", {S, B}, profiles.density_error, s.context);
    write_dataset(g, "temperature", {S, B}, profiles.temperature, s.context);
    write_dataset(g, "temperature_error", {S, B}, profiles.temperature_error, s.context);
    if (!profiles.rotational_temperature.empty()) {
      write_dataset(g, "rotational_temperature", {S, B}, profiles.rotational_temperature, s.context);
      write_dataset(g, "rotational_temperature_error", {S, B}, profiles.rotational_temperature_error, s.context);
    }
    write_dataset(g, "density_blocks", {static_cast<std::size_t>(profiles.blocks), S, B}, profiles.density_blocks,
                  s.context);
    write_attribute(g, "samples", static_cast<long long>(profiles.samples), s.context);
    write_attribute(g, "blocks", static_cast<long long>(profiles.blocks), s.context);
  }
  if (series.species > 0 && !series.time.empty()) {
    Handle g = make_group(s.file, "series", s.context);
    const std::size_t M = series.time.size(), S = static_cast<std::size_t>(series.species);
    write_dataset(g, "time", {M}, series.time, s.context);
    write_dataset(g, "temperature", {M, S}, series.temperature, s.context);
    write_dataset(g, "collisions", {M}, series.collisions, s.context);
    write_dataset(g, "pressure", {M}, series.pressure, s.context);
    // Only what the run modelled: wall series with walls, potential energy with gravity.
    if (!series.wall_collisions.empty()) {
      write_dataset(g, "wall_collisions", {M, sim::wall_sides}, series.wall_collisions, s.context);
      write_dataset(g, "wall_work", {M, sim::wall_sides}, series.wall_work, s.context);
    }
    if (!series.potential_energy.empty()) write_dataset(g, "potential_energy", {M}, series.potential_energy, s.context);
    if (!series.rotational_temperature.empty())
      write_dataset(g, "rotational_temperature", {M, S}, series.rotational_temperature, s.context);
  }
  Handle g = make_group(s.file, "stats", s.context);
  write_attribute(g, "collisions", static_cast<long long>(stats.collisions), s.context);
  write_attribute(g, "events", static_cast<long long>(stats.events), s.context);
  write_attribute(g, "cell_crossings", static_cast<long long>(stats.cell_crossings), s.context);
  write_attribute(g, "reservoir_crossings", static_cast<long long>(stats.reservoir_crossings), s.context);
  write_attribute(g, "band_kicks", static_cast<long long>(stats.band_kicks), s.context);
  write_attribute(g, "stale_events", static_cast<long long>(stats.stale_events), s.context);
  write_attribute(g, "overlaps", static_cast<long long>(stats.overlaps), s.context);
  write_attribute(g, "tc_elastic", static_cast<long long>(stats.tc_elastic), s.context);
  write_attribute(g, "wall_seconds", stats.wall_seconds, s.context);
  g.reset();
  if (complete) {
    // Overwrite the attribute written as 0 at creation.
    check(H5Adelete(s.file, "complete"), s.context, "complete");
    write_attribute(s.file, "complete", 1LL, s.context);
  }
  check(H5Fflush(s.file, H5F_SCOPE_GLOBAL), s.context, "flush");
  s.close();
  if (!complete) return s.partial_path;
  // On the disk before it is named complete: a crash never leaves a run.h5
  // whose data the kernel had not written.
  try {
    files::move_into_place(s.partial_path, s.final_path, true);
  } catch (const files::FileError& e) {
    throw IoError(s.context + ": " + e.what());
  }
  return s.final_path;
}

}  // namespace granmovie::io
