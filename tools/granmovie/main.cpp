// granmovie: simulate 2D granular gases with heat-reservoir lines and render
// them off screen. One file per subcommand; this one only dispatches.

#include <exception>
#include <iostream>
#include <map>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"granmovie: event-driven granular gases, off-screen figures and movies"};
  app.require_subcommand(1);
  std::map<std::string, granmovie::tools::Command> commands;
  commands["run"] = granmovie::tools::add_run_command(app);
  commands["render"] = granmovie::tools::add_render_command(app);
  commands["compare"] = granmovie::tools::add_compare_command(app);
  commands["figure"] = granmovie::tools::add_figure_command(app);
  commands["movie"] = granmovie::tools::add_movie_command(app);
  commands["profiles"] = granmovie::tools::add_profiles_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 2.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return commands.at(app.get_subcommands().front()->get_name())();
  } catch (const std::exception& e) {
    std::cerr << "granmovie: " << e.what() << '\n';
    return 2;
  }
}
