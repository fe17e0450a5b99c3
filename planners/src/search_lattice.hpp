#pragma once
// The footstep search's data structures (private): lattice keys, the node
// pool, the hash table from keys to nodes and the binary heap of open nodes.
// All storage is reserved once against the budgets; nothing allocates while
// the search runs.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "footfall/learning/state.hpp"

namespace footfall::planners::detail {

/// A stance on the lattice: the four feet's cells, the next leg, the yaw bin.
struct LatticeKey {
  std::array<std::int32_t, 8> feet{};  ///< (i, j) of each foot, by index(Leg)
  std::int32_t yaw_bin{0};
  std::int32_t next_leg{0};
  std::int32_t goal{0};  ///< goal and other states never merge

  bool operator==(const LatticeKey&) const = default;
  std::uint64_t hash() const;
};

/// Quantises states onto the lattice around a fixed origin.
struct Lattice {
  Eigen::Vector2d origin_W{Eigen::Vector2d::Zero()};
  double cell_m{0.04};
  double yaw_bin_rad{0.0872664626};

  LatticeKey key(const State& s, bool goal) const;
};

/// One search node. Its state is not stored until it is expanded: it is
/// stepped again from its parent's (immutable) state then.
struct Node {
  LatticeKey key{};
  double g{0.0};
  double h{0.0};
  double f{0.0};
  double distance_m{0.0};  ///< COM to goal
  std::int32_t parent{-1};
  std::int32_t state_slot{-1};   ///< index into the expanded states, −1 before expansion
  std::int32_t heap_pos{-1};     ///< −1 when not in the open heap
  std::int32_t closed_pass{-1};  ///< the pass it was expanded in, −1 before
  std::uint32_t serial{0};       ///< creation order, the last tie-break
  std::int16_t action{-1};
  bool goal{false};
  bool incons{false};  ///< waiting in ARA*'s INCONS list
};

/// Open addressing from keys to node indices (the nodes hold the keys).
class NodeTable {
 public:
  /// Room for `max_nodes` nodes at a load factor ≤ 1/2.
  void reserve(std::size_t max_nodes);
  void clear();
  /// The node with `key`, or −1.
  std::int32_t find(const LatticeKey& key, const std::vector<Node>& nodes) const;
  /// Points `key` at `node` (replacing an earlier node of the key).
  void assign(const LatticeKey& key, std::int32_t node, const std::vector<Node>& nodes);

 private:
  std::size_t slot_of(const LatticeKey& key, const std::vector<Node>& nodes) const;
  std::vector<std::int32_t> slots_;
  std::size_t mask_{0};
};

/// A binary min-heap of node indices by (f, −g, serial); nodes know their position.
class OpenHeap {
 public:
  void reserve(std::size_t n) { heap_.reserve(n); }
  void clear() { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  std::int32_t top() const { return heap_.front(); }
  void push(std::int32_t node, std::vector<Node>& nodes);
  std::int32_t pop(std::vector<Node>& nodes);
  /// Restores order after the node's f changed.
  void update(std::int32_t node, std::vector<Node>& nodes);
  /// Re-heapifies after every f changed (a new weight).
  void rebuild(std::vector<Node>& nodes);
  const std::vector<std::int32_t>& items() const { return heap_; }

 private:
  static bool before(const Node& a, const Node& b);
  void sift_up(std::size_t i, std::vector<Node>& nodes);
  void sift_down(std::size_t i, std::vector<Node>& nodes);
  void place(std::size_t i, std::int32_t node, std::vector<Node>& nodes);
  std::vector<std::int32_t> heap_;
};

}  // namespace footfall::planners::detail
