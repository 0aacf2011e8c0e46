// granmovie regress SUITE.toml [--update] [--report DIR] [--junit FILE] [-j N] [--cache DIR]
// Runs an image-regression suite (docs/image-regression.md): each case's
// frame drawn as `granmovie render` draws it and compared with its golden(s).
// Exit 0 when every case passes (or, with --update, was rewritten), 1 when
// any fails or has no golden, 2 for a bad suite or a case that could not be
// drawn (a run file absent or damaged).

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "figures.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/scene/suite_file.hpp"
#include "granmovie/scene/text_file.hpp"
#include "regress_case.hpp"
#include "regress_report.hpp"
#include "run_files.hpp"
#include "run_job.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {

struct RegressOptions {
  std::string suite;
  bool update = false;
  std::string report, junit, cache;
  int jobs = 1;
};

// FNV-1a, 64 bits: a cache key, not a defence against anyone.
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

// A scene's run, made once and kept in the cache folder under a name keyed
// by the scene's text and the program's version: an edited scene, or another
// granmovie, runs afresh; the same one is never run twice. Only the run file
// is written (no snapshot, no movie); it is always named run.h5.
std::filesystem::path cached_run(const std::filesystem::path& scene_path, const std::filesystem::path& cache,
                                 const std::atomic<bool>& stop) {
  const std::string text = scene::read_text_file(scene_path, std::size_t{1} << 24, "scene file");
  char key[17];
  std::snprintf(key, sizeof key, "%016llx",
                static_cast<unsigned long long>(fnv1a(io::program_version() + "\n" + text)));
  const auto folder = cache / (scene_path.stem().string() + "-" + key);
  const auto run = folder / "run.h5";
  std::error_code error;
  if (std::filesystem::is_regular_file(run, error)) return run;
  std::printf("regress: running %s (kept in %s)\n", scene_path.c_str(), folder.c_str());
  std::fflush(stdout);
  RunJob job;
  job.scene = scene_path;
  job.out_dir = folder;
  job.overrides = {"output.hdf5=\"run.h5\"", "output.movie=\"\"", "output.snapshot=\"\""};
  job.quiet = true;
  job.force = true;  // a run stopped part way left its files: they are this scene's own
  const int code = run_scene(job, stop);
  if (code >= 128) throw std::runtime_error("stopped");
  if (code != 0) throw std::runtime_error(scene_path.string() + ": the run ended with exit code " + std::to_string(code) +
                                          (code == 3 ? " (inelastic collapse)" : ""));
  return run;
}

std::string case_label(const scene::SuiteCase& c) { return "case " + c.name + " (" + c.where + ")"; }

// Where --update writes a case's image: its first golden that does not exist
// (a new valid alternative), else its first.
std::filesystem::path update_target(const scene::SuiteCase& c, const CaseResult& r) {
  for (std::size_t k = 0; k < c.goldens.size(); ++k)
    if (!r.golden_exists[k]) return c.goldens[k];
  return c.goldens.front();
}

