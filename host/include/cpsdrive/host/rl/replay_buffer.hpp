// cpsdrive::host::rl experience replay: a fixed-capacity ring of transitions (s, a, R, s', done,
// discount) that overwrites the oldest, sampled uniformly from a seeded stream, or, as an option,
// proportionally to priority (Schaul et al. 2016: P(i) = p_i^alpha / sum p^alpha, stratified over the
// batch, importance weights (N P(i))^-beta normalized by the batch's largest, new transitions at the
// largest priority seen so far). States are stored as columns so a sampled batch is column copies.
// Depends on Eigen, base/ and sum_tree only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/q_backend.hpp"
#include "cpsdrive/host/rl/sum_tree.hpp"

namespace cpsdrive::host::rl {

struct replay_config {
  std::size_t capacity = 100000;
  unsigned n_inputs = 4;
  bool prioritized = false;
  double alpha = 0.6;          // PER: how strongly priorities shape sampling (0 = uniform)
  double priority_eps = 1e-6;  // PER: p = (|TD| + eps)^alpha, so no transition becomes unreachable
  std::uint64_t seed = 0;      // the sampling stream
};

class replay_buffer {
 public:
  explicit replay_buffer(const replay_config& c);

  // Stores one transition (states: n_inputs floats each), overwriting the oldest when full.
  void add(const float* state, std::uint32_t action, float reward, const float* next_state, bool done,
           float discount);

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return c_.capacity; }
  const replay_config& config() const { return c_; }

  // Fills `out` with `batch` sampled transitions and `indices` with their slots; with prioritized
  // replay out.weights gets the importance weights for this beta, else it is left empty.
  void sample(std::size_t batch, double beta, transition_batch& out, std::vector<std::size_t>& indices);

  // PER: the sampled slots' new priorities from their TD errors (no-op for uniform replay).
  void update_priorities(const std::vector<std::size_t>& indices, const std::vector<float>& td_errors);

  // The slot's stored transition (slot in [0, size()); slot 0 is the first ever written until the
  // ring wraps, then the write position moves on).
  const float* state(std::size_t slot) const { return states_.col(static_cast<Eigen::Index>(slot)).data(); }
  const float* next_state(std::size_t slot) const {
    return next_states_.col(static_cast<Eigen::Index>(slot)).data();
  }
  std::uint32_t action(std::size_t slot) const { return actions_[slot]; }
  float reward(std::size_t slot) const { return rewards_[slot]; }
  float discount(std::size_t slot) const { return discounts_[slot]; }
  bool done(std::size_t slot) const { return dones_[slot] != 0; }
  std::size_t write_position() const { return next_; }
  double priority(std::size_t slot) const { return tree_ ? tree_->get(slot) : 1.0; }

  // Checkpoints: the stored transitions, the write position, the sampling stream and the priorities
  // as bytes (byte_io.hpp), and back. restore_state() throws std::runtime_error naming the problem for
  // a state of another capacity, input count or replay kind, or corrupt bytes, and then changes nothing.
  std::string save_state() const;
  void restore_state(const std::string& bytes);
  // Only the sampling stream (a demonstration buffer is refilled from its file, not checkpointed).
  std::uint64_t sampling_state() const { return rng_.state(); }
  void set_sampling_state(std::uint64_t state) { rng_ = base::splitmix64(state); }
  // FNV-1a of the stored transitions: tells a resumed run that it has the same demonstrations.
  std::uint64_t content_hash() const;

 private:
  replay_config c_;
  matrix_f states_, next_states_;
  std::vector<std::uint32_t> actions_;
  std::vector<float> rewards_, discounts_;
  std::vector<std::uint8_t> dones_;
  std::size_t size_ = 0, next_ = 0;
  base::splitmix64 rng_;
  std::optional<sum_tree> tree_;
  double max_priority_ = 1.0;  // p^alpha given to new transitions
};

}  // namespace cpsdrive::host::rl
