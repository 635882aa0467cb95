/// \file
/// The default traits model of CompatibleHierarchyTraits_2.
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

  /// \name Types and function objects of the kernel
  /// Their requirements are those of `CompatibleHierarchyTraits_2`
  /// (doc/concepts.md); the predicates must be exact.
  ///@{
  using FT = typename Kernel::FT;                        ///< the number type of the coordinates
  using Point_2 = typename Kernel::Point_2;              ///< the point type of the shapes
  using Segment_2 = typename Kernel::Segment_2;          ///< an edge, for intersection tests
  using Orientation_2 = typename Kernel::Orientation_2;  ///< the removal and insertion tests, angle classes
  /// A collinear vertex, a point on an open edge.
  using Collinear_are_strictly_ordered_along_line_2 = typename Kernel::Collinear_are_strictly_ordered_along_line_2;
  using Compare_xy_2 = typename Kernel::Compare_xy_2;      ///< sorting points to find repeated vertices
  using Equal_2 = typename Kernel::Equal_2;                ///< point equality
  using Do_intersect_2 = typename Kernel::Do_intersect_2;  ///< an edge crossing a side of an insertion's triangle
  using Construct_barycenter_2 = typename Kernel::Construct_barycenter_2;  ///< refinement points on edges
  using Construct_bbox_2 = typename Kernel::Construct_bbox_2;  ///< a box enclosing the exact point, for the grid
  using Compute_x_2 = typename Kernel::Compute_x_2;            ///< the x coordinate as FT
  using Compute_y_2 = typename Kernel::Compute_y_2;            ///< the y coordinate as FT
  ///@}

  /// Keeps a copy of `kernel`, which every function object comes from.
  explicit Compatible_hierarchy_traits_2(const Kernel& kernel = Kernel()) : kernel_(kernel) {}

  /// The kernel, for CGAL functions that take a `PolygonTraits_2`.
  const Kernel& kernel() const { return kernel_; }

  /// \name Function object accessors
  /// The kernel's function objects, as CGAL kernels give them.
  ///@{
  Orientation_2 orientation_2_object() const { return kernel_.orientation_2_object(); }  ///< an Orientation_2
  /// A Collinear_are_strictly_ordered_along_line_2.
  Collinear_are_strictly_ordered_along_line_2 collinear_are_strictly_ordered_along_line_2_object() const {
    return kernel_.collinear_are_strictly_ordered_along_line_2_object();
  }
  Compare_xy_2 compare_xy_2_object() const { return kernel_.compare_xy_2_object(); }        ///< a Compare_xy_2
  Equal_2 equal_2_object() const { return kernel_.equal_2_object(); }                       ///< an Equal_2
  Do_intersect_2 do_intersect_2_object() const { return kernel_.do_intersect_2_object(); }  ///< a Do_intersect_2
  /// A Construct_barycenter_2.
  Construct_barycenter_2 construct_barycenter_2_object() const { return kernel_.construct_barycenter_2_object(); }
  Construct_bbox_2 construct_bbox_2_object() const {
    return kernel_.construct_bbox_2_object();
  }                                                                                ///< a Construct_bbox_2
  Compute_x_2 compute_x_2_object() const { return kernel_.compute_x_2_object(); }  ///< a Compute_x_2
  Compute_y_2 compute_y_2_object() const {
    return kernel_.compute_y_2_object();
  }  ///< a Compute_y_2
     ///@}

 private:
  Kernel kernel_;
};

}  // namespace polyblend

#endif
