#pragma once
// Terminal output for long commands: a progress line that rewrites itself on
// a terminal (and stays silent otherwise), and stop requests from signals.

#include <atomic>
#include <string>

namespace granmovie::tools {

// SIGINT, SIGTERM and SIGHUP (a closed terminal, a batch scheduler) set the
// returned flag instead of killing the process, so a run can close its files;
// a second signal kills at once.
const std::atomic<bool>& install_stop_handlers();
// The signal that set the flag (0 if none).
int stop_signal();

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  ~ProgressLine();
  void show(const std::string& text);
  void clear();

 private:
  bool enabled_;
  bool shown_ = false;
};

std::string human_count(double value);     // 1.52e6 -> "1.52 M"
std::string human_seconds(double seconds); // 75 -> "1 min 15 s"

}  // namespace granmovie::tools
