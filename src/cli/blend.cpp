#include "command_support.h"
#include "commands.h"
#include "session.h"
#include "shape_files.h"

#include <polyblend/handover.h>
#include <polyblend/hierarchy/verify_hierarchy.h>

namespace polyblend::cli {

namespace {

struct Blend_command {
  std::vector<std::string> inputs;
  std::string spec;
  double t = 0;
  Picture_flags pictures;
  std::string hierarchy;
  std::vector<double> weights;
  bool scale = false;
  Blend_flags blending;
  std::string method = "hierarchical";
  std::string output;
  Construction_flags construction;

  // The hierarchy of the shapes read, corresponded where their vertex
  // counts differ (shapes_to_blend).
  Numeric_hierarchy built(const std::vector<Shape_2d>& shapes) const {
    if (has_rings(shapes))
      return make_numeric_hierarchy(
          build<Epick_hierarchy_traits>(inputs, shapes_to_blend(inputs, shapes), construction));
    return make_numeric_hierarchy(
        build<Epick_hierarchy_traits>(inputs, shapes_to_blend(inputs, outlines_of(shapes)), construction));
  }

  // The numeric hierarchy from the file (checked exactly first) or built.
  Numeric_hierarchy numeric_hierarchy(const std::vector<Shape_2d>& shapes) const {
    if (hierarchy.empty()) return built(shapes);
    const Hierarchy_document doc = read_hierarchy_json(hierarchy);
    if (!inputs.empty()) {
      const std::string mismatch = shapes_mismatch(doc, inputs, shapes);
      if (!mismatch.empty()) throw File_error(hierarchy + ": does not belong to the given shapes: " + mismatch);
    }
    const Verification_result check =
        doc.has_rational_coordinates()
            ? verify_hierarchy<Epeck_hierarchy_traits>(doc.topology, points_of<Epeck_hierarchy_traits>(doc))
            : verify_hierarchy<Epick_hierarchy_traits>(doc.topology, points_of<Epick_hierarchy_traits>(doc));
    if (!check) throw File_error(hierarchy + ": not a valid hierarchy: " + check.message());
    return numeric_hierarchy_of(doc);
  }

  // The blender of the options given, which the blend of shapes with
  // several rings refuses in part (exit 2, naming the option).
  Blender blender_of(const Numeric_hierarchy& h) const {
    try {
      return Blender(h, blending.options);
    } catch (const Invalid_input& e) {
      throw CLI::ValidationError(blending.options.repair ? "--repair" : "--relax", e.what());
    }
  }

  int run_spec() const {
    if (!inputs.empty() || !hierarchy.empty() || !weights.empty())
      throw CLI::ValidationError("--spec",
                                 "a spec names its own shapes and weights; give no shapes, --hierarchy or --weights");
    Spec_morph session(spec, morph_options(construction, blending.options));
    std::vector<Output_file> outputs{{"--output", output}};
    for (const Output_file& picture : pictures.outputs()) outputs.push_back(picture);
    refuse_overwriting(outputs, spec_inputs(spec, session));
    write_polygon(output, session.frame(t), session.shapes());
    pictures.write(session, t);
    return report_repair(session.repair_report(), "the blend") ? success : failure;
  }

  int run() const {
    if (!spec.empty()) return run_spec();
    if (inputs.empty() && hierarchy.empty())
      throw CLI::ValidationError("shapes", "give the shapes, a --hierarchy, or both");
    std::vector<std::string> read = inputs;
    if (!hierarchy.empty()) read.push_back(hierarchy);
    refuse_overwriting({{"--output", output}}, read);
    const Numeric_hierarchy h = numeric_hierarchy(read_shapes(inputs));
    std::vector<double> w = weights;
    if (w.empty()) w.assign(h.shape_count(), 1.0);
    if (blending.options.repair && method == "linear")
      throw CLI::ValidationError("--repair", "repair works on hierarchical blends only");
    Blender blender = blender_of(h);
    Polygon_2d blended;
    try {
      blended = method == "linear" ? linear_blend(h, w) : blender.blend(w, scale);
    } catch (const Invalid_input& e) {
      throw CLI::ValidationError("--weights", e.what());
    }
    const Hierarchy_rings& rings = h.topology().rings();
    std::vector<Shape_2d> originals;
    for (std::size_t s = 0; s < h.shape_count(); ++s) originals.push_back(shape_of(rings, h.points(s)));
    if (rings.count() > 1) {
      write_shape(output, shape_of(rings, blended), originals);
      return success;
    }
    write_polygon(output, blended, outlines_of(originals));
    return report_repair(blender.repair_report(), "the blend") ? success : failure;
  }
};

}  // namespace

void add_blend(CLI::App& app, int& exit_code) {
  auto cmd = std::make_shared<Blend_command>();
  CLI::App* sub = app.add_subcommand("blend", "Blend corresponding shapes with one weight per shape");
  sub->add_option("shapes", cmd->inputs,
                  "Input shapes (.poly, .wkt, .svg; of different vertex counts, corresponded by arc length); optional "
                  "with --hierarchy")
      ->check(existing_shape_file);
  sub->add_option("--hierarchy", cmd->hierarchy, "Use this hierarchy JSON instead of building one")
      ->check(CLI::ExistingFile);
  sub->add_option("--spec", cmd->spec, "A blend spec (groups, weights, keyframes; doc/weights.md)")
      ->check(CLI::ExistingFile);
  sub->add_option("--t", cmd->t, "With --spec: the time of the frame, in [0, 1] (default 0)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->pictures.add_to(sub);
  sub->add_option("-w,--weights", cmd->weights, "One weight per shape, e.g. 0.5,0.3,0.2 (default: equal)")
      ->delimiter(',');
  sub->add_flag("--scale", cmd->scale, "Scale every triangle to its current edge (paper Eq. 2 with w_s = 1)");
  cmd->blending.add_to(sub);
  sub->add_option("--method", cmd->method, "hierarchical (default) or linear (weighted vertex average)")
      ->check(CLI::IsMember({"hierarchical", "linear"}));
  sub->add_option("-o,--output", cmd->output, "Output: .poly, .wkt or .svg (the inputs faint, the blend bold)")
      ->required();
  cmd->construction.add_to(sub);
  sub->callback([cmd, &exit_code] { exit_code = cmd->run(); });
}

}  // namespace polyblend::cli
