#include <polyblend/Blender.h>
#include <polyblend/Invalid_input.h>
#include <polyblend/internal/blend_triangle.h>

#include <cmath>
#include <sstream>
#include <string>

namespace polyblend {

namespace {

constexpr std::size_t npos = Invalid_input::npos;

std::string number_text(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string triangle_prefix(std::size_t triangle) {
  return triangle == npos ? std::string() : "triangle " + std::to_string(triangle) + ": ";
}

// Checks one row of shape weights (of `triangle`, or the uniform row when
// npos) and returns its sum.
double checked_weight_sum(const double* w, std::size_t n, std::size_t triangle) {
  double sum = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    if (!std::isfinite(w[s]))
      throw Invalid_input(s, npos, triangle_prefix(triangle) + "weight " + number_text(w[s]) + " is not finite");
    if (w[s] < 0)
      throw Invalid_input(s, npos, triangle_prefix(triangle) + "weight " + number_text(w[s]) + " is negative");
    sum += w[s];
  }
  if (!(sum > 0) || !std::isfinite(sum))
    throw Invalid_input(npos, npos,
                        triangle_prefix(triangle) + "the weights must have a positive finite sum, not " + number_text(sum));
  return sum;
}

double checked_weight_sum(const std::vector<double>& weights, std::size_t n) {
  if (weights.size() != n)
    throw Invalid_input(npos, npos,
                        "expected " + std::to_string(n) + " weights (one per shape), got " + std::to_string(weights.size()));
  return checked_weight_sum(weights.data(), n, npos);
}

// The placed vertices of one triangle.
struct Placement {
  Point_2d start, end, apex;
};

// The local triangle scaled by `alpha`, turned to `direction` and moved so
// that its base midpoint is `mid`.
Placement place(const internal::Local_triangle& t, const Point_2d& mid, double alpha, double direction) {
  const double c = alpha * std::cos(direction), s = alpha * std::sin(direction);
  const double half = 0.5 * t.base;
  return {{mid.x - half * c, mid.y - half * s},
          {mid.x + half * c, mid.y + half * s},
          {mid.x + t.apex.x * c - t.apex.y * s, mid.y + t.apex.x * s + t.apex.y * c}};
}

// Coordinates are far from overflow (doc/blending.md, limits), so the plain
// formula is used rather than the slower std::hypot.
double edge_length(const Point_2d& a, const Point_2d& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

void add(Point_2d& sum, const Point_2d& p) {
  sum.x += p.x;
  sum.y += p.y;
}

}  // namespace

Triangle_weights Triangle_weights::uniform(const Numeric_hierarchy& h, const std::vector<double>& weights,
                                           double scaling) {
  checked_weight_sum(weights, h.shape_count());
  Triangle_weights out;
  out.shape.reserve(h.triangle_count() * weights.size());
  for (std::size_t t = 0; t < h.triangle_count(); ++t) out.shape.insert(out.shape.end(), weights.begin(), weights.end());
  out.scaling.assign(h.triangle_count(), scaling);
  return out;
}

Blender::Blender(const Numeric_hierarchy& hierarchy)
    : hierarchy_(&hierarchy),
      shape_weights_(hierarchy.triangle_count() * hierarchy.shape_count()),
      scaling_weights_(hierarchy.triangle_count()),
      direction_(hierarchy.triangle_count()),
      position_(hierarchy.topology().vertex_count()),
      sum_(hierarchy.topology().vertex_count()),
      output_(hierarchy.input_vertex_count()) {
  plan_averaging();
}

void Blender::plan_averaging() {
  const Numeric_hierarchy& h = *hierarchy_;
  const int top = h.level_count();
  average_first_.assign(static_cast<std::size_t>(top) + 1, 0);
  std::vector<unsigned> uses(h.topology().vertex_count(), 0);
  for (int level = top - 1; level >= 1; --level) {
    const std::size_t first = average_vertex_.size();
    average_first_[level] = first;
    for (std::size_t k = h.level_first_slot_[level]; k < h.level_first_slot_[level - 1]; ++k)
      for (Vertex_id v : {h.base_start_[k], h.base_end_[k]})
        if (uses[v]++ == 0) average_vertex_.push_back(v);
    for (std::size_t i = first; i < average_vertex_.size(); ++i) {
      average_scale_.push_back(1.0 / (1.0 + uses[average_vertex_[i]]));
      uses[average_vertex_[i]] = 0;
    }
  }
  average_first_[0] = average_vertex_.size();
  if (top >= 1) average_first_[top] = 0;
}

Blender::Frame_weights Blender::load(const std::vector<double>& weights, bool scaling) {
  const std::size_t n = hierarchy_->shape_count();
  const double sum = checked_weight_sum(weights, n);
  for (std::size_t s = 0; s < n; ++s) shape_weights_[s] = weights[s] / sum;
  scaling_weights_[0] = scaling ? 1.0 : 0.0;
  return {shape_weights_.data(), 0, scaling_weights_.data(), 0};
}

Blender::Frame_weights Blender::load(const Triangle_weights& weights) {
  const Numeric_hierarchy& h = *hierarchy_;
  const std::size_t n = h.shape_count(), count = h.triangle_count();
  if (weights.shape.size() != count * n)
    throw Invalid_input(npos, npos,
                        "expected " + std::to_string(count) + " x " + std::to_string(n) +
                            " shape weights (triangles x shapes), got " + std::to_string(weights.shape.size()));
  if (weights.scaling.size() != count)
    throw Invalid_input(npos, npos,
                        "expected " + std::to_string(count) + " scaling weights (one per triangle), got " +
                            std::to_string(weights.scaling.size()));
  for (std::size_t t = 0; t < count; ++t) {
    const double* row = weights.shape.data() + t * n;
    const double sum = checked_weight_sum(row, n, t);
    const std::size_t k = h.slot(t);
    for (std::size_t s = 0; s < n; ++s) shape_weights_[k * n + s] = row[s] / sum;
    const double ws = weights.scaling[t];
    if (!(ws >= 0 && ws <= 1))
      throw Invalid_input(npos, npos, triangle_prefix(t) + "scaling weight " + number_text(ws) + " is not in [0, 1]");
    scaling_weights_[k] = ws;
  }
  return {shape_weights_.data(), n, scaling_weights_.data(), 1};
}

internal::Blended_triangle Blender::blend_slot(const Frame_weights& f, std::size_t k) const {
  const Numeric_hierarchy& h = *hierarchy_;
  const std::size_t n = h.shape_count(), cell = k * n;
  return internal::blend_triangle(n, f.shape + k * f.shape_stride,
                                  {h.at_apex_.data() + cell, h.at_start_.data() + cell, h.at_end_.data() + cell,
                                   h.angle_.data() + cell, h.apex_left_.data() + cell});
}

void Blender::place_root(const Frame_weights& f, Blend_trace* trace) {
  const Numeric_hierarchy& h = *hierarchy_;
  const std::size_t n = h.shape_count();
  const double* w = f.shape;
  const internal::Blended_triangle b = blend_slot(f, 0);
  Point_2d mid;
  for (std::size_t s = 0; s < n; ++s) {
    mid.x += w[s] * h.root_midpoint_[s].x;
    mid.y += w[s] * h.root_midpoint_[s].y;
  }
  direction_[0] = internal::wrap_angle(b.angle);
  const Placement p = place(b.shape, mid, 1.0, direction_[0]);
  position_[h.base_start_[0]] = p.start;
  position_[h.base_end_[0]] = p.end;
  position_[h.detail_[0]] = p.apex;
  if (trace)
    trace->triangles.push_back({h.order_[0], h.level_count(), {{p.start, p.end}}, {{p.start, p.end}}, p.apex,
                                b.shape.base, 1.0});
}

template <bool traced>
void Blender::place_triangle(const Frame_weights& f, std::size_t k, Blend_trace* trace) {
  const Numeric_hierarchy& h = *hierarchy_;
  const internal::Blended_triangle b = blend_slot(f, k);
  const Vertex_id u = h.base_start_[k], w = h.base_end_[k];
  const Point_2d e0 = position_[u], e1 = position_[w];
  const Point_2d mid{0.5 * (e0.x + e1.x), 0.5 * (e0.y + e1.y)};
  const double ws = f.scaling[k * f.scaling_stride];
  double alpha = 1.0;
  if (ws != 0 && b.shape.base > 0) alpha = (1 - ws) + ws * edge_length(e0, e1) / b.shape.base;
  // The parent's placed base direction: the direction it was given when it
  // was placed, before the averaging moved its base vertices. Wrapping keeps
  // the angle small, and so its sine and cosine accurate, down long chains.
  const double direction = internal::wrap_angle(direction_[h.parent_slot_[k]] + b.angle);
  direction_[k] = direction;
  const Placement p = place(b.shape, mid, alpha, direction);
  add(sum_[u], p.start);
  add(sum_[w], p.end);
  position_[h.detail_[k]] = p.apex;
  if constexpr (traced)
    trace->triangles.push_back({h.order_[k], h.topology().triangles()[h.order_[k]].level, {{e0, e1}},
                                {{p.start, p.end}}, p.apex, b.shape.base, alpha});
}

// All triangles of a level read the positions the level starts with: the
// base vertices gather their placements in sum_ and move only at the end.
// Detail vertices of a level are never its base vertices (removals of one
// level are not adjacent), so they can be written at once.
template <bool traced>
void Blender::place_level(const Frame_weights& f, int level, Blend_trace* trace) {
  const Numeric_hierarchy& h = *hierarchy_;
  const std::size_t a0 = average_first_[level], a1 = average_first_[level - 1];
  for (std::size_t i = a0; i < a1; ++i) sum_[average_vertex_[i]] = position_[average_vertex_[i]];
  for (std::size_t k = h.level_first_slot_[level]; k < h.level_first_slot_[level - 1]; ++k)
    place_triangle<traced>(f, k, trace);
  for (std::size_t i = a0; i < a1; ++i) {
    const Vertex_id v = average_vertex_[i];
    position_[v] = {sum_[v].x * average_scale_[i], sum_[v].y * average_scale_[i]};
  }
}

template <bool traced>
void Blender::reconstruct(const Frame_weights& f, int stop_level, Blend_trace* trace) {
  if constexpr (traced) trace->triangles.clear();
  place_root(f, trace);
  for (int level = hierarchy_->level_count() - 1; level > stop_level; --level) place_level<traced>(f, level, trace);
}

const Polygon_2d& Blender::output() {
  for (std::size_t i = 0; i < output_.size(); ++i) output_[i] = position_[i];
  return output_;
}

const Polygon_2d& Blender::blend(const std::vector<double>& weights, bool scaling) {
  reconstruct<false>(load(weights, scaling), 0, nullptr);
  return output();
}

const Polygon_2d& Blender::blend(const Triangle_weights& weights) {
  reconstruct<false>(load(weights), 0, nullptr);
  return output();
}

const Polygon_2d& Blender::blend(const Triangle_weights& weights, Blend_trace& trace) {
  trace.triangles.reserve(hierarchy_->triangle_count());
  reconstruct<true>(load(weights), 0, &trace);
  return output();
}

Level_polygon Blender::blend_level(const Triangle_weights& weights, int level) {
  const int top = hierarchy_->level_count();
  if (level < 0 || level > top)
    throw Invalid_input(npos, npos, "level " + std::to_string(level) + " is not in [0, " + std::to_string(top) + "]");
  reconstruct<false>(load(weights), level, nullptr);
  Level_polygon out;
  out.level = level;
  out.ids = hierarchy_->topology().polygon_at_level(level);
  out.points.reserve(out.ids.size());
  for (Vertex_id v : out.ids) out.points.push_back(position_[v]);
  return out;
}

Polygon_2d blend(const Numeric_hierarchy& h, const std::vector<double>& weights, bool scaling) {
  Blender blender(h);
  return blender.blend(weights, scaling);
}

Polygon_2d linear_blend(const Numeric_hierarchy& h, const std::vector<double>& weights) {
  Polygon_2d out;
  linear_blend(h, weights, out);
  return out;
}

void linear_blend(const Numeric_hierarchy& h, const std::vector<double>& weights, Polygon_2d& out) {
  const std::size_t n = h.shape_count(), count = h.input_vertex_count();
  const double sum = checked_weight_sum(weights, n);
  out.resize(count);
  Point_2d* __restrict o = out.data();
  // One streaming pass per shape over contiguous points; the first one writes.
  for (std::size_t s = 0; s < n; ++s) {
    const double a = weights[s] / sum;
    const Point_2d* __restrict p = h.points(s).data();
    if (s == 0)
      for (std::size_t i = 0; i < count; ++i) o[i] = {a * p[i].x, a * p[i].y};
    else
      for (std::size_t i = 0; i < count; ++i) {
        o[i].x += a * p[i].x;
        o[i].y += a * p[i].y;
      }
  }
}

}  // namespace polyblend
