#include <polyblend/base/numbers.h>
#include <polyblend/correspondence/Turning_function_2.h>

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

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
  Shift_sweep(double mean_at_zero, double slope, double start = 0.0)
      : mean_at_zero_(mean_at_zero), slope_(slope), shift_(start), best_shift_(start) {}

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
  double shift_;
  // F(best shift) - F(anchor).
  double best_value_ = 0.0;
  double best_shift_;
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

double best_critical_shift_pruned(const Turning_function& P, const Turning_function& Q, const Progress& progress);
// Below this many events the full sweep is as fast as the grid.
constexpr std::size_t pruned_sweep_events = std::size_t(1) << 16;

// The critical shift that minimises the incrementally computed objective:
// over the intervals the grid could not rule out where it rules out most,
// else over all.
double best_critical_shift(const Turning_function& P, const Turning_function& Q, const Progress& progress,
                           bool pruned = true) {
  if (pruned && P.breakpoints.size() * Q.breakpoints.size() >= pruned_sweep_events) {
    const double shift = best_critical_shift_pruned(P, Q, progress);
    if (shift >= 0.0) return shift;
  }
  const std::vector<double> d = jumps(P);
  const std::vector<double> e = jumps(Q);
  Event_lists lists(P, Q, d, e);
  Shift_sweep sweep(moments_at(P, Q, 0.0).mean, initial_slope(P, Q, d));
  sweep_in_blocks(lists, P.breakpoints.size() * Q.breakpoints.size(), target_block_size(Q.breakpoints.size()), sweep,
                  progress);
  return sweep.best_shift();
}

// ---------------------------------------------------------------------------
// Pruning by a grid of shifts
//
// With c_ij = 2 d_i e_j at the critical shift tau_ij in (0, 1], for t in [0, 1)
//   A(t) = A(0) + A'(0+) t + sum_ij c_ij ramp(t - tau_ij),
// and for x in (-1, 1), ramp(x) = -B(x) + x^2 / 2 + x / 2 + 1 / 12 with B the
// periodic function that is x^2 / 2 - x / 2 + 1 / 12 on [0, 1). The sum of
// the polynomial terms needs only the moments sum c, sum c tau, sum c tau^2;
// sum c B(t - tau) is the circular convolution of B with the correlation of
// the jumps of Theta_P and Theta_Q, which an FFT evaluates at G grid shifts
// k / G at once, each jump spread over its two grid neighbours with its
// first moment kept. The spreading adds to the B term exactly half the
// variance of the spread positions (B'' = 1), which is subtracted, except
// for pairs whose tau lies within 2 / G of the grid shift (where B has its
// kink): B is 1/2-Lipschitz, so their error is at most
// (1 / (2 sqrt 2 G) + 1 / (4 G^2)) |c|, and their sum of |c| is bounded by
// one more correlation, of the jumps' magnitudes binned. Between two grid
// shifts, A lies at most (1 / 4G) sum |c| (over the pairs between them)
// below its chord and -M^2 is concave, so F is at least the smaller end
// value less that much. Only the intervals whose bound can beat
// the objective at the best grid shift are swept exactly.

using Spectrum = std::vector<std::complex<double>>;

// The buffers of the grid. Grids up to `kept_grid` shifts (those of d_max on
// its resampled copies, and of outlines up to 20,000 vertices) keep theirs
// per thread, some 28 MB at most: a distance would otherwise spend more time
// having fresh memory mapped than computing. Larger grids free theirs.
constexpr std::size_t kept_grid = std::size_t(1) << 18;

struct Grid_workspace {
  Eigen::FFT<double> fft;
  // The transforms of B on the grids used so far, one per size: a distance
  // refines its grid, and the next starts coarse again.
  std::vector<std::pair<std::size_t, Spectrum>> kernels;
  const Spectrum* kernel = nullptr;  // on the current grid
  std::vector<double> p_linear, p_magnitude, q_linear, q_magnitude, scratch;
  Spectrum fx, fy;
  std::vector<double> convolved, near, inside, value, error, padded;
  Grid_workspace() { fft.SetFlag(Eigen::FFT<double>::HalfSpectrum); }
};

