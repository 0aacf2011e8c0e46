#include "granmovie/scene/text_file.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace granmovie::scene {
namespace {

std::atomic<const std::atomic<bool>*> stop_flag{nullptr};

bool stop_requested() {
  const std::atomic<bool>* flag = stop_flag.load();
  return flag && flag->load();
}

// Closes the descriptor however the read ends.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

void stop_reads_when(const std::atomic<bool>* flag) { stop_flag = flag; }

std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& kind) {
  const auto stopped = [&] { return ReadStopped(path.string() + ": stopped while waiting for the " + kind); };
  const auto failed = [&](const std::string& what) {
    return SceneError(path.string() + ": cannot " + what + " the " + kind + ": " + std::strerror(errno));
  };
  // Non-blocking, so that opening a FIFO does not wait for its writer (the
  // wait is in poll below, where a stop is seen).
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    if (errno == EINTR && stop_requested()) throw stopped();
    throw failed("open");
  }
  std::string text;
  char buffer[1 << 16];
  while (true) {
    if (stop_requested()) throw stopped();
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n > 0) {
      text.append(buffer, static_cast<std::size_t>(n));
      if (text.size() > max_bytes)
        throw SceneError(path.string() + ": larger than " + std::to_string(max_bytes >> 20) + " MB, which no " + kind +
                         " is");
      continue;
    }
    if (n == 0) {
      // The end of the file; or, for a FIFO no writer has opened yet, no
      // writer: wait for one as a blocking read would (POLLHUP is only
      // reported once a writer has come and gone).
      struct stat info{};
      if (fstat(file.fd, &info) != 0 || !S_ISFIFO(info.st_mode) || !text.empty()) return text;
      pollfd wait{file.fd, POLLIN, 0};
      const int ready = ::poll(&wait, 1, 100);  // ms: how soon a stop is seen
      if (ready < 0 && errno != EINTR) throw failed("read");
      if (ready > 0 && (wait.revents & POLLHUP) && !(wait.revents & POLLIN)) return text;  // the writer came and went
      continue;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) throw failed("read");
    pollfd wait{file.fd, POLLIN, 0};
    if (::poll(&wait, 1, 100) < 0 && errno != EINTR) throw failed("read");
  }
}

}  // namespace granmovie::scene
