/// \file
/// Weights that vary across the shape and over time (paper 6.1, 7).
///
/// The user splits the input vertices into groups, each with one weight per
/// shape and a scaling flag. A Weight_field spreads the groups over the
/// triangles of a hierarchy once (link graph, breadth-first depths, information
/// weights exp(-d^2 / sigma)); a frame then only re-mixes the groups' weights
/// into per-triangle weights for the Blender. Weight_track gives a group
/// weights that change over time (keyframes). doc/weights.md has the rules.
#ifndef POLYBLEND_WEIGHT_FIELD_H
#define POLYBLEND_WEIGHT_FIELD_H

#include <polyblend/base/Hierarchy_topology.h>
#include <polyblend/blend/Blender.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace polyblend {

/// The cut-off of the information weights unless one is given.
constexpr double default_weight_epsilon = 1e-4;

/// The input vertex ids `first..last`, both included.
struct Vertex_range {
  Vertex_id first = 0;  ///< the first vertex id of the range
  Vertex_id last = 0;   ///< the last vertex id of the range, >= first

  /// Field-by-field equality.
  friend bool operator==(const Vertex_range& a, const Vertex_range& b) {
    return a.first == b.first && a.last == b.last;
  }
};

/// A group of input vertices and its scaling flag (paper 3). The groups of a
/// Weight_field must split the input vertices: every vertex in exactly one.
struct Vertex_group {
  std::vector<Vertex_range> ranges;  ///< non-empty, each within the input vertices
  bool scaling = false;              ///< fit the triangles of this group to their current edge (paper Eq. 2)
};

/// How Weight_track moves between its keys.
enum class Interpolation {
  linear,  ///< piecewise linear
  smooth   ///< monotone cubic (Fritsch-Carlson): C1, never beyond the keys
};

/// The weights of one group at one time.
struct Weight_key {
  double time = 0.0;            ///< in [0, 1]
  std::vector<double> weights;  ///< one per shape, >= 0, positive sum

  /// Field-by-field equality.
  friend bool operator==(const Weight_key& a, const Weight_key& b) {
    return a.time == b.time && a.weights == b.weights;
  }
};

/// The weights of one group as a function of time (paper Fig. 14): keys at
/// strictly increasing times in [0, 1], interpolated per shape; before the
/// first key and after the last the nearest key holds. Constant weights are
/// one key.
class Weight_track {
 public:
  /// Constant weights. Throws Invalid_input for refused weights.
  explicit Weight_track(std::vector<double> weights);
  /// Keyframes, all with the same number of weights. Throws Invalid_input
  /// for no key, a time outside [0, 1] or not after the previous one, or
  /// refused weights. O(keys x shapes).
  Weight_track(std::vector<Weight_key> keys, Interpolation interpolation);

  /// The number of weights per key.
  std::size_t shape_count() const noexcept { return keys_.front().weights.size(); }
  /// The keys, in time order.
  const std::vector<Weight_key>& keys() const noexcept { return keys_; }
  /// How the track moves between its keys.
  Interpolation interpolation() const noexcept { return interpolation_; }

  /// The weights at `time` (not normalised), written to the `shape_count()` values at `out`:
  /// exactly a key's weights at its time, and with `smooth` within the range
  /// of the two keys around `time`. O(log keys + shapes), no allocation.
  /// Throws Invalid_input for a time that is not finite.
  void evaluate(double time, double* out) const;
  /// The weights at `time`, allocated.
  std::vector<double> at(double time) const;

 private:
  void compute_slopes();

  std::vector<Weight_key> keys_;
  Interpolation interpolation_;
  std::vector<double> slopes_;  // smooth: d weight / d time at key k, shape s: [k * n + s]
};

/// The weights of every group for one frame: a groups x shapes matrix whose
/// rows are validated and normalised when set (each divided by its sum).
class Group_weights {
 public:
  /// Every group with equal weights 1 / `shape_count`. Throws Invalid_input
  /// for no group or no shape.
  Group_weights(std::size_t group_count, std::size_t shape_count);
  /// One row per group, each validated and normalised. Throws Invalid_input
  /// for no row, rows of different lengths or refused weights.
  explicit Group_weights(const std::vector<std::vector<double>>& rows);

  /// The number of groups (rows).
  std::size_t group_count() const noexcept { return group_count_; }
  /// The number of shapes (weights per row).
  std::size_t shape_count() const noexcept { return shape_count_; }
  /// The normalised weights of `group`, shape_count() of them.
  const double* row(std::size_t group) const { return rows_.data() + group * shape_count_; }

  /// Sets the weights of `group` (>= 0, finite, positive sum). Throws
  /// Invalid_input naming the group for refused weights.
  void assign(std::size_t group, const std::vector<double>& weights);
  /// Sets the weights of `group` to `track` at `time`. No allocation.
  void assign(std::size_t group, const Weight_track& track, double time);
  /// Sets every group to its track (one per group) at `time`: the frame of a
  /// morph. O(groups x (log keys + shapes)), no allocation.
  void assign(const std::vector<Weight_track>& tracks, double time);

 private:
  void check_group(std::size_t group) const;
  void normalise(std::size_t group);

  std::size_t group_count_;
  std::size_t shape_count_;
  std::vector<double> rows_;
};

