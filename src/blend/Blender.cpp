#include <polyblend/base/Invalid_input.h>
#include <polyblend/base/numbers.h>
#include <polyblend/base/shape_measures.h>
#include <polyblend/blend/Blender.h>
#include "blend/Blender_engine.h"
#include "blend/blend_triangle.h"
#include "blend/weight_rules.h"

#include "Lanes.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <type_traits>

namespace polyblend {

namespace {

using internal::Lanes;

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
// npos) by the rule of every blend (weight_rules.h), and returns its sum.
double checked_weight_sum(const double* w, std::size_t count, std::size_t expected, std::size_t triangle) {
  if (const auto violation = internal::check_weights(w, count, expected))
    throw Invalid_input(violation->item, npos, triangle_prefix(triangle) + violation->reason);
  double sum = 0.0;
  for (std::size_t s = 0; s < count; ++s) sum += w[s];
  return sum;
}

double checked_weight_sum(const std::vector<double>& weights, std::size_t n) {
  return checked_weight_sum(weights.data(), weights.size(), n, npos);
}

// The share of one shape in a row of weights: weight / sum, or 0 below 2^-500.
// So small a share moves the blend by far less than the rounding of doubles,
// but its products with the lengths of the blend's range (limits.h) would
// fall below the normal doubles, where the blend's divisions by group base
// lengths overflow into points that are not finite.
double blend_share(double weight, double sum) {
  const double share = weight / sum;
  return share < 0x1p-500 ? 0.0 : share;
}

// The polynomial with the coefficients `c` (lowest degree first) at z, given
// z, z^2, z^4 and z^8, by Estrin's scheme: neighbouring terms pair up with z,
// the pairs with z^2, and so on, so that the dependency chain is short.
template <class V>
inline V polynomial(const double (&c)[9], const V (&powers)[4]) {
  const V z = powers[0], z2 = powers[1], z4 = powers[2], z8 = powers[3];
  const V low = (c[0] + z * c[1]) + z2 * (c[2] + z * c[3]);
  const V high = (c[4] + z * c[5]) + z2 * (c[6] + z * c[7]);
  return (low + z4 * high) + z8 * c[8];
}

// cos and sin of two angles in (-pi, pi], to about 4e-16: the libm pair
// costs as much as the rest of a triangle. The angle is reduced by the
// nearest multiple q of pi (pi in two parts, q times a part exact for
// |q| <= 1) to |r| <= pi/2; an odd q turns the vector by pi. There
// sin(r) / r and cos(r) are polynomials of degree 8 in r^2, Chebyshev fits
// on [0, (pi/2)^2] whose coefficients, rounded to double, are within 6e-17 of
// sine and cosine. V: Lanes or Wide_lanes.
template <class V>
inline internal::Offset<V> unit_vectors(V a) {
  static constexpr double sine[] = {1.0,
                                    -0.16666666666666666,
                                    0.008333333333333186,
                                    -0.00019841269841208676,
                                    2.7557319211229606e-06,
                                    -2.5052106890569507e-08,
                                    1.6058940878485947e-10,
                                    -7.643026557955253e-13,
                                    2.72157494212134e-15};
  static constexpr double cosine[] = {1.0,
                                      -0.4999999999999997,
                                      0.04166666666666388,
                                      -0.001388888888877299,
                                      2.4801587277414923e-05,
                                      -2.755731639102573e-07,
                                      2.0876561839932e-09,
                                      -1.1462901901726255e-11,
                                      4.6089770026665827e-14};
  constexpr double one_over_pi = 0.3183098861837907;
  constexpr double pi_high = pi, pi_low = 1.2246467991473532e-16;
  // Truncating a / pi + sign(a) / 2 rounds in any rounding mode.
  const V q = truncated(a * one_over_pi + signed_half(a));
  const V r = (a - q * pi_high) - q * pi_low, z = r * r, z2 = z * z, z4 = z2 * z2;
  const V powers[] = {z, z2, z4, z4 * z4};
  const auto odd = q != 0.0;
  return {negate_where(odd, polynomial(cosine, powers)), negate_where(odd, r * polynomial(sine, powers))};
}

// Turns the blended triangles of slots [from, end) of a block (base
// lengths, apex coordinates) to their directions, V::width slots at a time:
// the base's half and the apex as placed vectors. Returns where it stopped,
// short of `end` by less than V::width.
template <class V>
std::size_t turn_slots(std::size_t from, std::size_t end, const double* direction, const double* base,
                       const double* apex_x, const double* apex_y, Point_2d* half_base, Point_2d* apex) {
  std::size_t i = from;
  for (; i + V::width <= end; i += V::width) {
    const internal::Offset<V> d = unit_vectors(V::load(direction + i));
    const V half = 0.5 * V::load(base + i), x = V::load(apex_x + i), y = V::load(apex_y + i);
    store_points(half * d.x, half * d.y, half_base + i);
    store_points(x * d.x - y * d.y, x * d.y + y * d.x, apex + i);
  }
  return i;
}

#if POLYBLEND_WIDE_LANES
// turn_slots four at a time, compiled for AVX2: the Wide_lanes code that
// it inlines then runs in 256-bit registers.
__attribute__((target("avx2"), flatten)) std::size_t turn_wide(std::size_t end, const double* direction,
                                                               const double* base, const double* apex_x,
                                                               const double* apex_y, Point_2d* half_base,
                                                               Point_2d* apex) {
  return turn_slots<internal::Wide_lanes>(0, end, direction, base, apex_x, apex_y, half_base, apex);
}

std::atomic<bool> wide_lanes_allowed{true};
#endif

double square(double x) { return x * x; }

// The length of the edge from a to b. Coordinates are far from overflow
// (doc/blending.md, limits), so the plain formula is used rather than the
// slower std::hypot.
double edge_length(Lanes a, Lanes b) {
  const Lanes d = b - a, squares = d * d;
  return std::sqrt(squares.low() + squares.high());
}

// Calls `run(n)` with the shape count as a compile-time constant for the
// usual small counts, so that the loops over the shapes unroll.
template <class Run>
void with_shape_count(std::size_t n, Run&& run) {
  switch (n) {
    case 2:
      return run(std::integral_constant<std::size_t, 2>());
    case 3:
      return run(std::integral_constant<std::size_t, 3>());
    case 4:
      return run(std::integral_constant<std::size_t, 4>());
    case 5:
      return run(std::integral_constant<std::size_t, 5>());
    default:
      return run(n);
  }
}

}  // namespace

void validate_weights(const std::vector<double>& weights, std::size_t shape_count) {
  checked_weight_sum(weights, shape_count);
}

Triangle_weights Triangle_weights::uniform(const Numeric_hierarchy& h, const std::vector<double>& weights,
                                           double scaling) {
  checked_weight_sum(weights, h.shape_count());
  Triangle_weights out;
  out.shape.reserve(h.triangle_count() * weights.size());
  for (std::size_t t = 0; t < h.triangle_count(); ++t)
    out.shape.insert(out.shape.end(), weights.begin(), weights.end());
  out.scaling.assign(h.triangle_count(), scaling);
  return out;
}

namespace internal {

#if POLYBLEND_WIDE_LANES
bool wide_lanes() { return wide_lanes_allowed && __builtin_cpu_supports("avx2"); }
void allow_wide_lanes(bool allowed) { wide_lanes_allowed = allowed; }
#else
bool wide_lanes() { return false; }
void allow_wide_lanes(bool) {}
#endif

namespace {

// The options, refusing what the blend of shapes with several rings does
// not do yet: the repair and the relaxation work on one polygon.
const Blender_options& supported(const Numeric_hierarchy& h, const Blender_options& options) {
  const std::size_t rings = h.topology().rings().count();
  if (rings > 1 && (options.repair || options.relaxation_steps > 0))
    throw Invalid_input(npos, npos,
                        "the shapes have " + std::to_string(rings) +
                            " rings, and the repair and the relaxation of shapes with several rings are not "
                            "supported yet");
  return options;
}

}  // namespace

Blender_engine::Blender_engine(const Numeric_hierarchy& hierarchy, const Blender_options& options)
    : hierarchy_(hierarchy),
      layout_(layout_of(hierarchy_)),
      options_(supported(hierarchy, options)),
      repair_(options.repair ? std::make_unique<Level_repair>(hierarchy_) : nullptr),
      relaxation_(options.relaxation_steps > 0 ? std::make_unique<Relaxation>(layout_) : nullptr),
      shape_weights_((hierarchy.triangle_count() + 1) / 2 * 2 * hierarchy.shape_count()),
      scaling_weights_(hierarchy.triangle_count()),
      direction_((hierarchy.triangle_count() + 1) / 2 * 2 + 1),
      base_(block),
      apex_x_(block),
      apex_y_(block),
      half_base_(block),
      apex_(block),
      state_(4 * hierarchy.topology().vertex_count()),
      output_(hierarchy.input_vertex_count()) {
  wide_lanes_ = wide_lanes();
  plan_steps();
  plan_placement_order();
  if (options.repair) unplaced_.reserve(state_.size()), unrepaired_.reserve(state_.size());
  if (options.relaxation_steps < 0)
    throw Invalid_input(npos, npos, "relaxation steps " + std::to_string(options.relaxation_steps) + " is negative");
  if (relaxation_) local_.resize(hierarchy.triangle_count());
  if (options.placement != Placement::paper || options.repair) {
    const Numeric_hierarchy& h = hierarchy;
    vertex_slot_.assign(h.topology().vertex_count(), 0);
    for (std::size_t k = 0; k < h.triangle_count(); ++k)
      vertex_slot_[layout_.detail[k]] = static_cast<std::uint32_t>(k);
    shape_share_.resize(h.shape_count());
    fit_angle_.resize(h.shape_count());
    linear_.resize(h.topology().vertex_count());
  }
}

// Levels are contiguous runs of slots, so the averaging of each level can be
// decided per use: a base vertex used m times in its level collects its
// placements in its partial sum, and its position, which the other triangles
// of the level still read, changes only at its last use.
void Blender_engine::plan_steps() {
  const Numeric_hierarchy& h = hierarchy_;
  const std::size_t count = h.triangle_count(), vertices = h.topology().vertex_count();
  const auto at = [](std::size_t point) { return static_cast<std::uint32_t>(2 * point); };
  const std::uint32_t x_axis = static_cast<std::uint32_t>(direction_.size() - 1);
  // A padding slot pairs an odd last slot: it is blended and turned, never placed.
  steps_.assign(direction_.size() - 1, {0, 0, 0, x_axis, {}});
  for (std::size_t k = 0; k < count; ++k)
    steps_[k] = {at(layout_.base_start[k]),
                 at(layout_.base_end[k]),
                 at(layout_.detail[k]),
                 k == 0 ? x_axis : static_cast<std::uint32_t>(layout_.parent_slot[k]),
                 {}};
  std::vector<unsigned> uses(vertices, 0), seen(vertices, 0);
  for (int level = h.level_count() - 1; level >= 1; --level) {
    const std::size_t first = layout_.level_first_slot[level], last = layout_.level_first_slot[level - 1];
    for (std::size_t k = first; k < last; ++k) ++uses[layout_.base_start[k]], ++uses[layout_.base_end[k]];
    for (std::size_t k = first; k < last; ++k)
      for (int j = 0; j < 2; ++j) {
        const Vertex_id v = j == 0 ? layout_.base_start[k] : layout_.base_end[k];
        const bool is_first = seen[v]++ == 0, is_last = seen[v] == uses[v];
        const std::uint32_t scale = is_last ? uses[v] : 0;
        steps_[k].base[j] = {at(is_first ? v : vertices + v), at(is_last ? v : vertices + v), 4 * scale};
        while (scales_.size() <= 4 * scale) {
          const double s = scales_.empty() ? 1.0 : 1.0 / (1.0 + scales_.size() / 4);
          scales_.insert(scales_.end(), {s, s, 0.5 * s, 0.5 * s});
        }
      }
    for (std::size_t k = first; k < last; ++k)
      for (Vertex_id v : {layout_.base_start[k], layout_.base_end[k]}) uses[v] = seen[v] = 0;
  }
}

// Placing a triangle waits for the positions it reads, which are often the
// ones the previous triangle wrote. Within a block the placements are
// therefore sorted by their depth in the block's dependency graph (ties in
// slot order): a placement that reads a point comes after the one that
// wrote it, one that writes a point after those that read or wrote it
// before, so every point sees the same reads and writes as in slot order
// and the results do not change, but independent placements follow each
// other and their waits overlap.
void Blender_engine::plan_placement_order() {
  static_assert(block % 2 == 0 && block <= 256, "blocks hold whole pairs, their slots fit a byte");
  const std::size_t count = hierarchy_.triangle_count();
  place_order_.resize(count);
  // Per point of state_: the depth of its last writer and of its deepest
  // reader in the current block, -1 for none.
  std::vector<int> written(state_.size(), -1), read(state_.size(), -1);
  std::vector<int> depth(block);
  std::vector<std::uint32_t> touched;
  for (std::size_t first = 0; first < count; first += block) {
    const std::size_t size = std::min(block, count - first);
    for (std::size_t i = 0; i < size; ++i) {
      const Step& step = steps_[first + i];
      // A root writes its three vertices (and is placed apart, place_roots).
      const bool root = first + i < layout_.root_count;
      const std::uint32_t reads[] = {step.start, step.end, step.base[0].from, step.base[1].from};
      const std::uint32_t writes[] = {root ? step.start : step.base[0].to, root ? step.end : step.base[1].to,
                                      step.detail};
      int d = 0;
      if (!root)
        for (std::uint32_t point : reads) d = std::max(d, written[point] + 1);
      for (std::uint32_t point : writes) d = std::max({d, written[point], read[point]});
      depth[i] = d;
      if (!root)
        for (std::uint32_t point : reads) read[point] = std::max(read[point], d);
      for (std::uint32_t point : writes) written[point] = d;
      touched.insert(touched.end(), std::begin(reads), std::end(reads));
      touched.insert(touched.end(), std::begin(writes), std::end(writes));
    }
    std::uint8_t* const order = place_order_.data() + first;
    for (std::size_t i = 0; i < size; ++i) order[i] = static_cast<std::uint8_t>(i);
    std::stable_sort(order, order + size, [&](std::uint8_t a, std::uint8_t b) { return depth[a] < depth[b]; });
    for (std::uint32_t point : touched) written[point] = read[point] = -1;
    touched.clear();
  }
}

Blender_engine::Frame_weights Blender_engine::load(const std::vector<double>& weights, bool scaling) {
  const std::size_t n = hierarchy_.shape_count();
  const double sum = checked_weight_sum(weights, n);
  for (std::size_t s = 0; s < n; ++s) shape_weights_[2 * s] = shape_weights_[2 * s + 1] = blend_share(weights[s], sum);
  scaling_weights_[0] = 1.0;
  return {shape_weights_.data(), 0, internal::heaviest_shape(n, shape_weights_.data(), 2),
          scaling ? scaling_weights_.data() : nullptr, 0};
}

Blender_engine::Frame_weights Blender_engine::load(const Triangle_weights& weights) {
  const Numeric_hierarchy& h = hierarchy_;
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
    const double sum = checked_weight_sum(row, n, n, t);
    const std::size_t k = h.slot(t);
    for (std::size_t s = 0; s < n; ++s) shape_weights_[(k / 2 * n + s) * 2 + k % 2] = blend_share(row[s], sum);
    const double ws = weights.scaling[t];
    if (!(ws >= 0 && ws <= 1))
      throw Invalid_input(npos, npos, triangle_prefix(t) + "scaling weight " + number_text(ws) + " is not in [0, 1]");
    scaling_weights_[k] = ws;
  }
  return {shape_weights_.data(), n, npos, scaling_weights_.data(), 1};
}

// Blends the slot pairs of [first, first + size) into the block buffers and
// places their directions: the parent's placed base direction (the direction
// it was given when it was placed, before the averaging moved its base
// vertices) plus the blended relative angle, wrapped to keep the angle small,
// and so its sine and cosine accurate, down long chains.
template <class Count>
void Blender_engine::blend_block(const Frame_weights& f, Count n, std::size_t first, std::size_t size) {
  if (options_.triangle_blend == Triangle_blend::paper)
    blend_pairs<Triangle_blend::paper>(f, n, first, size);
  else
    blend_pairs<Triangle_blend::frame>(f, n, first, size);
}

template <Triangle_blend kind, class Count>
void Blender_engine::blend_pairs(const Frame_weights& f, Count n, std::size_t first, std::size_t size) {
  const internal::Slot_pair* pairs = layout_.pairs.data();
  for (std::size_t i = 0; i < size; i += 2) {
    const std::size_t k = first + i, p = k / 2;
    const internal::Slot_pair* data = pairs + p * n;
    const double* w = f.shape + 2 * p * f.pair_stride;
    const Lanes ref_angle = f.heaviest != npos ? Lanes::load(data[f.heaviest].angle)
                                               : Lanes(data[internal::heaviest_shape(n, w, 2)].angle[0],
                                                       data[internal::heaviest_shape(n, w + 1, 2)].angle[1]);
    const auto blend = [&](auto wrap) {
      constexpr bool wrapped = decltype(wrap)::value;
      if constexpr (kind == Triangle_blend::paper) {
        const auto sample = [&](std::size_t s) {
          const internal::Slot_pair& d = data[s];
          return internal::Shape_sample<Lanes, internal::Lane_mask>{
              Lanes::load(w + 2 * s), internal::Lane_mask::load(d.left),
              Lanes::load(d.at_apex), Lanes::load(d.at_start),
              Lanes::load(d.at_end),  Lanes::load(d.angle)};
        };
        return internal::blend_samples<wrapped>(n, sample, ref_angle);
      } else {
        const auto sample = [&](std::size_t s) {
          const internal::Slot_pair& d = data[s];
          return internal::Frame_sample<Lanes>{Lanes::load(w + 2 * s), Lanes::load(d.base), Lanes::load(d.apex_x),
                                               Lanes::load(d.apex_y), Lanes::load(d.angle)};
        };
        return internal::blend_frame_samples<wrapped>(n, sample, ref_angle);
      }
    };
    const internal::Blended<Lanes> b = layout_.close_angles[p] ? blend(std::false_type()) : blend(std::true_type());
    b.shape.base.store(&base_[i]);
    b.shape.apex.x.store(&apex_x_[i]);
    b.shape.apex.y.store(&apex_y_[i]);
    direction_[k] = internal::wrap_angle(direction_[steps_[k].parent] + b.angle.low());
    direction_[k + 1] = internal::wrap_angle(direction_[steps_[k + 1].parent] + b.angle.high());
  }
}

// With relaxation steps: the block's blended triangles, for the relaxation
// (the placement scales them by alpha).
void Blender_engine::keep_local_triangles(std::size_t first, std::size_t size) {
  if (relaxation_)
    for (std::size_t i = 0; i < size; ++i) local_[first + i] = {base_[i], apex_x_[i], apex_y_[i]};
}

// Turns the blended triangles of the block to their directions, a padding
// slot after an odd last one included: four slots at a time where the
// processor has AVX2, the rest two at a time. Both give the same bits.
void Blender_engine::turn_block(std::size_t first, std::size_t size) {
  // Local copies: the stores could otherwise alias the members.
  const double* const direction = direction_.data() + first;
  const double *const base = base_.data(), *const apex_x = apex_x_.data(), *const apex_y = apex_y_.data();
  Point_2d *const half_base = half_base_.data(), *const apex = apex_.data();
  const std::size_t end = (size + 1) / 2 * 2;
  std::size_t done = 0;
#if POLYBLEND_WIDE_LANES
  if (wide_lanes_) done = turn_wide(end, direction, base, apex_x, apex_y, half_base, apex);
#endif
  turn_slots<Lanes>(done, end, direction, base, apex_x, apex_y, half_base, apex);
}

// The roots among the slots [first, first + size) of a block, at scale 1;
// returns how many there are. The first part's root, slot 0, goes to the
// weighted mean of the shapes' root base midpoints; every other ring's root
// goes to its blended offset in the frame of its parent root as placed
// (doc/blending.md, Rings), so that a rigid motion of the inputs moves all
// rings alike.
std::size_t Blender_engine::place_roots(const Frame_weights& f, std::size_t first, std::size_t size,
                                        Blend_trace* trace) {
  const Numeric_hierarchy& h = hierarchy_;
  const std::size_t n = h.shape_count(), end = std::min(first + size, layout_.root_count);
  for (std::size_t k = first; k < end; ++k) {
    const double* w = f.shape + (k / 2 * f.pair_stride) * 2 + k % 2;
    Lanes mid = 0.0;
    if (k == 0) {
      for (std::size_t s = 0; s < n; ++s) mid += w[2 * s] * Lanes::load(layout_.root_midpoint[s]);
    } else {
      Point_2d offset{0.0, 0.0};
      for (std::size_t s = 0; s < n; ++s) {
        const Point_2d& o = layout_.root_offset[k * n + s];
        offset = {offset.x + w[2 * s] * o.x, offset.y + w[2 * s] * o.y};
      }
      const Step& parent = steps_[layout_.parent_slot[k]];
      const Lanes from = Lanes::load(&state_[parent.start]), to = Lanes::load(&state_[parent.end]);
      const Lanes along = (to - from) * (1.0 / edge_length(from, to));
      const Point_2d e = along.point();
      mid = 0.5 * (from + to) + Lanes(offset.x * e.x - offset.y * e.y, offset.x * e.y + offset.y * e.x);
    }
    const Lanes half = Lanes::load(half_base_[k - first]);
    const Step& step = steps_[k];
    const Lanes start = mid - half, finish = mid + half, apex = mid + Lanes::load(apex_[k - first]);
    start.store(&state_[step.start]);
    finish.store(&state_[step.end]);
    apex.store(&state_[step.detail]);
    if (trace)
      trace->triangles.push_back({layout_.order[k],
                                  h.level_count(),
                                  {{start.point(), finish.point()}},
                                  {{start.point(), finish.point()}},
                                  apex.point(),
                                  base_[k - first],
                                  1.0});
  }
  return end > first ? end - first : 0;
}

// The slots [first + lo, first + hi) of a block, in placement order
// (plan_placement_order) or in slot order (traced or repaired frames). Every triangle reads
// the positions its level starts with (plan_steps); detail vertices of a
// level are never its base vertices (removals of one level are not
// adjacent), so they are written at once.
template <bool traced, bool scaled, bool in_slot_order>
void Blender_engine::place_block(const Frame_weights& f, std::size_t first, std::size_t lo, std::size_t hi,
                                 Blend_trace* trace) {
  // Local copies: the stores could otherwise alias the members.
  double* const state = state_.data();
  const double* const scales = scales_.data();
  const Step* const steps = steps_.data() + first;
  const std::uint8_t* const order = place_order_.data() + first;
  const Point_2d* const half_base = half_base_.data();
  const Point_2d* const apex_vector = apex_.data();
  const double* const base = base_.data();
  // The order lists the whole block: a level at which the reconstruction
  // stops can end within it.
  const std::size_t from = in_slot_order ? lo : 0;
  const std::size_t to = in_slot_order ? hi : std::min(block, hierarchy_.triangle_count() - first);
  for (std::size_t j = from; j < to; ++j) {
    const std::size_t i = in_slot_order ? j : order[j];
    if (i < lo || i >= hi) continue;
    const Step& step = steps[i];
    const Lanes e0 = Lanes::load(state + step.start), e1 = Lanes::load(state + step.end);
    const Lanes ends = e0 + e1, mid = 0.5 * ends;
    double alpha = 1.0;
    Lanes half = Lanes::load(half_base[i]), apex = Lanes::load(apex_vector[i]);
    if constexpr (scaled) {
      const double ws = f.scaling[(first + i) * f.scaling_stride];
      // ws / b does not wait for the positions, the edge length does.
      if (ws != 0 && base[i] > 0) alpha = (1 - ws) + ws / base[i] * edge_length(e0, e1);
      half = alpha * half;
      apex = alpha * apex;
      if (!local_.empty()) {
        Local_triangle& l = local_[first + i];
        l = {alpha * l.base, alpha * l.apex_x, alpha * l.apex_y};
      }
    }
    // (sum + mid -+ half) scale as (sum -+ half) scale + ends scale / 2:
    // positions depend on the previous triangles' through fewer operations.
    const auto update = [&](const Base_update& u, Lanes moved_sum) {
      const double* scale = scales + u.scale;
      (Lanes::load(scale) * moved_sum + Lanes::load(scale + 2) * ends).store(state + u.to);
    };
    update(step.base[0], Lanes::load(state + step.base[0].from) - half);
    update(step.base[1], Lanes::load(state + step.base[1].from) + half);
    (mid + apex).store(state + step.detail);
    if constexpr (traced) {
      const Numeric_hierarchy& h = hierarchy_;
      const std::size_t t = layout_.order[first + i];
      trace->triangles.push_back({t,
                                  h.topology().triangles()[t].level,
                                  {{e0.point(), e1.point()}},
                                  {{(mid - half).point(), (mid + half).point()}},
                                  (mid + apex).point(),
                                  base[i],
                                  alpha});
    }
  }
}

template <bool traced, bool in_slot_order>
void Blender_engine::place_slots(const Frame_weights& f, std::size_t first, std::size_t lo, std::size_t hi,
                                 Blend_trace* trace) {
  if (f.scaling)
    place_block<traced, true, in_slot_order>(f, first, lo, hi, trace);
  else
    place_block<traced, false, in_slot_order>(f, first, lo, hi, trace);
}

// Slots [0, end) in blocks: blend and direct a block, turn it, place it.
template <bool traced, class Count>
void Blender_engine::reconstruct_slots(const Frame_weights& f, Count n, std::size_t end, Blend_trace* trace) {
  for (std::size_t first = 0; first < end; first += block) {
    const std::size_t size = std::min(block, end - first);
    blend_block(f, n, first, size);
    turn_block(first, size);
    keep_local_triangles(first, size);
    place_slots<traced, traced>(f, first, place_roots(f, first, size, trace), size, trace);
  }
}

// As reconstruct_slots, a level at a time in slot order, with the repair
// after each level.
template <bool traced, class Count>
void Blender_engine::reconstruct_repaired_slots(const Frame_weights& f, Count n, std::size_t end, Blend_trace* trace) {
  const Numeric_hierarchy& h = hierarchy_;
  const auto& triangles = h.topology().triangles();
  for (std::size_t first = 0; first < end; first += block) {
    const std::size_t size = std::min(block, end - first);
    blend_block(f, n, first, size);
    turn_block(first, size);
    keep_local_triangles(first, size);
    std::size_t lo = place_roots(f, first, size, trace);
    if (first == 0) repair_->start(state_.data(), internal::heaviest_shape(h.shape_count(), f.shape, 2), report_);
    while (lo < size) {
      const int level = triangles[layout_.order[first + lo]].level;
      const std::size_t level_end = layout_.level_first_slot[level - 1];
      const std::size_t hi = std::min(size, level_end - first);
      if (first + lo == layout_.level_first_slot[level]) repair_->begin_level(level, state_.data());
      place_slots<traced, true>(f, first, lo, hi, trace);
      if (first + hi == level_end) repair_->end_level(level, state_.data(), report_);
      lo = hi;
    }
  }
  repair_->finish(state_.data(), report_);
}

template <bool traced>
void Blender_engine::reconstruct(const Frame_weights& f, int stop_level, Blend_trace* trace) {
  if constexpr (traced) trace->triangles.clear();
  // The roots are placed even when the reconstruction stops at their level.
  const std::size_t end = std::max(layout_.level_first_slot[stop_level], layout_.root_count);
  with_shape_count(hierarchy_.shape_count(), [&](auto n) { reconstruct_slots<traced>(f, n, end, trace); });
}

template <bool traced>
void Blender_engine::reconstruct_repaired(const Frame_weights& f, int stop_level, Blend_trace* trace) {
  if constexpr (traced) trace->triangles.clear();
  const std::size_t end = std::max(layout_.level_first_slot[stop_level], layout_.root_count);
  with_shape_count(hierarchy_.shape_count(), [&](auto n) { reconstruct_repaired_slots<traced>(f, n, end, trace); });
}

// The plain reconstruction, and with repair on, when it leaves the polygon
// of `stop_level` not simple, the repaired one; each put in place.
template <bool traced>
void Blender_engine::frame(const Frame_weights& f, int stop_level, Blend_trace* trace) {
  report_ = {};
  reconstruct<traced>(f, stop_level, trace);
  // One shape of weight 1 is that shape, exactly: the reconstruction would
  // give it up to rounding, which can make close edges of a near-degenerate
  // shape meet, and the repair would then move it.
  if (const std::size_t s = sole_shape(f); s != npos) {
    const Polygon_2d& shape = hierarchy_.points(s);
    for (std::size_t v = 0; v < shape.size(); ++v) state_[2 * v] = shape[v].x, state_[2 * v + 1] = shape[v].y;
    return;
  }
  if (relaxation_ && stop_level == 0) relax();
  if (repair_) unrepaired_.assign(state_.begin(), state_.end());
  place_polygon(f, stop_level);
  if (!repair_ || level_is_simple(stop_level)) return;
  plain_.assign(state_.begin(), state_.end());
  report_.repaired = true;
  reconstruct_repaired<traced>(f, stop_level, trace);  // sets report_.simple
  if (report_.simple) {
    if (relaxation_ && stop_level == 0) relax_repaired();
    with_level_ids(stop_level, [&](const auto& ids) { blend_linearly(f, ids); });
    repair_->return_to_unrepaired(state_.data(), unrepaired_.data(), linear_.data(), report_);
  }
  if (options_.placement != Placement::paper && report_.simple) place_repaired(f, stop_level);
  report_.largest_move = largest_move(stop_level);
}

// The placement is a rigid motion in doubles: its rounding can make close
// edges meet, or lose detail far smaller than the polygon's distance from
// the origin, so the placed polygon is checked again and the repaired one
// kept where the reconstruction put it when the placed one is not simple.
void Blender_engine::place_repaired(const Frame_weights& f, int stop_level) {
  unplaced_.assign(state_.begin(), state_.end());
  place_polygon(f, stop_level);
  if (level_is_simple(stop_level)) return;
  state_.swap(unplaced_);
  report_.placed = false;
}

// The relaxation of the output, scaled back to the area the reconstruction
// gave it (doc/blending.md, Relaxation).
void Blender_engine::relax() {
  const double before = output_area();
  relaxation_->relax(state_.data(), local_, options_.relaxation_steps);
  scale_to_area(before);
}

// The signed area of the output polygon in state_.
double Blender_engine::output_area() const {
  const std::size_t count = hierarchy_.input_vertex_count();
  double twice = 0.0;
  for (std::size_t i = 0, j = count - 1; i < count; j = i++)
    twice += state_[2 * j] * state_[2 * i + 1] - state_[2 * i] * state_[2 * j + 1];
  return 0.5 * twice;
}

// The repaired polygon moved toward its relaxation, so that it starts its
// return to the relaxed plain blend from nearby: all the way, or 1/2, 1/4,
// 1/8 of the way, the first that keeps it simple (else not at all).
void Blender_engine::relax_repaired() {
  unplaced_.assign(state_.begin(), state_.end());
  relax();
  relaxed_.assign(state_.begin(), state_.end());
  const std::size_t points = 2 * hierarchy_.topology().vertex_count();
  for (double share = 1.0; share >= 0.125; share /= 2) {
    for (std::size_t i = 0; i < points; ++i) state_[i] = unplaced_[i] + share * (relaxed_[i] - unplaced_[i]);
    if (level_is_simple(0)) return;
  }
  state_.swap(unplaced_);
}

// Scales the positions of every vertex id about the output's vertex centroid
// toward the area `area` in magnitude: by f with f^2 = (|area| + c S) /
// (|now| + c S), S the mean squared distance of the output's vertices from
// their centroid and c = 1/10, and f kept within [2/3, 3/2]. The term c S
// (a tenth of the area of a circle through the vertices, over pi) makes f
// continuous everywhere and 1 where both areas are 0 (a flat blend halfway
// between a shape and its mirror image), and costs a few percent of the
// correction on round shapes.
void Blender_engine::scale_to_area(double area) {
  const std::size_t count = hierarchy_.input_vertex_count();
  double cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < count; ++i) cx += state_[2 * i], cy += state_[2 * i + 1];
  cx /= static_cast<double>(count), cy /= static_cast<double>(count);
  double spread = 0.0;
  for (std::size_t i = 0; i < count; ++i) spread += square(state_[2 * i] - cx) + square(state_[2 * i + 1] - cy);
  const double floor = 0.1 * spread / static_cast<double>(count);
  const double squared = (std::fabs(area) + floor) / (std::fabs(output_area()) + floor);
  if (!std::isfinite(squared) || !(floor > 0)) return;
  const double factor = std::clamp(std::sqrt(squared), 2.0 / 3.0, 1.5);
  if (factor == 1.0) return;
  for (std::size_t v = 0; v < hierarchy_.topology().vertex_count(); ++v) {
    state_[2 * v] = cx + factor * (state_[2 * v] - cx);
    state_[2 * v + 1] = cy + factor * (state_[2 * v + 1] - cy);
  }
}

