// granmovie: simulate 2D granular gases with heat-reservoir lines and render
// them off screen. One file per subcommand; this one only dispatches, and is
// the one place errors are printed: "granmovie COMMAND: message", exit 2.

#include <exception>
#include <iostream>
#include <map>
#include <new>

#include "commands.hpp"

namespace granmovie::tools {

void report(const std::string& command, const std::string& message) {
  std::cerr << "granmovie " << command << ": " << message << '\n';
}

}  // namespace granmovie::tools

int main(int argc, char** argv) {
  using namespace granmovie::tools;
  CLI::App app{"granmovie: event-driven granular gases, off-screen figures and movies"};
  app.require_subcommand(1);
  std::map<std::string, Command> commands;
  commands["run"] = add_run_command(app);
  commands["render"] = add_render_command(app);
  commands["compare"] = add_compare_command(app);
  commands["figure"] = add_figure_command(app);
  commands["movie"] = add_movie_command(app);
  commands["profiles"] = add_profiles_command(app);
  commands["sweep"] = add_sweep_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2.
    return app.exit(e) == 0 ? 0 : 2;
  }
  const std::string name = app.get_subcommands().front()->get_name();
  try {
    return commands.at(name)();
  } catch (const std::bad_alloc&) {
    report(name, "out of memory (the scene or file asks for more than this machine has)");
  } catch (const std::exception& e) {
    report(name, e.what());
  }
  return 2;
}
