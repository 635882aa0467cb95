#include <polyblend/morph.h>

#include <polyblend/base/Invalid_input.h>
#include <polyblend/handover.h>
#include <polyblend/io/shape_file.h>

namespace polyblend {

namespace {

Blender_options with_repair(Blender_options options, bool repair) {
  options.repair = repair;
  return options;
}

}  // namespace

struct Spec_morph::State {
  State(Blend_spec spec, std::vector<Polygon_2d> shapes, const Morph_options& options);

  void use_field_of(const Blend_spec& frame);
  void load_weights(const Blend_spec& frame);
  void mix_weights();
  const Polygon_2d& blend_loaded();
  Blender& blender() { return repair ? *repairing_blender : plain_blender; }

  Blend_spec spec;
  std::vector<Polygon_2d> shapes;
  Numeric_hierarchy hierarchy;
  Weight_field field;
  std::vector<bool> field_scaling;  // the groups' scaling flags in field
  std::vector<Weight_track> tracks;
  // The frame's weights per group as given (for a single group, the weights
  // the uniform blend normalises) and normalised.
  std::vector<std::vector<double>> group_rows;
  Group_weights group_weights;
  Triangle_weights triangle_weights;
  Blender plain_blender;
  std::unique_ptr<Blender> repairing_blender;  // made on the first repaired frame
  Blender_options repairing_options;           // plain_blender has the same without repair
  bool repair = false;
};

Spec_morph::State::State(Blend_spec spec_, std::vector<Polygon_2d> shapes_, const Morph_options& options)
    : spec(std::move(spec_)),
      shapes(shapes_.empty() ? read_shape_files(spec.shapes) : std::move(shapes_)),
      hierarchy(make_numeric_hierarchy(naming_files(spec.shapes,
                                                    [&] {
                                                      return Compatible_hierarchy_2<Epick_hierarchy_traits>(
                                                          kernel_points(shapes), options.construction);
                                                    }))),
      field(hierarchy.topology(), vertex_groups(spec), spec.sigma, spec.epsilon),
      tracks(weight_tracks(spec)),
      group_rows(spec.groups.size(), std::vector<double>(shapes.size())),
      group_weights(spec.groups.size(), shapes.size()),
      plain_blender(hierarchy, with_repair(options.blend, false)),
      repairing_options(with_repair(options.blend, true)) {
  for (const Blend_spec_group& g : spec.groups) field_scaling.push_back(g.scaling);
}

// Rebuilds the weight field when the frame's sigma, epsilon or scaling flags
// are not those it was built with; the groups' vertices are the spec's.
void Spec_morph::State::use_field_of(const Blend_spec& frame) {
  if (frame.groups.size() != spec.groups.size())
    throw Invalid_input(
        Invalid_input::npos, Invalid_input::npos,
        "expected " + std::to_string(spec.groups.size()) + " groups, got " + std::to_string(frame.groups.size()));
  std::vector<bool> scaling;
  for (const Blend_spec_group& g : frame.groups) scaling.push_back(g.scaling);
  if (frame.sigma == field.sigma() && frame.epsilon == field.epsilon() && scaling == field_scaling) return;
  field = Weight_field(hierarchy.topology(), vertex_groups(frame), frame.sigma, frame.epsilon);
  field_scaling = scaling;
}

void Spec_morph::State::load_weights(const Blend_spec& frame) {
  use_field_of(frame);
  for (std::size_t g = 0; g < frame.groups.size(); ++g) {
    if (frame.groups[g].weights.size() != shapes.size())
      throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                          "group " + std::to_string(g) + ": expected constant weights, one per shape");
    group_rows[g] = frame.groups[g].weights;
  }
  mix_weights();
}

void Spec_morph::State::mix_weights() {
  for (std::size_t g = 0; g < group_rows.size(); ++g) group_weights.assign(g, group_rows[g]);
  field.mix(group_weights, triangle_weights);
}

const Polygon_2d& Spec_morph::State::blend_loaded() {
  if (group_rows.size() == 1) return blender().blend(group_rows[0], field_scaling[0]);
  return blender().blend(triangle_weights);
}

Spec_morph::Spec_morph(const std::string& spec_path, const Morph_options& options)
    : Spec_morph(read_blend_spec(spec_path), {}, options) {}

Spec_morph::Spec_morph(Blend_spec spec, std::vector<Polygon_2d> shapes, const Morph_options& options)
    : state_(std::make_unique<State>(std::move(spec), std::move(shapes), options)) {
  set_repair(options.blend.repair);
}

Spec_morph::Spec_morph(Spec_morph&&) noexcept = default;
Spec_morph& Spec_morph::operator=(Spec_morph&&) noexcept = default;
Spec_morph::~Spec_morph() = default;

const Blend_spec& Spec_morph::spec() const { return state_->spec; }
const std::vector<Polygon_2d>& Spec_morph::shapes() const { return state_->shapes; }
const Numeric_hierarchy& Spec_morph::hierarchy() const { return state_->hierarchy; }
const Weight_field& Spec_morph::field() const { return state_->field; }
const std::vector<Weight_track>& Spec_morph::tracks() const { return state_->tracks; }
const Triangle_weights& Spec_morph::triangle_weights() const { return state_->triangle_weights; }
const Repair_report& Spec_morph::repair_report() const { return state_->blender().repair_report(); }

void Spec_morph::set_repair(bool repair) {
  State& s = *state_;
  if (repair && !s.repairing_blender) s.repairing_blender = std::make_unique<Blender>(s.hierarchy, s.repairing_options);
  s.repair = repair;
}

const Polygon_2d& Spec_morph::frame(double t) {
  State& s = *state_;
  s.use_field_of(s.spec);
  for (std::size_t g = 0; g < s.tracks.size(); ++g) s.tracks[g].evaluate(t, s.group_rows[g].data());
  s.mix_weights();
  return s.blend_loaded();
}

const Polygon_2d& Spec_morph::frame(const Blend_spec& frame) {
  state_->load_weights(frame);
  return state_->blend_loaded();
}

Polygon_2d Spec_morph::linear_frame(const Blend_spec& frame) {
  State& s = *state_;
  s.load_weights(frame);
  // The operations of `linear_blend` in its order, per vertex with its group's
  // row: a single group gives exactly its result.
  const std::size_t n = s.hierarchy.shape_count();
  Polygon_2d out(s.hierarchy.input_vertex_count());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const double* w = s.group_weights.row(s.field.group_of(static_cast<Vertex_id>(v)));
    const Point_2d& first = s.hierarchy.points(0)[v];
    out[v] = {w[0] * first.x, w[0] * first.y};
    for (std::size_t r = 1; r < n; ++r) {
      out[v].x += w[r] * s.hierarchy.points(r)[v].x;
      out[v].y += w[r] * s.hierarchy.points(r)[v].y;
    }
  }
  return out;
}

Level_polygon Spec_morph::level_frame(const Blend_spec& frame, int level) {
  state_->load_weights(frame);
  return state_->blender().blend_level(state_->triangle_weights, level);
}

}  // namespace polyblend
