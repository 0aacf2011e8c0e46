// GSD files (HOOMD-blue's format, file layer version 2.0, "hoomd" schema 1.4)
// written directly: Debian has no C or C++ GSD library, and a writer of a
// whole file at once needs little of the format.
//
// The file layer: a 256-byte header; data chunks, each a row-major N x M array
// of one type; a name list (the chunk names, each ended by a NUL, padded with
// NULs to a multiple of 64 bytes); an index of 32-byte entries (frame, N,
// location, M, name id, type, flags), sorted by frame and then name id, which
// readers binary-search. Chunks and index are written as frames come; the name
// list, index and header (which points at both) at the end, so the header is
// written last, over the zeros the file begins with: until then no reader
// takes the file for a GSD file. Little-endian, like every x86 and ARM
// machine granmovie runs on.
//
// The schema: every frame holds the whole state (step, box, dimensions = 2, N,
// types, typeid, mass, diameter, position, velocity) and log/time, rather
// than leaving out what equals frame 0 as HOOMD-blue does: about 40 % more
// bytes, but every frame reads alone in any reader. Lengths in millimetres
// (trajectory_writer.hpp); rough disks add their orientation, moment of
// inertia and angular momentum (spins(), below). HOOMD's box is centred on the origin, so positions
// are shifted by half the box (docs/export.md).

#include <bit>
#include <cmath>
#include <cstring>
#include <string_view>

#include "granmovie/io/run_writer.hpp"
#include "trajectory_writers.hpp"

namespace granmovie::io::detail {
namespace {

static_assert(std::endian::native == std::endian::little, "GSD files are written in the machine's byte order");

constexpr std::uint64_t gsd_magic = 0x65DF65DF65DF65DFULL;
constexpr std::uint32_t make_version(std::uint32_t major, std::uint32_t minor) { return major << 16 | minor; }
constexpr std::size_t name_block = 64;  // the name list's size is a multiple of this

// Element types of the file layer.
enum GsdType : std::uint8_t { Uint8 = 1, Uint32 = 3, Uint64 = 4, Int8 = 5, Float32 = 9, Float64 = 10 };

struct Header {
  std::uint64_t magic;
  std::uint64_t index_location;
  std::uint64_t index_allocated_entries;
  std::uint64_t namelist_location;
  std::uint64_t namelist_allocated_entries;  // the name list's bytes / 64
  std::uint32_t schema_version;
  std::uint32_t gsd_version;
  char application[64];
  char schema[64];
  char reserved[80];
};
static_assert(sizeof(Header) == 256);

struct IndexEntry {
  std::uint64_t frame;
  std::uint64_t n;
  std::int64_t location;
  std::uint32_t m;
  std::uint16_t id;
  std::uint8_t type;
  std::uint8_t flags;
};
static_assert(sizeof(IndexEntry) == 32);

// The chunk names, in name-id order; each frame writes its chunks in this
// order, so the index comes out sorted by (frame, id) as the format requires.
enum Chunk : std::uint16_t {
  Step, Dimensions, Box, ParticleCount, Types, TypeId, Mass, Diameter, Position, Velocity, Time,
  Orientation, MomentInertia, AngularMomentum, ChunkCount
};
constexpr std::string_view chunk_names[ChunkCount] = {
    "configuration/step", "configuration/dimensions", "configuration/box", "particles/N",
    "particles/types",    "particles/typeid",         "particles/mass",    "particles/diameter",
    "particles/position", "particles/velocity",       "log/time",
    "particles/orientation", "particles/moment_inertia", "particles/angmom"};

class GsdWriter final : public TrajectoryWriter {
 public:
  GsdWriter(TrajectoryFile file, const TrajectorySpecies& species)
      : path_(file.name()), species_(species), out_(std::move(file)) {
    const Header zeros{};
    write_bytes(&zeros, sizeof zeros);
  }

