// granmovie export RUN.h5 -o TRAJ.gsd|TRAJ.xyz [--format gsd|xyz] [--frames K:L] [--every N]
// The stored frames of a run as a trajectory for other programs: GSD (HOOMD-blue's
// format: gsd.hoomd, OVITO) or extended XYZ (OVITO); layouts in docs/export.md.
// Written as NAME.partial.EXT and renamed when complete, like movies, so a failed
// or stopped export never looks complete; a stopped one keeps its .partial name
// and reads up to its last frame.

#include <charconv>
#include <memory>
#include <optional>
#include <system_error>

#include "commands.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/trajectory_writer.hpp"
#include "run_files.hpp"
#include "terminal.hpp"

namespace granmovie::tools {
namespace {

// --frames K:L: frames K to L - 1, as a Python slice; either end may be left
// out, and a lone K is frame K alone.
struct FrameRange {
  std::size_t first = 0;
  std::optional<std::size_t> end;
};

std::optional<std::size_t> parse_index(const std::string& text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<FrameRange> parse_range(const std::string& text) {
  const auto colon = text.find(':');
  FrameRange range;
  if (colon == std::string::npos) {
    const auto k = parse_index(text);
    if (!k) return std::nullopt;
    return FrameRange{*k, *k + 1};
  }
  const std::string first = text.substr(0, colon), end = text.substr(colon + 1);
  if (!first.empty()) {
    const auto k = parse_index(first);
    if (!k) return std::nullopt;
    range.first = *k;
  }
  if (!end.empty()) {
    range.end = parse_index(end);
    if (!range.end) return std::nullopt;
  }
  return range;
}

struct ExportOptions {
  std::string run, output, format, frames;
  std::size_t every = 1;
};

// Where the file goes: through a symbolic link to the file it names; a device
// or pipe is written in place (XYZ only), anything else as NAME.partial.EXT
// first.
struct Destination {
  std::filesystem::path target, written;
  bool in_place = false;
};

Destination destination(const std::string& output) {
  std::error_code error;
  Destination d;
  d.target = output;
  const auto status = std::filesystem::status(d.target, error);  // through links
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    d.in_place = true;
    d.written = d.target;
    return d;
  }
  // Followed link by link: the last one may name a file not yet made.
  for (int hops = 0; hops < 40 && std::filesystem::is_symlink(d.target, error); ++hops) {
    const auto next = std::filesystem::read_symlink(d.target, error);
    if (error) break;
    d.target = next.is_absolute() ? next : d.target.parent_path() / next;
  }
  if (!d.target.has_filename() || std::filesystem::is_directory(d.target, error))
    throw UsageError("-o " + output + ": expected a file name, got a folder");
  d.written = d.target.parent_path() / (d.target.stem().string() + ".partial" + d.target.extension().string());
  return d;
}

int export_run(const ExportOptions& o) {
  const Destination d = destination(o.output);
  const auto format = o.format.empty() ? io::trajectory_format_of(o.output) : io::parse_trajectory_format(o.format);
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
  const std::size_t count = times.size();
  const std::size_t end = std::min(range->end.value_or(count), count);
  if (range->first >= count || range->first >= end)
    throw UsageError("--frames " + o.frames + " selects no frame: the run has frames 0 to " + std::to_string(count - 1));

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
      if (!keep && !d.in_place) std::filesystem::remove(d.written, ignored);
    }
  } cleanup{d};
  auto writer = io::open_trajectory(d.written, *format, species);
  const auto& stop = install_stop_handlers();
  ProgressLine line(true);
  const std::size_t total = (end - range->first + o.every - 1) / o.every;
  for (std::size_t k = range->first; k < end && !stop; k += o.every) {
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
  if (!d.in_place) {
    std::error_code error;
    std::filesystem::rename(d.written, d.target, error);
    if (error) {
      cleanup.keep = false;
      throw UsageError("cannot rename " + d.written.string() + " to " + d.target.string() + ": " + error.message());
    }
  }
  return 0;
}

}  // namespace

Command add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd =
      app.add_subcommand("export", "Write the stored frames of a run as a GSD or extended XYZ trajectory (OVITO, HOOMD)");
  cmd->add_option("run", o->run, "Run file (HDF5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Trajectory file: .gsd (HOOMD-blue's GSD) or .xyz (extended XYZ)")->required();
  cmd->add_option("--format", o->format, "gsd or xyz, whatever the file name (default: from its extension)")
      ->check(CLI::IsMember({"gsd", "xyz"}));
  cmd->add_option("--frames", o->frames, "Frames K to L-1 as K:L (either end may be left out; default: all)")
      ->check([](const std::string& v) { return parse_range(v) ? std::string() : "expected K:L, K:, :L or K"; });
  cmd->add_option("--every", o->every, "Every N-th of those frames, from the first (default 1)")
      ->check(CLI::PositiveNumber);
  return [o] { return export_run(*o); };
}

}  // namespace granmovie::tools
