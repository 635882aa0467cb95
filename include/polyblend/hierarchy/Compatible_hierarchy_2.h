/// \file
/// Compatible hierarchical representations of n polygons
/// (Johan & Nishita 2003, sections 4 and 5), built with exact predicates.
#ifndef POLYBLEND_COMPATIBLE_HIERARCHY_2_H
#define POLYBLEND_COMPATIBLE_HIERARCHY_2_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/base/Progress.h>
#include <polyblend/hierarchy/Compatible_hierarchy_traits_2.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace polyblend {

/// Which removable vertex the construction removes next (doc/hierarchy.md,
/// The order of removals). The exact removal and insertion tests are the
/// same for every order: an order changes only which valid hierarchy is built.
enum class Removal_order {
  /// Paper Eq. 1: the vertex whose angle vector (the angles below pi
  /// ascending, then those above descending) is smallest: the sharpest
  /// corners first.
  angle_vector,
  /// The vertex whose triangle is flattest and smallest, the worst over the
  /// shapes of area / base^2 + area / the shape's area: refinement vertices
  /// and near-collinear runs first, sharp corners last, so that the triangles
  /// have long bases. Better on similar shapes (glyphs in several fonts),
  /// worse on unlike ones (doc/quality.md).
  flat_first,
};

/// How the removals follow one another, and which share a level
/// (doc/hierarchy.md, Rounds). Either way the removals of a level are of
/// vertices not adjacent when removed, each passing the exact removal test.
enum class Removal_schedule {
  /// Paper 4: always the vertex first in the removal order, one a level
  /// with those of the same key that are not adjacent to it (paper Fig. 4b;
  /// in practice refinement vertices at pi).
  greedy,
  /// In rounds: a level removes, in the removal order, every vertex not
  /// adjacent to one removed at that level, a maximal independent set. The
  /// chains of parent triangles, along which the blend's orientation errors
  /// add up, are then three to eleven times shorter on the corpus, and blends
  /// are simpler, closer in area to the inputs and closer to linear
  /// (doc/hierarchy.md, Rounds); articulated motion loses some length.
  rounds,
};

/// Optional settings of the construction.
struct Compatible_hierarchy_options {
  /// The order of removals.
  Removal_order removal_order = Removal_order::angle_vector;
  /// How the removals follow one another.
  Removal_schedule schedule = Removal_schedule::rounds;
  /// The size restriction of paper 5.2: before a removal, split the removed
  /// vertex's incident edges that are longer than the per-shape threshold.
  bool size_restriction = true;
  /// d_max, the largest turning-function distance between two input shapes,
  /// used by the size restriction (N_T = N_alive (1 + d_max)); computed from
  /// the shapes when not given.
  std::optional<double> d_max;
  /// Shapes with more vertices than this are resampled by arc length to this
  /// many for computing d_max, which costs O(m n log(m n)) per pair; a
  /// resampled copy that folds back (its total turn is not 2 pi) is not used,
  /// and copies of twice and four times the size are tried. A shape still
  /// folding at four times the size is used whole if it is no larger, else
  /// refused with Invalid_input (give d_max instead).
  std::size_t d_max_resample_size = 4000;
  /// The most threads that computing d_max may use, the calling one
  /// included: its pairs of shapes are shared among them. 0, the default,
  /// means std::thread::hardware_concurrency(); 1 starts no thread. The
  /// result does not depend on it.
  std::size_t threads = 0;
  /// The most vertices the construction may create (size refinement and
  /// forced refinement together); 0 means 4 N + 1024 plus the size budget.
  /// Size refinement on its own adds at most N d_max vertices (the size
  /// budget), so that the hierarchy stays near the paper's predicted
  /// N_T = N (1 + d_max) triangles and a split-remove cycle cannot run on.
  std::size_t max_created_vertices = 0;
  /// Called at every step of the size restriction with the per-shape
  /// thresholds l_s in force (diagnostics).
  std::function<void(const std::vector<double>& thresholds)> size_thresholds_observer;
  /// Told the alive and the input vertex count every 1024 removals and at
  /// the end; returning false cancels the construction (Cancelled).
  Progress progress;
};

