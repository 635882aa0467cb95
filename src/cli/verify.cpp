#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

#include <iostream>

namespace polyblend::cli {

namespace {

struct Verify_command {
  std::string hierarchy;
  std::vector<std::string> inputs;
  std::string kernel;

  template <class Traits>
  int run(const Hierarchy_document& doc) const {
    const auto points = named_file(hierarchy, [&] { return points_of<Traits>(doc); });
    if (!inputs.empty()) {
      const std::string mismatch = shapes_mismatch(doc, inputs, read_shapes(inputs));
      if (!mismatch.empty()) {
        std::cout << hierarchy << ": invalid: " << mismatch << '\n';
        return failure;
      }
    }
    Verification_options options;
    options.progress = progress_bar("verifying");
    const Verification_result result = verify_hierarchy<Traits>(doc.topology, points, options);
    if (!result) {
      std::cout << hierarchy << ": invalid: " << result.message() << '\n';
      return failure;
    }
    std::cout << hierarchy << ": valid (" << doc.points.size() << " shapes, " << doc.topology.triangles().size()
              << " triangles, " << result.level_count << " levels; CGAL is_simple checked "
              << result.levels_checked_independently << " of " << result.level_count + 1 << " level polygons)\n";
    return success;
  }
};

}  // namespace

void add_verify(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Verify_command>();
  CLI::App* sub =
      app.add_subcommand("verify", "Check a hierarchy JSON exactly (exit 0 valid, 1 invalid, 2 unreadable)");
  sub->add_option("hierarchy", cmd->hierarchy, "Hierarchy JSON")->required()->check(CLI::ExistingFile);
  sub->add_option("shapes", cmd->inputs, "The input shapes it must start from (optional)")->check(existing_shape_file);
  sub->add_option("--kernel", cmd->kernel, "epick or epeck (default: epeck when the file has rational coordinates)");
  sub->callback([cmd, &exit_code] {
    if (!cmd->kernel.empty()) require_kernel(cmd->kernel);
    const Hierarchy_document doc = read_hierarchy_json(cmd->hierarchy);
    const bool exact = cmd->kernel.empty() ? doc.has_rational_coordinates() : cmd->kernel == "epeck";
    exit_code = exact ? cmd->run<Epeck_hierarchy_traits>(doc) : cmd->run<Epick_hierarchy_traits>(doc);
  });
}

}  // namespace polyblend::cli
