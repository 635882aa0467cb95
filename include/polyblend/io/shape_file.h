/// \file
/// Reading a shape file in any of the formats polyblend reads, chosen by
/// its extension.
#ifndef POLYBLEND_IO_SHAPE_FILE_H
#define POLYBLEND_IO_SHAPE_FILE_H

#include <polyblend/base/Point_2d.h>

#include <string>

namespace polyblend {

/// Reads one outline from a .poly, .wkt or .svg file (read_poly,
/// read_wkt_polygon, read_svg_file with its default options). Throws
/// File_error naming the file, for an unknown extension too.
Polygon_2d read_shape_file(const std::string& path);

}  // namespace polyblend

#endif