// Jumps spread over the grid: weight (1 - f) at cell k and f at k + 1 for a
// breakpoint at (k + f) / G, and |jump| binned at cell k; returns their
// summed spread variance (in shifts^2), weighted by the jumps.
double spread_jumps(const std::vector<double>& breakpoints, const std::vector<double>& jumps, std::size_t grid,
                    std::vector<double>& linear, std::vector<double>& magnitude) {
  linear.assign(grid, 0.0);
  magnitude.assign(grid, 0.0);
  const double g = static_cast<double>(grid);
  double weighted_variance = 0.0;
  for (std::size_t i = 0; i < breakpoints.size(); ++i) {
    const double x = breakpoints[i] * g;
    const std::size_t k = std::min(static_cast<std::size_t>(x), grid - 1);
    const double f = x - static_cast<double>(k);
    linear[k] += jumps[i] * (1.0 - f);
    linear[(k + 1) % grid] += jumps[i] * f;
    magnitude[k] += std::abs(jumps[i]);
    weighted_variance += jumps[i] * f * (1.0 - f) / (g * g);
  }
  return weighted_variance;
}

// sum_ij c_ij tau_ij and sum_ij c_ij tau_ij^2, tau_ij = a_i - b_j + [a_i <= b_j].
std::array<double, 2> shift_moments(const Turning_function& P, const Turning_function& Q, const std::vector<double>& d,
                                    const std::vector<double>& e) {
  const std::vector<double>& a = P.breakpoints;
  const std::vector<double>& b = Q.breakpoints;
  const std::size_t n = b.size();
  // Suffix sums over Q of e, e b, e b^2.
  std::vector<double> e0(n + 1, 0.0), e1(n + 1, 0.0), e2(n + 1, 0.0);
  for (std::size_t j = n; j-- > 0;) {
    e0[j] = e0[j + 1] + e[j];
    e1[j] = e1[j + 1] + e[j] * b[j];
    e2[j] = e2[j + 1] + e[j] * b[j] * b[j];
  }
  double first = 0.0, second = 0.0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    while (j < n && b[j] < a[i]) ++j;  // the pairs with a_i <= b_j are j.. n-1
    const double x = a[i];
    // sum_j e_j (x - b_j) and its square, plus the wrapped pairs' extra 1.
    const double all1 = x * e0[0] - e1[0], all2 = x * x * e0[0] - 2 * x * e1[0] + e2[0];
    const double wrapped0 = e0[j], wrapped1 = x * e0[j] - e1[j];
    first += d[i] * (all1 + wrapped0);
    second += d[i] * (all2 + 2 * wrapped1 + wrapped0);
  }
  return {2 * first, 2 * second};
}

// dA/dt just after t: 4 pi Theta_P(t) + 4 pi^2 - 2 sum_i d_i Theta_Q(s_i^-),
// s_i in (0, 1] where jump i of Theta_P(. + t) lies (initial_slope at t = 0).
double slope_after(const Turning_function& P, const Turning_function& Q, const std::vector<double>& d, double t) {
  const std::vector<double>& a = P.breakpoints;
  const std::vector<double>& b = Q.breakpoints;
  double cross_rate = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double s = aligning_shift(a[i], t);
    const std::size_t j = static_cast<std::size_t>(std::lower_bound(b.begin(), b.end(), s) - b.begin()) - 1;
    cross_rate += d[i] * Q.angles[j];
  }
  const std::size_t piece = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), t) - a.begin()) - 1;
  return 4.0 * pi * P.angles[piece] + 4.0 * pi * pi - 2.0 * cross_rate;
}

