// granmovie: simulate 2D granular gases with heat-reservoir lines and render
// them off screen. One file per subcommand; this one only dispatches, and is
// the one place errors are printed: "granmovie COMMAND: message" (or
// "granmovie: message" before a command is known), exit 2.

#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "granmovie/io/run_reader.hpp"
#include "granmovie/io/run_writer.hpp"
#include "granmovie/scene/scene_file.hpp"

namespace granmovie::tools {

void report(const std::string& command, const std::string& message) {
  std::cerr << "granmovie" << (command.empty() ? "" : " " + command) << ": " << message << '\n';
}

}  // namespace granmovie::tools

namespace {

using namespace granmovie::tools;

struct Registered {
  std::string name;
  Command run;
};

std::string command_list(const std::vector<Registered>& commands) {
  std::string list;
  for (const auto& c : commands) list += (list.empty() ? "" : ", ") + c.name;
  return list;
}

const Registered* find(const std::vector<Registered>& commands, const std::string& name) {
  for (const auto& c : commands)
    if (c.name == name) return &c;
  return nullptr;
}

// The command a command line names: its first argument that is not an option
// (the program itself takes no option with a value). Empty when there is none.
std::string named_command(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--") == 0) return k + 1 < argc ? argv[k + 1] : "";
    if (argv[k][0] != '-') return argv[k];
  }
  return "";
}

int unknown_command(const std::string& name, const std::vector<Registered>& commands) {
  report("", "unknown command \"" + name + "\" (commands: " + command_list(commands) + ")");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // A file grown past the size limit (ulimit -f) then fails its write with
  // EFBIG, which every writer reports and cleans up after, instead of the
  // signal ending the program with its files half written.
  std::signal(SIGXFSZ, SIG_IGN);
  // A scene's [initial] state may be a run file, which only the io library
  // reads (it builds on the scene library, which therefore cannot call it).
  granmovie::scene::set_run_state_reader(granmovie::io::read_run_state);
  CLI::App app{"granmovie: event-driven granular gases, off-screen figures and movies", "granmovie"};
  app.set_version_flag("--version", "granmovie " + granmovie::io::program_version(), "Print the version and exit");
  app.require_subcommand(1);

  // In the order `granmovie --help` lists them.
  std::vector<Registered> commands;
  commands.push_back({"run", add_run_command(app)});
  commands.push_back({"sweep", add_sweep_command(app)});
  commands.push_back({"render", add_render_command(app)});
  commands.push_back({"figure", add_figure_command(app)});
  commands.push_back({"movie", add_movie_command(app)});
  commands.push_back({"compare", add_compare_command(app)});
  commands.push_back({"regress", add_regress_command(app)});
  commands.push_back({"profiles", add_profiles_command(app)});
  commands.push_back({"export", add_export_command(app)});
  commands.push_back({"analyze", add_analyze_command(app)});
  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Describe a command and its options (granmovie help COMMAND)");
  help->add_option("command", help_topic, "The command to describe (default: list the commands)");
  commands.push_back({"help", [&] {
                        if (help_topic.empty()) {
                          std::cout << app.help();
                          return 0;
                        }
                        if (!find(commands, help_topic)) return unknown_command(help_topic, commands);
                        std::cout << app.get_subcommand(help_topic)->help(app.get_name());
                        return 0;
                      }});

  // After the commands, which would inherit it.
  app.footer("granmovie help COMMAND (or granmovie COMMAND --help) describes a command and its options.\n");

  // CLI11 would say "A subcommand is required" or "The following argument was
  // not expected" for a misspelt command; name it and the commands instead.
  const std::string named = named_command(argc, argv);
  if (!named.empty() && !find(commands, named)) return unknown_command(named, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);  // --help: printed on stdout, exit 0 (also --version below)
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors get the same one-line prefix as every other error, exit 2.
    if (named.empty())
      report("", "no command given (commands: " + command_list(commands) + "; granmovie --help describes them)");
    else
      report(named, std::string(e.what()) + " (granmovie help " + named + " lists the options)");
    return 2;
  }
  const std::string name = app.get_subcommands().front()->get_name();
  try {
    return find(commands, name)->run();
  } catch (const std::bad_alloc&) {
    report(name, "out of memory (the scene or file asks for more than this machine has)");
  } catch (const std::exception& e) {
    report(name, e.what());
  }
  return 2;
}
