/// \file
/// PNG pictures through Cairo.
#ifndef POLYBLEND_PICTURES_PNG_H
#define POLYBLEND_PICTURES_PNG_H

#include <polyblend/base/Point_2d.h>

#include <string>
#include <vector>

namespace polyblend {

/// A square PNG of `size` pixels: `bold` filled over the `faint` shapes,
/// fitted into `view` (the contents that decide the framing, so that the
/// frames of a morph share one). Throws File_error when it cannot be written.
void write_png(const std::string& path, const std::vector<Polygon_2d>& faint, const Polygon_2d& bold,
               const std::vector<Polygon_2d>& view, int size = 512);

}  // namespace polyblend

#endif
