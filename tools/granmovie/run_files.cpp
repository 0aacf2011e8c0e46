#include "run_files.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "commands.hpp"
#include "granmovie/render/frame_history.hpp"

namespace granmovie::tools {

void check_look_overrides(const std::vector<std::string>& overrides, scene::LookUse use) {
  if (const auto problem = scene::look_override_problem(overrides, use))
    throw UsageError("--set " + problem->override_text + ": " + problem->why +
                     (problem->not_a_look ? "; the physics is what the run stored" : ""));
}

std::string png_output(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension.empty() || extension == ".png") return {};
  return "writes PNG images: the name should end in .png, not " + std::filesystem::path(path).extension().string();
}

namespace {

// A number check: the option's text read as a double, then `holds` asked.
CLI::Validator number_check(const std::string& expected, bool (*holds)(double)) {
  return CLI::Validator(
      [expected, holds](std::string& text) {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !holds(value)) return "expected " + expected + ", got \"" + text + "\"";
        return std::string();
      },
      "NUMBER");
}

}  // namespace

const CLI::Validator& positive_number() {
  static const CLI::Validator check = number_check("a number > 0", [](double v) { return v > 0; });
  return check;
}

const CLI::Validator& non_negative_number() {
  static const CLI::Validator check = number_check("a number ≥ 0", [](double v) { return v >= 0; });
  return check;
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

std::optional<long long> parse_index(const std::string& text) {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<FrameRange> parse_range(const std::string& text) {
  const auto colon = text.find(':');
  FrameRange range;
  if (colon == std::string::npos) {
    range.first = parse_index(text);
    range.single = true;
    return range.first ? std::optional(range) : std::nullopt;
  }
  const std::string first = text.substr(0, colon), end = text.substr(colon + 1);
  if (!first.empty() && !(range.first = parse_index(first))) return std::nullopt;
  if (!end.empty() && !(range.end = parse_index(end))) return std::nullopt;
  return range;
}

std::string frame_range_check(const std::string& v) {
  return parse_range(v) ? std::string()
                        : "expected a Python slice K:L, K:, :L or a lone K, of whole numbers (negative from the "
                          "end: -10: is the last ten frames), got \"" + v + "\"";
}

namespace {

// An index of a slice of COUNT frames, as Python resolves it: negative from
// the end, then clamped to [0, COUNT].
std::size_t slice_index(long long index, std::size_t count) {
  const auto n = static_cast<long long>(count);
  if (index < 0) index += n;
  return static_cast<std::size_t>(std::clamp(index, 0LL, n));
}

}  // namespace

std::pair<std::size_t, std::size_t> select_frames(const FrameRange& range, const std::string& text, std::size_t count) {
  const std::string frames = count == 0 ? std::string("no frames")
                                        : "frames 0 to " + std::to_string(count - 1) + " (-" + std::to_string(count) +
                                              " to -1 from the end)";
  std::size_t first = slice_index(range.first.value_or(0), count);
  std::size_t end = range.end ? slice_index(*range.end, count) : count;
  if (range.single) {
    // A lone index names one frame, which must exist (as a Python index).
    const long long k = *range.first;
    if (k >= static_cast<long long>(count) || k < -static_cast<long long>(count))
      throw UsageError("--frames " + text + ": the run has " + frames);
    first = k < 0 ? count - static_cast<std::size_t>(-k) : static_cast<std::size_t>(k);
    end = first + 1;
  }
  if (first >= end) throw UsageError("--frames " + text + " selects no frame: the run has " + frames);
  return {first, end};
}

std::size_t nearest_frame(const std::vector<double>& times, double t, const std::string& what) {
  // A time within the run's frames (to half a frame interval beyond the
  // first and the last): one outside them is a mistake, not a request for
  // the first or last frame.
  const double first = times.front(), last = times.back();
  const double slack = times.size() > 1 ? 0.5 * (last - first) / static_cast<double>(times.size() - 1)
                                        : 1e-9 * std::max(1.0, std::abs(first));
  if (t < first - slack || t > last + slack) {
    char text[256];
    std::snprintf(text, sizeof text, "%s %g s is outside the run's frames, which are at t = %g to %g s (%zu frames); "
                  "give a time in that range, or a frame number", what.c_str(), t, first, last, times.size());
    throw UsageError(text);
  }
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
