/// \file
/// SVG pictures (kernel-free).
#ifndef POLYBLEND_PICTURES_SVG_H
#define POLYBLEND_PICTURES_SVG_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/base/Point_2d.h>
#include <polyblend/correspondence/Turning_function_2.h>

#include <sstream>
#include <string>
#include <vector>

namespace polyblend {

/// Maps world coordinates (y up) into a square panel of a picture (y down),
/// fitting given contents with a margin, centred, aspect kept.
struct Panel_transform {
  double x0 = 0;     ///< the picture x of world x = 0
  double y0 = 0;     ///< the picture y of world y = 0
  double scale = 1;  ///< picture units per world unit, the same along both axes
  /// The transform that fits `contents` into the square of side `size` at (left, top).
  static Panel_transform fit(const std::vector<Polygon_2d>& contents, double left, double top, double size,
                             double margin);
  /// The picture point of world point `p` (y flipped).
  Point_2d operator()(const Point_2d& p) const { return {x0 + p.x * scale, y0 - p.y * scale}; }
};

/// The SVG path data "M x y L x y ... Z" of a polygon in picture coordinates.
std::string svg_path_data(const Polygon_2d& polygon, const Panel_transform& transform);

/// A grid of square panels, each showing shapes fitted into it (y up).
class Svg_canvas {
 public:
  /// An empty picture of `columns` x `rows` panels, each `panel_size` units square.
  Svg_canvas(int columns, int rows, double panel_size = 220.0);

  /// Sets the world box that panel (column, row) shows; call before drawing in it.
  void fit(int column, int row, const std::vector<Polygon_2d>& contents);
  /// Draws a closed polygon in a panel with the given SVG presentation attributes.
  void polygon(int column, int row, const Polygon_2d& polygon, const std::string& attributes);
  /// Draws the rings of a shape with holes or parts as one path of
  /// fill-rule evenodd, so that holes stay open.
  void rings(int column, int row, const std::vector<Polygon_2d>& rings, const std::string& attributes);
  /// Draws an open polyline in a panel.
  void polyline(int column, int row, const Polygon_2d& points, const std::string& attributes);
  /// Writes a caption under a panel.
  void caption(int column, int row, const std::string& text);
  /// The SVG document.
  std::string str() const;
  /// Writes the document; throws File_error when it cannot.
  void save(const std::string& path) const;

 private:
  Panel_transform& frame(int column, int row) { return frames_[static_cast<std::size_t>(row) * columns_ + column]; }
  int columns_, rows_;
  double panel_;
  std::vector<Panel_transform> frames_;
  std::ostringstream body_;
};

/// An animated SVG of a morph: the frames as one path whose shape a SMIL
/// `<animate>` steps through (one value per frame, looping over `seconds`),
/// over the input shapes drawn faintly. Plays in a browser.
void write_animated_svg(const std::string& path, const std::vector<Polygon_2d>& frames,
                        const std::vector<Polygon_2d>& inputs, double seconds);

/// A film strip like the paper's Fig. 11-13: `frames` in panels of
/// `panel_size` units, row by row in `rows` rows, every panel framed to show
/// all of `view`, each frame over its caption (captions[k]; none where the
/// list ends).
void write_strip_svg(const std::string& path, const std::vector<Polygon_2d>& frames,
                     const std::vector<Polygon_2d>& view, const std::vector<std::string>& captions, int rows = 1,
                     double panel_size = 160.0);

/// The picture of a turning-function distance (Turning_function_2.h): the
/// shapes a and b, and their turning functions, a's shifted and rotated as
/// `distance` aligns it.
void write_turning_distance_svg(const std::string& path, const Polygon_2d& a, const Polygon_2d& b,
                                const Turning_distance_result& distance);

/// A colour for level `level` of `levels` (fine levels light, coarse dark), as "#rrggbb".
std::string level_colour(int level, int levels);

/// The picture of a hierarchy like the paper's Fig. 3 and 6: one row per
/// shape, the triangles coloured by level, then the polygons of a few levels.
/// `points[s]` holds the vertex_count() points of shape s.
void write_levels_svg(const std::string& path, const Hierarchy_topology& topology,
                      const std::vector<Polygon_2d>& points);

}  // namespace polyblend

#endif
