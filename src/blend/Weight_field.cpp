#include <polyblend/base/Invalid_input.h>
#include <polyblend/blend/Weight_field.h>
#include <polyblend/io/poly.h>
#include "blend/weight_rules.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace polyblend {

namespace internal {

namespace {

std::string vertex_run_text(std::size_t first, std::size_t last) {
  return first == last ? "vertex " + std::to_string(first) + " is"
                       : "vertices " + std::to_string(first) + " to " + std::to_string(last) + " are";
}

}  // namespace

std::optional<Rule_violation> check_partition(const std::vector<Vertex_group>& groups, std::size_t vertex_count,
                                              const std::vector<std::string>& names) {
  constexpr std::size_t npos = Rule_violation::npos;
  auto label = [&](std::size_t g) {
    return names.empty() ? "group " + std::to_string(g) : "group \"" + names[g] + "\"";
  };
  std::vector<std::size_t> owner(vertex_count, npos);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::vector<Vertex_range>& ranges = groups[g].ranges;
    if (ranges.empty()) return Rule_violation{g, npos, "the group has no vertex"};
    for (std::size_t r = 0; r < ranges.size(); ++r) {
      const std::size_t first = ranges[r].first, last = ranges[r].last;
      if (first > last)
        return Rule_violation{g, r, "range [" + std::to_string(first) + ", " + std::to_string(last) + "] is reversed"};
      if (last >= vertex_count)
        return Rule_violation{g, r,
                              "vertex " + std::to_string(first >= vertex_count ? first : last) +
                                  " is out of range (the shapes have " + std::to_string(vertex_count) + " vertices)"};
      for (std::size_t v = first; v <= last; ++v) {
        // Overlapping ranges of one group are harmless; only two owners are wrong.
        if (owner[v] != npos && owner[v] != g)
          return Rule_violation{g, r, "vertex " + std::to_string(v) + " is also in " + label(owner[v])};
        owner[v] = g;
      }
    }
  }
  const auto missing = std::find(owner.begin(), owner.end(), npos);
  if (missing == owner.end()) return std::nullopt;
  const auto run_end = std::find_if(missing, owner.end(), [](std::size_t g) { return g != npos; });
  return Rule_violation{npos, npos,
                        vertex_run_text(static_cast<std::size_t>(missing - owner.begin()),
                                        static_cast<std::size_t>(run_end - owner.begin()) - 1) +
                            " in no group"};
}

std::optional<Rule_violation> check_weights(const double* weights, std::size_t count, std::size_t expected) {
  constexpr std::size_t npos = Rule_violation::npos;
  if (count != expected)
    return Rule_violation{
        npos, npos,
        "expected " + std::to_string(expected) + " weights (one per shape), found " + std::to_string(count)};
  double sum = 0.0;
  for (std::size_t s = 0; s < count; ++s) {
    if (!std::isfinite(weights[s]))
      return Rule_violation{npos, s, "weight " + format_double(weights[s]) + " is not finite"};
    if (weights[s] < 0) return Rule_violation{npos, s, "weight " + format_double(weights[s]) + " is negative"};
    sum += weights[s];
  }
  if (sum == 0) return Rule_violation{npos, npos, "the weights are all zero"};
  if (!std::isfinite(sum)) return Rule_violation{npos, npos, "the weights have no finite sum"};
  return std::nullopt;
}

std::optional<Rule_violation> check_key_times(const std::vector<Weight_key>& keys) {
  constexpr std::size_t npos = Rule_violation::npos;
  if (keys.empty()) return Rule_violation{npos, npos, "expected at least one key"};
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const double t = keys[k].time;
    if (!(t >= 0 && t <= 1)) return Rule_violation{npos, k, "time " + format_double(t) + " is not in [0, 1]"};
    if (k > 0 && !(t > keys[k - 1].time))
      return Rule_violation{npos, k,
                            "time " + format_double(t) + " does not follow " + format_double(keys[k - 1].time) +
                                " (times must increase)"};
  }
  return std::nullopt;
}

std::optional<std::string> check_sigma(double sigma) {
  if (sigma > 0 && std::isfinite(sigma)) return std::nullopt;
  return "sigma " + format_double(sigma) + " is not a positive finite number";
}

