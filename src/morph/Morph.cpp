#include <polyblend/morph.h>

#include <polyblend/correspondence/resample.h>
#include <polyblend/handover.h>

namespace polyblend {

namespace {

std::pair<std::vector<Polygon_2d>, bool> ready_to_blend(std::vector<Polygon_2d> shapes) {
  bool corresponded = false;
  std::vector<Polygon_2d> ready = outlines_to_blend(std::move(shapes), corresponded);
  return {std::move(ready), corresponded};
}

}  // namespace

Morph::Morph(std::vector<Polygon_2d> shapes, const Morph_options& options)
    : Morph(ready_to_blend(std::move(shapes)), options) {}

Morph::Morph(std::pair<std::vector<Polygon_2d>, bool> shapes, const Morph_options& options)
    : shapes_(std::move(shapes.first)),
      corresponded_(shapes.second),
      hierarchy_(make_numeric_hierarchy(
          Compatible_hierarchy_2<Epick_hierarchy_traits>(kernel_points(shapes_), options.construction))),
      blender_(hierarchy_, options.blend) {}

const Polygon_2d& Morph::blend(const std::vector<double>& weights) { return blender_.blend(weights); }

const Polygon_2d& Morph::at(double t) { return blender_.blend(morph_weights_at(shapes_.size(), t)); }

}  // namespace polyblend
