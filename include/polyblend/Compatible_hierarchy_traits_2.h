// polyblend: the default traits model of CompatibleHierarchyTraits_2.
#ifndef POLYBLEND_COMPATIBLE_HIERARCHY_TRAITS_2_H
#define POLYBLEND_COMPATIBLE_HIERARCHY_TRAITS_2_H

namespace polyblend {

/// The default model of the concept `CompatibleHierarchyTraits_2`
/// (doc/concepts.md) for any CGAL kernel with exact predicates.
///
/// Every geometric decision of construction and verification goes through
/// the kernel's predicates; the only constructions are the refinement points
/// (`Construct_barycenter_2`), which are exact with an exact-constructions
/// kernel and rounded otherwise (rounded points are admitted only after the
/// exact insertion test).
template <class Kernel_>
struct Compatible_hierarchy_traits_2 {
  /// The kernel; it is also the model of CGAL's `PolygonTraits_2` used for
  /// the independent simplicity check of the verifier.
  using Kernel = Kernel_;
  using FT = typename Kernel::FT;
  using Point_2 = typename Kernel::Point_2;
  using Segment_2 = typename Kernel::Segment_2;
  using Triangle_2 = typename Kernel::Triangle_2;
  using Orientation_2 = typename Kernel::Orientation_2;
  using Collinear_are_strictly_ordered_along_line_2 = typename Kernel::Collinear_are_strictly_ordered_along_line_2;
  using Compare_xy_2 = typename Kernel::Compare_xy_2;
  using Equal_2 = typename Kernel::Equal_2;
  using Do_intersect_2 = typename Kernel::Do_intersect_2;
  using Construct_barycenter_2 = typename Kernel::Construct_barycenter_2;
  using Construct_bbox_2 = typename Kernel::Construct_bbox_2;
  using Compute_x_2 = typename Kernel::Compute_x_2;
  using Compute_y_2 = typename Kernel::Compute_y_2;

  explicit Compatible_hierarchy_traits_2(const Kernel& kernel = Kernel()) : kernel_(kernel) {}

  const Kernel& kernel() const { return kernel_; }
  Orientation_2 orientation_2_object() const { return kernel_.orientation_2_object(); }
  Collinear_are_strictly_ordered_along_line_2 collinear_are_strictly_ordered_along_line_2_object() const {
    return kernel_.collinear_are_strictly_ordered_along_line_2_object();
  }
  Compare_xy_2 compare_xy_2_object() const { return kernel_.compare_xy_2_object(); }
  Equal_2 equal_2_object() const { return kernel_.equal_2_object(); }
  Do_intersect_2 do_intersect_2_object() const { return kernel_.do_intersect_2_object(); }
  Construct_barycenter_2 construct_barycenter_2_object() const { return kernel_.construct_barycenter_2_object(); }
  Construct_bbox_2 construct_bbox_2_object() const { return kernel_.construct_bbox_2_object(); }
  Compute_x_2 compute_x_2_object() const { return kernel_.compute_x_2_object(); }
  Compute_y_2 compute_y_2_object() const { return kernel_.compute_y_2_object(); }

 private:
  Kernel kernel_;
};

}  // namespace polyblend

#endif