// The events with a shift in (from, to], sorted by shift.
std::vector<Event> events_between(const Turning_function& P, const Turning_function& Q, const std::vector<double>& d,
                                  const std::vector<double>& e, double from, double to) {
  const std::vector<double>& a = P.breakpoints;
  const std::vector<double>& b = Q.breakpoints;
  std::vector<Event> out;
  // The indices j with b_j in [lo, hi), one more on each side: the shifts
  // are then decided as computed.
  const auto range = [&](double lo, double hi) {
    const auto at = [&](double x) {
      return static_cast<std::size_t>(std::lower_bound(b.begin(), b.end(), x) - b.begin());
    };
    const std::size_t first = at(lo), last = at(hi);
    return std::pair<std::size_t, std::size_t>{first > 0 ? first - 1 : 0, std::min(b.size(), last + 1)};
  };
  const auto take = [&](std::size_t i, std::size_t first, std::size_t last) {
    for (std::size_t j = first; j < last; ++j) {
      const double t = aligning_shift(a[i], b[j]);
      if (t > from && t <= to) out.push_back({t, 2.0 * d[i] * e[j]});
    }
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double lo = a[i] - to, hi = a[i] - from;
    if (lo >= 0.0 || hi <= 0.0) {
      const auto [first, last] = lo >= 0.0 ? range(lo, hi) : range(lo + 1.0, hi + 1.0);
      take(i, first, last);
    } else {
      // Two ranges, [lo + 1, 1) and [0, hi), taken without their overlap.
      const auto high = range(lo + 1.0, 1.0), low = range(0.0, hi);
      take(i, high.first, high.second);
      take(i, low.first, std::min(low.second, high.first));
    }
  }
  std::sort(out.begin(), out.end(), [](const Event& x, const Event& y) { return x.shift < y.shift; });
  return out;
}

// The circular correlation r[k] = sum_l x[l + k] y[l] of two real sequences
// of length G (a power of two) into `out`, convolved with the workspace's
// kernel when asked.
void correlation(Grid_workspace& w, const std::vector<double>& x, const std::vector<double>& y, bool with_kernel,
                 std::vector<double>& out) {
  w.fft.fwd(w.fx, x);
  w.fft.fwd(w.fy, y);
  for (std::size_t k = 0; k < w.fx.size(); ++k) {
    w.fx[k] *= std::conj(w.fy[k]);
    if (with_kernel) w.fx[k] *= (*w.kernel)[k];
  }
  w.fft.inv(out, w.fx, static_cast<Eigen::Index>(x.size()));
}

// Per grid shift k / G, the sum of `near` over the cells k - r .. k + r
// (circularly), each clamped below at 0 where rounding made a sum of
// magnitudes negative.
// `padded` is scratch: the cells clamped, with r cells of wrap on each
// side, so that the sums run without a modulo, in the same order as around
// the circle.
void window_sums(const std::vector<double>& near, std::size_t r, std::vector<double>& padded,
                 std::vector<double>& out) {
  const std::size_t grid = near.size();
  padded.resize(grid + 2 * r);
  for (std::size_t i = 0; i < grid + 2 * r; ++i) padded[i] = std::max(0.0, near[(i + grid - r) % grid]);
  out.resize(grid);
  for (std::size_t k = 0; k < grid; ++k) {
    double w = 0.0;
    for (std::size_t i = 0; i <= 2 * r; ++i) w += padded[k + i];
    out[k] = w;
  }
}

// The grid's bound on F over each interval [k / G, (k + 1) / G], and the
// grid shift of the smallest F.
struct Grid_bounds {
  std::vector<double> lower;
  double best_shift = 0.0;
};

