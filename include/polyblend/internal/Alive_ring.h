// polyblend internal: the circular list of alive vertex ids shared by all shapes.
#ifndef POLYBLEND_INTERNAL_ALIVE_RING_H
#define POLYBLEND_INTERNAL_ALIVE_RING_H

#include <polyblend/base/Hierarchy_topology.h>

#include <cstddef>
#include <vector>

namespace polyblend {
namespace internal {

class Alive_ring {
 public:
  /// A ring of the ids 0..n-1 in order.
  explicit Alive_ring(std::size_t n) : prev_(n), next_(n), alive_(n, true), size_(n) {
    for (std::size_t i = 0; i < n; ++i) {
      prev_[i] = static_cast<Vertex_id>((i + n - 1) % n);
      next_[i] = static_cast<Vertex_id>((i + 1) % n);
    }
  }

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return alive_.size(); }
  bool contains(Vertex_id v) const noexcept { return v < alive_.size() && alive_[v]; }
  Vertex_id prev(Vertex_id v) const noexcept { return prev_[v]; }
  Vertex_id next(Vertex_id v) const noexcept { return next_[v]; }

  /// Appends the new id `capacity()` between the alive neighbours a and b = next(a).
  Vertex_id insert_after(Vertex_id a) {
    const Vertex_id m = static_cast<Vertex_id>(alive_.size());
    const Vertex_id b = next_[a];
    prev_.push_back(a);
    next_.push_back(b);
    alive_.push_back(true);
    next_[a] = m;
    prev_[b] = m;
    ++size_;
    return m;
  }

  void erase(Vertex_id v) {
    next_[prev_[v]] = next_[v];
    prev_[next_[v]] = prev_[v];
    alive_[v] = false;
    --size_;
  }

  /// Undoes the most recent `insert_after` whose id is the last one.
  void drop_last_inserted() {
    const Vertex_id m = static_cast<Vertex_id>(alive_.size() - 1);
    erase(m);
    prev_.pop_back();
    next_.pop_back();
    alive_.pop_back();
  }

  /// The alive ids in boundary order, starting at the smallest alive id.
  std::vector<Vertex_id> sequence() const {
    std::vector<Vertex_id> out;
    out.reserve(size_);
    Vertex_id start = 0;
    while (start < alive_.size() && !alive_[start]) ++start;
    if (start == alive_.size()) return out;
    Vertex_id v = start;
    do {
      out.push_back(v);
      v = next_[v];
    } while (v != start);
    return out;
  }

 private:
  std::vector<Vertex_id> prev_;
  std::vector<Vertex_id> next_;
  std::vector<bool> alive_;
  std::size_t size_;
};

}  // namespace internal
}  // namespace polyblend

#endif
