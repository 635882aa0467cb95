// polyblend internal: the circular lists of alive vertex ids shared by all
// shapes, one per ring.
#ifndef POLYBLEND_INTERNAL_ALIVE_RING_H
#define POLYBLEND_INTERNAL_ALIVE_RING_H

#include <polyblend/base/Hierarchy_topology.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace polyblend {
namespace internal {

class Alive_ring {
 public:
  /// One ring of the ids 0..n-1 in order.
  explicit Alive_ring(std::size_t n) : Alive_ring(std::vector<std::size_t>{n}) {}

  /// Ring j of the next `sizes[j]` ids in order, ring after ring.
  explicit Alive_ring(const std::vector<std::size_t>& sizes) {
    for (std::size_t j = 0; j < sizes.size(); ++j) {
      const std::size_t first = alive_.size(), n = sizes[j];
      for (std::size_t i = 0; i < n; ++i) {
        prev_.push_back(static_cast<Vertex_id>(first + (i + n - 1) % n));
        next_.push_back(static_cast<Vertex_id>(first + (i + 1) % n));
        alive_.push_back(true);
        ring_of_.push_back(static_cast<std::uint32_t>(j));
      }
      ring_size_.push_back(n);
      ring_first_.push_back(static_cast<Vertex_id>(first));
    }
    size_ = alive_.size();
  }

  /// The alive vertices of all rings.
  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return alive_.size(); }
  bool contains(Vertex_id v) const noexcept { return v < alive_.size() && alive_[v]; }
  Vertex_id prev(Vertex_id v) const noexcept { return prev_[v]; }
  Vertex_id next(Vertex_id v) const noexcept { return next_[v]; }
  std::size_t ring_count() const noexcept { return ring_size_.size(); }
  /// The ring of id v, alive or not.
  std::size_t ring_of(Vertex_id v) const noexcept { return ring_of_[v]; }
  /// The alive vertices of ring j.
  std::size_t ring_size(std::size_t j) const noexcept { return ring_size_[j]; }
  /// The alive vertices of v's ring.
  std::size_t ring_size_of(Vertex_id v) const noexcept { return ring_size_[ring_of_[v]]; }

  /// Appends the new id `capacity()` between the alive neighbours a and b = next(a).
  Vertex_id insert_after(Vertex_id a) {
    const Vertex_id m = static_cast<Vertex_id>(alive_.size());
    const Vertex_id b = next_[a];
    prev_.push_back(a);
    next_.push_back(b);
    alive_.push_back(true);
    ring_of_.push_back(ring_of_[a]);
    next_[a] = m;
    prev_[b] = m;
    ++size_;
    ++ring_size_[ring_of_[a]];
    return m;
  }

  void erase(Vertex_id v) {
    next_[prev_[v]] = next_[v];
    prev_[next_[v]] = prev_[v];
    alive_[v] = false;
    --size_;
    --ring_size_[ring_of_[v]];
  }

  /// Undoes the most recent `insert_after` whose id is the last one.
  void drop_last_inserted() {
    const Vertex_id m = static_cast<Vertex_id>(alive_.size() - 1);
    erase(m);
    prev_.pop_back();
    next_.pop_back();
    alive_.pop_back();
    ring_of_.pop_back();
  }

  /// The alive ids of ring j in boundary order, starting at its smallest alive id.
  std::vector<Vertex_id> ring_sequence(std::size_t j) const {
    std::vector<Vertex_id> out;
    out.reserve(ring_size_[j]);
    append_ring(j, out);
    return out;
  }

  /// The alive ids of every ring, ring after ring, as ring_sequence.
  std::vector<Vertex_id> sequence() const {
    std::vector<Vertex_id> out;
    out.reserve(size_);
    for (std::size_t j = 0; j < ring_count(); ++j) append_ring(j, out);
    return out;
  }

 private:
  // An input id of a ring is its smallest id; inserted ones come later. The
  // search for the smallest alive one therefore starts at the ring's first
  // input id and, past the ring's input ids, looks among the inserted ids.
  Vertex_id smallest_alive(std::size_t j) const {
    for (Vertex_id v = ring_first_[j]; v < alive_.size(); ++v)
      if (alive_[v] && ring_of_[v] == j) return v;
    return static_cast<Vertex_id>(alive_.size());
  }

  void append_ring(std::size_t j, std::vector<Vertex_id>& out) const {
    if (ring_size_[j] == 0) return;
    const Vertex_id start = smallest_alive(j);
    Vertex_id v = start;
    do {
      out.push_back(v);
      v = next_[v];
    } while (v != start);
  }

  std::vector<Vertex_id> prev_;
  std::vector<Vertex_id> next_;
  std::vector<bool> alive_;
  std::vector<std::uint32_t> ring_of_;
  std::vector<std::size_t> ring_size_;
  std::vector<Vertex_id> ring_first_;
  std::size_t size_ = 0;
};

}  // namespace internal
}  // namespace polyblend

#endif
