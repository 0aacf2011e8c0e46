// granmovie export RUN.h5 -o TRAJ.gsd|TRAJ.xyz [--format gsd|xyz] [--frames K:L] [--every N]
// The stored frames of a run as a trajectory for other programs: GSD (HOOMD-blue's
// format: gsd.hoomd, OVITO) or extended XYZ (OVITO); layouts in docs/export.md.
// Written as NAME.partial.EXT and renamed when complete, like movies, so a failed
// or stopped export never looks complete; a stopped one keeps its .partial name
// and reads up to its last frame.

#include <algorithm>
#include <memory>
#include <optional>
#include <system_error>

#include "commands.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/trajectory_writer.hpp"
#include "run_files.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {

struct ExportOptions {
  std::string run, output, format, frames;
  std::size_t every = 1;
};

// Where the file goes: "-" is the standard output (XYZ only, written in
// order); a name is written as NAME.partial.EXT, made new in the folder of
// the file it names (through symbolic links), and renamed when complete.
// Never over the run file, never into a folder, FIFO or device
// (granmovie/files/output_files.hpp).
struct Destination {
  std::filesystem::path target, written;
  bool standard_output = false;
};

Destination destination(const ExportOptions& o) {
  Destination d;
  if (o.output == "-") {
    d.standard_output = true;
    d.target = d.written = "standard output";
    return d;
  }
  files::CommandFiles checked;
  checked.input("the run file", o.run);
  checked.output("-o", o.output);
  checked.check();
  d.target = files::output_target(o.output);
  d.written = files::partial_name(d.target);
  return d;
}

int export_run(const ExportOptions& o) {
  const Destination d = destination(o);
  const auto format = !o.format.empty()      ? io::parse_trajectory_format(o.format)
                      : d.standard_output ? std::optional(io::TrajectoryFormat::Xyz)
                                          : io::trajectory_format_of(o.output);
  if (!format) {
    const std::string extension = std::filesystem::path(o.output).extension().string();
    throw UsageError("-o " + o.output + ": unknown format " +
                     (extension.empty() ? "(no extension)" : "\"" + extension + "\"") +
                     "; name a .gsd or .xyz file, or give --format gsd|xyz");
  }
  const auto range = parse_range(o.frames.empty() ? ":" : o.frames);  // checked by the option already

  io::RunReader run(o.run);
  warn_if_incomplete("export", run, o.run);
  const auto& times = run.frame_times();
  if (times.empty()) throw UsageError(o.run + ": " + no_frames_reason(run));
  const auto [first, end] = select_frames(*range, o.frames, times.size());

  io::TrajectorySpecies species;
  const auto& physics = run.scene().physics;
  for (std::size_t k = 0; k < physics.species.size(); ++k) {
    species.names.push_back(physics.species[k].name);
    species.masses.push_back(physics.species_mass(k));
  }
  // A failed export removes what it wrote; a stopped one keeps it (readable).
  struct Cleanup {
    const Destination& d;
    bool keep = false;
    ~Cleanup() {
      std::error_code ignored;
      if (!keep && !d.standard_output) std::filesystem::remove(d.written, ignored);
    }
  } cleanup{d};
  auto writer = d.standard_output ? io::open_trajectory_on_stdout(*format, species)
                                  : io::open_trajectory(d.written, *format, species);
  const auto& stop = install_stop_handlers();
  ProgressLine line(true);
  const std::size_t total = (end - first + o.every - 1) / o.every;
  for (std::size_t k = first; k < end && !stop; k += o.every) {
    writer->add(run.frame(k), k);
    if (writer->frames() % 16 == 1) line.show("frame " + std::to_string(writer->frames()) + " / " + std::to_string(total));
  }
  line.clear();
  writer->finish();
  cleanup.keep = true;
  if (stop) {
    report("export", "stopped after " + std::to_string(writer->frames()) + " of " + std::to_string(total) +
                         " frames; " + d.written.string() + " holds them");
    return 128 + stop_signal();
  }
  if (!d.standard_output) {
    cleanup.keep = false;
    files::move_into_place(d.written, d.target);
    cleanup.keep = true;
  }
  return 0;
}

}  // namespace

Command add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd =
      app.add_subcommand("export", "Write the stored frames of a run as a GSD or extended XYZ trajectory (OVITO, HOOMD)");
  cmd->add_option("run", o->run, "Run file (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Trajectory file: .gsd (HOOMD-blue's GSD) or .xyz (extended XYZ); - for XYZ on the standard output")->required();
  cmd->add_option("--format", o->format, "gsd or xyz, whatever the file name (default: from its extension)")
      ->check(CLI::IsMember({"gsd", "xyz"}));
  cmd->add_option("--frames", o->frames,
                  "Frames K to L-1 as K:L, a Python slice (either end may be left out; negative from the end; default: all)")
      ->check(frame_range_check);
  cmd->add_option("--every", o->every, "Every N-th of those frames, from the first (default 1)")
      ->check([](const std::string& v) {
        const auto n = parse_index(v);
        return n && *n >= 1 ? std::string() : "expected a whole number ≥ 1, got \"" + v + "\"";
      });
  return [o] { return export_run(*o); };
}

}  // namespace granmovie::tools