// The shape whose weight is the only nonzero one in every triangle, or npos.
std::size_t Blender_engine::sole_shape(const Frame_weights& f) const {
  const std::size_t n = hierarchy_.shape_count(), rows = f.pair_stride == 0 ? 1 : hierarchy_.triangle_count();
  std::size_t sole = npos;
  for (std::size_t k = 0; k < rows; ++k) {
    const double* w = f.shape + (k / 2 * f.pair_stride) * 2 + k % 2;
    for (std::size_t s = 0; s < n; ++s) {
      if (w[2 * s] == 0) continue;
      if (sole != npos && sole != s) return npos;
      sole = s;
    }
  }
  return sole;
}

// The largest distance of a vertex of the polygon of `stop_level` from its
// place in the plain blend, in units of the plain blend's bounding-box diagonal.
double Blender_engine::largest_move(int stop_level) {
  double largest = 0;
  level_points_.clear();
  with_level_ids(stop_level, [&](const auto& ids) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const std::size_t v = ids[i];
      level_points_.push_back({plain_[2 * v], plain_[2 * v + 1]});
      largest = std::max(largest, std::hypot(state_[2 * v] - plain_[2 * v], state_[2 * v + 1] - plain_[2 * v + 1]));
    }
  });
  const double diagonal = bounding_box_diagonal(level_points_);
  return diagonal > 0 && std::isfinite(diagonal) ? largest / diagonal : 0.0;
}

