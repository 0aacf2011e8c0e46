#pragma once
// Terminal output for long commands: a progress line that rewrites itself on
// a terminal, printed whole every so often where no terminal is (a log file,
// Slurm's output), and stop requests from signals.

#include <atomic>
#include <chrono>
#include <string>

namespace granmovie::tools {

// SIGINT, SIGTERM and SIGHUP (a closed terminal, a batch scheduler) set the
// returned flag instead of killing the process, so a run can close its files;
// a second signal kills at once.
const std::atomic<bool>& install_stop_handlers();
// The signal that set the flag (0 if none).
int stop_signal();

// Progress: with `enabled`, on a terminal (stderr) one line rewritten in
// place; and, when stdout is not a terminal and log_every > 0 (seconds),
// the text as a line of its own on stdout every log_every seconds (the first
// after log_every), so a log shows a long command moving.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled, double log_every = 0);
  ~ProgressLine();
  void show(const std::string& text);
  void clear();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::duration log_every_{};  // zero: no log lines
  std::chrono::steady_clock::time_point next_log_;
};

// The default of --progress-every (s).
inline constexpr double default_progress_every = 60;

std::string human_count(double value);     // 1.52e6 -> "1.52 M"
std::string human_seconds(double seconds); // 75 -> "1 min 15 s"

}  // namespace granmovie::tools
