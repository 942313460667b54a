// cpsdrive::host::rl n-step return assembly: one queue per environment of the last n (s, a, r); when it
// holds n steps the oldest leaves as (s_t, a_t, R = sum_k gamma^k r_{t+k}, s_{t+n}, done, gamma^n).
// At an episode's end every queued step leaves with the rewards up to the end: after a termination
// with done = 1 (nothing to bootstrap), after a truncation (time limit) with done = 0 and discount
// gamma^k, so the learner bootstraps from the truncated episode's final observation. n = 1 is plain
// one-step replay. Depends on replay_buffer only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cpsdrive/host/rl/replay_buffer.hpp"

namespace cpsdrive::host::rl {

class n_step_assembler {
 public:
  n_step_assembler(std::size_t n_envs, unsigned n_inputs, unsigned n, double gamma);

  // Environment `env` went from `state` by `action` to `next_state` with `reward`; `terminated` /
  // `truncated` end its episode (next_state is then the episode's final observation). Completed
  // transitions go into `out`.
  void push(std::size_t env, const float* state, std::uint32_t action, float reward, const float* next_state,
            bool terminated, bool truncated, replay_buffer& out);

  std::size_t pending(std::size_t env) const { return queues_[env].count; }

  // Checkpoints: every queue's steps as bytes, and back (throws std::runtime_error naming the problem
  // for a state of another shape or corrupt bytes, and then changes nothing).
  std::string save_state() const;
  void restore_state(const std::string& bytes);

 private:
  struct queue {
    std::vector<float> states;  // n slots of n_inputs floats
    std::vector<std::uint32_t> actions;
    std::vector<float> rewards;
    std::size_t head = 0, count = 0;
  };
  // The oldest queued step of q as a transition to next_state, then dropped.
  void emit_oldest(queue& q, const float* next_state, bool done, replay_buffer& out);

  unsigned n_inputs_, n_;
  double gamma_;
  std::vector<queue> queues_;
};

}  // namespace cpsdrive::host::rl
