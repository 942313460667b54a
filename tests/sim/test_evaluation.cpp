// Tests of policy evaluation by the paper's metrics (sim/include/cpsdrive/sim/evaluation.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "cpsdrive/sim/evaluation.hpp"

using namespace cpsdrive::sim;

namespace {

env_config short_episodes() {
  env_config cfg{};
  cfg.world.max_episode_steps = 1000;  // 20 s
  return cfg;
}

}  // namespace

TEST_CASE("the reference driver judged against itself: similarity 1, no collision", "[sim][evaluation]") {
  platoon_env env{short_episodes()};
  reference_driver driving{};
  const controls_policy policy = [&](const platoon_env& e) { return driving.act(e.sim_world()); };
  const std::vector<std::uint64_t> seeds{1, 2, 3};
  std::vector<evaluated_episode> episodes;
  for (std::uint64_t seed : seeds) {
    // The policy's own driver starts each episode fresh, as evaluate_episode resets the reference.
    env.reset(seed);
    driving.reset(env.sim_world());
    reference_driver reference{};
    episodes.push_back(evaluate_episode(env, policy, reference, seed));
  }
  REQUIRE(episodes.size() == 3);
  for (const evaluated_episode& e : episodes) {
    CHECK(e.summary.behaviour_similarity == Approx(1.0).margin(1e-12));
    CHECK_FALSE(e.summary.collided);
    CHECK_FALSE(e.terminated);
    CHECK(e.summary.timesteps == 1000);
    CHECK(e.summary.distance_m ==
          Approx(env.sim_world().config().max_episode_steps * 0.02 * 33.0).epsilon(0.15));
    CHECK(e.summary.mean_time_headway_s > 1.0);
    CHECK(e.summary.mean_lane_centre_error_m < 0.2);
    // It follows the master car: its mean speed is the leader's to a few per cent.
    CHECK(e.summary.mean_leader_speed_mps > 25.0);
    CHECK(e.summary.speed_ratio == Approx(e.summary.mean_speed_mps / e.summary.mean_leader_speed_mps));
    CHECK(std::abs(e.summary.speed_ratio - 1.0) < 0.1);
    CHECK(e.end == "truncated");
  }
}

TEST_CASE("a braking policy is unlike the reference and slower; a swerving one crashes",
          "[sim][evaluation]") {
  platoon_env env{short_episodes()};
  const std::vector<std::uint64_t> seeds{4, 5};
  const discrete_policy brake = [](const observation&) { return 3; };
  const discrete_policy swerve = [](const observation&) { return 2; };  // steer left, accelerate
  int episodes_seen = 0;
  const evaluation_result braking = evaluate_policy(env, brake, reference_driver_params{}, seeds,
                                                    [&](std::size_t, std::size_t) { ++episodes_seen; });
  CHECK(episodes_seen == 2);
  CHECK(braking.aggregate.episodes == 2);
  CHECK(braking.aggregate.collision_rate == 0.0);
  CHECK(braking.aggregate.behaviour_similarity.mean < 0.85);
  CHECK(braking.aggregate.mean_speed_mps.mean < 15.0);
  const evaluation_result swerving = evaluate_policy(env, swerve, reference_driver_params{}, seeds);
  CHECK(swerving.aggregate.collision_rate == 1.0);
  CHECK(swerving.aggregate.timesteps.max < 1000);
  for (const evaluated_episode& e : swerving.episodes) {
    CHECK(e.terminated);
    CHECK(e.end == "off-road");
  }
  for (const evaluated_episode& e : braking.episodes) {
    CHECK(e.end == "truncated");
    // Braking from the start: far slower than the master car.
    CHECK(e.summary.speed_ratio < 0.5);
  }
}

TEST_CASE("full throttle in the lane rear-ends the master car and the end names it", "[sim][evaluation]") {
  env_config cfg = short_episodes();
  cfg.world.traffic_cars = 0;  // nothing but the leader to hit
  platoon_env env{cfg};
  reference_driver_params keep_lane{};
  keep_lane.lane_changes = false;        // it would overtake
  reference_driver steering{keep_lane};  // keeps the lane; the pedals are ours
  const controls_policy ram = [&](const platoon_env& e) {
    if (e.sim_world().state().step == 0) steering.reset(e.sim_world());
    vehicle_controls c = steering.act(e.sim_world());
    c.throttle = 1.0;
    c.brake = 0.0;
    return c;
  };
  const std::vector<std::uint64_t> seeds{11, 12};
  const evaluation_result r = evaluate_policy(env, ram, reference_driver_params{}, seeds);
  CHECK(r.aggregate.collision_rate == 1.0);
  for (const evaluated_episode& e : r.episodes) {
    CHECK(e.terminated);
    CHECK(e.end == "leader");
    CHECK(e.summary.speed_ratio > 1.0);
  }
}

TEST_CASE("evaluation is deterministic per seed", "[sim][evaluation]") {
  env_config cfg = short_episodes();
  cfg.world.conditions.random_weather = true;
  cfg.world.conditions.random_sensor_noise = true;
  platoon_env env{cfg};
  const discrete_policy hold = [](const observation& o) { return o[14] < 0.2F ? 3 : 4; };
  const std::vector<std::uint64_t> seeds{7, 8, 9};
  const evaluation_result a = evaluate_policy(env, hold, reference_driver_params{}, seeds);
  const evaluation_result b = evaluate_policy(env, hold, reference_driver_params{}, seeds);
  REQUIRE(a.episodes.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(a.episodes[i].summary.total_reward == b.episodes[i].summary.total_reward);
    CHECK(a.episodes[i].summary.behaviour_similarity == b.episodes[i].summary.behaviour_similarity);
    CHECK(a.episodes[i].summary.distance_m == b.episodes[i].summary.distance_m);
    CHECK(a.episodes[i].conditions == b.episodes[i].conditions);
  }
}
