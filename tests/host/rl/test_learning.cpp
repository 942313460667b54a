// The trainer end to end: determinism of a whole run, and Double DQN learning CartPole-v1 (a fixed
// seed, so the test asserts the reached return, never a time).
#include <catch2/catch.hpp>

#include "cpsdrive/host/rl/cartpole.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/trainer.hpp"

namespace rl = cpsdrive::host::rl;

namespace {
std::vector<std::uint64_t> eval_seeds(unsigned n) {
  std::vector<std::uint64_t> s(n);
  for (unsigned i = 0; i < n; ++i) s[i] = 1'000'000 + i;  // held out: the trainer's envs use other streams
  return s;
}
}  // namespace

TEST_CASE("a short training run is bit-identical when repeated and differs by seed", "[rl]") {
  auto run = [](std::uint64_t seed, bool prioritized, unsigned n_step) {
    rl::float_backend_config bc;
    bc.hidden = {16, 16};
    bc.seed = seed;
    rl::float_backend be(bc);
    rl::cartpole_vector_env env(2);
    rl::trainer_config c;
    c.total_timesteps = 3000;
    c.learning_starts = 500;
    c.train_frequency = 64;
    c.gradient_steps = 8;
    c.buffer_size = 2000;
    c.prioritized = prioritized;
    c.n_step = n_step;
    c.seed = seed;
    const rl::train_progress p = rl::train_dqn(be, env, c);
    CHECK(p.env_steps == 3000);
    // One round of 8 per multiple of 64 env steps after learning_starts: 46 - 7 rounds.
    CHECK(p.gradient_steps == (3000 / 64 - 500 / 64) * 8);
    return be.serialize();
  };
  CHECK(run(1, false, 1) == run(1, false, 1));
  CHECK(run(1, true, 3) == run(1, true, 3));
  CHECK(run(1, false, 1) != run(2, false, 1));
  CHECK(run(1, false, 1) != run(1, true, 3));
}

TEST_CASE("double dqn learns cartpole to a greedy mean of 475 over 100 episodes", "[rl]") {
  // A smaller network than RL-Zoo's [256, 256] so the test takes seconds; the full three-seed check
  // with the tuned hyperparameters is `cpsdrive-rl-cartpole` (docs/rl-trainer.md).
  rl::float_backend_config bc;
  bc.hidden = {64, 64};
  bc.seed = 1000;
  rl::float_backend be(bc);
  rl::cartpole_vector_env env(1), eval_env(100);
  rl::trainer_config c;
  c.total_timesteps = 100000;
  c.seed = 0;
  c.eval_interval = 5000;
  double best = 0;
  std::uint64_t reached_at = 0;
  rl::trainer_hooks hooks;
  hooks.on_eval = [&](const rl::train_progress& p) {
    const double mean = rl::evaluate_greedy(be, eval_env, eval_seeds(100)).mean_return;
    best = std::max(best, mean);
    if (mean >= 475.0) reached_at = p.env_steps;
    return mean >= 475.0;  // the first evaluation at the bar ends the run
  };
  rl::train_dqn(be, env, c, hooks);
  INFO("best greedy eval mean " << best << ", reached at env step " << reached_at);
  CHECK(best >= 475.0);
  CHECK(reached_at > 0);
  CHECK(reached_at <= 100000);
}

TEST_CASE("the progress hook reports env steps epsilon returns and rate at its interval", "[rl]") {
  rl::float_backend_config bc;
  bc.hidden = {8};
  rl::float_backend be(bc);
  rl::cartpole_vector_env env(2);
  rl::trainer_config c;
  c.total_timesteps = 3000;
  c.learning_starts = 500;
  c.train_frequency = 100;
  c.gradient_steps = 1;
  c.buffer_size = 1000;
  c.exploration_fraction = 0.5;  // epsilon 1 -> 0.04 over 1,500 steps
  c.progress_interval = 1000;
  std::vector<rl::train_progress> seen;
  rl::trainer_hooks hooks;
  hooks.on_progress = [&](const rl::train_progress& p) { seen.push_back(p); };
  rl::train_dqn(be, env, c, hooks);
  REQUIRE(seen.size() == 3);
  CHECK(seen[0].env_steps == 1000);
  CHECK(seen[0].epsilon == Approx(1.0 - 0.96 * 1000.0 / 1500.0));
  CHECK(seen[1].env_steps == 2000);
  CHECK(seen[1].epsilon == Approx(0.04));
  CHECK(seen[2].env_steps == 3000);
  CHECK(seen[2].gradient_steps == 3000 / 100 - 500 / 100);
  for (const rl::train_progress& p : seen) {
    CHECK(p.episodes > 0);
    // 1 per step: early (mostly random) episodes last tens of steps, none beyond the 500-step limit.
    CHECK(p.recent_mean_return > 5.0);
    CHECK(p.recent_mean_return <= 500.0);
    CHECK(p.steps_per_second > 0);
  }
}
