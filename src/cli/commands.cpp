#include "commands.h"

#include <polyblend/Compatible_hierarchy_2.h>
#include <polyblend/io/hierarchy_json.h>
#include <polyblend/io/poly.h>
#include <polyblend/io/svg.h>
#include <polyblend/verify_hierarchy.h>

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <unistd.h>

namespace polyblend::cli {

namespace {

// ----- shared helpers --------------------------------------------------------

std::vector<Polygon_2d> read_shapes(const std::vector<std::string>& paths) {
  std::vector<Polygon_2d> shapes;
  for (const std::string& path : paths) {
    const std::size_t dot = path.rfind('.');
    const std::string extension = dot == std::string::npos ? "" : path.substr(dot);
    if (extension != ".poly") throw File_error(path + ": unknown shape format '" + extension + "' (expected .poly)");
    shapes.push_back(read_poly(path));
  }
  return shapes;
}

// Runs f, turning an Invalid_input about shape s into a File_error naming file s.
template <class F>
auto naming_files(const std::vector<std::string>& paths, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Invalid_input& e) {
    if (e.shape() >= paths.size()) throw;
    const std::string vertex = e.vertex() == Invalid_input::npos ? "" : "vertex " + std::to_string(e.vertex()) + ": ";
    throw File_error(paths[e.shape()] + ": " + vertex + e.reason());
  }
}

template <class Traits>
std::vector<std::vector<typename Traits::Point_2>> kernel_points(const std::vector<Polygon_2d>& shapes) {
  std::vector<std::vector<typename Traits::Point_2>> out;
  for (const Polygon_2d& shape : shapes) {
    out.emplace_back();
    for (const Point_2d& p : shape) out.back().emplace_back(p.x, p.y);
  }
  return out;
}

// A one-line progress display on a terminal; silent otherwise.
std::function<void(std::size_t, std::size_t)> progress_display(const char* what) {
  if (!isatty(STDERR_FILENO)) return {};
  return [what](std::size_t alive, std::size_t input) {
    std::fprintf(stderr, "\r%s: %zu of %zu vertices left   ", what, alive, input);
    if (alive <= 3) std::fputc('\n', stderr);
  };
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void require_kernel(const std::string& kernel) {
  if (kernel != "epick" && kernel != "epeck")
    throw CLI::ValidationError("--kernel", "expected epick or epeck, found '" + kernel + "'");
}

// ----- polyblend hierarchy ------------------------------------------------------

struct Hierarchy_command {
  std::vector<std::string> inputs;
  std::string output;
  std::string svg;
  std::string kernel = "epick";
  std::size_t max_created = 0;

  template <class Traits>
  int run() const {
    const std::vector<Polygon_2d> shapes = read_shapes(inputs);
    Compatible_hierarchy_options options;
    options.max_created_vertices = max_created;
    options.progress = progress_display("building");
    const auto start = std::chrono::steady_clock::now();
    const Compatible_hierarchy_2<Traits> h = naming_files(
        inputs, [&] { return Compatible_hierarchy_2<Traits>(kernel_points<Traits>(shapes), options); });
    const double seconds = seconds_since(start);
    write_hierarchy_json(output, to_document(h));
    if (!svg.empty()) write_levels_svg(svg, h.topology(), to_double_points(h));
    const Hierarchy_topology& t = h.topology();
    std::cout << "shapes " << h.shape_count() << ", vertices " << t.input_vertex_count() << ", triangles "
              << t.triangles().size() << ", levels " << t.level_count() << ", inserted vertices "
              << t.inserted_vertex_count() << " (forced refinements " << h.statistics().forced_refinements << "), "
              << std::fixed << std::setprecision(3) << seconds << " s\n";
    return success;
  }
};

void add_hierarchy(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Hierarchy_command>();
  CLI::App* sub = app.add_subcommand("hierarchy", "Build the compatible hierarchies of corresponding shapes");
  sub->add_option("shapes", cmd->inputs, "Input shapes (.poly), all with the same vertex count")->required()->check(CLI::ExistingFile);
  sub->add_option("-o,--output", cmd->output, "Hierarchy JSON to write")->required();
  sub->add_option("--svg", cmd->svg, "Also draw the levels and triangles as SVG");
  sub->add_option("--kernel", cmd->kernel, "epick (exact predicates, the default) or epeck (exact constructions too)");
  sub->add_option("--max-created", cmd->max_created, "Cap on created vertices (default 4 N + 1024)");
  sub->callback([cmd, &exit_code] {
    require_kernel(cmd->kernel);
    exit_code = cmd->kernel == "epeck" ? cmd->run<Epeck_hierarchy_traits>() : cmd->run<Epick_hierarchy_traits>();
  });
}

// ----- polyblend verify ----------------------------------------------------------

struct Verify_command {
  std::string hierarchy;
  std::vector<std::string> inputs;
  std::string kernel;

  template <class Traits>
  int run(const Hierarchy_document& doc) const {
    const auto points = naming_files({hierarchy}, [&] { return points_of<Traits>(doc); });
    if (!inputs.empty() && !matches_inputs(doc)) return failure;
    const Verification_result result = verify_hierarchy<Traits>(doc.topology, points);
    if (!result) {
      std::cout << hierarchy << ": invalid: " << result.message() << '\n';
      return failure;
    }
    std::cout << hierarchy << ": valid (" << doc.points.size() << " shapes, " << doc.topology.triangles().size()
              << " triangles, " << result.level_count << " levels; CGAL is_simple checked "
              << result.levels_checked_independently << " of " << result.level_count + 1 << " level polygons)\n";
    return success;
  }

  // The hierarchy's level 0 must be exactly the given shapes.
  bool matches_inputs(const Hierarchy_document& doc) const {
    const std::vector<Polygon_2d> shapes = read_shapes(inputs);
    if (shapes.size() != doc.points.size()) {
      std::cout << hierarchy << ": invalid: it has " << doc.points.size() << " shapes, " << shapes.size() << " given\n";
      return false;
    }
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      if (shapes[s].size() != doc.topology.input_vertex_count()) {
        std::cout << hierarchy << ": invalid: " << inputs[s] << " has " << shapes[s].size()
                  << " vertices, the hierarchy " << doc.topology.input_vertex_count() << '\n';
        return false;
      }
      for (std::size_t v = 0; v < shapes[s].size(); ++v) {
        const auto& xy = doc.points[s][v];
        if (!xy[0].rational.empty() || !xy[1].rational.empty() || xy[0].value != shapes[s][v].x || xy[1].value != shapes[s][v].y) {
          std::cout << hierarchy << ": invalid: shape " << s << " differs from " << inputs[s] << " at vertex " << v << '\n';
          return false;
        }
      }
    }
    return true;
  }
};

void add_verify(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Verify_command>();
  CLI::App* sub = app.add_subcommand("verify", "Check a hierarchy JSON exactly (exit 0 valid, 1 invalid, 2 unreadable)");
  sub->add_option("hierarchy", cmd->hierarchy, "Hierarchy JSON")->required()->check(CLI::ExistingFile);
  sub->add_option("shapes", cmd->inputs, "The input shapes it must start from (optional)")->check(CLI::ExistingFile);
  sub->add_option("--kernel", cmd->kernel, "epick or epeck (default: epeck when the file has rational coordinates)");
  sub->callback([cmd, &exit_code] {
    if (!cmd->kernel.empty()) require_kernel(cmd->kernel);
    const Hierarchy_document doc = read_hierarchy_json(cmd->hierarchy);
    const bool exact = cmd->kernel.empty() ? doc.has_rational_coordinates() : cmd->kernel == "epeck";
    exit_code = exact ? cmd->run<Epeck_hierarchy_traits>(doc) : cmd->run<Epick_hierarchy_traits>(doc);
  });
}

}  // namespace

void add_commands(CLI::App& app, int& exit_code) {
  add_hierarchy(app, exit_code);
  add_verify(app, exit_code);
}

}  // namespace polyblend::cli
