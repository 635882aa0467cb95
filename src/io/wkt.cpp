#include <polyblend/io/poly.h>
#include <polyblend/io/wkt.h>

namespace polyblend {

std::string to_wkt(const Polygon_2d& polygon) {
  std::string out = "POLYGON ((";
  for (std::size_t i = 0; i <= polygon.size() && !polygon.empty(); ++i) {
    const Point_2d& p = polygon[i % polygon.size()];  // WKT closes the ring
    out += (i ? ", " : "") + format_double(p.x) + " " + format_double(p.y);
  }
  return out + "))";
}

}  // namespace polyblend
