#include <polyblend/io/poly.h>
#include <polyblend/io/wkt.h>

namespace polyblend {

namespace {

// "(x0 y0, ..., x0 y0)": WKT closes the ring.
std::string ring_text(const Polygon_2d& ring) {
  std::string out = "(";
  for (std::size_t i = 0; i <= ring.size() && !ring.empty(); ++i) {
    const Point_2d& p = ring[i % ring.size()];
    out += (i ? ", " : "") + format_double(p.x) + " " + format_double(p.y);
  }
  return out + ")";
}

// "(outer, hole, ...)" of the part whose outer ring is ring `part`.
std::string polygon_text(const Shape_2d& shape, std::size_t part) {
  std::string out = "(" + ring_text(shape.rings[part]);
  for (std::size_t j = 0; j < shape.rings.size(); ++j)
    if (shape.part_of[j] == part) out += ", " + ring_text(shape.rings[j]);
  return out + ")";
}

}  // namespace

std::string to_wkt(const Polygon_2d& polygon) { return "POLYGON (" + ring_text(polygon) + ")"; }

std::string to_wkt(const Shape_2d& shape) {
  if (shape.rings.empty() || shape.part_of.size() != shape.rings.size())
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "to_wkt: a shape needs at least one ring and one part_of entry per ring");
  for (std::size_t j = 0; j < shape.rings.size(); ++j)
    if (shape.is_hole(j) && (shape.part_of[j] >= shape.rings.size() || shape.is_hole(shape.part_of[j])))
      throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                          "to_wkt: ring " + std::to_string(j) + " is a hole of ring " +
                              std::to_string(shape.part_of[j]) + ", which is not an outer ring");
  if (shape.part_count() == 1)
    for (std::size_t j = 0; j < shape.rings.size(); ++j)
      if (!shape.is_hole(j)) return "POLYGON " + polygon_text(shape, j);
  std::string out = "MULTIPOLYGON (";
  for (std::size_t j = 0; j < shape.rings.size(); ++j)
    if (!shape.is_hole(j)) out += (out.size() > 14 ? ", " : "") + polygon_text(shape, j);
  return out + ")";
}

}  // namespace polyblend
