// polyblend internals: the changes that the reconstruction of one level
// makes to the level polygon, made one at a time from a simple polygon so
// that it stays simple: the new detail vertices, the drops of inserted
// vertices, the moves of the base vertices and of the details.
#ifndef POLYBLEND_SRC_BLEND_REPAIR_LEVEL_CHANGES_H
#define POLYBLEND_SRC_BLEND_REPAIR_LEVEL_CHANGES_H

#include "blend/repair/Indexed_ring.h"
#include "blend/repair/Pull_back.h"

#include <polyblend/blend/Numeric_hierarchy.h>

#include <array>
#include <cstddef>
#include <vector>

namespace polyblend {
struct Repair_report;
}

namespace polyblend::internal::repair {

class Level_changes {
 public:
  Level_changes(const Numeric_hierarchy& hierarchy, Indexed_ring& ring, Pull_back& pull);

  /// A new frame: no inserted vertex is deferred.
  void reset();
  /// Before the triangles of `level` are placed: where its base vertices are in `state`.
  void begin_level(int level, const double* state);
  /// After they are placed: the ring becomes the level polygon below, simple.
  void end_level(int level, Repair_report& report);

  /// Drops the deferred vertices that can go now, until no more can.
  void retry_deferred();
  std::size_t deferred_count() const { return deferred_.size(); }
  /// Drops the deferred vertices all the same; returns the vertices of the
  /// edges their drops left that meet another edge, and of those edges.
  std::vector<Vertex_id> force_deferred_drops();

 private:
  // What the reconstruction of one level changes.
  struct Plan {
    std::vector<Vertex_id> bases;                          // the base vertices, each once
    std::vector<std::array<Vertex_id, 3>> details;         // detail vertex, base start, base end
    std::vector<std::array<std::size_t, 2>> detail_bases;  // per detail: its base vertices' indices in `bases`
    std::vector<Vertex_id> drops;                          // inserted vertices, latest insertion first
  };

  std::vector<char> insert_details_at_fallback(const Plan& plan, Repair_report& report);
  void drop_or_defer(const Plan& plan, Repair_report& report);
  void move_bases_then_details(const Plan& plan, const std::vector<Point_2d>& placed_bases,
                               const std::vector<Point_2d>& placed_details, const std::vector<char>& taken_over,
                               Repair_report& report);
  bool drop(Vertex_id x);
  bool drop_after_sliding(Vertex_id x);
  bool offends(Vertex_id v, Vertex_id dropping);
  bool drop_deferred(Vertex_id x);

  Indexed_ring& ring_;
  Pull_back& pull_;
  std::vector<Plan> plans_;          // by level
  std::vector<Point_2d> before_;     // the base vertices' positions before the level
  std::vector<Vertex_id> deferred_;  // inserted vertices whose drop would have broken the polygon
  // The detail vertices of the level still at their fallback, and the base
  // edge each was put on (its two ends' positions then).
  std::vector<char> fresh_;
  std::vector<std::array<Point_2d, 2>> fresh_base_;
};

}  // namespace polyblend::internal::repair

#endif
