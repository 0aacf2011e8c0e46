#pragma once
// The one error type of granmovie::analysis: a frame or an option the
// measurement cannot use (a reach beyond half the box, frames of different
// disks), with a message that says which and what was expected.

#include <stdexcept>

namespace granmovie::analysis {

struct AnalysisError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace granmovie::analysis
