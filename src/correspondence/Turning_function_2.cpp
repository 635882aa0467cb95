#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/Turning_function_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace polyblend {

namespace {

constexpr double two_pi = 2.0 * pi;
constexpr double infinity = std::numeric_limits<double>::infinity();
// The sweep reports the share of the shifts [0, 1) it has passed in these units.
constexpr std::size_t shift_steps = 1000;
constexpr std::size_t no_shape = Invalid_input::npos;

// ---------------------------------------------------------------------------
// Turning functions

Point_2d difference(const Point_2d& to, const Point_2d& from) { return {to.x - from.x, to.y - from.y}; }

double cross(const Point_2d& u, const Point_2d& v) { return u.x * v.y - u.y * v.x; }

double dot(const Point_2d& u, const Point_2d& v) { return u.x * v.x + u.y * v.y; }

// The polygon, refused unless it has at least 3 vertices and finite
// coordinates, scaled by the power of two that brings its largest coordinate
// magnitude into [1, 2). The turning function does not depend on the scale,
// and scaling by a power of two is exact (short of results below the normal
// range, far below the polygon's size), while the edges, the area and its
// error bound then neither overflow nor underflow, whatever the scale of the
// input: near the ends of the double range the shoelace products would.
Polygon_2d checked_normalised(const Polygon_2d& polygon, std::size_t shape) {
  const std::size_t n = polygon.size();
  if (n < 3)
    throw Invalid_input(shape, Invalid_input::npos,
                        "a polygon needs at least 3 vertices, this one has " + std::to_string(n));
  double largest = 0.0;
  for (std::size_t v = 0; v < n; ++v) {
    if (!std::isfinite(polygon[v].x) || !std::isfinite(polygon[v].y))
      throw Invalid_input(shape, v, "non-finite coordinate");
    largest = std::max({largest, std::abs(polygon[v].x), std::abs(polygon[v].y)});
  }
  if (largest == 0.0) return polygon;  // every vertex at the origin: refused as zero-length edges
  const int exponent = std::ilogb(largest);
  Polygon_2d out;
  out.reserve(n);
  for (const Point_2d& p : polygon) out.push_back({std::scalbn(p.x, -exponent), std::scalbn(p.y, -exponent)});
  return out;
}

// The edge vectors in input order (edge v goes from vertex v to vertex v+1)
// of a normalised polygon, refusing a zero-length edge.
std::vector<Point_2d> checked_edges(const Polygon_2d& polygon, std::size_t shape) {
  const std::size_t n = polygon.size();
  std::vector<Point_2d> edges(n);
  for (std::size_t v = 0; v < n; ++v) {
    edges[v] = difference(polygon[(v + 1) % n], polygon[v]);
    if (edges[v].x == 0.0 && edges[v].y == 0.0)
      throw Invalid_input(shape, v, "zero-length edge: the next vertex is the same point");
  }
  return edges;
}

// Twice the signed area; throws when rounding could have decided its sign.
double checked_twice_area(const Polygon_2d& polygon, std::size_t shape) {
  const std::size_t n = polygon.size();
  double sum = 0.0;
  double magnitude = 0.0;
  for (std::size_t v = 1; v + 1 < n; ++v) {
    const Point_2d p = difference(polygon[v], polygon[0]);
    const Point_2d q = difference(polygon[v + 1], polygon[0]);
    sum += cross(p, q);
    magnitude += std::abs(p.x * q.y) + std::abs(p.y * q.x);
  }
  // A standard bound on the rounding error of the shoelace sum.
  const double error_bound = static_cast<double>(n + 3) * std::numeric_limits<double>::epsilon() * magnitude;
  if (!(std::abs(sum) > error_bound))
    throw Invalid_input(shape, Invalid_input::npos, "zero area: the orientation of the polygon is undefined");
  return sum;
}

// Walking a clockwise polygon backwards from vertex 0 visits vertex 0, n-1,
// ..., 1; its k-th edge is the reversed input edge n-1-k.
std::vector<Point_2d> counterclockwise_edges(const Polygon_2d& polygon, std::size_t shape) {
  std::vector<Point_2d> edges = checked_edges(polygon, shape);
  if (checked_twice_area(polygon, shape) < 0.0) {
    std::reverse(edges.begin(), edges.end());
    for (Point_2d& e : edges) e = {-e.x, -e.y};
  }
  return edges;
}

Turning_function turning_function_of_edges(const std::vector<Point_2d>& edges) {
  std::vector<double> lengths(edges.size());
  double perimeter = 0.0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    lengths[k] = std::hypot(edges[k].x, edges[k].y);
    perimeter += lengths[k];
  }
  Turning_function f;
  f.breakpoints.push_back(0.0);
  f.angles.push_back(std::atan2(edges[0].y, edges[0].x));
  double walked = 0.0;
  double angle = f.angles[0];
  for (std::size_t k = 1; k < edges.size(); ++k) {
    walked += lengths[k - 1];
    angle += std::atan2(cross(edges[k - 1], edges[k]), dot(edges[k - 1], edges[k]));
    // `walked` is a prefix of the sum that gave `perimeter`, so s <= 1; an
    // edge below the resolution leaves a piece of width 0, which is dropped.
    const double s = walked / perimeter;
    if (s >= 1.0) break;
    if (s > f.breakpoints.back()) {
      f.breakpoints.push_back(s);
      f.angles.push_back(angle);
    } else {
      f.angles.back() = angle;
    }
  }
  return f;
}

