// cpsdrive::host::rl the DQN trainer: the loop of the paper's Algorithm 1 over a vector_env and a
// q_backend. Per vector step: epsilon-greedy actions, one step of every env, the transitions (n-step
// assembled) into the replay buffer; every train_frequency env steps after learning_starts,
// gradient_steps minibatch updates (Double-DQN target, loss, optimizer step, PER priorities); the
// target net updated every target_update_interval env (or gradient) steps. Every hyperparameter is in
// trainer_config with its default (RL-Zoo's tuned DQN for CartPole-v1, with Double DQN on).
// Depends on the rl headers and base/ only.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cpsdrive/host/rl/q_backend.hpp"
#include "cpsdrive/host/rl/replay_buffer.hpp"
#include "cpsdrive/host/rl/vector_env.hpp"

namespace cpsdrive::host::rl {

enum class target_clock : unsigned char {
  env_steps,       // as SB3: the target is updated every target_update_interval environment steps
  gradient_steps,  // every target_update_interval gradient steps (soft updates "every step")
};

struct trainer_config {
  std::uint64_t total_timesteps = 100000;  // environment steps, summed over the envs
  std::uint64_t learning_starts = 1000;    // env steps of uniform random actions before any training
  std::uint64_t train_frequency = 256;     // env steps between training rounds
  unsigned gradient_steps = 128;           // minibatch updates per training round
  std::size_t batch_size = 64;
  std::size_t buffer_size = 100000;
  double gamma = 0.99;
  unsigned n_step = 1;  // n of the n-step return (1 = one-step TD)
  std::uint64_t target_update_interval = 10;
  target_clock target_update_clock = target_clock::env_steps;
  double tau = 1.0;  // 1 = hard copy; else target <- tau online + (1 - tau) target
  double exploration_initial_eps = 1.0;
  double exploration_final_eps = 0.04;
  double exploration_fraction = 0.16;  // of total_timesteps over which epsilon falls linearly
  bool prioritized = false;            // proportional prioritized replay
  double per_alpha = 0.6;
  double per_beta0 = 0.4;  // annealed linearly to 1 over total_timesteps
  train_options train{td_target::double_dqn, td_loss::huber, 2.3e-3f, 10.0f};  // lr 2.3e-3, clip 10
  // lr falls linearly to this fraction of train.learning_rate over total_timesteps (1 = constant, as RL-Zoo).
  double learning_rate_end_fraction = 1.0;
  // The rewards the learner sees are the env's times this (the returns reported stay the env's): it sets
  // the scale of the Q-values, which must fit the kernel's fixed-point formats (docs/training.md).
  double reward_scale = 1.0;
  // Demonstrations (DQfD, Hester et al. 2018): expert transitions (transition_batch::expert = 1, so the
  // large-margin loss of train.margin_weight applies) from a buffer filled by fill_demonstration_buffer.
  // First pretrain_steps gradient steps on demonstrations alone, then demo_fraction of every minibatch
  // comes from them. Not owned; nullptr = none.
  replay_buffer* demonstrations = nullptr;
  std::uint64_t pretrain_steps = 0;
  double demo_fraction = 0.0;               // [0, 1)
  std::uint64_t seed = 0;                   // env, exploration and replay streams (the backend has its own)
  std::uint64_t progress_interval = 10000;  // env steps between progress reports (0 = none)
  std::uint64_t eval_interval = 0;          // env steps between on_eval calls (0 = none)

  std::string describe() const;  // "key=value" per line, for the run's log
};

struct train_progress {
  std::uint64_t pretrain_steps = 0;  // gradient steps on demonstrations alone, before env_steps began
  std::uint64_t env_steps = 0;
  std::uint64_t gradient_steps = 0;
  std::uint64_t episodes = 0;
  double epsilon = 0;
  double recent_mean_return = 0;  // mean of the last (up to) 100 finished episodes
  double steps_per_second = 0;    // env steps per wall-clock second, learning included
  float td_loss = 0, q_mean = 0;  // of the last gradient step
};

struct trainer_hooks {
  std::function<void(const train_progress&)> on_progress;
  // Called every eval_interval env steps; returning true stops training early.
  std::function<bool(const train_progress&)> on_eval;
};

// The training loop as an object, so it can stop, be saved and go on: every piece of state a step
// depends on (counters, the exploration stream, the replay buffer and its stream, the n-step queues, the
// current observations, the episode returns, the demonstrations' sampling stream, the back end, the
// envs) is in save_checkpoint(), and a trainer built with the same configuration and restored from it
// continues bit for bit as the uninterrupted run (tested on both back ends).
class dqn_trainer {
 public:
  // Checks the configuration (std::invalid_argument naming the field) and resets the envs.
  dqn_trainer(q_backend& backend, vector_env& env, const trainer_config& config, trainer_hooks hooks = {});
  ~dqn_trainer();
  dqn_trainer(const dqn_trainer&) = delete;
  dqn_trainer& operator=(const dqn_trainer&) = delete;

  // Trains on until total_timesteps, until on_eval asks to stop, until env_steps reaches `until`, or
  // until *stop is true (read once per vector step and pre-training step, so a signal handler may set
  // it); returns the progress then. Stopping anywhere and calling run() again changes nothing.
  train_progress run(std::uint64_t until = UINT64_MAX, const std::atomic<bool>* stop = nullptr);
  // total_timesteps reached, or on_eval asked to stop.
  bool finished() const;
  const train_progress& progress() const;

  // The whole run's state, with `user_data` (the caller's own, e.g. its logs) carried along; and back:
  // restore_checkpoint() returns that user data. It throws std::runtime_error naming the problem for a
  // corrupt or truncated checkpoint, one of another configuration (naming the first setting that
  // differs), other demonstrations, or another back end / env shape, and then leaves the run, back end
  // and envs included, as it was.
  std::string save_checkpoint(std::string_view user_data = {}) const;
  std::string restore_checkpoint(std::string_view bytes);

 private:
  struct loop;
  std::unique_ptr<loop> loop_;
};

// Runs the training loop to total_timesteps (or until on_eval asks to stop); returns the last progress.
train_progress train_dqn(q_backend& backend, vector_env& env, const trainer_config& config,
                         const trainer_hooks& hooks = {});

struct eval_result {
  double mean_return = 0, std_return = 0;
  std::vector<double> returns;
};

// The first episode of every env of `env`, greedy (argmax Q, ties to the lowest action), env i from
// seed seeds[i]: n_envs episodes, batched over the envs. std is the population standard deviation.
eval_result evaluate_greedy(q_backend& backend, vector_env& env, const std::vector<std::uint64_t>& seeds);

}  // namespace cpsdrive::host::rl
