#include "cpsdrive/host/rl/replay_buffer.hpp"

#include <algorithm>
#include <cmath>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"

namespace cpsdrive::host::rl {

namespace {
constexpr base::arg_check require{"cpsdrive::host::rl replay_buffer"};
constexpr const char* state_tag = "replay";
constexpr std::uint32_t state_version = 1;
}  // namespace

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

std::string replay_buffer::save_state() const {
  byte_writer w(state_tag, state_version);
  w.put(static_cast<std::uint64_t>(c_.capacity));
  w.put(c_.n_inputs);
  w.put(static_cast<std::uint8_t>(c_.prioritized ? 1 : 0));
  w.put(static_cast<std::uint64_t>(size_));
  w.put(static_cast<std::uint64_t>(next_));
  w.put(rng_.state());
  w.put(max_priority_);
  const std::size_t floats = size_ * c_.n_inputs;  // slots [0, size) are the filled ones
  w.put_array(states_.data(), floats);
  w.put_array(next_states_.data(), floats);
  w.put_array(actions_.data(), size_);
  w.put_array(rewards_.data(), size_);
  w.put_array(discounts_.data(), size_);
  w.put_array(dones_.data(), size_);
  if (tree_) {
    std::vector<double> leaves(size_);
    for (std::size_t i = 0; i < size_; ++i) leaves[i] = tree_->get(i);
    w.put_array(leaves.data(), leaves.size());
  }
  return w.finish();
}

void replay_buffer::restore_state(const std::string& bytes) {
  byte_reader r(bytes, state_tag, state_version, "replay buffer state");
  const auto capacity = r.get<std::uint64_t>("capacity");
  r.expect(capacity == c_.capacity, "a buffer of capacity " + std::to_string(capacity) + ", this one has " +
                                        std::to_string(c_.capacity));
  const auto inputs = r.get<unsigned>("inputs");
  r.expect(inputs == c_.n_inputs,
           "states of " + std::to_string(inputs) + " inputs, this buffer has " + std::to_string(c_.n_inputs));
  const bool prioritized = r.get<std::uint8_t>("replay kind") != 0;
  r.expect(prioritized == c_.prioritized, std::string("a ") + (prioritized ? "prioritized" : "uniform") +
                                              " buffer, this one is " +
                                              (c_.prioritized ? "prioritized" : "uniform"));
  const auto size = r.get<std::uint64_t>("size");
  const auto next = r.get<std::uint64_t>("write position");
  r.expect(size <= capacity && next < capacity && (size == capacity || next == size),
           "size and write position do not fit the capacity");
  const auto rng = r.get<std::uint64_t>("sampling stream");
  const auto max_priority = r.get<double>("largest priority");
  r.expect(std::isfinite(max_priority) && max_priority > 0, "largest priority must be > 0");
  // Read into new storage: a refused state leaves this buffer as it was.
  const auto n = static_cast<std::size_t>(size);
  matrix_f states, next_states;
  states.setZero(c_.n_inputs, static_cast<Eigen::Index>(c_.capacity));
  next_states.setZero(c_.n_inputs, static_cast<Eigen::Index>(c_.capacity));
  r.get_array(states.data(), n * c_.n_inputs, "states");
  r.get_array(next_states.data(), n * c_.n_inputs, "next states");
  std::vector<std::uint32_t> actions(c_.capacity, 0);
  std::vector<float> rewards(c_.capacity, 0.0f), discounts(c_.capacity, 0.0f);
  std::vector<std::uint8_t> dones(c_.capacity, 0);
  r.get_array(actions.data(), n, "actions");
  r.get_array(rewards.data(), n, "rewards");
  r.get_array(discounts.data(), n, "discounts");
  r.get_array(dones.data(), n, "done flags");
  std::vector<double> leaves;
  if (c_.prioritized) {
    leaves.assign(c_.capacity, 0.0);
    r.get_array(leaves.data(), n, "priorities");
    for (std::size_t i = 0; i < n; ++i)
      r.expect(std::isfinite(leaves[i]) && leaves[i] >= 0, "a priority that is not finite and >= 0");
  }
  r.finish();
  states_ = std::move(states);
  next_states_ = std::move(next_states);
  actions_ = std::move(actions);
  rewards_ = std::move(rewards);
  discounts_ = std::move(discounts);
  dones_ = std::move(dones);
  size_ = n;
  next_ = static_cast<std::size_t>(next);
  rng_ = base::splitmix64(rng);
  max_priority_ = max_priority;
  if (tree_) tree_->assign_leaves(leaves);
}

std::uint64_t replay_buffer::content_hash() const {
  const auto bytes = [](const auto& v) {
    return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
  };
  std::uint64_t h = fnv1a64(
      std::string_view(reinterpret_cast<const char*>(states_.data()), size_ * c_.n_inputs * sizeof(float)));
  h ^= fnv1a64(bytes(actions_)) * 3 + fnv1a64(bytes(rewards_)) * 5 + fnv1a64(bytes(discounts_)) * 7 + size_;
  return h;
}

}  // namespace cpsdrive::host::rl
