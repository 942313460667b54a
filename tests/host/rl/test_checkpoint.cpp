// Trainer checkpoints (dqn_trainer::save_checkpoint / restore_checkpoint): a run stopped anywhere,
// saved, and resumed in a new trainer (new back end, new envs) ends with the same bytes as the run that
// never stopped, on both back ends, with prioritized replay, n-step returns and demonstrations; and a
// checkpoint that is corrupt, truncated or of another configuration is refused by name.
#include <catch2/catch.hpp>

#include <atomic>
#include <memory>
#include <string>

#include "cpsdrive/host/rl/cartpole.hpp"
#include "cpsdrive/host/rl/demonstrations.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/kernel_networks.hpp"
#include "cpsdrive/host/rl/n_step.hpp"
#include "cpsdrive/host/rl/platoon_vector_env.hpp"
#include "cpsdrive/host/rl/trainer.hpp"

using namespace cpsdrive::host::rl;
namespace sim = cpsdrive::sim;

namespace {

trainer_config cartpole_config(bool prioritized, unsigned n_step) {
  trainer_config c;
  c.total_timesteps = 3000;
  c.learning_starts = 400;
  c.train_frequency = 16;
  c.gradient_steps = 2;
  c.buffer_size = 1500;  // wraps: the ring's write position matters
  c.prioritized = prioritized;
  c.n_step = n_step;
  c.seed = 5;
  c.progress_interval = 0;
  return c;
}

std::unique_ptr<float_backend> cartpole_net() {
  float_backend_config bc;
  bc.hidden = {16, 16};
  bc.seed = 9;
  return std::make_unique<float_backend>(bc);
}

// The run without a stop, and the run stopped at `stop_at` env steps, saved and resumed in new objects:
// the back ends' final states.
std::pair<std::string, std::string> straight_and_resumed(const trainer_config& c, std::uint64_t stop_at) {
  auto straight_net = cartpole_net();
  cartpole_vector_env straight_env(3);
  dqn_trainer straight(*straight_net, straight_env, c);
  straight.run();
  CHECK(straight.finished());

  std::string checkpoint;
  {
    auto net = cartpole_net();
    cartpole_vector_env env(3);
    dqn_trainer first(*net, env, c);
    first.run(stop_at);
    CHECK_FALSE(first.finished());
    CHECK(first.progress().env_steps >= stop_at);
    checkpoint = first.save_checkpoint("user bytes");
  }
  auto net = cartpole_net();
  cartpole_vector_env env(3);
  dqn_trainer resumed(*net, env, c);
  CHECK(resumed.restore_checkpoint(checkpoint) == "user bytes");
  resumed.run();
  CHECK(resumed.progress().env_steps == straight.progress().env_steps);
  CHECK(resumed.progress().gradient_steps == straight.progress().gradient_steps);
  CHECK(resumed.progress().episodes == straight.progress().episodes);
  CHECK(resumed.progress().recent_mean_return == straight.progress().recent_mean_return);
  return {straight_net->serialize(), net->serialize()};
}

}  // namespace

TEST_CASE("a resumed cartpole run ends bit-identical to the uninterrupted one", "[rl][checkpoint]") {
  for (const bool per : {false, true}) {
    for (const unsigned n : {1u, 3u}) {
      // Before learning starts, mid-learning, and one vector step before the end.
      for (const std::uint64_t stop_at : {std::uint64_t{200}, std::uint64_t{1700}, std::uint64_t{2997}}) {
        const auto [straight, resumed] = straight_and_resumed(cartpole_config(per, n), stop_at);
        CHECK(straight == resumed);
      }
    }
  }
}

TEST_CASE("the stop flag halts the run at a step boundary and run() goes on from there", "[rl][checkpoint]") {
  const trainer_config c = cartpole_config(false, 1);
  auto a = cartpole_net();
  cartpole_vector_env env_a(3);
  dqn_trainer straight(*a, env_a, c);
  straight.run();

  auto b = cartpole_net();
  cartpole_vector_env env_b(3);
  dqn_trainer stopped(*b, env_b, c);
  std::atomic<bool> stop{true};
  const train_progress p = stopped.run(UINT64_MAX, &stop);
  CHECK(p.env_steps == 0);  // asked to stop before the first step
  stop = false;
  stopped.run(1000, &stop);
  stopped.run();
  CHECK(a->serialize() == b->serialize());
}

