#include "search_lattice.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace footfall::planners::detail {

std::uint64_t LatticeKey::hash() const {
  // splitmix64-style mixing of each field in turn: fixed, platform-independent.
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  const auto mix = [&h](std::int32_t v) {
    h ^= static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) + 0x9E3779B97F4A7C15ULL +
         (h << 6) + (h >> 2);
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
    h ^= h >> 31;
  };
  for (std::int32_t v : feet) mix(v);
  mix(yaw_bin);
  mix(next_leg);
  mix(goal);
  return h;
}

LatticeKey Lattice::key(const State& s, bool goal) const {
  LatticeKey k;
  for (int f = 0; f < 4; ++f) {
    const Eigen::Vector3d& p = s.stance.p_WF[static_cast<std::size_t>(f)];
    k.feet[static_cast<std::size_t>(2 * f)] =
        static_cast<std::int32_t>(std::floor((p.x() - origin_W.x()) / cell_m));
    k.feet[static_cast<std::size_t>(2 * f + 1)] =
        static_cast<std::int32_t>(std::floor((p.y() - origin_W.y()) / cell_m));
  }
  k.yaw_bin = static_cast<std::int32_t>(std::floor(s.stance.body.yaw_rad / yaw_bin_rad));
  k.next_leg = index(s.stance.next_leg);
  k.goal = goal ? 1 : 0;
  return k;
}

// ---- the table -----------------------------------------------------------------

void NodeTable::reserve(std::size_t max_nodes) {
  const std::size_t n = std::bit_ceil(2 * max_nodes + 2);
  slots_.assign(n, -1);
  mask_ = n - 1;
}

void NodeTable::clear() { std::fill(slots_.begin(), slots_.end(), -1); }

std::size_t NodeTable::slot_of(const LatticeKey& key, const std::vector<Node>& nodes) const {
  std::size_t i = static_cast<std::size_t>(key.hash()) & mask_;
  while (slots_[i] >= 0 && !(nodes[static_cast<std::size_t>(slots_[i])].key == key))
    i = (i + 1) & mask_;  // linear probing; the load stays ≤ 1/2
  return i;
}

std::int32_t NodeTable::find(const LatticeKey& key, const std::vector<Node>& nodes) const {
  return slots_[slot_of(key, nodes)];
}

void NodeTable::assign(const LatticeKey& key, std::int32_t node, const std::vector<Node>& nodes) {
  slots_[slot_of(key, nodes)] = node;
}

// ---- the heap ------------------------------------------------------------------

bool OpenHeap::before(const Node& a, const Node& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g > b.g;  // deeper first: it is nearer a solution
  return a.serial < b.serial;
}

void OpenHeap::place(std::size_t i, std::int32_t node, std::vector<Node>& nodes) {
  heap_[i] = node;
  nodes[static_cast<std::size_t>(node)].heap_pos = static_cast<std::int32_t>(i);
}

void OpenHeap::sift_up(std::size_t i, std::vector<Node>& nodes) {
  const std::int32_t n = heap_[i];
  while (i > 0) {
    const std::size_t p = (i - 1) / 2;
    if (!before(nodes[static_cast<std::size_t>(n)], nodes[static_cast<std::size_t>(heap_[p])]))
      break;
    place(i, heap_[p], nodes);
    i = p;
  }
  place(i, n, nodes);
}

void OpenHeap::sift_down(std::size_t i, std::vector<Node>& nodes) {
  const std::int32_t n = heap_[i];
  const std::size_t size = heap_.size();
  while (true) {
    std::size_t c = 2 * i + 1;
    if (c >= size) break;
    if (c + 1 < size && before(nodes[static_cast<std::size_t>(heap_[c + 1])],
                               nodes[static_cast<std::size_t>(heap_[c])]))
      ++c;
    if (!before(nodes[static_cast<std::size_t>(heap_[c])], nodes[static_cast<std::size_t>(n)]))
      break;
    place(i, heap_[c], nodes);
    i = c;
  }
  place(i, n, nodes);
}

void OpenHeap::push(std::int32_t node, std::vector<Node>& nodes) {
  heap_.push_back(node);
  sift_up(heap_.size() - 1, nodes);
}

std::int32_t OpenHeap::pop(std::vector<Node>& nodes) {
  const std::int32_t n = heap_.front();
  const std::int32_t last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) {
    place(0, last, nodes);
    sift_down(0, nodes);
  }
  nodes[static_cast<std::size_t>(n)].heap_pos = -1;
  return n;
}

void OpenHeap::update(std::int32_t node, std::vector<Node>& nodes) {
  const auto i = static_cast<std::size_t>(nodes[static_cast<std::size_t>(node)].heap_pos);
  sift_up(i, nodes);
  sift_down(static_cast<std::size_t>(nodes[static_cast<std::size_t>(node)].heap_pos), nodes);
}

void OpenHeap::rebuild(std::vector<Node>& nodes) {
  for (std::size_t i = 0; i < heap_.size(); ++i) place(i, heap_[i], nodes);
  for (std::size_t i = heap_.size() / 2; i-- > 0;) sift_down(i, nodes);
}

}  // namespace footfall::planners::detail