void Blender_engine::place_polygon(const Frame_weights& f, int stop_level) {
  if (options_.placement == Placement::paper) return;
  with_level_ids(stop_level, [&](const auto& ids) { place_rigidly(f, ids, stop_level); });
}

// Calls `use` with the vertex ids of the polygon of `stop_level`: the input
// vertices in order for the output, else the level's polygon.
template <class Use>
void Blender_engine::with_level_ids(int stop_level, const Use& use) const {
  if (stop_level == 0)
    use(internal::First_ids{hierarchy_.input_vertex_count()});
  else
    use(hierarchy_.topology().polygon_at_level(stop_level));
}

// The linear blend of the vertices `ids` into linear_, and each shape's
// share of their weights into shape_share_. Each vertex takes the weights
// of the triangle that placed it, so that per-triangle weights are placed
// alike.
template <class Ids>
void Blender_engine::blend_linearly(const Frame_weights& f, const Ids& ids) {
  const Numeric_hierarchy& h = hierarchy_;
  const std::size_t n = h.shape_count();
  std::fill(shape_share_.begin(), shape_share_.end(), 0.0);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vertex_id v = ids[i];
    const std::size_t k = vertex_slot_[v];
    const double* w = f.shape + (k / 2 * f.pair_stride) * 2 + k % 2;
    Point_2d q{0, 0};
    for (std::size_t s = 0; s < n; ++s) {
      const Point_2d& p = h.points(s)[v];
      q.x += w[2 * s] * p.x;
      q.y += w[2 * s] * p.y;
      shape_share_[s] += w[2 * s];
    }
    linear_[v] = q;
  }
}