TEST_CASE("a resumed run with demonstrations on the fixed-point back end ends bit-identical",
          "[rl][checkpoint][demos]") {
  sim::env_config env_cfg{};
  env_cfg.world.max_episode_steps = 80;
  record_options o;
  o.steps = 160;
  const demonstration_set set = record_demonstrations(env_cfg, o);
  network_options net;
  net.backend = backend_kind::fixed_kernel;
  net.seed = 4;
  trainer_config c;
  c.total_timesteps = 300;
  c.learning_starts = 60;
  c.train_frequency = 4;
  c.batch_size = 8;
  c.buffer_size = 500;
  c.tau = 0.01;
  c.target_update_clock = target_clock::gradient_steps;
  c.target_update_interval = 1;
  c.reward_scale = 0.01;
  c.pretrain_steps = 10;
  c.demo_fraction = 0.25;
  c.train.learning_rate = 1e-3f;
  c.train.max_grad_norm = 0.0f;
  c.train.margin = 0.05f;
  c.train.margin_weight = 1.0f;
  c.progress_interval = 0;
  c.seed = 2;
  // stop_at: 0 = no stop; else stop when env_steps reach stop_at - 1 (so 1: right after pre-training);
  // flag_stop: the stop flag set before the first step (nothing done yet).
  const auto demonstrations = [&] {
    replay_buffer demos(replay_config{set.transitions(), 16, false, 0.6, 1e-6, 3});
    fill_demonstration_buffer(set, sim::action_levels{}, 0.99f, 0.01f, demos);
    return demos;
  };
  const auto run = [&](std::uint64_t stop_at, bool flag_stop) {
    replay_buffer demos = demonstrations();
    c.demonstrations = &demos;
    std::unique_ptr<q_backend> backend = make_network(net);
    platoon_vector_env env(env_cfg, 2);
    dqn_trainer t(*backend, env, c);
    if (stop_at == 0 && !flag_stop) {
      t.run();
      return backend->serialize();
    }
    if (flag_stop) {
      const std::atomic<bool> stop{true};
      CHECK(t.run(UINT64_MAX, &stop).pretrain_steps == 0);
    } else {
      t.run(stop_at - 1);
    }
    const std::string checkpoint = t.save_checkpoint();
    // A new everything, the demonstrations refilled from the set (their sampling stream restored).
    replay_buffer demos2 = demonstrations();
    c.demonstrations = &demos2;
    std::unique_ptr<q_backend> backend2 = make_network(net);
    platoon_vector_env env2(env_cfg, 2);
    dqn_trainer resumed(*backend2, env2, c);
    resumed.restore_checkpoint(checkpoint);
    resumed.run();
    return backend2->serialize();
  };
  const std::string straight = run(0, false);
  CHECK(run(0, false) == straight);
  CHECK(run(171, false) == straight);  // mid-episode for both envs (80-step episodes, 2 envs: 85 each)
  CHECK(run(1, false) == straight);    // after pre-training, before any env step
  CHECK(run(0, true) == straight);     // before anything
}

