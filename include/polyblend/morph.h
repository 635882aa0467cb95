/// \file
/// The front door: shapes in, blended polygons out.
///
/// `blend_shapes` blends outlines in one call; a `Morph` keeps what repeated
/// frames need; a `Spec_morph` blends the frames of a blend spec (groups,
/// weights over time: doc/weights.md). Each builds the compatible
/// hierarchies exactly, verifiably (polyblend::polyblend), and blends on
/// their floating-point copy. Outlines of different vertex counts are made
/// into corresponding outlines first. The engines underneath
/// (Compatible_hierarchy_2, Numeric_hierarchy, Blender, Weight_field) stay
/// available for everything else.
#ifndef POLYBLEND_MORPH_H
#define POLYBLEND_MORPH_H

#include <polyblend/base/Point_2d.h>
#include <polyblend/blend/Blender.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/blend_spec.h>

#include <CGAL/number_utils.h>

#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace polyblend {

/// The point of a shape vertex as a Point_2d: from points with `x()` and
/// `y()` (CGAL's of any kernel, converted by `CGAL::to_double`), with `x`
/// and `y` members, or with two elements (`std::array<double, 2>`,
/// `std::pair`). Pass your own accessor for other point types, as earcut.hpp
/// takes one.
struct Point_accessor {
  /// The point p as doubles.
  template <class Point>
  Point_2d operator()(const Point& p) const {
    if constexpr (has_coordinate_functions<Point>(0))
      return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
    else if constexpr (has_coordinate_members<Point>(0))
      return {static_cast<double>(p.x), static_cast<double>(p.y)};
    else
      return {static_cast<double>(std::get<0>(p)), static_cast<double>(std::get<1>(p))};
  }

 private:
  template <class P>
  static constexpr auto has_coordinate_functions(int) -> decltype(std::declval<P>().x(), bool()) {
    return true;
  }
  template <class P>
  static constexpr bool has_coordinate_functions(...) {
    return false;
  }
  template <class P>
  static constexpr auto has_coordinate_members(int) -> decltype(std::declval<P>().x, bool()) {
    return true;
  }
  template <class P>
  static constexpr bool has_coordinate_members(...) {
    return false;
  }
};

/// The shapes as Point_2d polygons: any range of shapes, each a range of
/// points (a CGAL `Polygon_2`, a `std::vector` of points, ...).
template <class Shapes, class ToPoint = Point_accessor>
std::vector<Polygon_2d> to_polygons(const Shapes& shapes, ToPoint to_point = {}) {
  std::vector<Polygon_2d> out;
  for (const auto& shape : shapes) {
    out.emplace_back();
    for (const auto& p : shape) out.back().push_back(to_point(p));
  }
  return out;
}

/// Optional settings of the front door.
struct Morph_options {
  /// How the hierarchies are built (their defaults: doc/hierarchy.md).
  Compatible_hierarchy_options construction;
  /// How the frames are blended (their defaults: doc/blending.md).
  Blender_options blend;
};

/// The shapes, and what blending them frame by frame needs: their
/// compatible hierarchies' floating-point copy and a Blender. Movable; it
/// owns all it uses.
class Morph {
 public:
  /// Builds the hierarchies of `shapes` (n >= 1 simple polygons; of
  /// different vertex counts they are made into corresponding outlines of
  /// the largest count first, see `corresponded`). Throws Invalid_input
  /// naming the shape and vertex of a bad input.
  explicit Morph(std::vector<Polygon_2d> shapes, const Morph_options& options = {});
  /// The same from any shapes and point type (`to_polygons`).
  template <class Shapes, class ToPoint = Point_accessor,
            class = std::enable_if_t<!std::is_same<std::decay_t<Shapes>, std::vector<Polygon_2d>>::value>>
  explicit Morph(const Shapes& shapes, ToPoint to_point = {}, const Morph_options& options = {})
      : Morph(to_polygons(shapes, to_point), options) {}

