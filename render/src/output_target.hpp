#pragma once
// Where a file named by the user is written: through a symbolic link to the
// file it points to (never replacing the link), and never over a folder.

#include <filesystem>
#include <system_error>

#include "granmovie/render/error.hpp"

namespace granmovie::render::detail {

inline std::filesystem::path output_target(const std::filesystem::path& path) {
  if (path.empty() || !path.has_filename()) throw RenderError(path.string() + ": expected a file name, got a folder");
  std::error_code error;
  std::filesystem::path target = path;
  if (std::filesystem::is_symlink(path, error)) {
    const auto resolved = std::filesystem::weakly_canonical(path, error);
    if (!error) target = resolved;
  }
  if (std::filesystem::is_directory(target, error)) throw RenderError(path.string() + ": is a folder");
  return target;
}

// True when the target exists and is not a regular file (a device, a pipe).
inline bool is_special_file(const std::filesystem::path& target) {
  std::error_code error;
  return std::filesystem::exists(target, error) && !std::filesystem::is_regular_file(target, error);
}

}  // namespace granmovie::render::detail
