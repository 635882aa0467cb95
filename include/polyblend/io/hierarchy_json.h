/// \file
/// Hierarchy JSON, version 1 (doc/formats.md).
#ifndef POLYBLEND_IO_HIERARCHY_JSON_H
#define POLYBLEND_IO_HIERARCHY_JSON_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/blend/Numeric_hierarchy.h>

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace polyblend {

/// A coordinate as the file holds it: a double that is the exact value, or,
/// when the exact value is not a double, also the exact rational "p/q".
struct Exact_coordinate {
  double value = 0.0;    ///< the value, or `rational` truncated toward zero to a double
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
/// A coordinate that is not finite, or a rational that is not "p/q", is
/// refused with Invalid_input naming its shape and vertex.
void write_hierarchy_json(std::ostream& out, const Hierarchy_document& document);
/// Writes the document to the file `path`; throws File_error naming it when it cannot.
void write_hierarchy_json(const std::string& path, const Hierarchy_document& document);

/// Reads hierarchy JSON. Throws File_error naming `source` and the offending
/// field (e.g. "events[3].vertex") for malformed files. The rules of the
/// hierarchy are not checked here: that is `verify_hierarchy`'s job.
Hierarchy_document read_hierarchy_json(std::istream& in, const std::string& source);
/// Reads the hierarchy JSON file `path`, which the errors name.
Hierarchy_document read_hierarchy_json(const std::string& path);

/// The floating-point copy of a document, to blend a hierarchy file without
/// the exact world: each coordinate is its `value`. Throws Invalid_input as
/// Numeric_hierarchy does. The document is not verified (that needs the
/// exact world: verify_hierarchy).
Numeric_hierarchy numeric_hierarchy_of(const Hierarchy_document& document);

}  // namespace polyblend

#endif
