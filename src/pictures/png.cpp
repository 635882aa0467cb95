#include <polyblend/base/Invalid_input.h>
#include <polyblend/io/text_file.h>
#include <polyblend/pictures/png.h>
#include <polyblend/pictures/svg.h>

#include <cairo.h>

#include <memory>

namespace polyblend {

namespace {

void trace(cairo_t* cr, const Polygon_2d& polygon, const Panel_transform& view) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point_2d q = view(polygon[i]);
    (i ? cairo_line_to : cairo_move_to)(cr, q.x, q.y);
  }
  cairo_close_path(cr);
}

}  // namespace

void write_png(const std::string& path, const std::vector<Polygon_2d>& faint, const Polygon_2d& bold,
               const std::vector<Polygon_2d>& view, int size) {
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size, size), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  const Panel_transform transform = Panel_transform::fit(view, 0, 0, size, size / 40.0);
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  cairo_set_line_join(cr.get(), CAIRO_LINE_JOIN_ROUND);
  const double dashes[] = {4.0, 3.0};
  cairo_set_dash(cr.get(), dashes, 2, 0);
  cairo_set_line_width(cr.get(), 1.0);
  cairo_set_source_rgb(cr.get(), 0.6, 0.65, 0.65);
  for (const Polygon_2d& shape : faint) {
    trace(cr.get(), shape, transform);
    cairo_stroke(cr.get());
  }
  cairo_set_dash(cr.get(), nullptr, 0, 0);
  trace(cr.get(), bold, transform);
  cairo_set_source_rgba(cr.get(), 0.23, 0.49, 0.85, 0.45);
  cairo_fill_preserve(cr.get());
  cairo_set_source_rgb(cr.get(), 0.07, 0.13, 0.2);
  cairo_set_line_width(cr.get(), 2.0);
  cairo_stroke(cr.get());
  // Encoded in memory, then written as every file is (whole or not at all).
  std::string png;
  const auto append = [](void* out, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(out)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  if (cairo_surface_write_to_png_stream(surface.get(), append, &png) != CAIRO_STATUS_SUCCESS)
    throw File_error(path + ": cannot encode the PNG picture");
  write_text_file(path, png);
}

}  // namespace polyblend
