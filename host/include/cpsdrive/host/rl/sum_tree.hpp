// cpsdrive::host::rl sum tree for proportional prioritized replay (Schaul et al. 2016): leaf i holds
// priority p_i, every inner node the sum of its children, so setting a priority and finding the leaf
// where a prefix sum falls are both O(log capacity). Sums are kept in double: float drift after
// millions of updates would bias the sampling. Depends on the C++ library only.
#pragma once

#include <cstddef>
#include <vector>

namespace cpsdrive::host::rl {

class sum_tree {
 public:
  explicit sum_tree(std::size_t capacity);

  std::size_t capacity() const { return capacity_; }
  void set(std::size_t index, double priority);  // priority >= 0
  double get(std::size_t index) const { return nodes_[leaves_ + index]; }
  double total() const { return nodes_[1]; }
  // The leaf whose cumulative range [sum of the leaves before it, + its priority) holds `prefix`
  // (clamped into [0, total)); leaves of priority 0 are never returned while total() > 0.
  std::size_t find(double prefix) const;
  // Every leaf at once (leaves.size() == capacity), the sums rebuilt bottom-up: the same values set()
  // would have left, since each parent is its children's sum either way (a checkpoint's restore).
  void assign_leaves(const std::vector<double>& leaves);

 private:
  std::size_t capacity_, leaves_;  // leaves_: the power of two >= capacity
  std::vector<double> nodes_;      // 1-based heap layout; leaves at [leaves_, leaves_ + capacity)
};

}  // namespace cpsdrive::host::rl
