#pragma once
// The granmovie subcommands: each registers its options on the CLI11 app and
// returns the function that runs it (exit code: 0 ok, 1 check failed, 2 bad
// input or I/O error; 130/143 when stopped by SIGINT/SIGTERM).

#include <CLI/CLI.hpp>
#include <functional>

namespace granmovie::tools {

using Command = std::function<int()>;

Command add_run_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_figure_command(CLI::App& app);
Command add_movie_command(CLI::App& app);
Command add_profiles_command(CLI::App& app);

// Default tolerances of `granmovie compare` (README, "Image regression tests").
inline constexpr int default_compare_threshold = 32;
inline constexpr long long default_compare_max_bad_pixels = 0;

}  // namespace granmovie::tools
