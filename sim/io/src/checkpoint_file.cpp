#include "granmovie/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "granmovie/io/run_writer.hpp"
#include "hdf5_file.hpp"

namespace granmovie::io {

using namespace detail;

namespace {

// Forces a file's data to the disk (so that the rename that follows never
// publishes a file the kernel has not written yet).
void sync_file(const std::filesystem::path& path, const std::string& context) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) close(fd);
    throw IoError(context + ": cannot flush " + path.string() + " to disk: " + reason);
  }
  close(fd);
}

// What a resume relies on besides the state, as one text: its copy under the
// checksum (dataset "attributes") must equal the attributes it is made of.
std::string checked_attributes(const std::string& version, const Checkpoint& c) {
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.17g", c.wall_seconds);
  return "program_version " + version + "\nframes " + std::to_string(c.frames) + "\nresumes " +
         std::to_string(c.resumes) + "\nwall_seconds " + wall + "\nfinished " + (c.finished ? "1" : "0") + "\nscene\n" + c.scene;
}

// Bytes under a Fletcher-32 checksum: chunked (at most 4 MiB a chunk), the
// checksum verified by HDF5 on every read.
void write_checked_bytes(hid_t file, const char* name, const void* data, hsize_t size, const std::string& context,
                         bool kill_for_test = false) {
  const hsize_t chunk = std::max<hsize_t>(1, std::min<hsize_t>(size, hsize_t{1} << 22));
  Handle space = space_handle(H5Screate_simple(1, &size, nullptr), context, name);
  Handle plist = plist_handle(H5Pcreate(H5P_DATASET_CREATE), context, name);
  check(H5Pset_chunk(plist, 1, &chunk), context, name);
  check(H5Pset_fletcher32(plist), context, name);
  Handle set = dataset_handle(H5Dcreate2(file, name, H5T_NATIVE_UINT8, space, H5P_DEFAULT, plist, H5P_DEFAULT), context,
                              std::string("create ") + name);
  if (kill_for_test) std::raise(SIGKILL);  // a test: killed while the new checkpoint is half written
  if (size > 0) check(H5Dwrite(set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), context, std::string("write ") + name);
}

std::vector<std::byte> read_checked_bytes(hid_t file, const char* name, const std::string& context) {
  const auto dims = dataset_dims(file, name, context);
  if (dims.size() != 1) throw IoError(context + ": damaged (" + name + ")");
  Handle set = dataset_handle(H5Dopen2(file, name, H5P_DEFAULT), context, std::string("open ") + name);
  expect_stored(set, name, dims[0], 1, context);
  std::vector<std::byte> bytes(dims[0]);
  if (dims[0] > 0) check(H5Dread(set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), context, std::string("read ") + name);
  return bytes;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) {
  quiet_errors();
  const std::string context = path.string();
  std::filesystem::path temporary = path;
  temporary += ".new";
  {
    Handle file = create_file(temporary, "granmovie-checkpoint", checkpoint_format_version, context);
    write_attribute(file, "scene", c.scene, context);
    write_attribute(file, "frames", static_cast<long long>(c.frames), context);
    write_attribute(file, "resumes", static_cast<long long>(c.resumes), context);
    write_attribute(file, "wall_seconds", c.wall_seconds, context);
    write_attribute(file, "finished", static_cast<long long>(c.finished ? 1 : 0), context);
    const std::string attributes = checked_attributes(program_version(), c);
    write_checked_bytes(file, "attributes", attributes.data(), attributes.size(), context);
    const char* kill = std::getenv("GRANMOVIE_TEST_KILL_IN_CHECKPOINT");
    write_checked_bytes(file, "state", c.state.data(), c.state.size(), context, kill && std::strcmp(kill, "1") == 0);
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), context, "flush");
  }
  sync_file(temporary, context);
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw IoError(context + ": cannot rename " + temporary.string() + ": " + error.message());
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  quiet_errors();
  const std::string context = path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw IoError(context + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw IoError(context + ": damaged (not an HDF5 file, or truncated)");
  Checkpoint c;
  std::string format;
  long long version = 0;
  bool opened = false;
  try {
    Handle file = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), context, "cannot open");
    opened = true;
    if (H5Aexists(file, "format") > 0) format = read_string_attribute(file, "format", context);
    if (format != "granmovie-checkpoint") throw IoError(context + ": not a granmovie checkpoint");
    version = read_integer_attribute(file, "format_version", context);
    if (version != checkpoint_format_version) throw IoError(context + ": format version");
    c.program_version = read_string_attribute(file, "program_version", context);
    c.scene = read_string_attribute(file, "scene", context);
    c.frames = static_cast<std::uint64_t>(read_integer_attribute(file, "frames", context));
    c.resumes = read_integer_attribute(file, "resumes", context);
    c.wall_seconds = read_double_attribute(file, "wall_seconds", context);
    c.finished = read_integer_attribute(file, "finished", context) == 1;
    const std::vector<std::byte> attributes = read_checked_bytes(file, "attributes", context);
    if (std::string(reinterpret_cast<const char*>(attributes.data()), attributes.size()) != checked_attributes(c.program_version, c))
      throw IoError(context + ": damaged (its attributes differ from their copy under the checksum)");
    c.state = read_checked_bytes(file, "state", context);
  } catch (const IoError& e) {
    if (!opened) throw IoError(std::string(e.what()) + " (a damaged or truncated checkpoint)");
    if (format != "granmovie-checkpoint") throw IoError(context + ": not a granmovie checkpoint");
    if (version != checkpoint_format_version)
      throw IoError(context + ": a checkpoint of format version " + std::to_string(version) + "; this program reads " +
                    std::to_string(checkpoint_format_version));
    throw IoError(std::string(e.what()) + " (a damaged checkpoint)");
  }
  return c;
}

}  // namespace granmovie::io