Turning_function checked_turning_function(const Polygon_2d& polygon, std::size_t shape) {
  return turning_function_of_edges(counterclockwise_edges(checked_normalised(polygon, shape), shape));
}

// The jump of the extended turning function at each breakpoint: the turn at
// the vertex there, where jump 0 closes the loop, so the jumps sum to 2 pi.
std::vector<double> jumps(const Turning_function& f) {
  const std::size_t m = f.angles.size();
  std::vector<double> d(m);
  d[0] = f.angles[0] + two_pi - f.angles[m - 1];
  for (std::size_t i = 1; i < m; ++i) d[i] = f.angles[i] - f.angles[i - 1];
  return d;
}

// ---------------------------------------------------------------------------
// The objective at one shift, from scratch

// Calls visit(width, value) for the pieces, in order, of the step function
// f_t(s) = Theta_P(s + t) - Theta_Q(s) on s in [0, 1), for t in [0, 1).
// The widths add up to 1.
template <class Visitor>
void for_each_piece(const Turning_function& P, const Turning_function& Q, double t, Visitor&& visit) {
  const std::vector<double>& a = P.breakpoints;
  const std::vector<double>& b = Q.breakpoints;
  const std::size_t m = a.size();
  const std::size_t n = b.size();
  // P's pieces are visited from the one containing t, once around and back
  // to it: the (first + k)-th piece for k = 0..m, one lap (+2 pi) after index m-1.
  const std::size_t first = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), t) - a.begin()) - 1;
  std::size_t k = 0;
  std::size_t j = 0;
  auto p_value = [&] {
    const std::size_t i = first + k;
    return i < m ? P.angles[i] : P.angles[i - m] + two_pi;
  };
  auto p_end = [&] {
    if (k == m) return infinity;
    const std::size_t i = first + k + 1;
    return i < m ? a[i] - t : (a[i - m] + 1.0) - t;
  };
  auto q_end = [&] { return j + 1 < n ? b[j + 1] : infinity; };
  double s = 0.0;
  for (;;) {
    const double end = std::min(p_end(), q_end());
    if (end >= 1.0) {
      visit(1.0 - s, p_value() - Q.angles[j]);
      return;
    }
    visit(end - s, p_value() - Q.angles[j]);
    s = end;
    while (p_end() <= s) ++k;
    while (q_end() <= s) ++j;
  }
}

// Weighted mean and spread (sum of w (x - mean)^2) in one stable pass
// (West 1979): the objective is a small difference of large integrals when
// the shapes are alike, and this keeps it accurate.
struct Moments {
  double weight = 0.0;
  double mean = 0.0;
  double spread = 0.0;

  void add(double w, double x) {
    weight += w;
    const double delta = x - mean;
    mean += delta * (w / weight);
    spread += w * delta * (x - mean);
  }
};

Moments moments_at(const Turning_function& P, const Turning_function& Q, double t) {
  Moments moments;
  for_each_piece(P, Q, t, [&moments](double w, double x) { moments.add(w, x); });
  return moments;
}

