#pragma once
// TempDir: a fresh, uniquely named folder under the system's temporary folder
// (mkdtemp), removed with everything in it when the object goes. Every test
// and benchmark that writes files makes its own, so that `ctest -j`, repeated
// runs and two checkouts at once never share a path.
// GRANMOVIE_KEEP_TEMP=1 keeps the folders, to look at what a failing test wrote.

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace granmovie::test {

class TempDir {
 public:
  explicit TempDir(const std::string& label = "test") {
    std::string pattern = (std::filesystem::temp_directory_path() / ("granmovie-" + label + "-XXXXXX")).string();
    if (!mkdtemp(pattern.data()))
      throw std::system_error(errno, std::generic_category(), "TempDir: mkdtemp " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    if (const char* keep = std::getenv("GRANMOVIE_KEEP_TEMP"); keep && std::strcmp(keep, "1") == 0) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace granmovie::test