/// What the construction did, beyond the topology.
struct Construction_statistics {
  std::size_t removals = 0;                    ///< vertices removed, one triangle each
  std::size_t size_refinement_vertices = 0;    ///< vertices inserted by the size restriction (paper 5.2)
  std::size_t forced_refinements = 0;          ///< corners cut (paper Fig. 7)
  std::size_t forced_refinement_vertices = 0;  ///< vertices inserted to cut those corners
  std::size_t rejected_insertions = 0;         ///< refinement points that failed the exact insertion test
  bool size_budget_exhausted = false;          ///< size refinement stopped at its budget
  double d_max = 0.0;                          ///< the d_max the size restriction used
};

/// Compatible hierarchies of n >= 1 simple polygons with the same vertex
/// count and one-to-one vertex correspondence.
///
/// \tparam Traits a model of `CompatibleHierarchyTraits_2`.
///
/// Vertices are removed from all shapes at once, smallest angle vector first
/// (paper 5.1); a removal is allowed only when an exact test shows that every
/// shape stays simple with its orientation. When no vertex can be removed, a
/// corner is cut (forced refinement, paper Fig. 7). The construction stops at
/// the root triangle. Complexity: O(N log N) heap work plus the local exact
/// tests, each a grid query around one triangle.
template <class Traits = Compatible_hierarchy_traits_2<CGAL::Exact_predicates_inexact_constructions_kernel>>
class Compatible_hierarchy_2 {
 public:
  using Traits_type = Traits;                ///< the geometric traits
  using Point_2 = typename Traits::Point_2;  ///< the exact point type of the shapes
  using Polygon = std::vector<Point_2>;      ///< a shape: its vertices in order, not closed

  /// Builds the hierarchies of `shapes`. Throws Invalid_input for shapes that
  /// are not simple polygons of the same vertex count (each may be CW or
  /// CCW), and Construction_error when the construction exceeds its cap.
  /// Computing d_max for three or more shapes shares their pairs among up to
  /// `options.threads` threads (one per core by default).
  explicit Compatible_hierarchy_2(std::vector<Polygon> shapes, const Compatible_hierarchy_options& options = {},
                                  const Traits& traits = Traits());

  /// Builds the hierarchies of shapes of several rings (doc/hierarchy.md,
  /// Rings): `shapes[s][j]` is ring j of shape s, and `part_of[j]` names the
  /// outer ring that ring j is a hole of, or is Shape_2d::outer, as in
  /// Shape_2d. Every level of every shape is then a valid shape of these
  /// rings. Vertex ids run ring after ring. Throws Invalid_input unless every
  /// shape is valid (check_valid, on coordinates that must be doubles) with
  /// these rings and ring j has one vertex count in all shapes.
  Compatible_hierarchy_2(const std::vector<std::vector<Polygon>>& shapes, const std::vector<std::size_t>& part_of,
                         const Compatible_hierarchy_options& options = {}, const Traits& traits = Traits());

  /// Wraps a topology with its points (from a file, say) without checking
  /// them; `verify_hierarchy` checks them.
  Compatible_hierarchy_2(Hierarchy_topology topology, std::vector<Polygon> points, const Traits& traits = Traits())
      : traits_(traits), topology_(std::move(topology)), points_(std::move(points)) {}

  /// The traits the predicates come from.
  const Traits& traits() const { return traits_; }
  /// The number n of shapes, all sharing one topology.
  std::size_t shape_count() const { return points_.size(); }
  /// The events, triangles and levels, common to all shapes.
  const Hierarchy_topology& topology() const { return topology_; }
  /// All V points of shape s, indexed by vertex id.
  const Polygon& points(std::size_t s) const { return points_[s]; }
  /// `points(s)` of every shape s, in shape order.
  const std::vector<Polygon>& all_points() const { return points_; }
  /// Counts of the construction; all zero for a wrapped topology.
  const Construction_statistics& statistics() const { return statistics_; }
  /// The number of removal levels; level `level_count()` is the root triangle.
  int level_count() const { return topology_.level_count(); }

