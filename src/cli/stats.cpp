#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <iomanip>
#include <iostream>
#include <sstream>

namespace polyblend::cli {

void add_stats(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> inputs;
    Construction_flags construction;
  };
  auto cmd = std::make_shared<Options>();
  CLI::App* sub =
      app.add_subcommand("stats", "Levels, triangles and inserted vertices for a set and each pair (paper Table 1)");
  sub->add_option("shapes", cmd->inputs,
                  "Two or more shapes (.poly, .wkt, .svg, .dat; icon.svg#id or icon.svg#N picks one outline)")
      ->required()
      ->check(existing_shape_file);
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] {
    if (cmd->inputs.size() < 2) throw CLI::ValidationError("shapes", "give at least two shapes");
    const std::vector<Polygon_2d> shapes = read_shape_files(cmd->inputs);
    // The table is written only once every row is built: a refused shape
    // leaves no partial table behind.
    std::ostringstream table;
    table << std::left << std::setw(48) << "shapes" << std::right << std::setw(8) << "levels" << std::setw(11)
          << "triangles" << std::setw(10) << "inserted" << std::setw(9) << "d_max" << '\n';
    auto row = [&](const std::vector<std::size_t>& members) {
      std::vector<std::string> paths;
      std::vector<Polygon_2d> subset;
      std::string label;
      for (std::size_t m : members) {
        paths.push_back(cmd->inputs[m]);
        subset.push_back(shapes[m]);
        label += (label.empty() ? "" : " + ") + stem_of(cmd->inputs[m]);
      }
      const auto h = build<Epick_hierarchy_traits>(paths, subset, cmd->construction);
      std::ostringstream d;
      d << std::fixed << std::setprecision(3) << h.statistics().d_max;
      table << std::left << std::setw(48) << label << std::right << std::setw(8) << h.level_count() << std::setw(11)
            << h.topology().triangles().size() << std::setw(10) << h.topology().inserted_vertex_count() << std::setw(9)
            << d.str() << '\n';
    };
    std::vector<std::size_t> all(shapes.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    row(all);
    if (shapes.size() > 2)
      for (std::size_t a = 0; a < shapes.size(); ++a)
        for (std::size_t b = a + 1; b < shapes.size(); ++b) row({a, b});
    std::cout << table.str();
    exit_code = success;
  });
}

}  // namespace polyblend::cli
