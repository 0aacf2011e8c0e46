#pragma once
// finished_within(): waits for a forked child for at most `seconds`; a child
// still there then hangs, and is killed, so that a test fails rather than
// waiting for ctest's time limit.

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

namespace granmovie::test {

// True once the child has ended (its wait status in `status`); false, the
// child killed, if it was still running after `seconds`.
inline bool finished_within(pid_t child, int seconds, int& status) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > end) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace granmovie::test
