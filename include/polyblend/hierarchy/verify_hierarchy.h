/// \file
/// An exact, independent check of a compatible hierarchy.
#ifndef POLYBLEND_VERIFY_HIERARCHY_H
#define POLYBLEND_VERIFY_HIERARCHY_H

#include <polyblend/hierarchy/Compatible_hierarchy_2.h>

#include <CGAL/Kernel_traits.h>

#include <cstddef>
#include <string>
#include <vector>

namespace polyblend {

/// Optional settings of `verify_hierarchy`.
struct Verification_options {
  /// The independent second opinion (CGAL::Polygon_2::is_simple on the
  /// polygon of a level) costs O(V log V) per level and shape. Every level is
  /// checked while the summed polygon sizes stay within this budget; beyond
  /// it, evenly spaced levels (always level 0 and the root) are checked. The
  /// primary check, exact local tests on every event, is always complete.
  std::size_t second_opinion_budget = 20'000'000;
  /// Told the steps done of all: one per event replayed, then one per level
  /// polygon of the second opinion, every 256 steps and at the end;
  /// returning false cancels the verification (Cancelled).
  Progress progress;
};

/// The verdict: valid, or the first violation with where it happened.
struct Verification_result {
  /// The location of a violation that concerns no single shape, event, vertex or triangle.
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  bool valid = true;                     ///< every check passed
  std::string reason;                    ///< what is wrong (empty when valid)
  std::size_t shape = npos;              ///< the shape concerned, if one
  std::size_t event = npos;              ///< the event concerned, if one
  std::size_t vertex = npos;             ///< the vertex concerned, if one
  std::size_t triangle = npos;           ///< the triangle concerned, if one
  int level_count = 0;                   ///< the levels of the verified hierarchy
  int levels_checked_independently = 0;  ///< levels the second opinion saw

  /// `valid`, so that `if (verify_hierarchy(h))` reads as it means.
  explicit operator bool() const { return valid; }
  /// A one-line description ("valid", or where and why not).
  std::string message() const;
};

/// Checks exactly that every shape is simple at level 0, that every event
/// keeps every shape simple with its orientation, that the triangles, levels,
/// parents and root follow the rules of doc/hierarchy.md, and, as a second
/// opinion, that level polygons pass CGAL's is_simple with their orientation.
/// `points[s]` holds the vertex_count() points of shape s.
template <class Traits>
Verification_result verify_hierarchy(const Hierarchy_topology& topology,
                                     const std::vector<std::vector<typename Traits::Point_2>>& points,
                                     const Verification_options& options = {}, const Traits& traits = Traits());

/// The same with the traits deduced from the point type, as CGAL deduces a
/// kernel: Compatible_hierarchy_traits_2 of the point's kernel.
template <class Point>
Verification_result verify_hierarchy(const Hierarchy_topology& topology, const std::vector<std::vector<Point>>& points,
                                     const Verification_options& options = {}) {
  using Traits = Compatible_hierarchy_traits_2<typename CGAL::Kernel_traits<Point>::Kernel>;
  return verify_hierarchy<Traits>(topology, points, options);
}

/// Checks a hierarchy built (or read) by this library.
template <class Traits>
Verification_result verify_hierarchy(const Compatible_hierarchy_2<Traits>& hierarchy,
                                     const Verification_options& options = {}) {
  return verify_hierarchy<Traits>(hierarchy.topology(), hierarchy.all_points(), options, hierarchy.traits());
}

/// \cond
// Compiled once in the library for the default traits.
extern template Verification_result verify_hierarchy<Epick_hierarchy_traits>(
    const Hierarchy_topology&, const std::vector<std::vector<Epick_hierarchy_traits::Point_2>>&,
    const Verification_options&, const Epick_hierarchy_traits&);
extern template Verification_result verify_hierarchy<Epeck_hierarchy_traits>(
    const Hierarchy_topology&, const std::vector<std::vector<Epeck_hierarchy_traits::Point_2>>&,
    const Verification_options&, const Epeck_hierarchy_traits&);
/// \endcond

}  // namespace polyblend

#include <polyblend/internal/verify_hierarchy_impl.h>

#endif