std::optional<std::string> check_epsilon(double epsilon) {
  if (epsilon > 0 && epsilon < 1) return std::nullopt;
  return "epsilon " + format_double(epsilon) + " is not in (0, 1)";
}

}  // namespace internal

namespace {

constexpr std::size_t npos = Invalid_input::npos;
using internal::Rule_violation;

// Library wording of a violation: `context` names what was checked ("group 2",
// "key 1"), `item_kind` what the violation's item counts ("range", "key");
// an item that is a weight locates a shape.
[[noreturn]] void refuse(const Rule_violation& v, const std::string& context, const char* item_kind = nullptr) {
  std::string where = context;
  if (v.group != npos) where += (where.empty() ? "" : ", ") + std::string("group ") + std::to_string(v.group);
  if (item_kind && v.item != npos)
    where += (where.empty() ? "" : ", ") + std::string(item_kind) + " " + std::to_string(v.item);
  const std::size_t shape = item_kind ? npos : v.item;
  throw Invalid_input(shape, npos, where.empty() ? v.reason : where + ": " + v.reason);
}

void require_weights(const double* weights, std::size_t count, std::size_t expected, const std::string& context) {
  if (auto v = internal::check_weights(weights, count, expected)) refuse(*v, context);
}

// The cubic Hermite basis on [0, 1]; at s = 0 only the first term is nonzero,
// so a key's time gives the key exactly.
double hermite(double s, double y0, double y1, double d0, double d1) {
  const double r = 1 - s;
  return (1 + 2 * s) * r * r * y0 + s * r * r * d0 + s * s * (3 - 2 * s) * y1 + s * s * (s - 1) * d1;
}

// Fritsch-Carlson slopes for one channel: zero at interior extrema and on
// flat stretches, the mean of the neighbouring secants elsewhere, shrunk into
// the circle of radius 3 (in units of the secant) that keeps each piece monotone.
void monotone_slopes(const std::vector<double>& times, const std::vector<double>& values, std::vector<double>& slopes) {
  const std::size_t k_count = times.size();
  std::vector<double> secant(k_count - 1);
  for (std::size_t k = 0; k + 1 < k_count; ++k) secant[k] = (values[k + 1] - values[k]) / (times[k + 1] - times[k]);
  slopes.assign(k_count, 0.0);
  slopes.front() = secant.front();
  slopes.back() = secant.back();
  for (std::size_t k = 1; k + 1 < k_count; ++k)
    slopes[k] = secant[k - 1] * secant[k] <= 0 ? 0.0 : 0.5 * (secant[k - 1] + secant[k]);
  for (std::size_t k = 0; k + 1 < k_count; ++k) {
    if (secant[k] == 0) {
      slopes[k] = slopes[k + 1] = 0.0;
      continue;
    }
    const double a = slopes[k] / secant[k], b = slopes[k + 1] / secant[k], r = a * a + b * b;
    if (r > 9) {
      const double tau = 3 / std::sqrt(r);
      slopes[k] = tau * a * secant[k];
      slopes[k + 1] = tau * b * secant[k];
    }
  }
}

}  // namespace

// ---- Weight_track -------------------------------------------------------------

Weight_track::Weight_track(std::vector<double> weights)
    : Weight_track(std::vector<Weight_key>{{0.0, std::move(weights)}}, Interpolation::linear) {}

Weight_track::Weight_track(std::vector<Weight_key> keys, Interpolation interpolation)
    : keys_(std::move(keys)), interpolation_(interpolation) {
  if (auto v = internal::check_key_times(keys_)) refuse(*v, "", "key");
  const std::size_t n = keys_.front().weights.size();
  if (n == 0) throw Invalid_input(npos, npos, "key 0: no weight");
  for (std::size_t k = 0; k < keys_.size(); ++k)
    require_weights(keys_[k].weights.data(), keys_[k].weights.size(), n, "key " + std::to_string(k));
  if (interpolation_ == Interpolation::smooth) compute_slopes();
}

