#pragma once
// RunReader: reads a run file written by RunWriter. The scene is parsed back
// from the text stored in the file (with optional --set overrides, e.g. of
// [render] keys), so a stored run needs nothing else to be re-rendered.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"
#include "granmovie/sim/observables.hpp"
#include "granmovie/sim/scene.hpp"

namespace granmovie::io {

class RunReader {
 public:
  explicit RunReader(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
  ~RunReader();
  RunReader(const RunReader&) = delete;
  RunReader& operator=(const RunReader&) = delete;

  const sim::Scene& scene() const;
  const std::string& scene_text() const;
  bool complete() const;
  std::size_t particle_count() const;
  const std::vector<double>& frame_times() const;
  Frame frame(std::size_t index) const;  // with species radii and colours from the scene
  sim::Profiles profiles() const;        // bins = 0 when the run has none
  sim::Series series() const;            // empty when the run has none

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace granmovie::io
