#include "regress_case.hpp"

#include <algorithm>
#include <chrono>
#include <new>

#include "comparison_text.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/render/frame_history.hpp"
#include "granmovie/render/png_file.hpp"
#include "run_files.hpp"

namespace granmovie::tools {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "FAIL";
    case Verdict::Missing: return "MISSING";
    case Verdict::Error: return "ERROR";
  }
  return "?";
}

namespace {

// The frame the case asks for, as `granmovie render --frame K | --time T` picks it.
std::size_t chosen_frame(const scene::SuiteCase& c, const std::vector<double>& times) {
  if (c.time) return nearest_frame(times, *c.time, "time");
  const long long n = static_cast<long long>(times.size());
  const long long k = c.frame.value_or(-1);
  const long long index = k < 0 ? n + k : k;
  if (index < 0 || index >= n)
    throw std::runtime_error("frame " + std::to_string(k) + ": the run has frames 0 to " + std::to_string(n - 1) +
                             " (or -1 to -" + std::to_string(n) + " from the end)");
  return static_cast<std::size_t>(index);
}

CaseResult draw_and_compare(render::Renderer& renderer, const scene::SuiteCase& c, const std::filesystem::path& path,
                            std::mutex& io, bool keep_images) {
  CaseResult r;
  r.run = path;
  // The frames drawn, read under the lock; the drawing after it.
  std::vector<Frame> history_frames;
  Frame frame;
  render::RenderStyle style;
  {
    std::lock_guard lock(io);
    io::RunReader run(path, c.set);
    const auto& times = run.frame_times();
    if (times.empty()) throw std::runtime_error(path.string() + ": " + no_frames_reason(run));
    r.frame = chosen_frame(c, times);
    style = run.scene().style;
    r.title = run.scene().title;
    const std::size_t before = history_frames_before(style, r.frame);
    for (std::size_t k = 0; k < before; ++k) history_frames.push_back(run.frame(k));
    frame = run.frame(r.frame);
  }
  r.frame_time = frame.time;
  render::FrameHistory history;
  for (const auto& f : history_frames) history.observe(f, style);
  history_frames.clear();
  renderer.render(frame, style, r.actual, &history);

  std::vector<render::Image> goldens;
  for (const auto& g : c.goldens) {
    std::error_code error;
    const bool exists = std::filesystem::exists(g, error);
    r.golden_exists.push_back(exists);
    // An absent golden stands in as an empty image, which matches nothing.
    goldens.push_back(exists ? render::read_png(g) : render::Image{});
  }
  r.comparison = render::compare_with_goldens(goldens, r.actual, c.tolerance);
  const bool any_exists = std::find(r.golden_exists.begin(), r.golden_exists.end(), true) != r.golden_exists.end();
  if (r.comparison.match()) {
    r.verdict = Verdict::Pass;
  } else if (!any_exists) {
    r.verdict = Verdict::Missing;
    r.message = "no golden: " + c.goldens.front().string() + " does not exist (granmovie regress --update writes it)";
  } else {
    r.verdict = Verdict::Fail;
    const std::size_t k = r.comparison.closest;
    const auto& cmp = r.comparison.comparisons[k];
    if (!cmp.same_size)
      r.message = "sizes differ: " + c.goldens[k].string() + " is " + std::to_string(goldens[k].width) + "x" +
                  std::to_string(goldens[k].height) + ", the frame is " + std::to_string(r.actual.width) + "x" +
                  std::to_string(r.actual.height);
    else
      r.message = comparison_line(cmp, c.tolerance) + (c.goldens.size() > 1 ? " (closest: " + c.goldens[k].string() + ")" : "");
    if (keep_images) r.expected = std::move(goldens[k]);
  }
  if (!keep_images || r.verdict == Verdict::Pass) r.actual = {};
  return r;
}

}  // namespace

CaseResult run_case(render::Renderer& renderer, const scene::SuiteCase& c, const std::filesystem::path& run,
                    std::mutex& io, bool keep_images) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  try {
    r = draw_and_compare(renderer, c, run, io, keep_images);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    r = CaseResult{};
    r.run = run;
    r.verdict = Verdict::Error;
    r.message = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace granmovie::tools