TEST_CASE("a corrupt, truncated or foreign checkpoint is refused by name and changes nothing",
          "[rl][checkpoint]") {
  const trainer_config c = cartpole_config(true, 3);
  auto net = cartpole_net();
  cartpole_vector_env env(3);
  dqn_trainer t(*net, env, c);
  t.run(900);
  const std::string good = t.save_checkpoint();
  const std::string backend_before = net->serialize();
  const std::string env_before = env.save_state();

  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  CHECK_THROWS_WITH(t.restore_checkpoint(flipped),
                    Catch::Contains("trainer checkpoint") && Catch::Contains("checksum mismatch"));
  CHECK_THROWS_WITH(t.restore_checkpoint(good.substr(0, good.size() - 100)),
                    Catch::Contains("checksum mismatch"));
  CHECK_THROWS_WITH(t.restore_checkpoint(env_before), Catch::Contains("wrong tag"));
  CHECK_THROWS_WITH(t.restore_checkpoint(""), Catch::Contains("too short"));

  trainer_config other = c;
  other.train.learning_rate = 1e-4f;
  auto net2 = cartpole_net();
  cartpole_vector_env env2(3);
  dqn_trainer t2(*net2, env2, other);
  CHECK_THROWS_WITH(t2.restore_checkpoint(good),
                    Catch::Contains("another configuration") && Catch::Contains("learning_rate="));
  cartpole_vector_env env4(4);
  auto net4 = cartpole_net();
  dqn_trainer t4(*net4, env4, c);
  CHECK_THROWS_WITH(t4.restore_checkpoint(good), Catch::Contains("envs"));
  // Nothing of the refusing trainers' own runs changed.
  CHECK(net->serialize() == backend_before);
  CHECK(env.save_state() == env_before);
  CHECK(t.progress().env_steps >= 900);
}

TEST_CASE("replay and n-step state round-trip exactly and refuse another shape", "[rl][checkpoint]") {
  replay_buffer a(replay_config{5, 2, true, 0.6, 1e-6, 11});
  float s[2] = {1.0f, 2.0f}, n[2] = {3.0f, 4.0f};
  for (int k = 0; k < 7; ++k) {  // wraps once
    s[0] = static_cast<float>(k);
    a.add(s, static_cast<std::uint32_t>(k % 3), 0.5f * static_cast<float>(k), n, k == 6, 0.99f);
  }
  transition_batch batch;
  std::vector<std::size_t> idx;
  a.sample(3, 0.5, batch, idx);
  a.update_priorities(idx, {0.1f, 2.0f, 0.7f});
  replay_buffer b(replay_config{5, 2, true, 0.6, 1e-6, 99});
  b.restore_state(a.save_state());
  CHECK(b.save_state() == a.save_state());
  CHECK(b.write_position() == a.write_position());
  CHECK(b.content_hash() == a.content_hash());
  transition_batch ba, bb;
  std::vector<std::size_t> ia, ib;
  a.sample(4, 0.7, ba, ia);
  b.sample(4, 0.7, bb, ib);
  CHECK(ia == ib);
  CHECK(ba.weights.isApprox(bb.weights, 0.0f));
  replay_buffer uniform(replay_config{5, 2, false, 0.6, 1e-6, 1});
  CHECK_THROWS_WITH(uniform.restore_state(a.save_state()), Catch::Contains("prioritized buffer"));
  replay_buffer wider(replay_config{5, 3, true, 0.6, 1e-6, 1});
  CHECK_THROWS_WITH(wider.restore_state(a.save_state()), Catch::Contains("states of 2 inputs"));

  n_step_assembler q1(2, 2, 3, 0.9), q2(2, 2, 3, 0.9), q3(2, 2, 4, 0.9);
  replay_buffer out1(replay_config{10, 2, false, 0.6, 1e-6, 1}),
      out2(replay_config{10, 2, false, 0.6, 1e-6, 1});
  q1.push(0, s, 1, 1.0f, n, false, false, out1);
  q1.push(1, n, 2, 2.0f, s, false, false, out1);
  q2.restore_state(q1.save_state());
  CHECK(q2.pending(0) == 1);
  // The same pushes after the restore emit the same transitions.
  for (int k = 0; k < 3; ++k) {
    q1.push(0, s, 0, 0.5f, n, false, false, out1);
    q2.push(0, s, 0, 0.5f, n, false, false, out2);
  }
  CHECK(out1.size() == out2.size());
  CHECK(out1.reward(0) == out2.reward(0));
  CHECK_THROWS_WITH(q3.restore_state(q1.save_state()), Catch::Contains("n = 3"));
}
