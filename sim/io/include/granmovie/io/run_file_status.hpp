#pragma once
// What stands at a run file's path (docs/run-file.md): nothing, a file that is
// not a granmovie run file, a damaged run file, the file of a run that did not
// finish, or a complete run — and of which scene. `run --resume` asks it
// before it touches a folder; a sweep asks it of each run's folder, and its
// merge of each run it merges.

#include <filesystem>
#include <string>

namespace granmovie::io {

enum class RunFileKind {
  Missing,     // nothing at the path
  NotRunFile,  // not a granmovie run file: another program's file, a folder, a FIFO
  Damaged,     // a granmovie run file that cannot be read whole (a dataset missing or broken)
  Incomplete,  // complete = 0: the file of a stopped or failed run
  Complete,    // complete = 1, and every dataset its scene asks for is there and readable
};

struct RunFileStatus {
  RunFileKind kind = RunFileKind::Missing;
  std::string scene;   // the stored scene text, after --set (empty unless a readable granmovie run file)
  std::string reason;  // NotRunFile and Damaged: what is wrong, naming the dataset ("no /stats")

  // A complete run of exactly this scene text (its --set overrides and seed included).
  bool complete_run_of(const std::string& scene_text) const { return kind == RunFileKind::Complete && scene == scene_text; }
};

// Never throws for what it finds: a broken file is a status, not an error.
RunFileStatus run_file_status(const std::filesystem::path& path);

}  // namespace granmovie::io