void Weight_track::compute_slopes() {
  const std::size_t n = shape_count(), k_count = keys_.size();
  slopes_.assign(k_count * n, 0.0);
  if (k_count < 2) return;
  std::vector<double> times, values, slopes;
  for (const Weight_key& key : keys_) times.push_back(key.time);
  for (std::size_t s = 0; s < n; ++s) {
    values.clear();
    for (const Weight_key& key : keys_) values.push_back(key.weights[s]);
    monotone_slopes(times, values, slopes);
    for (std::size_t k = 0; k < k_count; ++k) slopes_[k * n + s] = slopes[k];
  }
}

void Weight_track::evaluate(double time, double* out) const {
  if (!std::isfinite(time)) throw Invalid_input(npos, npos, "time " + format_double(time) + " is not finite");
  const std::size_t n = shape_count();
  if (time <= keys_.front().time || time >= keys_.back().time) {
    const Weight_key& held = time <= keys_.front().time ? keys_.front() : keys_.back();
    std::copy(held.weights.begin(), held.weights.end(), out);
    return;
  }
  // keys_[k].time <= time < keys_[k + 1].time
  const auto next =
      std::upper_bound(keys_.begin(), keys_.end(), time, [](double t, const Weight_key& key) { return t < key.time; });
  const std::size_t k = static_cast<std::size_t>(next - keys_.begin()) - 1;
  const Weight_key &a = keys_[k], &b = keys_[k + 1];
  const double h = b.time - a.time, s = (time - a.time) / h;
  for (std::size_t i = 0; i < n; ++i) {
    const double y0 = a.weights[i], y1 = b.weights[i];
    if (interpolation_ == Interpolation::linear) {
      out[i] = y0 + s * (y1 - y0);
    } else {
      // The clamp only catches rounding: the monotone slopes keep the cubic within the keys.
      const double y = hermite(s, y0, y1, h * slopes_[k * n + i], h * slopes_[(k + 1) * n + i]);
      out[i] = std::min(std::max(y, std::min(y0, y1)), std::max(y0, y1));
    }
  }
}

std::vector<double> Weight_track::at(double time) const {
  std::vector<double> out(shape_count());
  evaluate(time, out.data());
  return out;
}

// ---- Group_weights ------------------------------------------------------------

Group_weights::Group_weights(std::size_t group_count, std::size_t shape_count)
    : group_count_(group_count), shape_count_(shape_count) {
  if (group_count == 0) throw Invalid_input(npos, npos, "no group");
  if (shape_count == 0) throw Invalid_input(npos, npos, "no shape");
  rows_.assign(group_count * shape_count, 1.0 / static_cast<double>(shape_count));
}

Group_weights::Group_weights(const std::vector<std::vector<double>>& rows)
    : Group_weights(rows.size(), rows.empty() ? 0 : rows.front().size()) {
  for (std::size_t g = 0; g < rows.size(); ++g) assign(g, rows[g]);
}

void Group_weights::check_group(std::size_t group) const {
  if (group >= group_count_)
    throw Invalid_input(
        npos, npos, "group " + std::to_string(group) + " does not exist (" + std::to_string(group_count_) + " groups)");
}

void Group_weights::assign(std::size_t group, const std::vector<double>& weights) {
  check_group(group);
  require_weights(weights.data(), weights.size(), shape_count_, "group " + std::to_string(group));
  std::copy(weights.begin(), weights.end(), rows_.begin() + static_cast<std::ptrdiff_t>(group * shape_count_));
  normalise(group);
}

void Group_weights::assign(std::size_t group, const Weight_track& track, double time) {
  check_group(group);
  if (track.shape_count() != shape_count_)
    throw Invalid_input(npos, npos,
                        "group " + std::to_string(group) + ": the track has " + std::to_string(track.shape_count()) +
                            " weights per key, expected " + std::to_string(shape_count_) + " (one per shape)");
  track.evaluate(time, rows_.data() + group * shape_count_);
  normalise(group);
}

void Group_weights::assign(const std::vector<Weight_track>& tracks, double time) {
  if (tracks.size() != group_count_)
    throw Invalid_input(
        npos, npos,
        "expected " + std::to_string(group_count_) + " tracks (one per group), got " + std::to_string(tracks.size()));
  for (std::size_t g = 0; g < group_count_; ++g) assign(g, tracks[g], time);
}