// Puts the vertices `ids` of the polygon of `stop_level` in place by a
// rigid motion, its centroid at that of their linear blend.
template <class Ids>
void Blender_engine::place_rigidly(const Frame_weights& f, const Ids& ids, int stop_level) {
  const std::size_t count = ids.size();
  const auto placed = [&](std::size_t i) { return Point_2d{state_[2 * ids[i]], state_[2 * ids[i] + 1]}; };
  Rigid_motion m;
  if (options_.placement == Placement::fit_to_inputs) {
    if (stop_level != 0) internal::centre_shapes(layout_.points, ids, level_shapes_);
    const internal::Centred_shapes& shapes = stop_level == 0 ? layout_.centred_inputs : level_shapes_;
    with_shape_count(hierarchy_.shape_count(), [&](auto n) { m = fit_to_inputs(f, n, ids, shapes); });
  } else {
    blend_linearly(f, ids);
    m = rigid_fit(count, placed, [&](std::size_t i) { return linear_[ids[i]]; });
  }
  // A reconstruction that left the doubles' range is left as it is, for the
  // caller to see (and the repair to rebuild from a finite root).
  if (!std::isfinite(m.cos + m.sin) || !std::isfinite(m.from.x + m.from.y) || !std::isfinite(m.to.x + m.to.y)) return;
  for (std::size_t i = 0; i < count; ++i) {
    const Point_2d p = m(placed(i));
    state_[2 * ids[i]] = p.x;
    state_[2 * ids[i] + 1] = p.y;
  }
}

