#pragma once
// shell(): runs a command through /bin/sh for the command-line tests, with its
// standard output and error captured in a temporary file of its own.

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "temp_dir.hpp"

namespace granmovie::test {

// Returns the exit code (-1 if the command did not exit) and fills `output` with stderr and stdout.
inline int shell(const std::string& command, std::string* output = nullptr) {
  const TempDir scratch("shell");
  const auto log = scratch / "output.log";
  const int status = std::system((command + " > " + log.string() + " 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    std::ostringstream text;
    text << in.rdbuf();
    *output = text.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace granmovie::test
