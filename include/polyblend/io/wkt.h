// polyblend: WKT output of polygons.
#ifndef POLYBLEND_IO_WKT_H
#define POLYBLEND_IO_WKT_H

#include <polyblend/Point_2d.h>

#include <string>

namespace polyblend {

/// "POLYGON ((x0 y0, x1 y1, ..., x0 y0))" with round-trip exact coordinates.
std::string to_wkt(const Polygon_2d& polygon);

}  // namespace polyblend

#endif
