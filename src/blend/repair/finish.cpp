#include "blend/repair/finish.h"

#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Blender.h>
#include "base/Simplicity_sweep.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace polyblend::internal::repair {

namespace {

// Of the return to the unrepaired polygon, which moves every vertex: the
// factor to 2^-10, a thousandth of each vertex's way, is enough.
constexpr int return_bisection_steps = 10;
// The last resort's search: a grid of 1/64 steps, then bisection to 2^-22.
constexpr int pull_grid = 64;
constexpr int pull_bisection_steps = 16;

std::vector<std::size_t> all_indices(std::size_t n) {
  std::vector<std::size_t> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = k;
  return out;
}

// The indices within `reach` < n / 2 steps of a seed on a ring of n, in order.
std::vector<std::size_t> ring_neighbourhood(const std::vector<std::size_t>& seeds, std::size_t reach, std::size_t n) {
  std::vector<char> in(n, 0);
  for (std::size_t seed : seeds)
    for (std::size_t d = 0; d <= reach; ++d) in[(seed + d) % n] = in[(seed + n - d) % n] = 1;
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < n; ++k)
    if (in[k]) out.push_back(k);
  return out;
}

Point_2d centroid(const std::vector<Point_2d>& points) {
  Point_2d sum{0, 0};
  for (const Point_2d& p : points) sum.x += p.x, sum.y += p.y;
  const double n = static_cast<double>(points.size());
  return {sum.x / n, sum.y / n};
}

// The points `from` moved by the similarity (rotation, uniform scale,
// translation, and a reflection if that fits better) that takes them
// closest to `to` in the least-squares sense.
std::vector<Point_2d> fit_similarity(const std::vector<Point_2d>& from, const std::vector<Point_2d>& to) {
  const Point_2d cf = centroid(from), ct = centroid(to);
  double dot = 0, cross = 0, dot_mirrored = 0, cross_mirrored = 0, norm = 0;
  for (std::size_t k = 0; k < from.size(); ++k) {
    const double fx = from[k].x - cf.x, fy = from[k].y - cf.y, tx = to[k].x - ct.x, ty = to[k].y - ct.y;
    dot += fx * tx + fy * ty, cross += fx * ty - fy * tx, norm += fx * fx + fy * fy;
    dot_mirrored += fx * tx - fy * ty, cross_mirrored += fx * ty + fy * tx;
  }
  if (!(norm > 0)) return to;  // the shape's points coincide: nothing to fit
  const bool mirror = dot_mirrored * dot_mirrored + cross_mirrored * cross_mirrored > dot * dot + cross * cross;
  const double a = (mirror ? dot_mirrored : dot) / norm, b = (mirror ? cross_mirrored : cross) / norm;
  std::vector<Point_2d> out(from.size());
  for (std::size_t k = 0; k < from.size(); ++k) {
    const double fx = from[k].x - cf.x, fy = (from[k].y - cf.y) * (mirror ? -1 : 1);
    out[k] = {ct.x + a * fx - b * fy, ct.y + b * fx + a * fy};
  }
  return out;
}

// Puts the points of `part` in `points` at the shape's, fitted to them.
void fit_part(const std::vector<Point_2d>& shape, const std::vector<std::size_t>& part, std::vector<Point_2d>& points) {
  std::vector<Point_2d> from, to;
  for (std::size_t k : part) from.push_back(shape[k]), to.push_back(points[k]);
  const std::vector<Point_2d> fitted = fit_similarity(from, to);
  for (std::size_t i = 0; i < part.size(); ++i) points[part[i]] = fitted[i];
}

// The largest f in [0, 1] found at which the polygon with `part` at
// (1 - f) start + f target is simple; it is at f = 0. Simplicity need not
// hold on all of [0, f] when it holds at f: the largest simple f on a grid
// from 1 down, then bisection above it.
double largest_simple_factor(const std::vector<Point_2d>& start, const std::vector<Point_2d>& target,
                             const std::vector<std::size_t>& part, Simplicity_sweep& sweep) {
  std::vector<Point_2d> mix = start;
  const auto simple_at = [&](double f) {
    for (std::size_t k : part) mix[k] = between(start[k], target[k], f);
    return sweep.is_simple(mix.data(), mix.size());
  };
  double simple = 0, broken = 1;
  for (int k = 1; k < pull_grid; ++k) {
    const double f = 1 - static_cast<double>(k) / pull_grid;
    if (simple_at(f)) {
      simple = f;
      break;
    }
    broken = f;
  }
  for (int step = 0; step < pull_bisection_steps; ++step) {
    const double f = 0.5 * (simple + broken);
    (simple_at(f) ? simple : broken) = f;
  }
  return simple;
}

