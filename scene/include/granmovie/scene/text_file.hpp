#pragma once
// Reading a scene or sweep file: a regular file, or a pipe, FIFO or terminal
// (`granmovie run /dev/stdin`, `run <(make-scene)`). Reading a pipe waits for
// its writer; a stop flag (set by a signal handler) ends the wait within a
// tenth of a second, so SIGINT, SIGTERM and SIGHUP are answered even by a
// program whose scene never comes.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <string>

#include "granmovie/scene/scene_file.hpp"

namespace granmovie::scene {

// The read was ended by the stop flag: no scene was read.
struct ReadStopped : SceneError {
  using SceneError::SceneError;
};

// Reads from now on end when `flag` is set (nullptr: never). The flag must
// outlive the reads; it is one per process (a signal's), so it is set here once.
void stop_reads_when(const std::atomic<bool>* flag);

// The whole file, at most max_bytes (SceneError "larger than ..." past that:
// /dev/zero, a movie given by mistake). `kind` names it in messages ("scene
// file"). Throws SceneError, or ReadStopped.
std::string read_text_file(const std::filesystem::path& path, std::size_t max_bytes, const std::string& kind);

}  // namespace granmovie::scene