// The default placement's motion (doc/blending.md, Placement): the vertices
// `ids` turned by the weighted mean of the rotations that fit them best to
// each shape, averaged around the heaviest shape's like the triangles'
// angles, a shape's weight its share of the vertices' weights (each vertex
// takes the weights of the triangle that placed it), and their centroid put
// onto that of their linear blend. It makes a rigid motion of the inputs come
// out exactly: blending A and R(phi) A with weights 1 - t and t turns A by
// t phi, where the fit to the linear blend turns it by the angle of
// (1 - t) + t e^(i phi).
//
// One pass over the vertices gathers every fit. The fit onto shape s turns
// by the angle of sum_i (p_i - p_0) x q_is against sum_i (p_i - p_0) . q_is,
// q_is the shape's points about its centroid c_s (`shapes`): they sum to
// zero, so p_0 stands in for the centroid of the p_i, as precise and without
// a pass of its own. The linear blend of vertex i is sum_s w_is (c_s + q_is).
template <class Count, class Ids>
Rigid_motion Blender_engine::fit_to_inputs(const Frame_weights& f, Count n, const Ids& ids,
                                           const internal::Centred_shapes& shapes) {
  constexpr std::size_t group = 5;  // shapes per pass: their sums stay in registers
  const std::size_t count = ids.size();
  const Lanes origin = Lanes::load(&state_[2 * ids[0]]);
  Lanes offset = 0.0, linear = 0.0;  // the sums of p_i - p_0 and of w_is q_is
  for (std::size_t first = 0; first < n; first += group) {
    const std::size_t size = std::min<std::size_t>(group, n - first);
    Lanes dot[group] = {0.0, 0.0, 0.0, 0.0, 0.0}, cross[group] = {0.0, 0.0, 0.0, 0.0, 0.0};
    double share[group] = {};
    for (std::size_t i = 0; i < count; ++i) {
      const Vertex_id v = ids[i];
      const std::size_t k = vertex_slot_[v];
      const Lanes p = Lanes::load(&state_[2 * v]) - origin;
      const double* w = f.shape + (k / 2 * f.pair_stride) * 2 + k % 2 + 2 * first;
      const Point_2d* q = shapes.points.data() + i * n + first;
      if (first == 0) offset += p;
      for (std::size_t s = 0; s < size; ++s) {
        const Lanes qs = Lanes::load(q[s]);
        dot[s] += p * qs;
        cross[s] += p * swapped(qs);
        share[s] += w[2 * s];
        linear += w[2 * s] * qs;
      }
    }
    for (std::size_t s = 0; s < size; ++s) {
      fit_angle_[first + s] = std::atan2(cross[s].low() - cross[s].high(), dot[s].low() + dot[s].high());
      shape_share_[first + s] = share[s];
    }
  }
  const std::size_t heaviest = internal::heaviest_shape(n, shape_share_.data());
  double turn = 0.0, total = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    linear += shape_share_[s] * Lanes::load(shapes.centroid[s]);
    turn += shape_share_[s] * internal::wrap_angle(fit_angle_[s] - fit_angle_[heaviest]);
    total += shape_share_[s];
  }
  const double inverse = 1.0 / static_cast<double>(count), angle = fit_angle_[heaviest] + turn / total;
  Rigid_motion m;
  m.cos = std::cos(angle);
  m.sin = std::sin(angle);
  m.from = (origin + inverse * offset).point();
  m.to = (inverse * linear).point();
  return m;
}

