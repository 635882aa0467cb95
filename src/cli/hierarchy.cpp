#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <polyblend/handover.h>
#include <polyblend/pictures/svg.h>

#include <chrono>
#include <iomanip>
#include <iostream>

namespace polyblend::cli {

namespace {

struct Hierarchy_command {
  std::vector<std::string> inputs;
  std::string output;
  std::string svg;
  std::string kernel = "epick";
  Construction_flags construction;

  // Shapes of one outer ring each take the polygons' path, the others the rings'.
  template <class Traits>
  Compatible_hierarchy_2<Traits> built(const std::vector<Shape_2d>& shapes) const {
    if (has_rings(shapes)) return build<Traits>(inputs, shapes, construction);
    return build<Traits>(inputs, outlines_of(shapes), construction);
  }

  template <class Traits>
  int run() const {
    refuse_overwriting({{"--output", output}, {"--svg", svg}}, inputs);
    const std::vector<Shape_2d> shapes = read_shapes(inputs);
    const auto start = std::chrono::steady_clock::now();
    const Compatible_hierarchy_2<Traits> h = built<Traits>(shapes);
    const double seconds = seconds_since(start);
    write_hierarchy_json(output, to_document(h));
    if (!svg.empty()) write_levels_svg(svg, h.topology(), to_double_points(h));
    const Hierarchy_topology& t = h.topology();
    const std::string rings = t.rings().count() > 1 ? ", rings " + std::to_string(t.rings().count()) : "";
    std::cout << "shapes " << h.shape_count() << rings << ", vertices " << t.input_vertex_count() << ", triangles "
              << t.triangles().size() << ", levels " << t.level_count() << ", inserted vertices "
              << t.inserted_vertex_count() << " (size " << h.statistics().size_refinement_vertices << ", forced "
              << h.statistics().forced_refinement_vertices << "), d_max " << std::setprecision(4)
              << h.statistics().d_max << (h.statistics().size_budget_exhausted ? " (size budget spent)" : "") << ", "
              << std::fixed << std::setprecision(3) << seconds << " s\n";
    return success;
  }
};

}  // namespace

void add_hierarchy(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Hierarchy_command>();
  CLI::App* sub = app.add_subcommand("hierarchy", "Build the compatible hierarchies of corresponding shapes");
  sub->add_option(
         "shapes", cmd->inputs,
         "Input shapes (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline), all with the same "
         "vertex count; shapes with holes or parts (.wkt, .poly rings, .dat, .svg compound paths) need the same rings "
         "and nesting")
      ->required()
      ->check(existing_shape_file);
  sub->add_option("-o,--output", cmd->output, "Hierarchy JSON to write")->required();
  sub->add_option("--svg", cmd->svg, "Also draw the levels and triangles as SVG");
  sub->add_option("--kernel", cmd->kernel, "epick (exact predicates, the default) or epeck (exact constructions too)");
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] {
    require_kernel(cmd->kernel);
    exit_code = cmd->kernel == "epeck" ? cmd->run<Epeck_hierarchy_traits>() : cmd->run<Epick_hierarchy_traits>();
  });
}

}  // namespace polyblend::cli
