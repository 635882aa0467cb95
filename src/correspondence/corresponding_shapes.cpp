// Corresponding shapes of holes and parts: rings matched across the shapes
// by nesting and position, each group of matched rings made into
// corresponding outlines (doc/correspondence.md, Shapes with holes and parts).
#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/correspondence/resample.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace polyblend {

namespace {

constexpr std::size_t npos = Invalid_input::npos;

double perimeter(const Polygon_2d& ring) {
  double sum = 0.0;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    sum += std::hypot(ring[i].x - ring[j].x, ring[i].y - ring[j].y);
  return sum;
}

// Where a shape is, to compare positions across shapes: the centre of the
// bounding box of all its rings, and its diagonal as the unit of length.
struct Shape_frame {
  Point_2d centre;
  double unit = 1.0;

  explicit Shape_frame(const Shape_2d& shape) {
    Polygon_2d all;
    for (const Polygon_2d& ring : shape.rings) all.insert(all.end(), ring.begin(), ring.end());
    double lo_x = all.front().x, hi_x = lo_x, lo_y = all.front().y, hi_y = lo_y;
    for (const Point_2d& p : all)
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    centre = {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)};
    const double diagonal = bounding_box_diagonal(all);
    if (diagonal > 0 && std::isfinite(diagonal)) unit = diagonal;
  }

  // The vertex centroid of a ring, in this frame.
  Point_2d place(const Polygon_2d& ring) const {
    Point_2d c{0.0, 0.0};
    for (const Point_2d& p : ring) c = {c.x + p.x, c.y + p.y};
    const double count = static_cast<double>(ring.size());
    return {(c.x / count - centre.x) / unit, (c.y / count - centre.y) / unit};
  }
};

// The rings of `shape` that are parts (part = npos) or holes of `part`.
std::vector<std::size_t> rings_in(const Shape_2d& shape, std::size_t part) {
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < shape.rings.size(); ++j)
    if ((part == npos && !shape.is_hole(j)) || (part != npos && shape.part_of[j] == part)) out.push_back(j);
  return out;
}

// The rings `theirs` of another shape matched to the first shape's `ours`,
// in its order: the assignment that minimises the summed squared distances
// of their places, tried over every permutation up to 8 rings, else taken
// greedily, the closest pair first.
std::vector<std::size_t> match(const std::vector<Point_2d>& ours, const std::vector<Point_2d>& theirs,
                               const std::vector<std::size_t>& their_rings) {
  const std::size_t count = ours.size();
  const auto cost = [&](std::size_t a, std::size_t b) {
    return (ours[a].x - theirs[b].x) * (ours[a].x - theirs[b].x) +
           (ours[a].y - theirs[b].y) * (ours[a].y - theirs[b].y);
  };
  std::vector<std::size_t> best(count);
  if (count <= 8) {
    std::vector<std::size_t> order(count);
    std::iota(order.begin(), order.end(), std::size_t(0));
    double lowest = std::numeric_limits<double>::infinity();
    do {
      double sum = 0.0;
      for (std::size_t a = 0; a < count; ++a) sum += cost(a, order[a]);
      if (sum < lowest) lowest = sum, best = order;
    } while (std::next_permutation(order.begin(), order.end()));
  } else {
    std::vector<bool> ours_taken(count, false), theirs_taken(count, false);
    for (std::size_t step = 0; step < count; ++step) {
      std::size_t a_best = 0, b_best = 0;
      double lowest = std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < count; ++a)
        for (std::size_t b = 0; b < count; ++b)
          if (!ours_taken[a] && !theirs_taken[b] && cost(a, b) < lowest) lowest = cost(a, b), a_best = a, b_best = b;
      ours_taken[a_best] = theirs_taken[b_best] = true;
      best[a_best] = b_best;
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t b : best) out.push_back(their_rings[b]);
  return out;
}

