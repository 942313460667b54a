// Demonstrations (host/include/cpsdrive/host/rl/demonstrations.hpp): recorded from the reference driver
// in turn per weather and labelled with the nearest actions, written and read back exactly, refused by
// name when corrupt or recorded under other action levels, and used by the trainer (pre-training and a
// share of each batch) deterministically.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "cpsdrive/base/read_file.hpp"
#include "cpsdrive/host/rl/demonstrations.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/platoon_vector_env.hpp"
#include "cpsdrive/host/rl/trainer.hpp"
#include "cpsdrive/sim/reference_driver.hpp"

using namespace cpsdrive;
using namespace cpsdrive::host::rl;

namespace {

sim::env_config short_env() {
  sim::env_config c;
  c.world.max_episode_steps = 120;
  return c;
}

struct temp_dir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("cpsdrive-demos-" + std::to_string(::getpid()));
  temp_dir() { std::filesystem::create_directories(path); }
  ~temp_dir() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST_CASE("demonstrations are the reference driver labelled with the nearest actions", "[rl][demos]") {
  record_options o;
  o.steps = 300;
  const demonstration_set set = record_demonstrations(short_env(), o);
  REQUIRE(set.transitions() == 300);
  REQUIRE(set.episodes.size() == 3);  // 120 + 120 + 60 steps
  CHECK(set.episodes[0].sky == sim::weather::clear);
  CHECK(set.episodes[1].sky == sim::weather::rain);
  CHECK(set.episodes[2].sky == sim::weather::fog);
  CHECK(set.episodes[2].steps() == 60);
  // Replaying episode 1 with the reference driver gives the same observations and labels.
  const demonstration_episode& e = set.episodes[1];
  sim::env_config c = short_env();
  c.world.conditions.fixed_weather = sim::weather::rain;
  sim::platoon_env env(c);
  sim::reference_driver driver{};
  sim::observation obs = env.reset(e.seed);
  driver.reset(env.sim_world());
  for (std::size_t t = 0; t < e.steps(); ++t) {
    for (std::size_t k = 0; k < sim::observation_size; ++k) REQUIRE(e.observations[t * 16 + k] == obs[k]);
    const sim::vehicle_controls u = driver.act(env.sim_world());
    REQUIRE(e.actions[t] == sim::nearest_action(u, c.actions));
    const sim::step_result r = env.step_controls(u);
    REQUIRE(e.rewards[t] == static_cast<float>(r.reward));
    obs = r.obs;
  }
  CHECK_FALSE(e.terminated);
}

TEST_CASE("demonstrations round trip through a file and a damaged file is refused by name", "[rl][demos]") {
  temp_dir dir;
  record_options o;
  o.steps = 150;
  const demonstration_set set = record_demonstrations(short_env(), o);
  const std::string path = (dir.path / "d.bin").string();
  write_demonstrations(path, set);
  const demonstration_set back = read_demonstrations(path);
  REQUIRE(back.episodes.size() == set.episodes.size());
  for (std::size_t k = 0; k < set.episodes.size(); ++k) {
    CHECK(back.episodes[k].seed == set.episodes[k].seed);
    CHECK(back.episodes[k].observations == set.episodes[k].observations);
    CHECK(back.episodes[k].actions == set.episodes[k].actions);
    CHECK(back.episodes[k].rewards == set.episodes[k].rewards);
  }
  std::string bytes = base::read_file(path, "test");
  const auto refused = [&](const std::string& content, const std::string& why) {
    const std::string p = (dir.path / "bad.bin").string();
    std::ofstream(p, std::ios::binary) << content;
    try {
      (void)read_demonstrations(p);
      FAIL("accepted: " << why);
    } catch (const std::runtime_error& err) {
      INFO(err.what());
      CHECK(std::string(err.what()).find(p) != std::string::npos);
      CHECK(std::string(err.what()).find(why) != std::string::npos);
    }
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  refused(flipped, "checksum mismatch");
  refused(bytes.substr(0, 9), "truncated");
  refused("not a demonstrations file at all", "wrong tag");
  CHECK_THROWS_WITH(read_demonstrations((dir.path / "missing.bin").string()), Catch::Contains("cannot open"));
  CHECK_THROWS_WITH(read_demonstrations(dir.path.string()), Catch::Contains("is a directory"));
}

TEST_CASE("demonstrations fill a buffer only under their own action levels", "[rl][demos]") {
  record_options o;
  o.steps = 100;
  const demonstration_set set = record_demonstrations(short_env(), o);
  replay_buffer buffer(replay_config{100, 12, false, 0.6, 1e-6, 1});
  fill_demonstration_buffer(set, sim::action_levels{}, 0.99f, 0.5f, buffer);
  CHECK(buffer.size() == 100);
  transition_batch b;
  std::vector<std::size_t> idx;
  buffer.sample(4, 1.0, b, idx);
  CHECK(b.states.rows() == 12);  // the paper's inputs: the leading 12 of 16
  sim::action_levels other{};
  other.steer = 0.25;
  replay_buffer again(replay_config{100, 16, false, 0.6, 1e-6, 1});
  CHECK_THROWS_WITH(fill_demonstration_buffer(set, other, 0.99f, 1.0f, again),
                    Catch::Contains("other action levels"));
  replay_buffer small(replay_config{10, 16, false, 0.6, 1e-6, 1});
  CHECK_THROWS_WITH(fill_demonstration_buffer(set, sim::action_levels{}, 0.99f, 1.0f, small),
                    Catch::Contains("too small"));
}

TEST_CASE(
    "training with demonstrations is deterministic and pre-training pulls the greedy actions to the labels",
    "[rl][demos]") {
  record_options o;
  o.steps = 600;
  const demonstration_set set = record_demonstrations(short_env(), o);
  const auto run = [&](std::uint64_t pretrain) {
    replay_buffer demos(replay_config{set.transitions(), 16, false, 0.6, 1e-6, 3});
    fill_demonstration_buffer(set, sim::action_levels{}, 0.99f, 0.01f, demos);
    float_backend_config fc;
    fc.n_inputs = 16;
    fc.n_actions = 9;
    fc.hidden = {32, 32};
    fc.seed = 1;
    auto backend = std::make_unique<float_backend>(fc);
    platoon_vector_env env(short_env(), 2);
    trainer_config c;
    c.total_timesteps = 400;
    c.learning_starts = 100;
    c.train_frequency = 4;
    c.gradient_steps = 1;
    c.batch_size = 32;
    c.buffer_size = 1000;
    c.reward_scale = 0.01;
    c.demonstrations = &demos;
    c.pretrain_steps = pretrain;
    c.demo_fraction = 0.25;
    c.train.margin = 0.05f;
    c.train.margin_weight = 1.0f;
    c.progress_interval = 0;
    const train_progress p = train_dqn(*backend, env, c);
    CHECK(p.pretrain_steps == pretrain);
    return backend;
  };
  const auto a = run(300), b = run(300);
  CHECK(a->serialize() == b->serialize());
  // After pre-training, the network's greedy actions agree with most demonstration labels, and the
  // large-margin loss J_E on the demonstrations is nearly zero (the labels here are mostly "straight,
  // hold", which an untrained network may also pick, so it is no yardstick).
  const auto measure = [&](q_backend& net, double& agree, double& margin_loss) {
    std::size_t same = 0, n = 0;
    double je = 0;
    matrix_f s(16, 1), q;
    for (const demonstration_episode& e : set.episodes) {
      for (std::size_t t = 0; t < e.steps(); t += 5, ++n) {
        for (Eigen::Index k = 0; k < 16; ++k) s(k, 0) = e.observations[t * 16 + static_cast<std::size_t>(k)];
        net.q_values(s, q);
        Eigen::Index best = 0;
        double best_margin = -1e30;
        for (Eigen::Index k = 0; k < 9; ++k) {
          best = q(k, 0) > q(best, 0) ? k : best;
          best_margin =
              std::max(best_margin, static_cast<double>(q(k, 0)) + (k == e.actions[t] ? 0.0 : 0.05));
        }
        same += best == e.actions[t] ? 1 : 0;
        je += best_margin - q(e.actions[t], 0);
      }
    }
    agree = static_cast<double>(same) / static_cast<double>(n);
    margin_loss = je / static_cast<double>(n);
  };
  float_backend_config fc;
  fc.n_inputs = 16;
  fc.n_actions = 9;
  fc.hidden = {32, 32};
  fc.seed = 1;
  float_backend untrained(fc);
  double agree_trained = 0, je_trained = 0, agree_untrained = 0, je_untrained = 0;
  measure(*a, agree_trained, je_trained);
  measure(untrained, agree_untrained, je_untrained);
  CHECK(agree_trained > 0.8);
  CHECK(je_trained < 0.25 * 0.05);  // the labels lead by most of the margin of 0.05
  (void)agree_untrained;
  (void)je_untrained;
}
