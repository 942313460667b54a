#include "cpsdrive/host/rl/sum_tree.hpp"

#include "cpsdrive/base/require.hpp"

namespace cpsdrive::host::rl {

namespace {
constexpr base::arg_check require{"cpsdrive::host::rl sum_tree"};
}

sum_tree::sum_tree(std::size_t capacity) : capacity_(capacity), leaves_(1) {
  require(capacity > 0, "capacity must be > 0");
  while (leaves_ < capacity) leaves_ *= 2;
  nodes_.assign(2 * leaves_, 0.0);
}

void sum_tree::set(std::size_t index, double priority) {
  require(index < capacity_, "index out of range");
  require(priority >= 0.0, "priority must be >= 0");
  std::size_t i = leaves_ + index;
  nodes_[i] = priority;
  // Recompute the parents from their children (not by adding a difference), so no rounding error
  // accumulates however often a priority changes.
  for (i /= 2; i >= 1; i /= 2) nodes_[i] = nodes_[2 * i] + nodes_[2 * i + 1];
}

void sum_tree::assign_leaves(const std::vector<double>& leaves) {
  require(leaves.size() == capacity_, "assign_leaves needs one priority per leaf");
  for (std::size_t i = 0; i < capacity_; ++i) {
    require(leaves[i] >= 0.0, "priority must be >= 0");
    nodes_[leaves_ + i] = leaves[i];
  }
  for (std::size_t i = leaves_ + capacity_; i < 2 * leaves_; ++i) nodes_[i] = 0.0;
  for (std::size_t i = leaves_ - 1; i >= 1; --i) nodes_[i] = nodes_[2 * i] + nodes_[2 * i + 1];
}

std::size_t sum_tree::find(double prefix) const {
  if (prefix < 0.0) prefix = 0.0;
  std::size_t i = 1;
  while (i < leaves_) {
    const double left = nodes_[2 * i];
    // Go right when the prefix is past the left subtree, or when the left one is empty (so a prefix
    // rounded up to total() never ends on a zero leaf).
    if (prefix >= left && nodes_[2 * i + 1] > 0.0) {
      prefix -= left;
      i = 2 * i + 1;
    } else {
      i = 2 * i;
    }
  }
  std::size_t leaf = i - leaves_;
  return leaf < capacity_ ? leaf : capacity_ - 1;
}

}  // namespace cpsdrive::host::rl
