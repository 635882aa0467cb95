// The polyblend command-line tool: one file and one function per subcommand.
#ifndef POLYBLEND_CLI_COMMANDS_H
#define POLYBLEND_CLI_COMMANDS_H

#include <CLI/CLI.hpp>

#include <string>

namespace polyblend::cli {

/// Exit codes: 0 success, 1 processing or verification failure, 2 bad input or usage.
enum Exit_code { success = 0, failure = 1, bad_input = 2 };

/// Adds every subcommand to `app`; each stores its exit code in `exit_code`.
void add_commands(CLI::App& app, int& exit_code);

// One file per subcommand, each adding it to `app`.
/// `polyblend hierarchy`: build and write the compatible hierarchies (hierarchy.cpp).
void add_hierarchy(CLI::App& app, int& exit_code);
/// `polyblend verify`: check a hierarchy file exactly (verify.cpp).
void add_verify(CLI::App& app, int& exit_code);
/// `polyblend blend`: one blend of shapes, a hierarchy file or a spec (blend.cpp).
void add_blend(CLI::App& app, int& exit_code);
/// `polyblend morph`: the frames of a spec over time (morph.cpp).
void add_morph(CLI::App& app, int& exit_code);
/// `polyblend check`: exact simplicity of polygons (check.cpp).
void add_check(CLI::App& app, int& exit_code);
/// `polyblend distance`: the turning-function distance of two shapes (distance.cpp).
void add_distance(CLI::App& app, int& exit_code);
/// `polyblend stats`: levels, triangles and inserted vertices per set and pair (stats.cpp).
void add_stats(CLI::App& app, int& exit_code);
/// `polyblend resample`: corresponding outlines by arc length (resample.cpp).
void add_resample(CLI::App& app, int& exit_code);
/// `polyblend eval`: the quality table of a morph (eval.cpp).
void add_eval(CLI::App& app, int& exit_code);
/// `polyblend view`: the interactive blend in the browser (view.cpp).
void add_view(CLI::App& app, int& exit_code);

}  // namespace polyblend::cli

#endif
