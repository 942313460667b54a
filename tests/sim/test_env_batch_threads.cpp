// The batch on worker threads (platoon_env_batch, sim/src/worker_pool.hpp): results bit-identical
// whatever the thread count, bad requests rejected before any env steps.
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "cpsdrive/sim/platoon_env.hpp"

namespace {

using namespace cpsdrive::sim;

bool same_double(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Everything a step returns, bit for bit, plus the ego's pose.
bool identical(const step_result& a, const step_result& b) {
  return a.obs == b.obs && same_double(a.reward, b.reward) && a.terminated == b.terminated &&
         a.truncated == b.truncated && a.info.collision == b.info.collision &&
         a.info.off_road == b.info.off_road && same_double(a.info.gap_m, b.info.gap_m) &&
         same_double(a.info.speed_mps, b.info.speed_mps) && a.info.lane == b.info.lane &&
         a.info.step == b.info.step && same_double(a.info.reward.total, b.info.reward.total);
}

struct run_record {
  std::vector<step_result> results;
  std::vector<double> ego_x;
};

// Steps a batch of `count` envs on `threads` threads for `steps` steps: per-env varied actions,
// an env whose episode ends is reset with a new seed. Random conditions and cut-ins, so that every
// env does different work.
run_record run_batch(std::size_t count, std::size_t threads, int steps) {
  env_config cfg{};
  cfg.world.conditions.random_weather = true;
  cfg.world.conditions.random_sensor_noise = true;
  cfg.world.conditions.random_sudden_lane_changes = true;
  cfg.world.max_episode_steps = 150;
  platoon_env_batch batch{cfg, count, threads};
  REQUIRE(batch.threads() == threads);
  std::vector<std::uint64_t> seeds(count);
  for (std::size_t i = 0; i < count; ++i) seeds[i] = 100 + i;
  std::vector<observation> obs(count);
  batch.reset(seeds, obs);
  std::vector<int> actions(count);
  std::vector<step_result> out(count);
  run_record rec;
  std::uint64_t next_seed = 1000;
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < count; ++i) {
      constexpr std::array<int, 8> pattern{{4, 5, 4, 1, 4, 7, 3, 4}};
      actions[i] = pattern[(static_cast<std::size_t>(k) + 3 * i) % pattern.size()];
    }
    batch.step(actions, out);
    for (std::size_t i = 0; i < count; ++i) {
      rec.results.push_back(out[i]);
      rec.ego_x.push_back(batch.env(i).sim_world().state().ego.x_m);
      if (out[i].terminated || out[i].truncated) batch.env(i).reset(next_seed++);
    }
  }
  return rec;
}

}  // namespace

TEST_CASE("batch results are bit-identical on 1, 2 and 3 threads", "[sim][env][batch][determinism]") {
  constexpr std::size_t count = 7;  // not a multiple of 2 or 3: uneven blocks
  constexpr int steps = 400;        // several episodes of 150 steps per env
  const run_record one = run_batch(count, 1, steps);
  for (const std::size_t threads : {std::size_t{2}, std::size_t{3}}) {
    INFO("threads " << threads);
    const run_record many = run_batch(count, threads, steps);
    REQUIRE(many.results.size() == one.results.size());
    for (std::size_t j = 0; j < one.results.size(); ++j) {
      INFO("step " << j / count << ", env " << j % count);
      REQUIRE(identical(many.results[j], one.results[j]));
      REQUIRE(same_double(many.ego_x[j], one.ego_x[j]));
    }
  }
  // The envs really differ from one another (the comparison above is not of seven copies).
  CHECK_FALSE(identical(one.results[0], one.results[1]));
}

TEST_CASE("batch thread count is clamped to [1, size]", "[sim][env][batch]") {
  const env_config cfg{};
  CHECK(platoon_env_batch{cfg, 2, 8}.threads() == 2);
  CHECK(platoon_env_batch{cfg, 3, 0}.threads() == 1);
  CHECK(platoon_env_batch{cfg, 3}.threads() == 1);
}

TEST_CASE("a bad batch request steps no env, whatever the threads", "[sim][env][batch]") {
  const env_config cfg{};
  platoon_env_batch batch{cfg, 4, 2};
  const std::array<std::uint64_t, 4> seeds{{1, 2, 3, 4}};
  std::array<observation, 4> obs{};
  batch.reset(seeds, obs);
  std::array<step_result, 4> out{};
  const std::array<int, 4> bad_action{{4, 4, 4, 9}};
  CHECK_THROWS_WITH(batch.step(bad_action, out), Catch::Contains("action 9 of env 3"));
  for (std::size_t i = 0; i < 4; ++i) CHECK(batch.env(i).sim_world().state().step == 0);

  // An env whose episode is over: reported by index, nobody steps.
  env_config short_cfg{};
  short_cfg.world.max_episode_steps = 1;
  platoon_env_batch short_batch{short_cfg, 3, 3};
  const std::array<std::uint64_t, 3> s3{{1, 2, 3}};
  std::array<observation, 3> o3{};
  short_batch.reset(s3, o3);
  std::array<step_result, 3> out3{};
  const std::array<int, 3> hold{{4, 4, 4}};
  short_batch.step(hold, out3);  // every episode truncates after one step
  short_batch.env(0).reset(7);
  short_batch.env(2).reset(8);
  CHECK_THROWS_WITH(short_batch.step(hold, out3), Catch::Contains("env 1's episode is over"));
  CHECK(short_batch.env(0).sim_world().state().step == 0);
  CHECK(short_batch.env(2).sim_world().state().step == 0);
}
