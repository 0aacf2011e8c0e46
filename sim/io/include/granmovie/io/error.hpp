#pragma once
// IoError: every failure of granmovie::io (a run file that cannot be written
// or read, or does not follow docs/run-file.md), naming the file and, for
// HDF5's own errors, carrying its message.

#include <stdexcept>

namespace granmovie::io {

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granmovie::io