bool Blender_engine::level_is_simple(int level) {
  level_points_.clear();
  const auto point = [&](std::size_t v) { return Point_2d{state_[2 * v], state_[2 * v + 1]}; };
  if (level == 0)
    for (std::size_t v = 0; v < hierarchy_.input_vertex_count(); ++v) level_points_.push_back(point(v));
  else
    for (Vertex_id v : hierarchy_.topology().polygon_at_level(level)) level_points_.push_back(point(v));
  for (const Point_2d& p : level_points_)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return sweep_.is_simple(level_points_.data(), level_points_.size());
}

const Polygon_2d& Blender_engine::output() {
  for (std::size_t i = 0; i < output_.size(); ++i) output_[i] = {state_[2 * i], state_[2 * i + 1]};
  return output_;
}

const Polygon_2d& Blender_engine::blend(const std::vector<double>& weights, bool scaling) {
  frame<false>(load(weights, scaling), 0, nullptr);
  return output();
}

const Polygon_2d& Blender_engine::blend(const Triangle_weights& weights) {
  frame<false>(load(weights), 0, nullptr);
  return output();
}

const Polygon_2d& Blender_engine::blend(const Triangle_weights& weights, Blend_trace& trace) {
  trace.triangles.reserve(hierarchy_.triangle_count());
  frame<true>(load(weights), 0, &trace);
  return output();
}