/// One piece of information a triangle holds: a group that reached it.
struct Group_information {
  std::size_t group = 0;  ///< the group's index in the spec
  double weight = 0.0;    ///< e_g = exp(-d_g^2 / sigma); 1 for a nearest group taken by an unreached triangle
  double share = 0.0;     ///< e_g divided by the sum of the triangle's e_g
};

/// The information of one triangle, ordered by group.
class Information_list {
 public:
  /// The pieces in [first, last).
  Information_list(const Group_information* first, const Group_information* last) : first_(first), last_(last) {}
  /// The first piece.
  const Group_information* begin() const noexcept { return first_; }
  /// Past the last piece.
  const Group_information* end() const noexcept { return last_; }
  /// The number of groups the triangle holds, at least 1.
  std::size_t size() const noexcept { return static_cast<std::size_t>(last_ - first_); }
  /// The piece `i`.
  const Group_information& operator[](std::size_t i) const { return first_[i]; }

 private:
  const Group_information* first_;
  const Group_information* last_;
};

/// The groups of a hierarchy spread over its triangles (paper 6.1).
///
/// Seeds: the triangle whose detail vertex is an input vertex carries that
/// vertex's group at depth 0, the root all groups of its three vertices; an
/// inserted vertex takes the group of its two neighbours at insertion when
/// they have the same one, and then seeds like an input vertex. The link
/// graph has a node per triangle and an edge between parent and child and
/// between triangles that share an edge (the same two vertices). A
/// breadth-first search from the seeds of group g gives its depth d_g at
/// every triangle and its information weight e_g = exp(-d_g^2 / sigma); a
/// triangle holds the groups with e_g >= epsilon, or, when there is none, its
/// nearest groups (smallest d_g) with equal weight. The shape weights of a
/// triangle are then sum_g W_g[s] e_g / sum_g e_g with the groups' normalised
/// weights W_g, its scaling weight sum of e_g over the groups with the
/// scaling flag / sum_g e_g.
///
/// Construction is O(T log T + G T) time and O(G T) memory for T triangles
/// and G groups; a frame (`mix`) is O(T n + I n) for I pieces of information
/// (at most G T) and n shapes.
class Weight_field {
 public:
  /// Spreads `groups` over the triangles of `topology`. Throws Invalid_input
  /// when the groups do not split the input vertices (a group without
  /// vertices, a reversed or out-of-range range, a vertex in two groups or in
  /// none), for sigma <= 0 or epsilon outside (0, 1).
  Weight_field(const Hierarchy_topology& topology, const std::vector<Vertex_group>& groups, double sigma,
               double epsilon = default_weight_epsilon);

  /// The number of groups G.
  std::size_t group_count() const noexcept { return group_count_; }
  /// The number of triangles T of the hierarchy, the root included.
  std::size_t triangle_count() const noexcept { return triangle_count_; }
  /// The blending coefficient of exp(-d^2 / sigma).
  double sigma() const noexcept { return sigma_; }
  /// The cut-off of the information weights.
  double epsilon() const noexcept { return epsilon_; }

  /// The group of vertex `v` (input or inserted), `no_group` for an inserted
  /// vertex whose neighbours at insertion had different groups.
  std::size_t group_of(Vertex_id v) const { return vertex_group_[v]; }
  /// The group of a vertex that has none.
  static constexpr std::size_t no_group = static_cast<std::size_t>(-1);

  /// The link-graph neighbours of topology triangle `t`, ascending.
  std::vector<std::size_t> neighbours(std::size_t t) const;
  /// The breadth-first depth at which group `g` reaches topology triangle
  /// `t`: its link-graph distance from the group's seeds, without cut-off
  /// (the graph is connected, so every group reaches every triangle).
  std::uint32_t depth(std::size_t g, std::size_t t) const { return depth_[g * triangle_count_ + t]; }
  /// The groups topology triangle `t` holds, ordered by group.
  Information_list information(std::size_t t) const {
    return {information_.data() + information_first_[t], information_.data() + information_first_[t + 1]};
  }
  /// The scaling weight w_s of topology triangle `t`, in [0, 1].
  double scaling_weight(std::size_t t) const { return scaling_[t]; }

  /// The weights of one frame into `out`: rows in topology triangle order,
  /// each summing to 1 (up to rounding), and the scaling weights. Allocates
  /// only when `out` lacks the capacity. Throws Invalid_input when `weights`
  /// has another number of groups.
  void mix(const Group_weights& weights, Triangle_weights& out) const;
  /// The weights of one frame, allocated.
  Triangle_weights mix(const Group_weights& weights) const;

 private:
  void assign_vertex_groups(const Hierarchy_topology& topology, const std::vector<Vertex_group>& groups);
  void compute_depths(const Hierarchy_topology& topology);
  void compute_information(const std::vector<Vertex_group>& groups);

  std::size_t group_count_;
  std::size_t triangle_count_;
  double sigma_;
  double epsilon_;
  std::vector<std::size_t> vertex_group_;     // per vertex id
  std::vector<std::size_t> neighbour_first_;  // link graph, compressed rows
  std::vector<std::size_t> neighbour_;
  std::vector<std::uint32_t> depth_;            // [g * T + t]
  std::vector<std::size_t> information_first_;  // compressed rows per triangle
  std::vector<Group_information> information_;
  std::vector<double> scaling_;  // per triangle
};

}  // namespace polyblend

#endif