// For every shape, its ring that corresponds to ring j of the first shape,
// at [s][j]; refuses shapes whose parts or holes do not pair up.
std::vector<std::vector<std::size_t>> matched_rings(const std::vector<Shape_2d>& shapes) {
  const Shape_2d& first = shapes.front();
  const Shape_frame first_frame(first);
  std::vector<std::vector<std::size_t>> out(shapes.size(), std::vector<std::size_t>(first.rings.size()));
  std::iota(out[0].begin(), out[0].end(), std::size_t(0));
  for (std::size_t s = 1; s < shapes.size(); ++s) {
    const Shape_2d& shape = shapes[s];
    const Shape_frame frame(shape);
    // `kind` is "part" or "hole", `where` says where the holes are.
    const auto pair_up = [&](std::size_t our_part, std::size_t their_part, const std::string& kind,
                             const std::string& where) {
      const std::vector<std::size_t> ours = rings_in(first, our_part), theirs = rings_in(shape, their_part);
      const auto counted = [&](std::size_t count) {
        return std::to_string(count) + " " + kind + (count == 1 ? "" : "s");
      };
      if (ours.size() != theirs.size())
        throw Invalid_input(s, npos,
                            "has " + counted(theirs.size()) + where + " where the first shape has " +
                                std::to_string(ours.size()) + "; corresponding shapes have the same rings");
      std::vector<Point_2d> our_places, their_places;
      for (std::size_t j : ours) our_places.push_back(first_frame.place(first.rings[j]));
      for (std::size_t j : theirs) their_places.push_back(frame.place(shape.rings[j]));
      const std::vector<std::size_t> matched = match(our_places, their_places, theirs);
      for (std::size_t k = 0; k < ours.size(); ++k) out[s][ours[k]] = matched[k];
    };
    pair_up(npos, npos, "part", "");
    for (std::size_t j : rings_in(first, npos))
      pair_up(j, out[s][j], "hole", " in the part that matches ring " + std::to_string(j) + " of the first shape");
  }
  return out;
}

// The vertices of each ring out of `n`: in proportion to the ring's mean
// share of its shape's perimeter, at least 3, by the largest remainders.
std::vector<std::size_t> ring_counts(const std::vector<Shape_2d>& shapes,
                                     const std::vector<std::vector<std::size_t>>& rings, std::size_t n) {
  const std::size_t count = shapes.front().rings.size();
  if (n < 3 * count)
    throw Invalid_input(
        npos, npos, std::to_string(n) + " vertices are too few for " + std::to_string(count) + " rings of at least 3");
  std::vector<double> share(count, 0.0);
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    double total = 0.0;
    for (const Polygon_2d& ring : shapes[s].rings) total += perimeter(ring);
    for (std::size_t j = 0; j < count; ++j)
      share[j] += perimeter(shapes[s].rings[rings[s][j]]) / total / static_cast<double>(shapes.size());
  }
  // 3 each, then the rest in proportion.
  const double rest = static_cast<double>(n - 3 * count);
  std::vector<std::size_t> counts(count, 3);
  std::vector<std::pair<double, std::size_t>> remainders;
  std::size_t given = 3 * count;
  for (std::size_t j = 0; j < count; ++j) {
    const double exact = rest * share[j];
    const auto whole = static_cast<std::size_t>(std::floor(exact));
    counts[j] += whole;
    given += whole;
    remainders.push_back({whole - exact, j});  // most negative first: the largest remainder
  }
  std::sort(remainders.begin(), remainders.end());
  for (std::size_t k = 0; given < n; ++k, ++given) ++counts[remainders[k % count].second];
  return counts;
}

}  // namespace

std::vector<Shape_2d> corresponding_shapes(const std::vector<Shape_2d>& shapes, std::size_t n,
                                           const Correspondence_options& options) {
  if (shapes.empty()) return {};
  if (!options.anchors.empty())
    throw Invalid_input(npos, npos, "anchors name vertices of outlines of one ring, not of shapes with holes or parts");
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const Shape_report report = check_valid(shapes[s]);
    if (!report) throw Invalid_input(s, npos, "is not a valid shape: " + report.reason);
  }
  const std::vector<std::vector<std::size_t>> rings = matched_rings(shapes);
  const std::vector<std::size_t> counts = ring_counts(shapes, rings, n);
  const Shape_2d& first = shapes.front();
  std::vector<Shape_2d> out(shapes.size(), Shape_2d{{}, first.part_of});
  for (std::size_t j = 0; j < first.rings.size(); ++j) {
    std::vector<Polygon_2d> group;
    for (std::size_t s = 0; s < shapes.size(); ++s) group.push_back(shapes[s].rings[rings[s][j]]);
    std::vector<Polygon_2d> made = corresponding_outlines(group, counts[j], options);
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      Polygon_2d& ring = made[s];
      // Counterclockwise out of corresponding_outlines; holes turn the other way, from the same vertex 0.
      if (first.is_hole(j)) std::reverse(ring.begin() + 1, ring.end());
      out[s].rings.push_back(std::move(ring));
    }
  }
  for (std::size_t s = 0; s < out.size(); ++s) {
    const Shape_report report = check_valid(out[s]);
    if (!report)
      throw Invalid_input(s, npos,
                          "its resampled rings are not a valid shape (" + report.reason + "); give more vertices");
  }
  return out;
}

}  // namespace polyblend