// For a fixed shift the best rotation is minus the mean of f_t and the
// squared objective is then the spread.
Turning_distance_result result_at(const Turning_function& P, const Turning_function& Q, double t) {
  const Moments moments = moments_at(P, Q, t);
  return {std::sqrt(std::max(0.0, moments.spread)), t, -moments.mean};
}

// The critical shift that puts breakpoint a of P onto breakpoint b of Q, in
// (0, 1]; 1 stands for 0 (a == b, or a just below b after rounding).
double aligning_shift(double a, double b) {
  const double t = a - b;
  return t > 0.0 ? t : t + 1.0;
}

// ---------------------------------------------------------------------------
// The sweep over the critical shifts
//
// Let A(t) = integral f_t^2 and M(t) = integral f_t, so that the squared
// objective is F(t) = A(t) - M(t)^2. Since Theta_P(s + 1) = Theta_P(s) + 2 pi,
// M(t) = M(0) + 2 pi t. A is continuous and piecewise linear: its slope
// changes only when a jump of Theta_P(. + t) passes a jump of Theta_Q, i.e. at
// the critical shift t = a_i - b_j (mod 1), and then by 2 d_i e_j, with d_i,
// e_j the jumps (turns) there. Between two critical shifts F is linear minus a
// convex quadratic, hence concave, so its minimum over t is at a critical
// shift (Arkin et al.).

struct Event {
  double shift;
  double slope_change;
};

// The events of the breakpoint pairs (i, j), in one list per breakpoint j of
// Q, each sorted by shift: list j starts at the first breakpoint of P after
// b_j and wraps around.
class Event_lists {
 public:
  Event_lists(const Turning_function& P, const Turning_function& Q, const std::vector<double>& d,
              const std::vector<double>& e)
      : a_(P.breakpoints), b_(Q.breakpoints), d_(d), e_(e), start_(b_.size()), taken_(b_.size(), 0) {
    for (std::size_t j = 0; j < b_.size(); ++j)
      start_[j] = static_cast<std::size_t>(std::upper_bound(a_.begin(), a_.end(), b_[j]) - a_.begin());
  }

  // Moves the events with a shift below `end` to `out`, which is empty, list
  // by list; if there are more than `limit`, takes none and returns false.
  bool take_before(double end, std::size_t limit, std::vector<Event>& out) {
    const std::size_t m = a_.size();
    saved_ = taken_;
    for (std::size_t j = 0; j < b_.size(); ++j) {
      for (std::size_t& k = taken_[j]; k < m; ++k) {
        const std::size_t i = start_[j] + k < m ? start_[j] + k : start_[j] + k - m;
        const double t = aligning_shift(a_[i], b_[j]);
        if (t >= end) break;
        if (out.size() == limit) {
          taken_.swap(saved_);
          out.clear();
          return false;
        }
        out.push_back({t, 2.0 * d_[i] * e_[j]});
      }
    }
    return true;
  }

 private:
  const std::vector<double>& a_;
  const std::vector<double>& b_;
  const std::vector<double>& d_;
  const std::vector<double>& e_;
  std::vector<std::size_t> start_;
  // Events taken from each list so far, and a copy to undo a refused block.
  std::vector<std::size_t> taken_;
  std::vector<std::size_t> saved_;
};

// dA/dt just after t = 0. The term integral Theta_P(s + t)^2 grows at the rate
// Theta_P(t + 1)^2 - Theta_P(t)^2 = 4 pi Theta_P(t) + 4 pi^2; the cross term
// -2 integral Theta_P(s + t) Theta_Q(s) changes at the rate -2 sum_i d_i
// Theta_Q(position of jump i), and just after t = 0 jump i is just left of
// a_i (jump 0 just left of 1).
double initial_slope(const Turning_function& P, const Turning_function& Q, const std::vector<double>& d) {
  const std::vector<double>& a = P.breakpoints;
  const std::vector<double>& b = Q.breakpoints;
  double cross_rate = d[0] * Q.angles.back();
  std::size_t j = 0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    while (j + 1 < b.size() && b[j + 1] < a[i]) ++j;
    cross_rate += d[i] * Q.angles[j];
  }
  return 4.0 * pi * P.angles[0] + 4.0 * pi * pi - 2.0 * cross_rate;
}

