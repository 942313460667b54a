#include "cpsdrive/host/rl/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <numeric>
#include <sstream>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"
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

struct dqn_trainer::loop {
  loop(q_backend& b, vector_env& e, const trainer_config& config, trainer_hooks h)
      : backend(b),
        env(e),
        c(config),
        hooks(std::move(h)),
        n_envs(e.n_envs()),
        explore(base::splitmix64_stream(config.seed, 1)),
        buffer(replay_config{config.buffer_size, e.n_obs(), config.prioritized, config.per_alpha, 1e-6,
                             base::splitmix64_stream(config.seed, 2).next()}),
        assembler(e.n_envs(), e.n_obs(), config.n_step, config.gamma),
        epsilon(linear_schedule::over_fraction(config.exploration_initial_eps, config.exploration_final_eps,
                                               config.exploration_fraction, config.total_timesteps)),
        beta(config.per_beta0, 1.0, config.total_timesteps),
        lr(config.train.learning_rate, config.train.learning_rate * config.learning_rate_end_fraction,
           config.total_timesteps),
        options(config.train),
        reward_scale(static_cast<float>(config.reward_scale)),
        demo_count(static_cast<std::size_t>(
            std::lround(config.demo_fraction * static_cast<double>(config.batch_size)))),
        own_count(config.batch_size - std::min(demo_count, config.batch_size - 1)),
        episode_return(e.n_envs(), 0.0),
        actions(e.n_envs()),
        random_pick(e.n_envs()) {
    // Independent streams for the envs, the exploration and the replay sampling, all from c.seed.
    std::vector<std::uint64_t> env_seeds(n_envs);
    for (std::size_t i = 0; i < n_envs; ++i) env_seeds[i] = base::splitmix64_stream(c.seed, 100 + i).next();
    env.reset(env_seeds, obs);
  }

  void pretrain_step();
  void vector_step_once();
  void refresh();

  q_backend& backend;
  vector_env& env;
  const trainer_config c;
  const trainer_hooks hooks;
  const std::size_t n_envs;
  base::splitmix64 explore;
  replay_buffer buffer;
  n_step_assembler assembler;
  const linear_schedule epsilon, beta, lr;
  train_options options;
  const float reward_scale;
  const std::size_t demo_count, own_count;
  bool stopped_by_eval = false;

  // The state a checkpoint carries (with the buffer, the assembler, the streams, the back end, the env).
  matrix_f obs;
  std::vector<double> episode_return;
  std::deque<double> recent;  // the last 100 finished episodes' returns
  train_progress p;

  // Scratch.
  matrix_f q;
  vector_step step;
  std::vector<std::uint32_t> actions;
  std::vector<std::uint8_t> random_pick;
  transition_batch batch, demo_batch, mixed;
  std::vector<std::size_t> indices, demo_indices;
  std::vector<float> own_td;
  train_report report;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  std::uint64_t steps_at_t0 = 0;  // env steps when this process started counting (resumed runs)
};

// Pre-training on demonstrations alone (DQfD's first phase): the target follows its own clock.
void dqn_trainer::loop::pretrain_step() {
  c.demonstrations->sample(c.batch_size, 1.0, demo_batch, demo_indices);
  demo_batch.expert.assign(demo_batch.actions.size(), 1);
  backend.train(demo_batch, options, report);
  ++p.pretrain_steps;
  p.td_loss = report.loss;
  p.q_mean = report.mean_q_taken;
  // No env steps yet: the interval counts these gradient steps, whatever the clock.
  if (p.pretrain_steps % c.target_update_interval == 0) backend.update_target(static_cast<float>(c.tau));
}

void dqn_trainer::loop::refresh() {
  p.epsilon = epsilon(p.env_steps);
  p.recent_mean_return = recent.empty() ? 0.0
                                        : std::accumulate(recent.begin(), recent.end(), 0.0) /
                                              static_cast<double>(recent.size());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.steps_per_second = secs > 0 ? static_cast<double>(p.env_steps - steps_at_t0) / secs : 0.0;
}

void dqn_trainer::loop::vector_step_once() {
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
    if (hooks.on_eval(p)) stopped_by_eval = true;
  }
}

dqn_trainer::dqn_trainer(q_backend& backend, vector_env& env, const trainer_config& config,
                         trainer_hooks hooks) {
  check(config, backend, env);
  loop_ = std::make_unique<loop>(backend, env, config, std::move(hooks));
}

dqn_trainer::~dqn_trainer() = default;

bool dqn_trainer::finished() const {
  return loop_->stopped_by_eval || loop_->p.env_steps >= loop_->c.total_timesteps;
}

const train_progress& dqn_trainer::progress() const {
  return loop_->p;
}

train_progress dqn_trainer::run(std::uint64_t until, const std::atomic<bool>* stop) {
  loop& l = *loop_;
  const auto stopped = [stop] { return stop != nullptr && stop->load(std::memory_order_relaxed); };
  while (l.p.pretrain_steps < l.c.pretrain_steps && !stopped()) l.pretrain_step();
  if (l.p.pretrain_steps == l.c.pretrain_steps) {
    while (!finished() && l.p.env_steps < until && !stopped()) l.vector_step_once();
  }
  l.refresh();
  return l.p;
}

namespace {
constexpr const char* checkpoint_tag = "dqnckpt";
constexpr std::uint32_t checkpoint_version = 1;

}  // namespace