Grid_bounds grid_bounds(const Turning_function& P, const Turning_function& Q, const std::vector<double>& d,
                        const std::vector<double>& e, std::size_t grid, Grid_workspace& w) {
  const double h = 1.0 / static_cast<double>(grid);
  const auto kept = std::find_if(w.kernels.begin(), w.kernels.end(), [&](const auto& k) { return k.first == grid; });
  if (kept != w.kernels.end()) {
    w.kernel = &kept->second;
  } else {
    w.scratch.resize(grid);
    for (std::size_t k = 0; k < grid; ++k) {
      const double x = static_cast<double>(k) * h;
      w.scratch[k] = 0.5 * x * x - 0.5 * x + 1.0 / 12.0;
    }
    w.kernels.emplace_back(grid, Spectrum());
    w.fft.fwd(w.kernels.back().second, w.scratch);
    w.kernel = &w.kernels.back().second;
  }
  const double variance_p = spread_jumps(P.breakpoints, d, grid, w.p_linear, w.p_magnitude);
  const double variance_q = spread_jumps(Q.breakpoints, e, grid, w.q_linear, w.q_magnitude);
  const std::vector<double>& convolved = w.convolved;
  const std::vector<double>& near = w.near;
  correlation(w, w.p_linear, w.q_linear, true, w.convolved);
  correlation(w, w.p_magnitude, w.q_magnitude, false, w.scratch);
  // The pairs (i, j) with |tau_ij - k / G| < 2 / G have cell differences
  // within 2 of k, those with tau_ij in [k / G, (k + 1) / G] within 1.
  window_sums(w.scratch, 2, w.padded, w.near);
  window_sums(w.scratch, 1, w.padded, w.inside);

  const double c0 = 8.0 * pi * pi;
  const auto [c1, c2] = shift_moments(P, Q, d, e);
  const double spread_correction = two_pi * (variance_p + variance_q);
  const Moments at_zero = moments_at(P, Q, 0.0);
  const double a0 = at_zero.spread + at_zero.mean * at_zero.mean;
  const double slope0 = initial_slope(P, Q, d);
  double total = 0.0;
  for (double x : w.p_magnitude) total += x;
  double total_q = 0.0;
  for (double x : w.q_magnitude) total_q += x;
  // Rounding, with a hundredfold room: an FFT convolution errs by about
  // 5 log2(G) epsilon |x|_2 |y|_2 <= 1e-14 sum |d| sum |e| at every entry; the
  // other terms are sums of that size, A(0) and M^2.
  const double m2 = (std::abs(at_zero.mean) + two_pi) * (std::abs(at_zero.mean) + two_pi);
  const double margin = 1e-12 * (2.0 * total * total_q + a0 + m2);
  std::vector<double>& value = w.value;
  std::vector<double>& error = w.error;
  value.resize(grid + 1);
  error.resize(grid + 1);
  for (std::size_t k = 0; k <= grid; ++k) {
    const double t = static_cast<double>(k) * h;
    const std::size_t cell = k % grid;
    const double b_term = 2.0 * convolved[cell] - spread_correction;  // c = 2 d e
    const double poly = c0 * t * t / 2 - c1 * t + c2 / 2 + c0 * t / 2 - c1 / 2 + c0 / 12;
    const double area = a0 + slope0 * t + poly - b_term;
    const double mean = at_zero.mean + two_pi * t;
    value[k] = area - mean * mean;
    error[k] = (0.36 * h + 0.25 * h * h) * 2.0 * near[cell] + margin;  // 0.36 > 1 / (2 sqrt 2)
  }
  // The end t = 1 stands for 0 a lap later; its value is F(0) (F has period 1).
  Grid_bounds out;
  out.lower.resize(grid);
  std::size_t best = 0;
  for (std::size_t k = 0; k < grid; ++k) {
    out.lower[k] = std::min(value[k] - error[k], value[k + 1] - error[k + 1]) - 0.5 * h * w.inside[k];
    if (value[k] < value[best]) best = k;
  }
  out.best_shift = static_cast<double>(best) * h;
  return out;
}

// The critical shift of the smallest objective among those of the intervals
// the grid could not rule out, or -1 when they are too many to gain. The
// grid starts at about 4 (m + n) shifts, and is made twice as fine (up to
// 32 (m + n)) while the events left to sweep would outnumber 8 grid shifts:
// its slack falls with the square of its spacing, so wiggly shapes, whose
// turns sum high, need it finer.
// The grid after its refinement, with the objective at its best shift and
// the number of intervals it could not rule out.
struct Grid_pass {
  Grid_bounds bounds;
  std::size_t grid = 1024;
  double best = 0.0;
  std::size_t candidates = 0;
};