Level_polygon Blender_engine::blend_level(const Triangle_weights& weights, int level) {
  const int top = hierarchy_.level_count();
  if (level < 0 || level > top)
    throw Invalid_input(npos, npos, "level " + std::to_string(level) + " is not in [0, " + std::to_string(top) + "]");
  frame<false>(load(weights), level, nullptr);
  Level_polygon out;
  out.level = level;
  out.ids = hierarchy_.topology().polygon_at_level(level);
  out.points.reserve(out.ids.size());
  for (Vertex_id v : out.ids) out.points.push_back({state_[2 * v], state_[2 * v + 1]});
  return out;
}

}  // namespace internal

Blender::Blender(const Numeric_hierarchy& hierarchy, const Blender_options& options)
    : engine_(std::make_unique<internal::Blender_engine>(hierarchy, options)) {}
Blender::Blender(Blender&&) noexcept = default;
Blender& Blender::operator=(Blender&&) noexcept = default;
Blender::~Blender() = default;

const Numeric_hierarchy& Blender::hierarchy() const noexcept { return engine_->hierarchy(); }
const Blender_options& Blender::options() const noexcept { return engine_->options(); }
const Repair_report& Blender::repair_report() const noexcept { return engine_->repair_report(); }

const Polygon_2d& Blender::blend(const std::vector<double>& weights, bool scaling) {
  return engine_->blend(weights, scaling);
}
const Polygon_2d& Blender::blend(const Triangle_weights& weights) { return engine_->blend(weights); }
const Polygon_2d& Blender::blend(const Triangle_weights& weights, Blend_trace& trace) {
  return engine_->blend(weights, trace);
}
Level_polygon Blender::blend_level(const Triangle_weights& weights, int level) {
  return engine_->blend_level(weights, level);
}