  /// The polygon of shape s at a level (0 = the input, level_count() = root);
  /// with several rings, their points ring after ring (see `rings`).
  Polygon polygon(std::size_t s, int level) const {
    Polygon out;
    for (Vertex_id v : topology_.polygon_at_level(level)) out.push_back(points_[s][v]);
    return out;
  }

  /// The rings of shape s at a level, in ring order.
  std::vector<Polygon> rings(std::size_t s, int level) const {
    std::vector<Polygon> out;
    for (const std::vector<Vertex_id>& ring : topology_.rings_at_level(level)) {
      out.emplace_back();
      for (Vertex_id v : ring) out.back().push_back(points_[s][v]);
    }
    return out;
  }

 private:
  void build(std::vector<Polygon> shapes, Hierarchy_rings rings, const Compatible_hierarchy_options& options);

  Traits traits_;
  Hierarchy_topology topology_;
  std::vector<Polygon> points_;
  Construction_statistics statistics_;
};

/// The largest turning-function distance between two of `shapes` (0 for one
/// shape), on copies resampled to `resample_size` vertices where larger
/// (Compatible_hierarchy_options::d_max_resample_size). Over every pair up
/// to exact_d_max_shapes shapes. Beyond, three pivot shapes are measured
/// against all, and the triangle inequality and a cheap objective bound rule
/// out most of the other pairs (doc/hierarchy.md); of those left, at most
/// max(120, the shape count) are measured, the most promising first. The
/// result is the largest distance of every pair (to a billionth) unless that
/// budget runs out, and then still at least half of it.
/// The pairs are computed on up to `threads` threads, the calling one
/// included (0: std::thread::hardware_concurrency()); the result does not
/// depend on how many.
double largest_turning_distance(const std::vector<Polygon_2d>& shapes, std::size_t resample_size,
                                std::size_t threads = 0);

/// What largest_turning_distance found, and what it measured to find it.
struct Largest_turning_distance_details {
  double d_max = 0.0;        ///< the value of largest_turning_distance
  std::size_t measured = 0;  ///< the pairs whose distance was computed
  bool exact = true;         ///< no pair left unmeasured can beat d_max by more than a billionth
};

/// largest_turning_distance, with what it measured.
Largest_turning_distance_details largest_turning_distance_details(const std::vector<Polygon_2d>& shapes,
                                                                  std::size_t resample_size, std::size_t threads = 0);

/// Throws Invalid_input unless every shape is a simple polygon with at least
/// 3 vertices, finite coordinates, no repeated vertex and nonzero area, and
/// all shapes have the same vertex count.
template <class Traits>
void validate_shapes(const std::vector<std::vector<typename Traits::Point_2>>& shapes, const Traits& traits);

/// Throws Invalid_input unless `shapes` can be the input of
/// Compatible_hierarchy_2's constructor for shapes of several rings, and
/// returns their rings.
template <class Traits>
Hierarchy_rings validate_ring_shapes(const std::vector<std::vector<std::vector<typename Traits::Point_2>>>& shapes,
                                     const std::vector<std::size_t>& part_of, const Traits& traits);

/// The default traits: exact predicates, rounded refinement points; compiled into the library.
using Epick_hierarchy_traits = Compatible_hierarchy_traits_2<CGAL::Exact_predicates_inexact_constructions_kernel>;
/// Exact predicates and exact refinement points (rational coordinates in hierarchy JSON); compiled into the library.
using Epeck_hierarchy_traits = Compatible_hierarchy_traits_2<CGAL::Exact_predicates_exact_constructions_kernel>;

/// \cond
// Compiled once in the library for the default traits.
extern template class Compatible_hierarchy_2<Epick_hierarchy_traits>;
extern template class Compatible_hierarchy_2<Epeck_hierarchy_traits>;
extern template void validate_shapes<Epick_hierarchy_traits>(
    const std::vector<std::vector<Epick_hierarchy_traits::Point_2>>&, const Epick_hierarchy_traits&);
extern template void validate_shapes<Epeck_hierarchy_traits>(
    const std::vector<std::vector<Epeck_hierarchy_traits::Point_2>>&, const Epeck_hierarchy_traits&);
/// \endcond

}  // namespace polyblend

#include <polyblend/internal/Compatible_hierarchy_2_impl.h>

#endif
