// granmovie run SCENE.toml [-o DIR] [--set table.key=value]... [--quality Q] [--quiet] [--force]
// Simulates a scene and writes DIR/<output.hdf5> (docs/run-file.md), and the
// snapshots and movie the scene asks for (run_job.cpp).

#include <memory>

#include "commands.hpp"
#include "run_job.hpp"
#include "terminal.hpp"

namespace granmovie::tools {

Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunJob>();
  auto quality = std::make_shared<std::string>("paper");
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scene and write its run file (HDF5)");
  cmd->add_option("scene", options->scene, "Scene file (TOML)")->required();
  cmd->add_option("-o,--output", options->out_dir, "Output folder (created if missing)");
  cmd->add_option("--set", options->overrides, "Override a scene key: table.key=value (repeatable)");
  cmd->add_option("--quality", *quality,
                  "paper: the scene as written; standard: duration / 4; draft: duration / 16, warm-up / 2, "
                  "frame interval x 2")
      ->check(CLI::IsMember({"draft", "standard", "paper"}));
  cmd->add_flag("-q,--quiet", options->quiet, "No progress and no summary");
  cmd->add_option("--progress-every", options->progress_every,
                  "Where stdout is not a terminal (a log), a progress line every SECONDS (default 60; 0: never)")
      ->check(non_negative_number());
  cmd->add_flag("--resume", options->resume,
                "Go on from the checkpoint in the output folder (none: start afresh; a complete run: nothing to do)");
  cmd->add_flag("--force", options->force,
                "Replace the files of an earlier run in the output folder (without it, they are refused)");
  return [options, quality] {
    options->quality = *scene::parse_quality(*quality);
    return run_scene(*options, install_stop_handlers());
  };
}

}  // namespace granmovie::tools