Polygon_2d blend(const Numeric_hierarchy& h, const std::vector<double>& weights, bool scaling,
                 const Blender_options& options) {
  Blender blender(h, options);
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

namespace {

// The weights at `along` in [0, shapes - 1], the position on the path
// through the shapes.
std::vector<double> weights_along_shapes(std::size_t shapes, double along) {
  if (shapes == 1) return {1.0};
  std::vector<double> w(shapes, 0.0);
  const std::size_t from = std::min(static_cast<std::size_t>(along), shapes - 2);
  w[from] = 1 - (along - static_cast<double>(from));
  w[from + 1] = along - static_cast<double>(from);
  return w;
}

}  // namespace

std::vector<double> morph_through_shapes(std::size_t shapes, std::size_t frame, std::size_t frames) {
  if (shapes == 0 || frames < 2 || frame >= frames)
    throw Invalid_input(npos, npos,
                        "a morph through " + std::to_string(shapes) + " shapes has no frame " + std::to_string(frame) +
                            " of " + std::to_string(frames) +
                            " (it needs a shape, 2 frames or more, and frame < frames)");
  return weights_along_shapes(
      shapes, static_cast<double>(frame) * static_cast<double>(shapes - 1) / static_cast<double>(frames - 1));
}

std::vector<double> morph_weights_at(std::size_t shapes, double t) {
  if (shapes == 0 || !(t >= 0 && t <= 1))
    throw Invalid_input(npos, npos,
                        "a morph through " + std::to_string(shapes) + " shapes has no time " + number_text(t) +
                            " (it needs a shape, and a time in [0, 1])");
  return weights_along_shapes(shapes, t * static_cast<double>(shapes - 1));
}

}  // namespace polyblend