// Sorts events by shift in expected linear time for spread-out shifts: the
// events of a block [begin, end) of shifts go into as many equal buckets as
// there are events, and only the buckets are sorted by comparison.
class Event_sorter {
 public:
  void sort(std::vector<Event>& events, double begin, double end) {
    const std::size_t count = events.size();
    const double scale = static_cast<double>(count) / (end - begin);
    if (!std::isfinite(scale)) {
      // A range too narrow for buckets: it only happens for crowded shifts.
      sort_range(events.begin(), events.end());
      return;
    }
    auto bucket = [=](const Event& event) {
      return std::min(count - 1, static_cast<std::size_t>((event.shift - begin) * scale));
    };
    bucket_start_.assign(count + 1, 0);
    for (const Event& event : events) ++bucket_start_[bucket(event) + 1];
    for (std::size_t k = 0; k < count; ++k) bucket_start_[k + 1] += bucket_start_[k];
    sorted_.resize(count);
    for (const Event& event : events) sorted_[bucket_start_[bucket(event)]++] = event;
    // Each bucket_start_[k] has moved to the end of bucket k.
    std::size_t first = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t last = bucket_start_[k];
      if (last - first > 1)
        sort_range(sorted_.begin() + static_cast<std::ptrdiff_t>(first),
                   sorted_.begin() + static_cast<std::ptrdiff_t>(last));
      first = last;
    }
    events.swap(sorted_);
  }

 private:
  using Iterator = std::vector<Event>::iterator;

  static void sort_range(Iterator first, Iterator last) {
    std::sort(first, last, [](const Event& x, const Event& y) { return x.shift < y.shift; });
  }

  std::vector<std::size_t> bucket_start_;
  std::vector<Event> sorted_;
};

// Follows F through the events in increasing order of shift, one block at a
// time, and keeps the shift of the smallest F seen. A and M^2 are large next
// to their difference F when the shapes are alike, and rounding them would
// blur the ranking of nearby shifts; so the sweep works with differences from
// an anchor, the shift where the block starts: the rise of A since the anchor,
// and F(t) - F(anchor) = rise - 2 pi (t - anchor) (M(t) + M(anchor)).
class Shift_sweep {
 public:
  Shift_sweep(double mean_at_zero, double slope) : mean_at_zero_(mean_at_zero), slope_(slope) {}

  void pass(const std::vector<Event>& events) {
    const double anchor = shift_;
    const double anchor_mean_sum = 2.0 * mean_at_zero_ + two_pi * anchor;
    // Locals keep the loop in registers.
    double shift = shift_;
    double slope = slope_;
    double best_value = best_value_;
    double best_shift = best_shift_;
    double rise = 0.0;
    double value = 0.0;
    for (const Event& event : events) {
      rise += slope * (event.shift - shift);
      shift = event.shift;
      slope += event.slope_change;
      value = rise - two_pi * (shift - anchor) * (anchor_mean_sum + two_pi * shift);
      if (value < best_value) {
        best_value = value;
        best_shift = shift;
      }
    }
    shift_ = shift;
    slope_ = slope;
    best_shift_ = best_shift;
    // The next anchor is the last shift passed.
    best_value_ = best_value - value;
  }

  double best_shift() const { return best_shift_; }

 private:
  double mean_at_zero_;
  double slope_;
  double shift_ = 0.0;
  // F(best shift) - F(anchor).
  double best_value_ = 0.0;
  double best_shift_ = 0.0;
};

// Events are sorted one block of shifts at a time, which keeps memory small.
// A block should hold enough events that visiting every list once per block
// costs little, and few enough that it stays in cache.
std::size_t target_block_size(std::size_t list_count) {
  return std::max<std::size_t>(std::size_t(1) << 13, 4 * list_count);
}

