#include "cpsdrive/host/rl/replay_buffer.hpp"

#include <algorithm>
#include <cmath>

#include "cpsdrive/base/require.hpp"

namespace cpsdrive::host::rl {

namespace {
constexpr base::arg_check require{"cpsdrive::host::rl replay_buffer"};
}

replay_buffer::replay_buffer(const replay_config& c) : c_(c), rng_(c.seed) {
  require(c.capacity > 0, "capacity must be > 0");
  require(c.n_inputs > 0, "n_inputs must be > 0");
  require(c.alpha >= 0.0, "alpha must be >= 0");
  require(c.priority_eps > 0.0, "priority_eps must be > 0");
  const auto cap = static_cast<Eigen::Index>(c.capacity);
  states_.setZero(c.n_inputs, cap);
  next_states_.setZero(c.n_inputs, cap);
  actions_.assign(c.capacity, 0);
  rewards_.assign(c.capacity, 0.0f);
  discounts_.assign(c.capacity, 0.0f);
  dones_.assign(c.capacity, 0);
  if (c.prioritized) tree_.emplace(c.capacity);
}

void replay_buffer::add(const float* state, std::uint32_t action, float reward, const float* next_state,
                        bool done, float discount) {
  const auto col = static_cast<Eigen::Index>(next_);
  const auto n = static_cast<Eigen::Index>(c_.n_inputs);
  states_.col(col) = Eigen::Map<const vector_f>(state, n);
  next_states_.col(col) = Eigen::Map<const vector_f>(next_state, n);
  actions_[next_] = action;
  rewards_[next_] = reward;
  discounts_[next_] = discount;
  dones_[next_] = done ? 1 : 0;
  if (tree_) tree_->set(next_, max_priority_);
  next_ = (next_ + 1) % c_.capacity;
  size_ = std::min(size_ + 1, c_.capacity);
}

void replay_buffer::sample(std::size_t batch, double beta, transition_batch& out,
                           std::vector<std::size_t>& indices) {
  require(size_ > 0, "sample from an empty buffer");
  require(batch > 0, "batch must be > 0");
  indices.resize(batch);
  if (tree_) {
    // Stratified: one draw in each of `batch` equal slices of the total priority mass.
    const double total = tree_->total();
    const double slice = total / static_cast<double>(batch);
    for (std::size_t i = 0; i < batch; ++i) {
      indices[i] = tree_->find(slice * (static_cast<double>(i) + rng_.next_unit()));
    }
  } else {
    for (std::size_t i = 0; i < batch; ++i) indices[i] = rng_.next_below(static_cast<std::uint32_t>(size_));
  }
  out.resize(c_.n_inputs, static_cast<Eigen::Index>(batch));
  for (std::size_t i = 0; i < batch; ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    const auto s = static_cast<Eigen::Index>(indices[i]);
    out.states.col(j) = states_.col(s);
    out.next_states.col(j) = next_states_.col(s);
    out.actions[i] = actions_[indices[i]];
    out.rewards[j] = rewards_[indices[i]];
    out.discounts[j] = discounts_[indices[i]];
    out.dones[j] = dones_[indices[i]] != 0 ? 1.0f : 0.0f;
  }
  if (!tree_) {
    out.weights.resize(0);
    return;
  }
  // w_i = (N P(i))^-beta, divided by the batch's largest weight (that of its smallest priority).
  const double total = tree_->total();
  const double n = static_cast<double>(size_);
  double w_max = 0.0;
  out.weights.resize(static_cast<Eigen::Index>(batch));
  for (std::size_t i = 0; i < batch; ++i) {
    const double p = tree_->get(indices[i]) / total;
    const double w = std::pow(n * p, -beta);
    out.weights[static_cast<Eigen::Index>(i)] = static_cast<float>(w);
    w_max = std::max(w_max, w);
  }
  out.weights /= static_cast<float>(w_max);
}

void replay_buffer::update_priorities(const std::vector<std::size_t>& indices,
                                      const std::vector<float>& td_errors) {
  if (!tree_) return;
  require(indices.size() == td_errors.size(), "update_priorities needs one TD error per index");
  for (std::size_t i = 0; i < indices.size(); ++i) {
    require(indices[i] < size_, "update_priorities: index out of range");
    const double p = std::pow(std::abs(static_cast<double>(td_errors[i])) + c_.priority_eps, c_.alpha);
    tree_->set(indices[i], p);
    max_priority_ = std::max(max_priority_, p);
  }
}

}  // namespace cpsdrive::host::rl
