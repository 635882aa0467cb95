/// \file
/// Hierarchy JSON, version 1 (doc/formats.md).
#ifndef POLYBLEND_IO_HIERARCHY_JSON_H
#define POLYBLEND_IO_HIERARCHY_JSON_H

#include <polyblend/hierarchy/Compatible_hierarchy_2.h>
#include <polyblend/base/Hierarchy_topology.h>

#include <CGAL/Fraction_traits.h>
#include <CGAL/Lazy_exact_nt.h>

#include <array>
#include <iosfwd>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace polyblend {

/// A coordinate as the file holds it: a double that is the exact value, or,
/// when the exact value is not a double, also the exact rational "p/q".
struct Exact_coordinate {
  double value = 0.0;    ///< the value, or the double nearest to `rational`
  std::string rational;  ///< empty when `value` is exact
};

/// The contents of a hierarchy file, independent of any kernel.
struct Hierarchy_document {
  Hierarchy_topology topology;  ///< the events and triangles, as stored (not derived)
  /// points[s][v] = {x, y} of vertex v in shape s.
  std::vector<std::vector<std::array<Exact_coordinate, 2>>> points;
  /// Whether some coordinate needs its rational form (an exact kernel's).
  bool has_rational_coordinates() const;
};

/// Writes the document as hierarchy JSON; the same document gives the same bytes.
void write_hierarchy_json(std::ostream& out, const Hierarchy_document& document);
/// Writes the document to the file `path`; throws File_error naming it when it cannot.
void write_hierarchy_json(const std::string& path, const Hierarchy_document& document);

/// Reads hierarchy JSON. Throws File_error naming `source` and the offending
/// field (e.g. "events[3].vertex") for malformed files. The rules of the
/// hierarchy are not checked here: that is `verify_hierarchy`'s job.
Hierarchy_document read_hierarchy_json(std::istream& in, const std::string& source);
/// Reads the hierarchy JSON file `path`, which the errors name.
Hierarchy_document read_hierarchy_json(const std::string& path);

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

template <class FT>
FT from_exact_coordinate(const Exact_coordinate& c) {
  if (c.rational.empty()) return FT(c.value);
  if constexpr (std::is_floating_point<FT>::value) {
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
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
    for (const auto& p : hierarchy.points(s))
      doc.points.back().push_back({internal::to_exact_coordinate(p.x()), internal::to_exact_coordinate(p.y())});
  }
  return doc;
}

/// The points of a document in a kernel's type. With an inexact-constructions
/// kernel a rational coordinate is refused (Invalid_input).
template <class Traits>
std::vector<std::vector<typename Traits::Point_2>> points_of(const Hierarchy_document& document) {
  using FT = typename Traits::FT;
  std::vector<std::vector<typename Traits::Point_2>> out;
  for (const auto& shape : document.points) {
    out.emplace_back();
    for (const auto& xy : shape)
      out.back().emplace_back(internal::from_exact_coordinate<FT>(xy[0]), internal::from_exact_coordinate<FT>(xy[1]));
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