// Passes all events to the sweep in increasing order of shift, sorting one
// block of shifts at a time. Blocks start as wide as spread-out events need;
// a block that would hold more than 4 `target` events is halved, and the next
// block is made twice or half as wide when one is far below or above the
// target. Shifts that coincide at double resolution cannot be split, and only
// they can exceed the limit. Shifts of 1 and above stand for 0, where the
// sweep starts.
void sweep_in_blocks(Event_lists& lists, std::size_t event_count, std::size_t target, Shift_sweep& sweep,
                     const Progress& progress) {
  const std::size_t limit = 4 * target;
  std::vector<Event> events;
  Event_sorter sorter;
  double width = std::min(1.0, static_cast<double>(target) / static_cast<double>(event_count));
  double begin = 0.0;
  while (begin < 1.0) {
    const double end = std::min(1.0, begin + width);
    const double middle = begin + 0.5 * width;
    const bool splittable = begin < middle && middle < end;
    if (!lists.take_before(end, splittable ? limit : events.max_size(), events)) {
      width *= 0.5;
      continue;
    }
    if (!events.empty()) sorter.sort(events, begin, end);
    sweep.pass(events);
    internal::report(progress, static_cast<std::size_t>(end * shift_steps), shift_steps);
    if (events.size() < target / 2) width *= 2.0;
    if (events.size() > 2 * target) width *= 0.5;
    events.clear();
    begin = end;
  }
}

// The critical shift that minimises the incrementally computed objective.
double best_critical_shift(const Turning_function& P, const Turning_function& Q, const Progress& progress) {
  const std::vector<double> d = jumps(P);
  const std::vector<double> e = jumps(Q);
  Event_lists lists(P, Q, d, e);
  Shift_sweep sweep(moments_at(P, Q, 0.0).mean, initial_slope(P, Q, d));
  sweep_in_blocks(lists, P.breakpoints.size() * Q.breakpoints.size(), target_block_size(Q.breakpoints.size()), sweep,
                  progress);
  return sweep.best_shift();
}

// Shifting P by t against Q pairs the same points as shifting Q by 1 - t
// against P, and f_t has period 1, so the objective has the same value.
double opposite_shift(double t) {
  const double opposite = 1.0 - t;
  return opposite < 1.0 ? opposite : 0.0;
}

}  // namespace

Turning_function turning_function(const Polygon_2d& polygon) { return checked_turning_function(polygon, no_shape); }

Turning_distance_result turning_function_distance_details(const Polygon_2d& P, const Polygon_2d& Q,
                                                          const Progress& progress) {
  const Turning_function fP = checked_turning_function(P, 0);
  const Turning_function fQ = checked_turning_function(Q, 1);
  // The sweep keeps one list per breakpoint of its second argument: give it
  // the smaller function.
  const double t = fQ.breakpoints.size() <= fP.breakpoints.size()
                       ? best_critical_shift(fP, fQ, progress)
                       : opposite_shift(best_critical_shift(fQ, fP, progress));
  return result_at(fP, fQ, t);
}

double turning_function_distance(const Polygon_2d& P, const Polygon_2d& Q) {
  return turning_function_distance_details(P, Q).distance;
}

Turning_distance_result testing::turning_function_distance_brute_force(const Polygon_2d& P, const Polygon_2d& Q) {
  const Turning_function fP = checked_turning_function(P, 0);
  const Turning_function fQ = checked_turning_function(Q, 1);
  // The minimum over all shifts is at a critical shift (see the sweep above).
  Turning_distance_result best = result_at(fP, fQ, 0.0);
  for (double a : fP.breakpoints) {
    for (double b : fQ.breakpoints) {
      const double t = aligning_shift(a, b);
      if (t >= 1.0) continue;
      const Turning_distance_result candidate = result_at(fP, fQ, t);
      if (candidate.distance < best.distance) best = candidate;
    }
  }
  return best;
}

double turning_function_distance_at(const Polygon_2d& P, const Polygon_2d& Q, double shift, double rotation) {
  if (!std::isfinite(shift) || !std::isfinite(rotation))
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "turning_function_distance_at: the shift and the rotation must be finite");
  const Turning_function fP = checked_turning_function(P, 0);
  const Turning_function fQ = checked_turning_function(Q, 1);
  // Whole laps of the shift become whole turns of the rotation.
  const double laps = std::floor(shift);
  double t = shift - laps;
  double theta = rotation + two_pi * laps;
  if (t >= 1.0) {
    t = 0.0;
    theta += two_pi;
  }
  double integral = 0.0;
  for_each_piece(fP, fQ, t, [&integral, theta](double w, double x) { integral += w * (x + theta) * (x + theta); });
  return std::sqrt(integral);
}

}  // namespace polyblend