// Divides by the sum accumulated in shape order, as the Blender normalises
// uniform weights, so that one group reproduces a uniform blend bit for bit.
void Group_weights::normalise(std::size_t group) {
  double* row = rows_.data() + group * shape_count_;
  require_weights(row, shape_count_, shape_count_, "group " + std::to_string(group));
  double sum = 0.0;
  for (std::size_t s = 0; s < shape_count_; ++s) sum += row[s];
  for (std::size_t s = 0; s < shape_count_; ++s) row[s] /= sum;
}

// ---- Weight_field -------------------------------------------------------------

Weight_field::Weight_field(const Hierarchy_topology& topology, const std::vector<Vertex_group>& groups, double sigma,
                           double epsilon)
    : group_count_(groups.size()), triangle_count_(topology.triangles().size()), sigma_(sigma), epsilon_(epsilon) {
  if (auto reason = internal::check_sigma(sigma)) throw Invalid_input(npos, npos, *reason);
  if (auto reason = internal::check_epsilon(epsilon)) throw Invalid_input(npos, npos, *reason);
  if (triangle_count_ == 0) throw Invalid_input(npos, npos, "the hierarchy has no triangle");
  if (auto v = internal::check_partition(groups, topology.input_vertex_count())) refuse(*v, "", "range");
  assign_vertex_groups(topology, groups);
  compute_depths(topology);
  compute_information(groups);
}

void Weight_field::assign_vertex_groups(const Hierarchy_topology& topology, const std::vector<Vertex_group>& groups) {
  vertex_group_.assign(topology.vertex_count(), no_group);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (const Vertex_range& r : groups[g].ranges)
      std::fill(vertex_group_.begin() + r.first, vertex_group_.begin() + r.last + 1, g);
  // In event order, so that an inserted neighbour already has the group it took.
  for (const Hierarchy_event& e : topology.events())
    if (e.kind == Hierarchy_event::Kind::insert)
      vertex_group_[e.vertex] = vertex_group_[e.after] == vertex_group_[e.before] ? vertex_group_[e.after] : no_group;
}

namespace {

// The link graph in compressed rows: parent-child pairs and triangles with a
// common edge, each neighbour once, ascending.
void build_link_graph(const std::vector<Hierarchy_triangle>& triangles, std::vector<std::size_t>& first,
                      std::vector<std::size_t>& neighbour) {
  auto key = [](Vertex_id a, Vertex_id b) { return static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b); };
  std::vector<std::pair<std::uint64_t, std::size_t>> edges;
  edges.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Hierarchy_triangle& tri = triangles[t];
    edges.emplace_back(key(tri.detail, tri.base[0]), t);
    edges.emplace_back(key(tri.detail, tri.base[1]), t);
    edges.emplace_back(key(tri.base[0], tri.base[1]), t);
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<std::size_t, std::size_t>> links;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t end = i;
    while (end < edges.size() && edges[end].first == edges[i].first) ++end;
    for (std::size_t a = i; a < end; ++a)
      for (std::size_t b = a + 1; b < end; ++b) {
        links.emplace_back(edges[a].second, edges[b].second);
        links.emplace_back(edges[b].second, edges[a].second);
      }
    i = end;
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
    if (triangles[t].parent != Hierarchy_triangle::no_parent) {
      links.emplace_back(t, triangles[t].parent);
      links.emplace_back(triangles[t].parent, t);
    }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  first.assign(triangles.size() + 1, 0);
  for (const auto& link : links) ++first[link.first + 1];
  for (std::size_t t = 0; t < triangles.size(); ++t) first[t + 1] += first[t];
  neighbour.clear();
  for (const auto& link : links) neighbour.push_back(link.second);
}

}  // namespace

