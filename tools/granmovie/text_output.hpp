#pragma once
// A text output (a report page, a JUnit file) written as every output is:
// into NAME.partial.EXT, made new, renamed into place when complete
// (granmovie/files/output_files.hpp).

#include <filesystem>
#include <string_view>

namespace granmovie::tools {

// Throws UsageError naming the file when a write fails.
void write_text_file(const std::filesystem::path& path, std::string_view text);

}  // namespace granmovie::tools