Grid_pass rule_out_shifts(const Turning_function& P, const Turning_function& Q, const std::vector<double>& d,
                          const std::vector<double>& e) {
  const std::size_t m = P.breakpoints.size(), n = Q.breakpoints.size();
  Grid_pass pass;
  while (pass.grid < 4 * (m + n)) pass.grid *= 2;
  thread_local Grid_workspace kept;
  for (;;) {
    Grid_workspace freed;
    pass.bounds = grid_bounds(P, Q, d, e, pass.grid, pass.grid <= kept_grid ? kept : freed);
    pass.best = moments_at(P, Q, pass.bounds.best_shift).spread;
    pass.candidates = 0;
    for (double lower : pass.bounds.lower) pass.candidates += lower <= pass.best;
    const double events = static_cast<double>(pass.candidates) * static_cast<double>(m) * static_cast<double>(n) /
                          static_cast<double>(pass.grid);
    if (events <= 8.0 * static_cast<double>(pass.grid) || pass.grid >= 16 * (m + n)) return pass;
    pass.grid *= 2;
  }
}

double best_critical_shift_pruned(const Turning_function& P, const Turning_function& Q, const Progress& progress) {
  const std::vector<double> d = jumps(P), e = jumps(Q);
  const Grid_pass pass = rule_out_shifts(P, Q, d, e);
  internal::report(progress, shift_steps / 2, shift_steps);
  if (pass.candidates > pass.grid / 8) return -1.0;
  const Grid_bounds& bounds = pass.bounds;
  const std::size_t grid = pass.grid;
  double best = pass.best;
  double best_shift = bounds.best_shift;
  const double h = 1.0 / static_cast<double>(grid);
  const double mean_at_zero = moments_at(P, Q, 0.0).mean;
  const std::size_t join_gap = std::max<std::size_t>(1, 4 * grid / P.breakpoints.size());
  for (std::size_t k = 0; k < grid;) {
    if (bounds.lower[k] > best) {
      ++k;
      continue;
    }
    // A run of candidates, joined with the next ones across gaps of up to
    // 4 G / m ruled-out intervals: a run costs O(m log n) to start, a
    // ruled-out interval about m n / G events, so a short gap is cheaper to
    // sweep than to skip.
    std::size_t end = k;
    for (std::size_t gap_end = k; gap_end < grid && gap_end - end <= join_gap;) {
      if (bounds.lower[gap_end] <= best) end = gap_end + 1;
      ++gap_end;
    }
    const double from = static_cast<double>(k) * h, to = static_cast<double>(end) * h;
    Shift_sweep sweep(mean_at_zero, slope_after(P, Q, d, from), from);
    sweep.pass(events_between(P, Q, d, e, from, to));
    const double shift = sweep.best_shift() < 1.0 ? sweep.best_shift() : 0.0;
    const double value = moments_at(P, Q, shift).spread;
    if (value < best) best = value, best_shift = shift;
    k = end;
  }
  internal::report(progress, shift_steps, shift_steps);
  return best_shift;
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

Turning_distance_result testing::turning_function_distance_full_sweep(const Polygon_2d& P, const Polygon_2d& Q) {
  const Turning_function fP = checked_turning_function(P, 0);
  const Turning_function fQ = checked_turning_function(Q, 1);
  const double t = fQ.breakpoints.size() <= fP.breakpoints.size()
                       ? best_critical_shift(fP, fQ, {}, false)
                       : opposite_shift(best_critical_shift(fQ, fP, {}, false));
  return result_at(fP, fQ, t);
}

double testing::turning_function_share_swept(const Polygon_2d& P, const Polygon_2d& Q) {
  Turning_function fP = checked_turning_function(P, 0);
  Turning_function fQ = checked_turning_function(Q, 1);
  if (fQ.breakpoints.size() > fP.breakpoints.size()) std::swap(fP, fQ);
  if (fP.breakpoints.size() * fQ.breakpoints.size() < pruned_sweep_events) return 1.0;
  const Grid_pass pass = rule_out_shifts(fP, fQ, jumps(fP), jumps(fQ));
  return pass.candidates > pass.grid / 8 ? 1.0 : static_cast<double>(pass.candidates) / static_cast<double>(pass.grid);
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

double turning_function_distance_at(const Turning_function& P, const Turning_function& Q, double shift) {
  if (!(shift >= 0.0 && shift < 1.0))
    throw Invalid_input(Invalid_input::npos, Invalid_input::npos,
                        "turning_function_distance_at: the shift must be in [0, 1)");
  return result_at(P, Q, shift).distance;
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
