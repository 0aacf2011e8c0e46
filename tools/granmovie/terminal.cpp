#include "terminal.hpp"

#include "granmovie/scene/text_file.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace granmovie::tools {
namespace {

std::atomic<bool> stop_requested{false};
std::atomic<int> stop_signal_number{0};

extern "C" void on_stop_signal(int signal) {
  if (stop_requested.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  stop_signal_number = signal;
}

}  // namespace

const std::atomic<bool>& install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGHUP, on_stop_signal);
  scene::stop_reads_when(&stop_requested);  // a scene read from a FIFO that never comes
  return stop_requested;
}

int stop_signal() { return stop_signal_number.load(); }

ProgressLine::ProgressLine(bool enabled, double log_every) : enabled_(enabled && isatty(STDERR_FILENO)) {
  if (enabled && log_every > 0 && !isatty(STDOUT_FILENO)) {
    log_every_ = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(log_every));
    next_log_ = std::chrono::steady_clock::now() + log_every_;
  }
}
ProgressLine::~ProgressLine() { clear(); }

void ProgressLine::show(const std::string& text) {
  if (log_every_.count() > 0) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_log_) {
      std::cout << text << std::endl;  // a whole line, flushed: a log read as it grows shows it
      while (next_log_ <= now) next_log_ += log_every_;
    }
  }
  if (!enabled_) return;
  std::cerr << "\r\033[K" << text << std::flush;
  shown_ = true;
}

void ProgressLine::clear() {
  if (!shown_) return;
  std::cerr << "\r\033[K" << std::flush;
  shown_ = false;
}

std::string human_count(double value) {
  char buffer[32];
  if (value >= 1e9) std::snprintf(buffer, sizeof buffer, "%.2f G", value / 1e9);
  else if (value >= 1e6) std::snprintf(buffer, sizeof buffer, "%.2f M", value / 1e6);
  else if (value >= 1e3) std::snprintf(buffer, sizeof buffer, "%.1f k", value / 1e3);
  else std::snprintf(buffer, sizeof buffer, "%.0f ", value);
  return buffer;
}

std::string human_seconds(double seconds) {
  std::ostringstream out;
  if (seconds < 60) out << static_cast<int>(seconds + 0.5) << " s";
  else if (seconds < 3600) out << static_cast<int>(seconds / 60) << " min " << static_cast<int>(seconds) % 60 << " s";
  else out << static_cast<int>(seconds / 3600) << " h " << static_cast<int>(seconds / 60) % 60 << " min";
  return out.str();
}

}  // namespace granmovie::tools
