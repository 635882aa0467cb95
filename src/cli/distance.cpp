#include "command_support.h"
#include "commands.h"
#include "shape_files.h"

#include <polyblend/base/check_simple.h>
#include <polyblend/correspondence/Turning_function_2.h>
#include <polyblend/io/poly.h>

#include <iostream>

namespace polyblend::cli {

void add_distance(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> inputs;
    bool details = false;
  };
  auto cmd = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("distance", "Turning-function distance of two shapes (Arkin et al. 1991)");
  sub->add_option("shapes", cmd->inputs,
                  "Two shapes (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline)")
      ->required()
      ->expected(2)
      ->check(existing_shape_file);
  sub->add_flag("--details", cmd->details, "Also print the optimal shift and rotation");
  sub->callback([cmd, &exit_code] {
    const std::vector<Polygon_2d> shapes = read_shape_files(cmd->inputs);
    const Turning_distance_result r = naming_files(cmd->inputs, [&] {
      // The distance is defined for any closed polyline, but every command
      // takes the same shapes: simple polygons.
      for (std::size_t s = 0; s < shapes.size(); ++s) require_simple(shapes[s], s);
      return turning_function_distance_details(shapes[0], shapes[1], progress_bar("measuring"));
    });
    std::cout << format_double(r.distance) << '\n';
    if (cmd->details)
      std::cout << "shift " << format_double(r.shift) << "\nrotation " << format_double(r.rotation) << '\n';
    exit_code = success;
  });
}

}  // namespace polyblend::cli
