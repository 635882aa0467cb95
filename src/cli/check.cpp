#include "command_support.h"
#include "commands.h"
#include "shape_files.h"

#include <polyblend/base/check_simple.h>

#include <iostream>

namespace polyblend::cli {

void add_check(CLI::App& app, int& exit_code) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* sub =
      app.add_subcommand("check", "Check exactly that polygons are simple (exit 0 all simple, 1 not, 2 unreadable)");
  sub->add_option("shapes", *inputs, "Polygons (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline)")
      ->required()
      ->check(existing_shape_file);
  sub->callback([inputs, &exit_code] {
    const std::vector<Polygon_2d> shapes = read_shape_files(*inputs);
    exit_code = success;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      const Simplicity_report report = check_simple(shapes[s]);
      std::cout << (*inputs)[s] << ": " << (report ? "simple" : "not simple: " + report.reason) << '\n';
      if (!report) exit_code = failure;
    }
  });
}

}  // namespace polyblend::cli
