#pragma once
// IoError: every failure of granmovie::io (a run file that cannot be written
// or read, or does not follow docs/run-file.md), naming the file and, for
// HDF5's own errors, carrying its message.

#include <stdexcept>
#include <string>
#include <utility>

namespace granmovie::io {

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
  IoError(const std::string& message, std::string system_reason)
      : std::runtime_error(message), reason(std::move(system_reason)) {}
  // The system's reason where HDF5 reported one ("No space left on device"),
  // already in the message; empty otherwise.
  std::string reason;
};

}  // namespace granmovie::io
