#include "blend/Level_repair.h"

#include "base/exact_segments.h"
#include "blend/repair/Indexed_ring.h"
#include "blend/repair/Level_changes.h"
#include "blend/repair/Pull_back.h"
#include "blend/repair/finish.h"

#include <polyblend/blend/Blender.h>

#include <algorithm>
#include <cmath>

namespace polyblend {
namespace internal {

using repair::Indexed_ring;
using repair::Level_changes;
using repair::Pull_back;

// The four parts of the repair (src/blend/repair/): the indexed ring, the
// pull-back, the level changes, and the end of a frame.
struct Level_repair::Engine {
  const Numeric_hierarchy& h;
  Indexed_ring ring;
  Pull_back pull;
  Level_changes levels;
  std::size_t heaviest = 0;  // the shape of the last resort

  explicit Engine(const Numeric_hierarchy& hierarchy)
      : h(hierarchy),
        ring(hierarchy.topology().vertex_count(), hierarchy.input_vertex_count()),
        pull(ring, hierarchy.topology().vertex_count()),
        levels(hierarchy, ring, pull) {}

  // The root triangle of shape s in the frame of the placed base u -> w.
  Point_2d root_apex_of_shape(std::size_t s, const Point_2d& u, const Point_2d& w) const {
    const std::size_t t = h.topology().root();
    const double b = h.base_length(t, s), p = h.leg_p(t, s), q = h.leg_q(t, s);
    const double along = (p * p - q * q + b * b) / (2 * b);
    const double height = std::sqrt(std::max(0.0, p * p - along * along)) * (h.apex_left(t, s) ? 1 : -1);
    const double dx = w.x - u.x, dy = w.y - u.y, scale = std::hypot(dx, dy) / b;
    const double ux = dx / std::hypot(dx, dy), uy = dy / std::hypot(dx, dy);
    return {u.x + scale * (along * ux - height * uy), u.y + scale * (along * uy + height * ux)};
  }
};

Level_repair::Level_repair(const Numeric_hierarchy& hierarchy) : engine_(std::make_unique<Engine>(hierarchy)) {}

Level_repair::~Level_repair() = default;

void Level_repair::start(double* state, std::size_t heaviest, Repair_report& report) {
  Engine& e = *engine_;
  e.heaviest = heaviest;
  e.levels.reset();
  e.ring.reset(state);
  const Hierarchy_triangle& root = e.h.topology().triangles()[e.h.topology().root()];
  const Vertex_id u = root.base[0], v = root.detail, w = root.base[1];
  if (orientation(e.ring.at(u), e.ring.at(v), e.ring.at(w)) == 0) {
    report.root_degenerate = true;
    e.ring.set(v, e.root_apex_of_shape(heaviest, e.ring.at(u), e.ring.at(w)));
  }
  e.ring.start(u, v, w);
}

void Level_repair::begin_level(int level, const double* state) { engine_->levels.begin_level(level, state); }

void Level_repair::end_level(int level, double* state, Repair_report& report) {
  engine_->ring.use_state(state);
  engine_->levels.end_level(level, report);
}

void Level_repair::finish(double* state, Repair_report& report) {
  Engine& e = *engine_;
  e.ring.use_state(state);
  e.levels.retry_deferred();
  report.drops_forced = e.levels.deferred_count();
  report.simple = repair::pull_toward_shape(e.ring, e.h.points(e.heaviest), e.levels.force_deferred_drops(), report);
}

void Level_repair::return_to_unrepaired(double* state, const double* unrepaired, const Point_2d* linear,
                                        Repair_report& report) {
  Engine& e = *engine_;
  e.ring.use_state(state);
  report.vertices_left_repaired = repair::return_to_unrepaired(e.ring, e.pull, unrepaired, linear);
}

}  // namespace internal
}  // namespace polyblend
