#include "command_support.h"
#include "commands.h"
#include "shape_files.h"

#include <polyblend/base/Shape_2d.h>
#include <polyblend/base/check_simple.h>

#include <iostream>

namespace polyblend::cli {

namespace {

struct Verdict {
  bool good;
  std::string text;
};

// A polygon's verdict as check_simple gives it; a shape of several rings
// gets check_valid's.
Verdict verdict(const Shape_2d& shape) {
  if (shape.rings.size() == 1) {
    const Simplicity_report report = check_simple(shape.rings[0]);
    return {report.simple, report ? "simple" : "not simple: " + report.reason};
  }
  const Shape_report report = check_valid(shape);
  if (!report) return {false, "not valid: " + report.reason};
  const auto count = [](std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  return {true, "valid (" + count(shape.part_count(), "part", "parts") + ", " +
                    count(shape.hole_count(), "hole", "holes") + ")"};
}

}  // namespace

void add_check(CLI::App& app, int& exit_code) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Check exactly that polygons are simple, and shapes with holes and parts valid (exit 0 all are, 1 not, "
      "2 unreadable)");
  sub->add_option("shapes", *inputs,
                  "Polygons (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline); .wkt POLYGON "
                  "with holes and MULTIPOLYGON, .poly of rings, .dat with holes")
      ->required()
      ->check(existing_shape_file);
  sub->callback([inputs, &exit_code] {
    const std::vector<Shape_2d> shapes = read_shapes(*inputs);
    exit_code = success;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      const Verdict v = verdict(shapes[s]);
      std::cout << (*inputs)[s] << ": " << v.text << '\n';
      if (!v.good) exit_code = failure;
    }
  });
}

}  // namespace polyblend::cli
