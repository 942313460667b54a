// cpsdrive::host::rl the environments a trainer drives: N copies stepped together (Gymnasium's vector
// env with auto-reset). An episode that ends in step() is reset at once: `obs` then holds the new
// episode's first observation and `final_obs` the observation the episode ended in, which the
// transition needs (a truncated episode bootstraps from it). Depends on Eigen only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cpsdrive/host/rl/q_backend.hpp"

namespace cpsdrive::host::rl {

struct vector_step {
  matrix_f obs;        // n_obs x n_envs: after auto-reset
  matrix_f final_obs;  // n_obs x n_envs: column i valid where env i's episode ended this step
  vector_f reward;     // n_envs
  std::vector<std::uint8_t> terminated, truncated;  // n_envs, 1 = ended this step
};

class vector_env {
 public:
  virtual ~vector_env() = default;
  virtual std::size_t n_envs() const = 0;
  virtual unsigned n_obs() const = 0;
  virtual unsigned n_actions() const = 0;
  // Starts every env's first episode; env i's random stream (its later auto-resets too) is seeds[i].
  virtual void reset(const std::vector<std::uint64_t>& seeds, matrix_f& obs) = 0;
  // One step of every env (actions[i] for env i), with auto-reset.
  virtual void step(const std::vector<std::uint32_t>& actions, vector_step& out) = 0;
  // Checkpoints: every env's position mid-episode (and its random stream) as bytes, and back, so a
  // resumed run steps on exactly as the uninterrupted one. restore_state() throws std::runtime_error
  // naming the problem for bytes that are not such a state, and then changes nothing.
  virtual std::string save_state() const = 0;
  virtual void restore_state(const std::string& bytes) = 0;
};

}  // namespace cpsdrive::host::rl
