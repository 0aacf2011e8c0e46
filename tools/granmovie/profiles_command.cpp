// granmovie profiles RUN.h5... [-o PLOT.png] [--csv OUT.csv] [--labels L...] [--title T]
// The density and temperature profiles of runs: a table (CSV, written here)
// and a plot like the paper's Figs. 2 and 3 (drawn by matplotlib through
// plot_profiles.py, run with Debian's /usr/bin/python3; the script is one of
// the data files, share/granmovie/python/ next to the program).

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/sweep_reader.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/render/data_files.hpp"
#include "run_files.hpp"
#include "text_output.hpp"

namespace granmovie::tools {
namespace {

struct ProfilesOptions {
  std::vector<std::string> runs, labels;
  std::string plot, csv, title;
};

// The points of a sweep with a complete run, and one of those runs (the
// species' sizes, for Z), or UsageError when it has none.
struct SweepCurves {
  io::SweepProfiles merge;
  std::vector<std::size_t> points;
  std::filesystem::path some_run;
};
SweepCurves sweep_curves(const std::string& path) {
  SweepCurves c;
  c.merge = io::read_sweep_profiles(path);
  if (c.merge.bins == 0) throw UsageError(path + ": the sweep's runs have no profiles (no [profiles] table)");
  for (std::size_t p = 0; p < c.merge.points; ++p)
    for (std::size_t k = 0; k < c.merge.seeds; ++k)
      if (c.merge.complete[p * c.merge.seeds + k] == 1) {
        if (c.points.empty() || c.points.back() != p) c.points.push_back(p);
        if (c.some_run.empty()) c.some_run = c.merge.run_file(path, p, k);
      }
  if (c.points.empty()) throw UsageError(path + ": the sweep has no complete run");
  return c;
}

// A sweep's rows: one curve per point with a complete run, its mean over the
// seeds and their standard error, "SWEEP.h5#p POINT'S OVERRIDES" in the run column.
std::string sweep_rows(const std::string& path) {
  const SweepCurves c = sweep_curves(path);
  const io::RunReader run(c.some_run);
  const double unit = run.scene().physics.largest_radius();
  const io::SweepProfiles& m = c.merge;
  std::string out;
  for (const std::size_t p : c.points)
    for (std::size_t k = 0; k < m.species; ++k)
      for (std::size_t b = 0; b < m.bins; ++b) {
        const std::size_t at = (p * m.species + k) * m.bins + b;
        char line[1024];
        std::snprintf(line, sizeof line, "%s#%zu %s,%s,%.9g,%.6g,%.9g,%.9g,%.9g,%.9g\n", path.c_str(), p,
                      m.overrides[p].c_str(), m.species_name[k].c_str(), m.z[b], m.z[b] / unit, m.density[at],
                      m.density_error[at], m.temperature[at], m.temperature_error[at]);
        out += line;
      }
  return out;
}

// Written as NAME.partial.csv, made new, and renamed when complete.
int write_csv(const ProfilesOptions& o) {
  std::string out = "run,species,z_m,Z,density,density_error,temperature,temperature_error\n";
  for (const auto& path : o.runs) {
    if (io::is_sweep_file(path)) {
      out += sweep_rows(path);
      continue;
    }
    io::RunReader run(path);
    const auto p = run.profiles();
    const double unit = run.scene().physics.largest_radius();  // Z = z / a_L, the paper's axis
    for (int k = 0; k < p.species; ++k)
      for (int b = 0; b < p.bins; ++b) {
        const auto at = static_cast<std::size_t>(k * p.bins + b);
        char line[512];
        std::snprintf(line, sizeof line, "%s,%s,%.9g,%.6g,%.9g,%.9g,%.9g,%.9g\n", path.c_str(),
                      run.scene().physics.species[static_cast<std::size_t>(k)].name.c_str(), p.z[static_cast<std::size_t>(b)],
                      p.z[static_cast<std::size_t>(b)] / unit, p.density[at], p.density_error[at], p.temperature[at],
                      p.temperature_error[at]);
        out += line;
      }
  }
  write_text_file(o.csv, out);
  return 0;
}

// Runs the plotting script without a shell (no quoting of user paths).
// matplotlib writes the plot by name: into NAME.partial.EXT, made new here
// (the extension chooses the format), renamed when the script succeeded.
int plot(const ProfilesOptions& o) {
  const std::filesystem::path script = render::data_file("python/plot_profiles.py");
  const auto target = files::output_target(o.plot), partial = files::partial_name(target);
  files::create_new_file(partial);
  files::RemoveUnlessRenamed cleanup(partial);
  std::vector<std::string> args{"/usr/bin/python3", script.string(), partial.string()};
  args.insert(args.end(), o.runs.begin(), o.runs.end());
  if (!o.labels.empty()) {
    args.push_back("--labels");
    args.insert(args.end(), o.labels.begin(), o.labels.end());
  }
  if (!o.title.empty()) args.insert(args.end(), {"--title", o.title});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw UsageError(std::string("cannot start the plotting script: ") + std::strerror(errno));
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::perror("granmovie profiles: cannot run /usr/bin/python3 (tools/install-deps installs it)");
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw UsageError("plotting failed (python3-matplotlib and python3-h5py are needed)");
  files::move_into_place(partial, target);
  cleanup.renamed();
  return 0;
}

int profiles(const ProfilesOptions& o) {
  if (o.plot.empty() && o.csv.empty()) throw UsageError("nothing to do: give -o PLOT.png and/or --csv OUT.csv");
  // A sweep's merge is a curve per point with a complete run.
  std::size_t curves = 0;
  for (const auto& path : o.runs) curves += io::is_sweep_file(path) ? sweep_curves(path).points.size() : 1;
  if (!o.labels.empty() && o.labels.size() != curves)
    throw UsageError(std::to_string(o.labels.size()) + " labels for " + std::to_string(curves) + " curves");
  files::CommandFiles checked;
  for (const auto& run : o.runs) checked.input("the run file", run);
  if (!o.plot.empty()) checked.output("-o", o.plot);
  if (!o.csv.empty()) checked.output("--csv", o.csv);
  checked.check();
  for (const auto& path : o.runs) {
    if (io::is_sweep_file(path)) continue;  // read above
    io::RunReader run(path);  // a clear error for a bad file, before python sees it
    warn_if_incomplete("profiles", run, path);
    if (run.profiles().bins == 0)
      throw UsageError(path + ": the run has no profiles (its scene has no [profiles] table)");
  }
  if (!o.csv.empty())
    if (const int code = write_csv(o)) return code;
  return o.plot.empty() ? 0 : plot(o);
}

}  // namespace

Command add_profiles_command(CLI::App& app) {
  auto o = std::make_shared<ProfilesOptions>();
  CLI::App* cmd = app.add_subcommand("profiles", "Plot (and tabulate) density and temperature profiles of runs");
  cmd->add_option("runs", o->runs, "Run files (HDF5), or a sweep's sweep.h5 (a curve per point)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->plot, "Plot (PNG, PDF or SVG, by matplotlib)");
  cmd->add_option("--csv", o->csv, "Table of the profiles");
  cmd->add_option("--labels", o->labels, "One legend label per run (default: r or T2/T1)");
  cmd->add_option("--title", o->title, "Figure title");
  return [o] { return profiles(*o); };
}

}  // namespace granmovie::tools
