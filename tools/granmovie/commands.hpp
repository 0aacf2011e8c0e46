#pragma once
// The granmovie subcommands: each registers its options on the CLI11 app and
// returns the function that runs it (exit code: 0 ok, 1 check failed, 2 bad
// input or I/O error, 3 inelastic collapse; 128 + the signal when stopped by
// SIGINT, SIGTERM or SIGHUP). A command reports bad input by throwing (any
// library error, or UsageError); main prints one line, "granmovie COMMAND:
// message", and exits 2.

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace granmovie::tools {

using Command = std::function<int()>;

// Bad input that no library reported: a wrong combination of options, a run
// file without what the command needs.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A check for an output that is a PNG: a name ending in another extension
// (".jpg") is refused, one without is not.
std::string png_output(const std::string& path);

// Checks of a number option that say what is expected in words: CLI11's
// PositiveNumber and NonNegativeNumber write out the largest double (over
// 300 digits) as the top of their range.
const CLI::Validator& positive_number();
const CLI::Validator& non_negative_number();

Command add_run_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_figure_command(CLI::App& app);
Command add_movie_command(CLI::App& app);
Command add_profiles_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_export_command(CLI::App& app);
Command add_analyze_command(CLI::App& app);
Command add_regress_command(CLI::App& app);

// Prints "granmovie COMMAND: message" on stderr (for the outcomes that are not
// exceptions: a collapse, a stop, a warning).
void report(const std::string& command, const std::string& message);

// Default tolerances of `granmovie compare` (docs/figures-and-movies.md).
inline constexpr int default_compare_threshold = 32;
inline constexpr long long default_compare_max_bad_pixels = 0;

}  // namespace granmovie::tools
