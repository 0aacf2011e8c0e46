#include "granmovie/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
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
    // The state under a checksum: chunked (at most 4 MiB a chunk) with Fletcher-32.
    const hsize_t size = c.state.size();
    const hsize_t chunk = std::max<hsize_t>(1, std::min<hsize_t>(size, hsize_t{1} << 22));
    Handle space = space_handle(H5Screate_simple(1, &size, nullptr), context, "state");
    Handle plist = plist_handle(H5Pcreate(H5P_DATASET_CREATE), context, "state");
    check(H5Pset_chunk(plist, 1, &chunk), context, "state");
    check(H5Pset_fletcher32(plist), context, "state");
    Handle set = dataset_handle(H5Dcreate2(file, "state", H5T_NATIVE_UINT8, space, H5P_DEFAULT, plist, H5P_DEFAULT),
                                context, "create state");
    if (const char* kill = std::getenv("GRANMOVIE_TEST_KILL_IN_CHECKPOINT"); kill && std::strcmp(kill, "1") == 0)
      std::raise(SIGKILL);  // a test: killed while the new checkpoint is half written
    if (size > 0) check(H5Dwrite(set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.state.data()), context, "write state");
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
    const auto dims = dataset_dims(file, "state", context);
    if (dims.size() != 1) throw IoError(context + ": damaged (state)");
    Handle set = dataset_handle(H5Dopen2(file, "state", H5P_DEFAULT), context, "open state");
    expect_stored(set, "state", dims[0], 1, context);
    c.state.resize(dims[0]);
    if (dims[0] > 0) check(H5Dread(set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.state.data()), context, "read state");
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
