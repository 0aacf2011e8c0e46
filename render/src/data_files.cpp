#include "granmovie/render/data_files.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

#include "granmovie/render/error.hpp"

namespace granmovie::render {
namespace {

// GRANMOVIE_DATA_FROM_BIN, GRANMOVIE_DATA_FROM_LIB: share/granmovie relative to
// bin/ and lib/ (render/CMakeLists.txt), e.g. "../share/granmovie".

std::optional<std::filesystem::path> program_dir() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error || exe.empty()) return std::nullopt;
  return exe.parent_path();
}

// The folder of the file this function was loaded from: libgranmovie_render.so
// (or the program itself, were the library linked statically).
std::optional<std::filesystem::path> library_dir() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<const void*>(&library_dir), &info) || !info.dli_fname || !*info.dli_fname)
    return std::nullopt;
  std::error_code error;
  const auto path = std::filesystem::weakly_canonical(info.dli_fname, error);
  if (error) return std::nullopt;
  return path.parent_path();
}

}  // namespace

std::vector<std::filesystem::path> data_dirs() {
  std::vector<std::filesystem::path> dirs;
  const auto add = [&dirs](const std::filesystem::path& dir) {
    const auto normal = dir.lexically_normal();
    for (const auto& d : dirs)
      if (d == normal) return;
    dirs.push_back(normal);
  };
  if (const char* assets = std::getenv("GRANMOVIE_ASSETS"); assets && *assets) add(assets);
  if (const auto dir = program_dir()) add(*dir / GRANMOVIE_DATA_FROM_BIN);
  if (const auto dir = library_dir()) add(*dir / GRANMOVIE_DATA_FROM_LIB);
  return dirs;
}

std::optional<std::filesystem::path> find_data_file(const std::filesystem::path& relative) {
  for (const auto& dir : data_dirs()) {
    std::error_code error;
    const auto path = dir / relative;
    if (std::filesystem::is_regular_file(path, error)) return path;
  }
  return std::nullopt;
}

std::filesystem::path data_file(const std::filesystem::path& relative) {
  if (auto path = find_data_file(relative)) return *path;
  std::string searched;
  for (const auto& dir : data_dirs()) searched += (searched.empty() ? "" : ", ") + dir.string();
  throw RenderError("cannot find granmovie's data file " + relative.string() + " (searched: " +
                    (searched.empty() ? "nowhere" : searched) +
                    "); reinstall granmovie, or set GRANMOVIE_ASSETS to a folder holding it");
}

}  // namespace granmovie::render
