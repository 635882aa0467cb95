/// \file
/// The handover between the two worlds: the only public header that includes
/// both the exact construction (CGAL kernels) and the numeric blend.
///
/// A hierarchy built exactly becomes the floating-point copy that blends
/// (`make_numeric_hierarchy`), and a hierarchy file becomes a hierarchy of a
/// kernel (`hierarchy_of`) or is written from one (`to_document`). A program
/// that only blends hierarchy files needs none of this: io/hierarchy_json.h
/// reads them into the numeric world directly.
#ifndef POLYBLEND_HANDOVER_H
#define POLYBLEND_HANDOVER_H

#include <polyblend/base/Shape_2d.h>
#include <polyblend/blend/Numeric_hierarchy.h>
#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/io/hierarchy_json.h>

#include <CGAL/Fraction_traits.h>
#include <CGAL/Lazy_exact_nt.h>

#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace polyblend {

/// The shapes as points of a kernel (exact from doubles), for Compatible_hierarchy_2.
template <class Traits = Epick_hierarchy_traits>
std::vector<std::vector<typename Traits::Point_2>> kernel_points(const std::vector<Polygon_2d>& shapes) {
  std::vector<std::vector<typename Traits::Point_2>> out;
  for (const Polygon_2d& shape : shapes) {
    out.emplace_back();
    for (const Point_2d& p : shape) out.back().emplace_back(p.x, p.y);
  }
  return out;
}

/// The rings of every shape as points of a kernel, `[shape][ring][vertex]`,
/// for Compatible_hierarchy_2's constructor of shapes of several rings.
template <class Traits = Epick_hierarchy_traits>
std::vector<std::vector<std::vector<typename Traits::Point_2>>> kernel_rings(const std::vector<Shape_2d>& shapes) {
  std::vector<std::vector<std::vector<typename Traits::Point_2>>> out;
  for (const Shape_2d& shape : shapes) out.push_back(kernel_points<Traits>(shape.rings));
  return out;
}

/// The points of every shape as doubles (`CGAL::to_double`), indexed by vertex id.
template <class Traits>
std::vector<Polygon_2d> to_double_points(const Compatible_hierarchy_2<Traits>& hierarchy) {
  std::vector<Polygon_2d> out(hierarchy.shape_count());
  for (std::size_t s = 0; s < hierarchy.shape_count(); ++s)
    for (const auto& p : hierarchy.points(s)) out[s].push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return out;
}

/// The floating-point copy on which blending runs.
template <class Traits>
Numeric_hierarchy make_numeric_hierarchy(const Compatible_hierarchy_2<Traits>& hierarchy) {
  return Numeric_hierarchy(hierarchy.topology(), to_double_points(hierarchy));
}

namespace internal {

template <class NT>
const NT& exact_value(const NT& x) {
  return x;
}
template <class ET>
ET exact_value(const CGAL::Lazy_exact_nt<ET>& x) {
  return CGAL::exact(x);
}

template <class FT>
Exact_coordinate to_exact_coordinate(const FT& x) {
  const double d = CGAL::to_double(x);
  if constexpr (std::is_floating_point<FT>::value) {
    return {d, ""};
  } else {
    if (FT(d) == x) return {d, ""};
    using ET = std::decay_t<decltype(exact_value(x))>;
    typename CGAL::Fraction_traits<ET>::Numerator_type num;
    typename CGAL::Fraction_traits<ET>::Denominator_type den;
    typename CGAL::Fraction_traits<ET>::Decompose()(exact_value(x), num, den);
    std::ostringstream text;
    text << num << '/' << den;
    return {d, text.str()};
  }
}

// The coordinate in FT; `shape` and `vertex` say where it is for a refusal.
template <class FT>
FT from_exact_coordinate(const Exact_coordinate& c, std::size_t shape, std::size_t vertex) {
  if (c.rational.empty()) return FT(c.value);
  if constexpr (std::is_floating_point<FT>::value) {
    throw Invalid_input(shape, vertex,
                        "coordinate " + c.rational + " is not a double; read the file with the exact kernel (epeck)");
  } else {
    using ET = std::decay_t<decltype(exact_value(std::declval<FT>()))>;
    typename CGAL::Fraction_traits<ET>::Numerator_type num;
    typename CGAL::Fraction_traits<ET>::Denominator_type den;
    const std::size_t slash = c.rational.find('/');
    std::istringstream(c.rational.substr(0, slash)) >> num;
    std::istringstream(c.rational.substr(slash + 1)) >> den;
    return FT(typename CGAL::Fraction_traits<ET>::Compose()(num, den));
  }
}

}  // namespace internal

/// The document of a hierarchy, for writing.
template <class Traits>
Hierarchy_document to_document(const Compatible_hierarchy_2<Traits>& hierarchy) {
  Hierarchy_document doc{hierarchy.topology(), {}};
  for (std::size_t s = 0; s < hierarchy.shape_count(); ++s) {
    doc.points.emplace_back();
    doc.points.back().reserve(hierarchy.points(s).size());
    for (const auto& p : hierarchy.points(s))
      doc.points.back().push_back({internal::to_exact_coordinate(p.x()), internal::to_exact_coordinate(p.y())});
  }
  return doc;
}

/// The points of a document in a kernel's type. With an inexact-constructions
/// kernel a rational coordinate is refused (Invalid_input naming the shape
/// and the vertex).
template <class Traits>
std::vector<std::vector<typename Traits::Point_2>> points_of(const Hierarchy_document& document) {
  using FT = typename Traits::FT;
  std::vector<std::vector<typename Traits::Point_2>> out;
  for (std::size_t s = 0; s < document.points.size(); ++s) {
    out.emplace_back();
    for (std::size_t v = 0; v < document.points[s].size(); ++v) {
      const auto& xy = document.points[s][v];
      out.back().emplace_back(internal::from_exact_coordinate<FT>(xy[0], s, v),
                              internal::from_exact_coordinate<FT>(xy[1], s, v));
    }
  }
  return out;
}

/// A hierarchy from a document (not checked: call verify_hierarchy).
template <class Traits>
Compatible_hierarchy_2<Traits> hierarchy_of(const Hierarchy_document& document, const Traits& traits = Traits()) {
  return Compatible_hierarchy_2<Traits>(document.topology, points_of<Traits>(document), traits);
}

}  // namespace polyblend

#endif