  void add(const Frame& frame, std::uint64_t step) override {
    check_frame(frame);
    const std::size_t n = frame.size();
    constexpr double mm = trajectory_millimetres_per_metre;
    const float w = static_cast<float>(frame.box[0] * mm), h = static_cast<float>(frame.box[1] * mm);
    const float box[6] = {w, h, 0, 0, 0, 0};  // Lx, Ly, Lz = 0 in 2D, no tilt
    const std::uint8_t dimensions = 2;
    const auto count = static_cast<std::uint32_t>(n);

    chunk(Step, Uint64, 1, 1, &step);
    chunk(Dimensions, Uint8, 1, 1, &dimensions);
    chunk(Box, Float32, 6, 1, box);
    chunk(ParticleCount, Uint32, 1, 1, &count);
    chunk(Types, Int8, types_.size() / type_width_, type_width_, types_.data());
    std::vector<std::uint32_t> type_ids(n);
    std::vector<float> mass(n), diameter(n), xyz(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(frame.species[i]);
      type_ids[i] = static_cast<std::uint32_t>(k);
      // Each disk's own with a radius spread (the frame's disk arrays).
      mass[i] = static_cast<float>(frame.disk_mass.empty() ? species_.masses[k] : frame.disk_mass[i]);
      diameter[i] = static_cast<float>(2 * frame.radius(i) * mm);
    }
    chunk(TypeId, Uint32, n, 1, type_ids.data());
    chunk(Mass, Float32, n, 1, mass.data());
    chunk(Diameter, Float32, n, 1, diameter.data());
    // HOOMD's box spans [-L/2, L/2): our x in [0, width), z in [0, height)
    // become x - width/2, y = z - height/2 (in double, then rounded once).
    for (std::size_t i = 0; i < n; ++i) {
      xyz[3 * i] = static_cast<float>((frame.position[i][0] - frame.box[0] / 2) * mm);
      xyz[3 * i + 1] = static_cast<float>((frame.position[i][1] - frame.box[1] / 2) * mm);
      xyz[3 * i + 2] = 0;
    }
    chunk(Position, Float32, n, 3, xyz.data());
    if (frame.velocity.size() == n) {
      for (std::size_t i = 0; i < n; ++i) {
        xyz[3 * i] = static_cast<float>(frame.velocity[i][0] * mm);
        xyz[3 * i + 1] = static_cast<float>(frame.velocity[i][1] * mm);
        xyz[3 * i + 2] = 0;
      }
      chunk(Velocity, Float32, n, 3, xyz.data());
    }
    chunk(Time, Float64, 1, 1, &frame.time);
    if (frame.orientation.size() == n && frame.angular_velocity.size() == n && frame.species_inertia.size() == s_count(frame))
      spins(frame);
    ++frames_;
  }

  void finish() override {
    if (frames_ == 0) throw IoError(path_.string() + ": a GSD file needs at least one frame");
    std::string names;
    // The names of the chunks written: the spins' only when a frame had them,
    // so that a smooth run's file is what it was before rough disks.
    const std::size_t named = spins_written_ ? ChunkCount : Orientation;
    for (std::size_t k = 0; k < named; ++k) (names += chunk_names[k]) += '\0';
    names.resize((names.size() + 1 + name_block - 1) / name_block * name_block, '\0');  // ends in an empty name
    Header header{};
    header.magic = gsd_magic;
    header.namelist_location = offset_;
    header.namelist_allocated_entries = names.size() / name_block;
    write_bytes(names.data(), names.size());
    header.index_location = offset_;
    header.index_allocated_entries = index_.size();
    write_bytes(index_.data(), index_.size() * sizeof(IndexEntry));
    header.schema_version = make_version(1, 4);
    header.gsd_version = make_version(2, 0);
    const std::string application = "granmovie " + program_version();
    std::strncpy(header.application, application.c_str(), sizeof header.application - 1);
    std::strncpy(header.schema, "hoomd", sizeof header.schema - 1);
    out_.seek_to_start();
    out_.write(&header, sizeof header);
    out_.close();
  }

  std::size_t frames() const override { return frames_; }

 private:
  static std::size_t s_count(const Frame& frame) { return frame.species_radius.size(); }

