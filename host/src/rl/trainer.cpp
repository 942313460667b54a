#include "cpsdrive/host/rl/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/epsilon_schedule.hpp"
#include "cpsdrive/host/rl/n_step.hpp"
#include "cpsdrive/host/rl/replay_buffer.hpp"

namespace cpsdrive::host::rl {

namespace {

constexpr base::arg_check require{"cpsdrive::host::rl trainer_config"};

// Greedy action of each column of q (ties to the lowest index, as the kernel's argmax).
void greedy_actions(const matrix_f& q, std::vector<std::uint32_t>& actions) {
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    Eigen::Index best = 0;
    for (Eigen::Index k = 1; k < q.rows(); ++k) best = q(k, i) > q(best, i) ? k : best;
    actions[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(best);
  }
}

// How many multiples of `every` lie in (before, after].
std::uint64_t crossings(std::uint64_t before, std::uint64_t after, std::uint64_t every) {
  return every == 0 ? 0 : after / every - before / every;
}

void check(const trainer_config& c, const q_backend& b, const vector_env& env) {
  require(c.batch_size > 0, "batch_size", "> 0");
  require(c.buffer_size >= c.batch_size, "buffer_size", ">= batch_size");
  require(c.train_frequency > 0, "train_frequency", "> 0");
  require(c.target_update_interval > 0, "target_update_interval", "> 0");
  require(c.gamma >= 0 && c.gamma <= 1, "gamma", "in [0, 1]");
  require(c.n_step >= 1, "n_step", ">= 1");
  require(c.tau > 0 && c.tau <= 1, "tau", "in (0, 1]");
  require(c.learning_rate_end_fraction >= 0, "learning_rate_end_fraction", ">= 0");
  require(c.exploration_fraction >= 0 && c.exploration_fraction <= 1, "exploration_fraction", "in [0, 1]");
  require(b.n_inputs() == env.n_obs(), "the backend's n_inputs must equal the env's n_obs");
  require(b.n_actions() == env.n_actions(), "the backend's n_actions must equal the env's n_actions");
  require(c.demo_fraction >= 0 && c.demo_fraction < 1, "demo_fraction", "in [0, 1)");
  require(c.reward_scale > 0 && std::isfinite(c.reward_scale), "reward_scale", "> 0");
  require(c.demonstrations == nullptr || c.demonstrations->config().n_inputs == env.n_obs(),
          "the demonstrations must have the env's n_obs inputs");
  require(c.demonstrations == nullptr || c.demonstrations->size() > 0,
          "the demonstrations must not be empty");
  require(c.demonstrations != nullptr || (c.pretrain_steps == 0 && c.demo_fraction == 0),
          "pretrain_steps and demo_fraction need demonstrations");
}

// dst <- the columns of a then b (b's transitions flagged as expert); weights of b are 1.
void concatenate(const transition_batch& a, const transition_batch& b, transition_batch& dst) {
  const Eigen::Index na = a.states.cols(), nb = b.states.cols(), rows = a.states.rows();
  dst.resize(rows, na + nb);
  dst.states << a.states, b.states;
  dst.next_states << a.next_states, b.next_states;
  std::copy(a.actions.begin(), a.actions.end(), dst.actions.begin());
  std::copy(b.actions.begin(), b.actions.end(), dst.actions.begin() + na);
  dst.rewards << a.rewards, b.rewards;
  dst.discounts << a.discounts, b.discounts;
  dst.dones << a.dones, b.dones;
  if (a.weights.size() != 0) {
    dst.weights.resize(na + nb);
    dst.weights << a.weights, vector_f::Ones(nb);
  } else {
    dst.weights.resize(0);
  }
  dst.expert.assign(static_cast<std::size_t>(na), 0);
  dst.expert.resize(static_cast<std::size_t>(na + nb), 1);
}

}  // namespace

std::string trainer_config::describe() const {
  std::ostringstream o;
  o << "total_timesteps=" << total_timesteps << "\nlearning_starts=" << learning_starts
    << "\ntrain_frequency=" << train_frequency << "\ngradient_steps=" << gradient_steps
    << "\nbatch_size=" << batch_size << "\nbuffer_size=" << buffer_size << "\ngamma=" << gamma
    << "\nn_step=" << n_step << "\ntarget_update_interval=" << target_update_interval
    << "\ntarget_update_clock="
    << (target_update_clock == target_clock::env_steps ? "env_steps" : "gradient_steps") << "\ntau=" << tau
    << "\nexploration_initial_eps=" << exploration_initial_eps
    << "\nexploration_final_eps=" << exploration_final_eps
    << "\nexploration_fraction=" << exploration_fraction << "\nprioritized=" << prioritized
    << "\nper_alpha=" << per_alpha << "\nper_beta0=" << per_beta0
    << "\ntarget=" << (train.target == td_target::double_dqn ? "double_dqn" : "dqn")
    << "\nloss=" << (train.loss == td_loss::huber ? "huber" : "mse")
    << "\nlearning_rate=" << train.learning_rate
    << "\nlearning_rate_end_fraction=" << learning_rate_end_fraction
    << "\nmax_grad_norm=" << train.max_grad_norm << "\nmargin=" << train.margin
    << "\nmargin_weight=" << train.margin_weight
    << "\ndemonstrations=" << (demonstrations ? std::to_string(demonstrations->size()) : std::string("none"))
    << "\nreward_scale=" << reward_scale << "\npretrain_steps=" << pretrain_steps
    << "\ndemo_fraction=" << demo_fraction << "\nseed=" << seed << "\n";
  return o.str();
}

train_progress train_dqn(q_backend& backend, vector_env& env, const trainer_config& c,
                         const trainer_hooks& hooks) {
  check(c, backend, env);
  const std::size_t n_envs = env.n_envs();
  const unsigned n_obs = env.n_obs();
  // Independent streams for the envs, the exploration and the replay sampling, all from c.seed.
  std::vector<std::uint64_t> env_seeds(n_envs);
  for (std::size_t i = 0; i < n_envs; ++i) env_seeds[i] = base::splitmix64_stream(c.seed, 100 + i).next();
  base::splitmix64 explore = base::splitmix64_stream(c.seed, 1);
  replay_buffer buffer(replay_config{c.buffer_size, n_obs, c.prioritized, c.per_alpha, 1e-6,
                                     base::splitmix64_stream(c.seed, 2).next()});
  n_step_assembler assembler(n_envs, n_obs, c.n_step, c.gamma);
  const linear_schedule epsilon = linear_schedule::over_fraction(
      c.exploration_initial_eps, c.exploration_final_eps, c.exploration_fraction, c.total_timesteps);
  const linear_schedule beta(c.per_beta0, 1.0, c.total_timesteps);
  const linear_schedule lr(c.train.learning_rate, c.train.learning_rate * c.learning_rate_end_fraction,
                           c.total_timesteps);
  train_options options = c.train;

  matrix_f obs, q;
  env.reset(env_seeds, obs);
  vector_step step;
  std::vector<std::uint32_t> actions(n_envs);
  std::vector<std::uint8_t> random_pick(n_envs);
  std::vector<double> episode_return(n_envs, 0.0);
  std::deque<double> recent;  // the last 100 finished episodes' returns
  transition_batch batch;
  std::vector<std::size_t> indices;
  train_report report;

  train_progress p;
  // Pre-training on demonstrations alone (DQfD's first phase): the target follows its own clock.
  transition_batch demo_batch, mixed;
  std::vector<std::size_t> demo_indices;
  for (std::uint64_t k = 0; k < c.pretrain_steps; ++k) {
    c.demonstrations->sample(c.batch_size, 1.0, demo_batch, demo_indices);
    demo_batch.expert.assign(demo_batch.actions.size(), 1);
    backend.train(demo_batch, options, report);
    ++p.pretrain_steps;
    p.td_loss = report.loss;
    p.q_mean = report.mean_q_taken;
    // No env steps yet: the interval counts these gradient steps, whatever the clock.
    if ((k + 1) % c.target_update_interval == 0) backend.update_target(static_cast<float>(c.tau));
  }
  const auto reward_scale = static_cast<float>(c.reward_scale);
  const auto demo_count =
      static_cast<std::size_t>(std::lround(c.demo_fraction * static_cast<double>(c.batch_size)));
  const std::size_t own_count = c.batch_size - std::min(demo_count, c.batch_size - 1);
  std::vector<float> own_td;
  const auto t0 = std::chrono::steady_clock::now();
  auto refresh = [&] {
    p.epsilon = epsilon(p.env_steps);
    p.recent_mean_return = recent.empty() ? 0.0
                                          : std::accumulate(recent.begin(), recent.end(), 0.0) /
                                                static_cast<double>(recent.size());
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.steps_per_second = secs > 0 ? static_cast<double>(p.env_steps) / secs : 0.0;
  };

  while (p.env_steps < c.total_timesteps) {
    // Perceive and act: epsilon-greedy (uniform random before learning_starts).
    const double eps = p.env_steps < c.learning_starts ? 1.0 : epsilon(p.env_steps);
    bool any_greedy = false;
    for (std::size_t i = 0; i < n_envs; ++i) {
      random_pick[i] = explore.next_unit() < eps ? 1 : 0;
      any_greedy = any_greedy || random_pick[i] == 0;
    }
    if (any_greedy) {
      backend.q_values(obs, q);
      greedy_actions(q, actions);
    }
    for (std::size_t i = 0; i < n_envs; ++i) {
      if (random_pick[i] != 0) actions[i] = explore.next_below(env.n_actions());
    }
    env.step(actions, step);

    // Store the transitions: an ended episode's transition goes to its final observation.
    for (std::size_t i = 0; i < n_envs; ++i) {
      const auto col = static_cast<Eigen::Index>(i);
      const bool ended = step.terminated[i] != 0 || step.truncated[i] != 0;
      const float* next = ended ? step.final_obs.col(col).data() : step.obs.col(col).data();
      assembler.push(i, obs.col(col).data(), actions[i], reward_scale * step.reward[col], next,
                     step.terminated[i] != 0, step.truncated[i] != 0, buffer);
      episode_return[i] += step.reward[col];
      if (ended) {
        recent.push_back(episode_return[i]);
        if (recent.size() > 100) recent.pop_front();
        episode_return[i] = 0.0;
        ++p.episodes;
      }
    }
    obs = step.obs;
    const std::uint64_t before = p.env_steps;
    p.env_steps += n_envs;

    // Learn: gradient_steps minibatch updates per train_frequency env steps after learning_starts.
    if (p.env_steps > c.learning_starts && buffer.size() >= c.batch_size) {
      const std::uint64_t rounds = crossings(before, p.env_steps, c.train_frequency);
      options.learning_rate = static_cast<float>(lr(p.env_steps));
      for (std::uint64_t r = 0; r < rounds * c.gradient_steps; ++r) {
        if (c.demonstrations != nullptr && demo_count > 0) {
          // own_count of the agent's transitions, then the demonstrations' share.
          buffer.sample(own_count, beta(p.env_steps), batch, indices);
          c.demonstrations->sample(c.batch_size - own_count, 1.0, demo_batch, demo_indices);
          concatenate(batch, demo_batch, mixed);
          backend.train(mixed, options, report);
          own_td.assign(report.td_errors.begin(),
                        report.td_errors.begin() + static_cast<std::ptrdiff_t>(own_count));
          buffer.update_priorities(indices, own_td);
        } else {
          buffer.sample(c.batch_size, beta(p.env_steps), batch, indices);
          backend.train(batch, options, report);
          buffer.update_priorities(indices, report.td_errors);
        }
        ++p.gradient_steps;
        p.td_loss = report.loss;
        p.q_mean = report.mean_q_taken;
        if (c.target_update_clock == target_clock::gradient_steps &&
            p.gradient_steps % c.target_update_interval == 0) {
          backend.update_target(static_cast<float>(c.tau));
        }
      }
    }
    if (c.target_update_clock == target_clock::env_steps &&
        crossings(before, p.env_steps, c.target_update_interval) > 0) {
      backend.update_target(static_cast<float>(c.tau));
    }

    if (hooks.on_progress && crossings(before, p.env_steps, c.progress_interval) > 0) {
      refresh();
      hooks.on_progress(p);
    }
    if (hooks.on_eval && crossings(before, p.env_steps, c.eval_interval) > 0) {
      refresh();
      if (hooks.on_eval(p)) break;
    }
  }
  refresh();
  return p;
}

eval_result evaluate_greedy(q_backend& backend, vector_env& env, const std::vector<std::uint64_t>& seeds) {
  const std::size_t n = env.n_envs();
  matrix_f obs, q;
  env.reset(seeds, obs);
  vector_step step;
  std::vector<std::uint32_t> actions(n);
  std::vector<std::uint8_t> finished(n, 0);
  eval_result r;
  r.returns.assign(n, 0.0);
  std::size_t left = n;
  while (left > 0) {
    backend.q_values(obs, q);
    greedy_actions(q, actions);
    env.step(actions, step);
    for (std::size_t i = 0; i < n; ++i) {
      if (finished[i] != 0) continue;  // its later episodes do not count
      r.returns[i] += step.reward[static_cast<Eigen::Index>(i)];
      if (step.terminated[i] != 0 || step.truncated[i] != 0) {
        finished[i] = 1;
        --left;
      }
    }
    obs = step.obs;
  }
  r.mean_return = std::accumulate(r.returns.begin(), r.returns.end(), 0.0) / static_cast<double>(n);
  double var = 0.0;
  for (const double x : r.returns) var += (x - r.mean_return) * (x - r.mean_return);
  r.std_return = std::sqrt(var / static_cast<double>(n));
  return r;
}

}  // namespace cpsdrive::host::rl
