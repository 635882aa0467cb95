// polyblend internals: the pull-back of the repair, which moves vertices of
// the level polygon from positions where it is simple toward targets and
// holds back, by one factor, those around the edges that would meet.
#ifndef POLYBLEND_SRC_BLEND_REPAIR_PULL_BACK_H
#define POLYBLEND_SRC_BLEND_REPAIR_PULL_BACK_H

#include "blend/repair/Indexed_ring.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace polyblend::internal::repair {

/// Movers of the ring, each with a fallback (where the ring is simple with
/// every mover there) and a target.
class Pull_back {
 public:
  /// Bisection steps of a pull-back: the factor to 2^-24.
  static constexpr int bisection_steps = 24;

  Pull_back(Indexed_ring& ring, std::size_t vertex_count)
      : ring_(ring), mover_of_(vertex_count, npos), edge_tested_(vertex_count, 0), shadow_tested_(vertex_count, 0) {}

  /// No movers.
  void clear() { movers_.clear(), fallback_.clear(), target_.clear(); }
  /// A mover v from `from` to `to`; a vertex not in the ring just takes its target.
  void add(Vertex_id v, const Point_2d& from, const Point_2d& to);
  std::size_t size() const { return movers_.size(); }
  /// Every mover at its target, keeping the ring's indexes.
  void move_to_targets();
  /// From the movers at their targets: pulls the offending movers back,
  /// all by one factor in [0, 1] found by `steps` bisection steps, so that
  /// the ring is simple; a mover joins them when it offends with them at
  /// their fallbacks. Returns the indices of the movers pulled back.
  std::vector<std::size_t> pull(int steps = bisection_steps);

 private:
  std::vector<std::size_t> offenders(const std::vector<std::size_t>& candidates);
  void place(const std::vector<std::size_t>& set, double f);

  Indexed_ring& ring_;
  std::vector<Vertex_id> movers_;
  std::vector<Point_2d> fallback_, target_;
  std::vector<std::size_t> mover_of_;  // per vertex id: its index in `movers_`, or npos
  std::vector<char> marked_;           // per mover
  std::vector<Vertex_id> meeting_;
  // Per vertex id: the offenders() call that last tested the edge starting
  // there, and the shadow of the vertex.
  std::vector<std::uint32_t> edge_tested_, shadow_tested_;
  std::uint32_t stamp_ = 0;
};

}  // namespace polyblend::internal::repair

#endif