int regress(const RegressOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const scene::SuiteFile suite = scene::load_suite_file(o.suite);
  // Every case's --set words are looks (as `granmovie render` takes them),
  // checked before anything is drawn.
  for (const auto& c : suite.cases) {
    try {
      check_look_overrides(c.set, scene::LookUse::Render);
    } catch (const UsageError& e) {
      throw UsageError(c.where + ": case " + c.name + ": set: " + e.what());
    }
  }
  files::CommandFiles checked;
  checked.input("the suite file", o.suite);
  for (const auto& c : suite.cases) {
    if (!c.run.empty()) checked.input("case " + c.name + " run", c.run);
    for (const auto& g : c.goldens) checked.input("case " + c.name + " golden", g);
  }
  if (!o.junit.empty()) checked.output("--junit", o.junit);
  if (!o.report.empty()) checked.output("--report", ReportFiles::page(o.report));
  checked.check();

  const auto& stop = install_stop_handlers();
  // The scenes' runs first, one at a time (each uses the machine's cores).
  const std::filesystem::path cache = o.cache.empty() ? suite.folder / ".granmovie-regress-cache" : std::filesystem::path(o.cache);
  std::map<std::filesystem::path, std::filesystem::path> scene_runs;
  std::map<std::filesystem::path, std::string> scene_failures;
  std::vector<std::filesystem::path> runs;
  for (const auto& c : suite.cases) {
    if (c.scene.empty()) {
      runs.push_back(c.run);
      continue;
    }
    if (!scene_runs.count(c.scene) && !scene_failures.count(c.scene)) {
      try {
        scene_runs[c.scene] = cached_run(c.scene, cache, stop);
      } catch (const std::bad_alloc&) {
        throw;
      } catch (const std::exception& e) {
        if (stop) return 128 + stop_signal();
        scene_failures[c.scene] = e.what();
      }
    }
    runs.push_back(scene_runs.count(c.scene) ? scene_runs[c.scene] : std::filesystem::path());
  }

  // The cases, on N threads with a renderer (an OSMesa context) each.
  const bool keep_images = o.update || !o.report.empty();
  std::vector<CaseResult> results(suite.cases.size());
  std::atomic<std::size_t> next{0};
  std::mutex io, print;
  std::exception_ptr failure;
  auto work = [&] {
    try {
      render::Renderer renderer;
      for (std::size_t k = next++; k < suite.cases.size() && !stop; k = next++) {
        const auto& c = suite.cases[k];
        CaseResult r;
        if (runs[k].empty()) {
          r.verdict = Verdict::Error;
          r.message = "scene " + c.scene.string() + ": " + scene_failures.at(c.scene);
        } else {
          r = run_case(renderer, c, runs[k], io, keep_images);
        }
        // The case's files at once, on this worker: a suite's images are never all held.
        if (!o.report.empty()) write_case_images(o.report, c, r);
        if (o.update && (r.verdict == Verdict::Fail || r.verdict == Verdict::Missing)) {
          r.updated = update_target(c, r);
          std::error_code error;
          if (r.updated.has_parent_path()) std::filesystem::create_directories(r.updated.parent_path(), error);
          render::write_png(r.updated, r.actual, png_options(r.title, r.frame_time));
        }
        r.actual = {}, r.expected = {};
        std::lock_guard lock(print);
        if (r.verdict == Verdict::Pass)
          std::printf("pass     %s\n", c.name.c_str());
        else
          std::printf("%-8s %s: %s\n", verdict_name(r.verdict), c.name.c_str(), r.message.c_str());
        std::fflush(stdout);
        results[k] = std::move(r);
      }
    } catch (...) {
      std::lock_guard lock(print);
      if (!failure) failure = std::current_exception();
      next = suite.cases.size();
    }
  };
  const int workers = std::max(1, std::min<int>(o.jobs, static_cast<int>(suite.cases.size())));
  if (workers == 1) {
    work();
  } else {
    std::vector<std::thread> threads;
    for (int t = 0; t < workers; ++t) threads.emplace_back(work);
    for (auto& t : threads) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (stop) return 128 + stop_signal();

  std::size_t passed = 0, failed = 0, missing = 0, errors = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    if (r.verdict == Verdict::Pass) ++passed;
    if (r.verdict == Verdict::Fail) ++failed;
    if (r.verdict == Verdict::Missing) ++missing;
    if (r.verdict == Verdict::Error) {
      ++errors;
      report("regress", case_label(suite.cases[k]) + ": " + r.message);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.report.empty()) write_report(o.report, suite, results, seconds);
  if (!o.junit.empty()) write_junit(o.junit, suite, results, seconds);

  std::size_t updated = 0;
  for (std::size_t k = 0; k < results.size(); ++k)
    if (!results[k].updated.empty()) {
      std::printf("updated  %s: %s\n", suite.cases[k].name.c_str(), results[k].updated.c_str());
      ++updated;
    }
  std::printf("regress: %zu cases, %zu passed, %zu failed, %zu missing a golden, %zu errors", results.size(), passed,
              failed, missing, errors);
  if (o.update) std::printf("; %zu goldens written", updated);
  std::printf(" (%.2f s)\n", seconds);
  if (!o.update && failed + missing > 0)
    std::printf("regress: to accept the images drawn now as goldens: granmovie regress %s --update\n", o.suite.c_str());
  if (errors > 0) return 2;
  return !o.update && failed + missing > 0 ? 1 : 0;
}

}  // namespace

Command add_regress_command(CLI::App& app) {
  auto o = std::make_shared<RegressOptions>();
  CLI::App* cmd = app.add_subcommand(
      "regress", "Run an image-regression suite (exit 0 all pass, 1 a case fails or lacks a golden, 2 bad input)");
  cmd->add_option("suite", o->suite, "Suite file (TOML, docs/image-regression.md)")->required();
  cmd->add_flag("--update", o->update, "Write the images drawn now as goldens, for failing and missing cases only");
  cmd->add_option("--report", o->report, "Write an HTML report into this folder (DIR/index.html)");
  cmd->add_option("--junit", o->junit, "Write a JUnit XML file of the results");
  cmd->add_option("-j,--jobs", o->jobs, "Cases drawn at once (threads, each with its own renderer)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--cache", o->cache, "Folder for the runs of scene cases (default: .granmovie-regress-cache beside the suite)");
  return [o] { return regress(*o); };
}

}  // namespace granmovie::tools
