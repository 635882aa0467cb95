#include <polyblend/Compatible_hierarchy_2.h>
#include <polyblend/Turning_function_2.h>
#include <polyblend/resample.h>

#include <algorithm>

namespace polyblend {

double largest_turning_distance(const std::vector<Polygon_2d>& shapes, std::size_t resample_size) {
  std::vector<Polygon_2d> copies;
  for (const Polygon_2d& shape : shapes)
    copies.push_back(shape.size() > resample_size ? resample_by_arc_length(shape, resample_size) : shape);
  double largest = 0.0;
  for (std::size_t a = 0; a < copies.size(); ++a)
    for (std::size_t b = a + 1; b < copies.size(); ++b)
      largest = std::max(largest, turning_function_distance(copies[a], copies[b]));
  return largest;
}

}  // namespace polyblend
