#include "text_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "commands.hpp"
#include "granmovie/files/output_files.hpp"

namespace granmovie::tools {

void write_text_file(const std::filesystem::path& path, std::string_view text) {
  const auto target = files::output_target(path), partial = files::partial_name(target);
  files::RemoveUnlessRenamed cleanup(partial);
  files::UniqueFd fd = files::create_new_file(partial);
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = write(fd.get(), text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UsageError("writing " + partial.string() + " failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (const int error = fd.close(); error != 0)
    throw UsageError("writing " + partial.string() + " failed: " + std::strerror(error));
  files::move_into_place(partial, target);
  cleanup.renamed();
}

}  // namespace granmovie::tools
