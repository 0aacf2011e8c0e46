#include "run_files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "commands.hpp"
#include "granmovie/render/frame_history.hpp"

namespace granmovie::tools {

void check_look_overrides(const std::vector<std::string>& overrides, LookCommand command) {
  const bool movie = command == LookCommand::Movie;
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    const bool caption = key == "output.overlay" || key == "output.overlay_position" || key == "output.overlay_opacity";
    const bool look = key.rfind("render.", 0) == 0 || key == "title" || key == "output.layout" || caption ||
                      (key.rfind("species.", 0) == 0 && key.size() > 6 && key.substr(key.size() - 6) == ".color");
    if (!look)
      throw UsageError("--set " + o + ": only the look can change here (render.*, species.NAME.color, title, " +
                       std::string(movie ? "output.overlay, output.overlay_position, output.overlay_opacity, " : "") +
                       "output.layout); the physics is what the run stored");
    if (caption && !movie)
      throw UsageError("--set " + o + ": the caption (output.overlay*) is drawn on movie frames only (granmovie "
                       "movie); a PNG keeps the time and title in its metadata");
    if (command == LookCommand::Figure && (key == "render.width" || key == "render.height" || key == "title"))
      throw UsageError("--set " + o + ": a figure's panels are --size wide (their height follows the box) and "
                       "labelled by --labels; " + key + " has no part in them");
  }
}

std::string png_output(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension.empty() || extension == ".png") return {};
  return "writes PNG images: the name should end in .png, not " + std::filesystem::path(path).extension().string();
}

void warn_if_incomplete(const std::string& command, const io::RunReader& run, const std::string& path) {
  if (!run.complete())
    report(command, "warning: " + path + " is the file of a run that did not finish (complete = 0); it holds " +
                        std::to_string(run.frame_times().size()) + " frames and no final statistics");
}

std::string no_frames_reason(const io::RunReader& run) {
  if (!run.scene().physics.frame_interval) return "the run has no frames (its scene has no [frames] table)";
  return "the run has no frames (it stopped before the first frame, at the end of its warm-up)";
}

std::size_t nearest_frame(const std::vector<double>& times, double t) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < times.size(); ++k)
    if (std::abs(times[k] - t) < std::abs(times[best] - t)) best = k;
  return best;
}

std::size_t history_frames_before(const render::RenderStyle& style, std::size_t first) {
  const auto need = render::history_need(style);
  return need == render::HistoryNeed::EveryFrame ? first
         : need == render::HistoryNeed::FirstFrame ? std::min<std::size_t>(1, first)
                                                   : 0;
}

}  // namespace granmovie::tools