// The ring's positions of the vertices in `crossing`, or, when none is in
// the ring, of the first pair of meeting edges.
std::vector<std::size_t> crossing_seeds(const std::vector<Vertex_id>& ring, const std::vector<Vertex_id>& crossing,
                                        std::pair<std::size_t, std::size_t> first_meeting) {
  std::vector<char> crosses(*std::max_element(ring.begin(), ring.end()) + 1, 0);
  for (Vertex_id v : crossing)
    if (v < crosses.size()) crosses[v] = 1;
  std::vector<std::size_t> seeds;
  for (std::size_t k = 0; k < ring.size(); ++k)
    if (crosses[ring[k]]) seeds.push_back(k);
  const auto [i, j] = first_meeting;
  const std::size_t n = ring.size();
  if (seeds.empty()) seeds = {i, (i + 1) % n, j, (j + 1) % n};  // broken otherwise than by a forced drop
  return seeds;
}

template <class Plain>
double squared_distance_sum(const std::vector<Point_2d>& points, const Plain& plain) {
  double sum = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point_2d p = plain(i);
    sum += (points[i].x - p.x) * (points[i].x - p.x) + (points[i].y - p.y) * (points[i].y - p.y);
  }
  return sum;
}

// Every vertex of the ring moves from the simple polygon `start` to its
// unrepaired position `plain(i)`, and the ones around the edges that meet
// are pulled back toward `start`. The edges are indexed afresh at the
// unrepaired positions, without shadows: no inserted vertex is left to
// guard. Returns the ring's positions and how many vertices were pulled back.
template <class Plain>
std::pair<std::vector<Point_2d>, std::size_t> return_from(Indexed_ring& ring, Pull_back& pull,
                                                          const std::vector<Vertex_id>& ids,
                                                          const std::vector<Point_2d>& start, const Plain& plain) {
  pull.clear();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Point_2d p = plain(i);
    if (p.x != start[i].x || p.y != start[i].y) pull.add(ids[i], start[i], p);
    ring.set(ids[i], p);
  }
  ring.index_afresh(ids);
  const std::size_t pulled = pull.pull(return_bisection_steps).size();
  std::vector<Point_2d> out(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) out[i] = ring.at(ids[i]);
  return {out, pulled};
}

}  // namespace

bool pull_toward_shape(Indexed_ring& ring, const Polygon_2d& shape_points, const std::vector<Vertex_id>& crossing,
                       Repair_report& report) {
  const std::vector<Vertex_id> ids = ring.vertices();
  const std::size_t n = ids.size();
  std::vector<Point_2d> current(n), shape(n);
  for (std::size_t k = 0; k < n; ++k) current[k] = ring.at(ids[k]), shape[k] = shape_points[ids[k]];
  if (!std::all_of(current.begin(), current.end(),
                   [](const Point_2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }))
    return false;
  Simplicity_sweep sweep;
  const auto first_meeting = sweep.smallest_meeting_pair(current.data(), n);
  if (first_meeting.first == Simplicity_sweep::npos) return true;
  const std::vector<std::size_t> seeds = crossing_seeds(ids, crossing, first_meeting);
  for (std::size_t reach = 1;; reach *= 2) {
    const bool whole = 2 * reach + 1 >= n;
    const std::vector<std::size_t> part = whole ? all_indices(n) : ring_neighbourhood(seeds, reach, n);
    std::vector<Point_2d> start = current;
    fit_part(shape, part, start);
    if (whole && !sweep.is_simple(start.data(), n))
      for (std::size_t k : part) start[k] = shape[k];  // rounding broke the fitted copy
    if (!sweep.is_simple(start.data(), n)) {
      if (whole) return false;
      continue;
    }
    const double f = largest_simple_factor(start, current, part, sweep);
    for (std::size_t k : part) ring.set(ids[k], between(start[k], current[k], f));
    report.pull_toward_heaviest_shape = 1 - f;
    report.vertices_pulled_toward_heaviest_shape = part.size();
    return true;  // the factor's polygon was swept simple
  }
}

std::size_t return_to_unrepaired(Indexed_ring& ring, Pull_back& pull, const double* unrepaired,
                                 const Point_2d* linear) {
  const std::vector<Vertex_id> ids = ring.vertices();
  const auto plain = [&](std::size_t i) { return Point_2d{unrepaired[2 * ids[i]], unrepaired[2 * ids[i] + 1]}; };
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (!std::isfinite(plain(i).x) || !std::isfinite(plain(i).y)) return ids.size();
  std::vector<Point_2d> start(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) start[i] = ring.at(ids[i]);
  const auto [from_repaired, left_repaired] = return_from(ring, pull, ids, start, plain);
  const Rigid_motion m = rigid_fit(
      ids.size(), [&](std::size_t i) { return linear[ids[i]]; }, plain);
  for (std::size_t i = 0; i < ids.size(); ++i) start[i] = m(linear[ids[i]]);
  Simplicity_sweep sweep;
  if (sweep.is_simple(start.data(), start.size())) {
    const auto [from_linear, left_linear] = return_from(ring, pull, ids, start, plain);
    if (squared_distance_sum(from_linear, plain) < squared_distance_sum(from_repaired, plain)) return left_linear;
  }
  for (std::size_t i = 0; i < ids.size(); ++i) ring.set(ids[i], from_repaired[i]);
  return left_repaired;
}

}  // namespace polyblend::internal::repair
