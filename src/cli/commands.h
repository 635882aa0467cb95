// The polyblend command-line tool: one function per subcommand.
#ifndef POLYBLEND_CLI_COMMANDS_H
#define POLYBLEND_CLI_COMMANDS_H

#include <CLI/CLI.hpp>

#include <string>

namespace polyblend::cli {

/// Exit codes: 0 success, 1 processing or verification failure, 2 bad input or usage.
enum Exit_code { success = 0, failure = 1, bad_input = 2 };

/// Adds every subcommand to `app`; each stores its exit code in `exit_code`.
void add_commands(CLI::App& app, int& exit_code);

/// `polyblend resample`: corresponding outlines by arc length (resample.cpp).
void add_resample(CLI::App& app, int& exit_code);

/// polyblend eval: the quality table of a morph (src/cli/eval.cpp).
void add_eval(CLI::App& app, int& exit_code);
/// Adds `polyblend view`, the interactive blend in the browser (src/cli/view.cpp).
void add_view(CLI::App& app, int& exit_code);

}  // namespace polyblend::cli

#endif