std::string dqn_trainer::save_checkpoint(std::string_view user_data) const {
  const loop& l = *loop_;
  byte_writer w(checkpoint_tag, checkpoint_version);
  w.put_text(l.c.describe());
  w.put(l.c.demonstrations ? l.c.demonstrations->content_hash() : std::uint64_t{0});
  w.put(l.c.demonstrations ? l.c.demonstrations->sampling_state() : std::uint64_t{0});
  w.put(l.p.pretrain_steps);
  w.put(l.p.env_steps);
  w.put(l.p.gradient_steps);
  w.put(l.p.episodes);
  w.put(l.p.td_loss);
  w.put(l.p.q_mean);
  w.put(static_cast<std::uint8_t>(l.stopped_by_eval ? 1 : 0));
  w.put(l.explore.state());
  w.put(static_cast<std::uint64_t>(l.n_envs));
  w.put(static_cast<std::uint64_t>(l.obs.rows()));
  w.put_array(l.obs.data(), static_cast<std::size_t>(l.obs.size()));
  w.put_array(l.episode_return.data(), l.episode_return.size());
  const std::vector<double> recent(l.recent.begin(), l.recent.end());
  w.put_array(recent.data(), recent.size());
  w.put_text(l.buffer.save_state());
  w.put_text(l.assembler.save_state());
  w.put_text(l.backend.serialize());
  w.put_text(l.env.save_state());
  w.put_text(user_data);
  return w.finish();
}

std::string dqn_trainer::restore_checkpoint(std::string_view bytes) {
  loop& l = *loop_;
  byte_reader r(bytes, checkpoint_tag, checkpoint_version, "trainer checkpoint");
  const std::string saved = r.get_text("configuration");
  const std::string mine = l.c.describe();
  r.expect(saved == mine, "written by another configuration: " + first_setting_difference(saved, mine));
  const auto demo_hash = r.get<std::uint64_t>("demonstrations fingerprint");
  r.expect(demo_hash == (l.c.demonstrations ? l.c.demonstrations->content_hash() : 0),
           "written with other demonstrations");
  const auto demo_stream = r.get<std::uint64_t>("demonstration sampling stream");
  train_progress p;
  p.pretrain_steps = r.get<std::uint64_t>("pre-training steps");
  p.env_steps = r.get<std::uint64_t>("env steps");
  p.gradient_steps = r.get<std::uint64_t>("gradient steps");
  p.episodes = r.get<std::uint64_t>("episodes");
  p.td_loss = r.get<float>("TD loss");
  p.q_mean = r.get<float>("mean Q");
  r.expect(p.pretrain_steps <= l.c.pretrain_steps && p.env_steps <= l.c.total_timesteps + l.n_envs,
           "step counts beyond this configuration's");
  // 0 or 1, as saved: any other byte would be read as "stopped" and saved back as 1 (a fuzz finding).
  const auto stop_flag = r.get<std::uint8_t>("stop flag");
  r.expect(stop_flag <= 1, "a stop flag of " + std::to_string(stop_flag) + " (saved as 0 or 1)");
  const bool stopped_by_eval = stop_flag != 0;
  const auto explore = r.get<std::uint64_t>("exploration stream");
  const auto envs = r.get<std::uint64_t>("env count");
  r.expect(envs == l.n_envs,
           "a run of " + std::to_string(envs) + " envs, this run has " + std::to_string(l.n_envs));
  const auto rows = r.get<std::uint64_t>("observation size");
  r.expect(
      rows == static_cast<std::uint64_t>(l.obs.rows()),
      "observations of " + std::to_string(rows) + " inputs, this run has " + std::to_string(l.obs.rows()));
  matrix_f obs(l.obs.rows(), l.obs.cols());
  r.get_array(obs.data(), static_cast<std::size_t>(obs.size()), "observations");
  std::vector<double> episode_return(l.n_envs);
  r.get_array(episode_return.data(), episode_return.size(), "episode returns");
  const std::vector<double> recent = r.get_vector<double>(100, "recent returns");
  const std::string buffer_state = r.get_text("replay buffer");
  const std::string assembler_state = r.get_text("n-step queues");
  const std::string backend_state = r.get_text("back end");
  const std::string env_state = r.get_text("envs");
  std::string user = r.get_text("user data");
  r.finish();
  // All or nothing: the buffer and the queues are restored into copies; the back end and the env
  // (each unchanged when it refuses) are rolled back if a later part is refused.
  replay_buffer buffer = l.buffer;
  buffer.restore_state(buffer_state);
  n_step_assembler assembler = l.assembler;
  assembler.restore_state(assembler_state);
  const std::string backend_before = l.backend.serialize();
  l.backend.deserialize(backend_state);
  try {
    l.env.restore_state(env_state);
  } catch (...) {
    l.backend.deserialize(backend_before);
    throw;
  }
  l.buffer = std::move(buffer);
  l.assembler = std::move(assembler);
  if (l.c.demonstrations) l.c.demonstrations->set_sampling_state(demo_stream);
  l.explore = base::splitmix64(explore);
  l.obs = std::move(obs);
  l.episode_return = std::move(episode_return);
  l.recent.assign(recent.begin(), recent.end());
  l.stopped_by_eval = stopped_by_eval;
  l.p = p;
  l.steps_at_t0 = p.env_steps;
  l.t0 = std::chrono::steady_clock::now();
  l.refresh();
  return user;
}

train_progress train_dqn(q_backend& backend, vector_env& env, const trainer_config& c,
                         const trainer_hooks& hooks) {
  dqn_trainer trainer(backend, env, c, hooks);
  return trainer.run();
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