  /// The shapes as blended: as given, or their corresponding outlines.
  const std::vector<Polygon_2d>& shapes() const noexcept { return shapes_; }
  /// Whether the shapes had different vertex counts and were corresponded.
  bool corresponded() const noexcept { return corresponded_; }
  /// The floating-point copy of the hierarchies.
  const Numeric_hierarchy& hierarchy() const noexcept { return hierarchy_; }

  /// The blend with one weight per shape (>= 0, positive sum; normalised),
  /// in a buffer the next frame overwrites. Throws Invalid_input for
  /// refused weights.
  const Polygon_2d& blend(const std::vector<double>& weights);
  /// The frame at time t in [0, 1] of a morph through the shapes in order:
  /// the first at 0, the last at 1, two neighbours at a time in between.
  const Polygon_2d& at(double t);
  /// What the repair did in the last frame (Blender_options::repair).
  const Repair_report& repair_report() const noexcept { return blender_.repair_report(); }

 private:
  Morph(std::pair<std::vector<Polygon_2d>, bool> shapes, const Morph_options& options);

  std::vector<Polygon_2d> shapes_;
  bool corresponded_;
  Numeric_hierarchy hierarchy_;
  Blender blender_;
};

/// The blend of `shapes` with one weight per shape, in one call (a Morph
/// for one frame: build it once for many).
template <class Shapes, class ToPoint = Point_accessor>
Polygon_2d blend_shapes(const Shapes& shapes, const std::vector<double>& weights, ToPoint to_point = {},
                        const Morph_options& options = {}) {
  return Morph(to_polygons(shapes, to_point), options).blend(weights);
}

/// Everything the frames of a blend spec need, set up once: the hierarchy
/// of its shapes, the propagated group information and the buffers of one
/// frame. Movable; it owns all it uses.
///
/// A spec of one group blends with that group's weights and scaling flag as
/// uniform weights, so that it gives exactly the polygon of
/// `Morph::blend` (the weight field would give every triangle the same
/// row, but normalise it twice).
class Spec_morph {
 public:
  /// Reads the spec file and its shapes (any format read_shape_file reads),
  /// and builds the hierarchy. Errors name the spec's shape files.
  explicit Spec_morph(const std::string& spec_path, const Morph_options& options = {});
  /// A spec made in memory (see `validate_against`) and its shapes, or no
  /// shapes to read the spec's.
  Spec_morph(Blend_spec spec, std::vector<Polygon_2d> shapes, const Morph_options& options = {});
  /// Takes the other's state; the other may then only be assigned to or destroyed.
  Spec_morph(Spec_morph&&) noexcept;
  /// Takes the other's state, as the move constructor.
  Spec_morph& operator=(Spec_morph&&) noexcept;
  ~Spec_morph();

  /// The spec.
  const Blend_spec& spec() const;
  /// Its shapes, as read.
  const std::vector<Polygon_2d>& shapes() const;
  /// The floating-point copy of their hierarchies.
  const Numeric_hierarchy& hierarchy() const;
  /// The weight field of the sigma and scaling flags of the last frame.
  const Weight_field& field() const;
  /// The weights of every group of the spec over time.
  const std::vector<Weight_track>& tracks() const;

  /// The blended polygon of the spec at time t (a buffer the next frame overwrites).
  const Polygon_2d& frame(double t);
  /// The blended polygon of `frame`: the spec's shapes and groups with
  /// constant weights and their own sigma, epsilon and scaling flags (a
  /// buffer the next frame overwrites).
  const Polygon_2d& frame(const Blend_spec& frame);
  /// The linear baseline of `frame`: every input vertex the average of its
  /// shapes' positions with the normalised weights of its group.
  Polygon_2d linear_frame(const Blend_spec& frame);
  /// The blended polygon of `frame` at hierarchy level `level`.
  Level_polygon level_frame(const Blend_spec& frame, int level);
  /// The per-triangle weights of the last frame.
  const Triangle_weights& triangle_weights() const;
  /// Whether the next frames are repaired (Blender_options::repair).
  void set_repair(bool repair);
  /// What the repair did in the last frame.
  const Repair_report& repair_report() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace polyblend

#endif