void Weight_field::compute_depths(const Hierarchy_topology& topology) {
  const std::vector<Hierarchy_triangle>& triangles = topology.triangles();
  build_link_graph(triangles, neighbour_first_, neighbour_);
  std::vector<std::vector<std::size_t>> seeds(group_count_);
  // A removal's triangle carries its detail vertex's group; a ring's root
  // (one per ring, the last triangles) carries the groups of its three.
  const std::size_t first_root = topology.ring_root(0);
  for (std::size_t t = 0; t < first_root; ++t)
    if (vertex_group_[triangles[t].detail] != no_group) seeds[vertex_group_[triangles[t].detail]].push_back(t);
  for (std::size_t t = first_root; t < triangle_count_; ++t)
    for (Vertex_id v : {triangles[t].detail, triangles[t].base[0], triangles[t].base[1]}) {
      const std::size_t g = vertex_group_[v];
      if (g != no_group && (seeds[g].empty() || seeds[g].back() != t)) seeds[g].push_back(t);
    }
  constexpr std::uint32_t unreached = std::numeric_limits<std::uint32_t>::max();
  depth_.assign(group_count_ * triangle_count_, unreached);
  std::vector<std::size_t> queue;
  for (std::size_t g = 0; g < group_count_; ++g) {
    std::uint32_t* depth = depth_.data() + g * triangle_count_;
    queue = seeds[g];
    for (std::size_t t : queue) depth[t] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t t = queue[head];
      for (std::size_t i = neighbour_first_[t]; i < neighbour_first_[t + 1]; ++i)
        if (depth[neighbour_[i]] == unreached) {
          depth[neighbour_[i]] = depth[t] + 1;
          queue.push_back(neighbour_[i]);
        }
    }
  }
}

void Weight_field::compute_information(const std::vector<Vertex_group>& groups) {
  information_first_.assign(triangle_count_ + 1, 0);
  scaling_.assign(triangle_count_, 0.0);
  for (std::size_t t = 0; t < triangle_count_; ++t) {
    const std::size_t start = information_.size();
    for (std::size_t g = 0; g < group_count_; ++g) {
      const double d = depth(g, t), e = std::exp(-d * d / sigma_);
      if (e >= epsilon_) information_.push_back({g, e, 0.0});
    }
    if (information_.size() == start) {
      std::uint32_t nearest = depth(0, t);
      for (std::size_t g = 1; g < group_count_; ++g) nearest = std::min(nearest, depth(g, t));
      for (std::size_t g = 0; g < group_count_; ++g)
        if (depth(g, t) == nearest) information_.push_back({g, 1.0, 0.0});
    }
    double sum = 0.0, scaled = 0.0;
    for (std::size_t i = start; i < information_.size(); ++i) {
      sum += information_[i].weight;
      if (groups[information_[i].group].scaling) scaled += information_[i].weight;
    }
    for (std::size_t i = start; i < information_.size(); ++i) information_[i].share = information_[i].weight / sum;
    scaling_[t] = scaled / sum;
    information_first_[t + 1] = information_.size();
  }
}

std::vector<std::size_t> Weight_field::neighbours(std::size_t t) const {
  return {neighbour_.begin() + static_cast<std::ptrdiff_t>(neighbour_first_[t]),
          neighbour_.begin() + static_cast<std::ptrdiff_t>(neighbour_first_[t + 1])};
}

void Weight_field::mix(const Group_weights& weights, Triangle_weights& out) const {
  if (weights.group_count() != group_count_)
    throw Invalid_input(npos, npos,
                        "expected weights for " + std::to_string(group_count_) + " groups, got " +
                            std::to_string(weights.group_count()));
  const std::size_t n = weights.shape_count();
  out.shape.resize(triangle_count_ * n);
  out.scaling.assign(scaling_.begin(), scaling_.end());
  // Every triangle holds at least one group; the first one sets the row.
  const Group_information* info = information_.data();
  for (std::size_t t = 0; t < triangle_count_; ++t) {
    double* row = out.shape.data() + t * n;
    const double* w = weights.row(info->group);
    for (std::size_t s = 0; s < n; ++s) row[s] = info->share * w[s];
    for (const Group_information* end = information_.data() + information_first_[t + 1]; ++info != end;) {
      w = weights.row(info->group);
      for (std::size_t s = 0; s < n; ++s) row[s] += info->share * w[s];
    }
  }
}

Triangle_weights Weight_field::mix(const Group_weights& weights) const {
  Triangle_weights out;
  mix(weights, out);
  return out;
}

}  // namespace polyblend
