#pragma once
// Helpers shared by the fuzz targets (tests/fuzz). A reader that takes a path
// (HDF5, libpng through a FILE*) gets each input as a file: one scratch file
// per process, in a folder of its own (TempDir: mkdtemp under the system's
// temporary folder), rewritten for every input and removed at exit. Processes
// run side by side (-fork, -jobs) never share it.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "temp_dir.hpp"

namespace granmovie::fuzz {

// Writes the input to the process's scratch file `name` and returns its path.
// A failed write is the harness's failure, not a finding: it aborts loudly.
inline const std::filesystem::path& write_input(const char* label, const char* name, const std::uint8_t* data,
                                                std::size_t size) {
  static const test::TempDir dir(label);
  static const std::filesystem::path path = dir / name;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file || (size > 0 && std::fwrite(data, 1, size, file) != size) || std::fclose(file) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

// An invariant of the library broken: reported as a crash, with a reason.
[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

}  // namespace granmovie::fuzz