  // Rough disks, as HOOMD-blue keeps rotation in 2D (about z): the
  // orientation q = (cos(phi/2), 0, 0, sin(phi/2)), the principal moments
  // (0, 0, I) with I = q_k m a^2 (mass units mm^2), and the angular momentum
  // as HOOMD's conjugate quaternion p = 2 q (x) (0, L_body), L_body = (0, 0, I w):
  // p = (-2 sin(phi/2) I w, 0, 0, 2 cos(phi/2) I w) (mass units mm^2/s).
  void spins(const Frame& frame) {
    const std::size_t n = frame.size();
    constexpr double mm = trajectory_millimetres_per_metre;
    std::vector<float> orientation(4 * n), moment(3 * n), angmom(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(frame.species[i]);
      const double a = frame.species_radius[k] * mm;
      const double inertia = frame.species_inertia[k] * species_.masses[k] * a * a;
      const double c = std::cos(frame.orientation[i] / 2), s = std::sin(frame.orientation[i] / 2);
      const double l = inertia * frame.angular_velocity[i];
      orientation[4 * i] = static_cast<float>(c);
      orientation[4 * i + 3] = static_cast<float>(s);
      moment[3 * i + 2] = static_cast<float>(inertia);
      angmom[4 * i] = static_cast<float>(-2 * s * l);
      angmom[4 * i + 3] = static_cast<float>(2 * c * l);
    }
    chunk(Orientation, Float32, n, 4, orientation.data());
    chunk(MomentInertia, Float32, n, 3, moment.data());
    chunk(AngularMomentum, Float32, n, 4, angmom.data());
    spins_written_ = true;
  }

  void write_bytes(const void* data, std::size_t bytes) {
    out_.write(data, bytes);
    offset_ += bytes;
  }

  void chunk(Chunk id, GsdType type, std::size_t n, std::size_t m, const void* data) {
    static constexpr std::size_t sizes[] = {0, 1, 2, 4, 8, 1, 2, 4, 8, 4, 8};
    // Readers refuse to read an empty chunk; an absent one reads as its default.
    if (n * m == 0) return;
    index_.push_back({frames_, n, static_cast<std::int64_t>(offset_), static_cast<std::uint32_t>(m), id, type, 0});
    write_bytes(data, n * m * sizes[type]);
  }

  // The first frame fixes the particles and species; the type names are
  // stored as a rows x width array of NUL-padded UTF-8 (particles/types).
  void check_frame(const Frame& frame) {
    const std::size_t n = frame.size(), s = frame.species_radius.size();
    if (frame.species.size() != n || (!frame.velocity.empty() && frame.velocity.size() != n) ||
        (!frame.disk_radius.empty() && frame.disk_radius.size() != n) || (!frame.disk_mass.empty() && frame.disk_mass.size() != n))
      throw IoError(path_.string() + ": a frame's arrays differ in length");
    if (species_.names.size() != s || species_.masses.size() != s)
      throw IoError(path_.string() + ": " + std::to_string(s) + " species in the frame, " +
                    std::to_string(species_.names.size()) + " names and " + std::to_string(species_.masses.size()) +
                    " masses given");
    for (const auto k : frame.species)
      if (k < 0 || static_cast<std::size_t>(k) >= s) throw IoError(path_.string() + ": a species index out of range");
    if (frames_ == 0) {
      particles_ = n;
      type_width_ = 1;
      for (const auto& name : species_.names) type_width_ = std::max(type_width_, name.size() + 1);
      types_.assign(s * type_width_, 0);
      for (std::size_t k = 0; k < s; ++k)
        std::memcpy(types_.data() + k * type_width_, species_.names[k].data(), species_.names[k].size());
    } else if (n != particles_) {
      throw IoError(path_.string() + ": a frame of " + std::to_string(n) + " particles after frames of " +
                    std::to_string(particles_));
    }
  }

  std::filesystem::path path_;
  TrajectorySpecies species_;
  TrajectoryFile out_;
  std::uint64_t offset_ = 0;
  std::vector<IndexEntry> index_;
  std::uint64_t frames_ = 0;
  bool spins_written_ = false;
  std::size_t particles_ = 0, type_width_ = 1;
  std::vector<std::int8_t> types_;
};

}  // namespace

std::unique_ptr<TrajectoryWriter> make_gsd_writer(TrajectoryFile file, const TrajectorySpecies& species) {
  return std::make_unique<GsdWriter>(std::move(file), species);
}

}  // namespace granmovie::io::detail
