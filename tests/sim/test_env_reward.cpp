// Tests of what platoon_env adds for the paper (docs/sim-env.md): the 12-input observation layout
// beside the 16-input one, the Eq. 9 accelerations and the response delay fed to the reward, and the
// switch between the paper's reward and the previous one.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "cpsdrive/sim/platoon_env.hpp"

using namespace cpsdrive::sim;

namespace {

// Mostly straight with some braking and weaving, so speeds, lanes and gaps change.
int varied_action(int k) {
  constexpr std::array<int, 12> pattern{{4, 5, 5, 4, 1, 4, 7, 3, 3, 4, 5, 4}};
  return pattern[static_cast<std::size_t>(k) % pattern.size()];
}

bool same_float_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("the paper's 12-input layout equals the first 12 entries of the 16-input one",
          "[sim][env][layout]") {
  env_config paper_cfg{};
  paper_cfg.layout = observation_layout::paper_12;
  platoon_env wide{env_config{}};
  platoon_env paper{paper_cfg};
  CHECK(wide.active_observation_size() == 16);
  CHECK(paper.active_observation_size() == 12);
  CHECK(observation_size_of(observation_layout::default_16) == observation_size);
  CHECK(observation_size_of(observation_layout::paper_12) == 12);

  for (std::uint64_t seed : {3u, 17u}) {
    observation a = wide.reset(seed);
    observation b = paper.reset(seed);
    for (int k = 0; k < 400; ++k) {
      for (std::size_t i = 0; i < 12; ++i) CHECK(same_float_bits(a[i], b[i]));
      for (std::size_t i = 12; i < observation_size; ++i) CHECK(b[i] == 0.0F);
      const step_result ra = wide.step(varied_action(k));
      const step_result rb = paper.step(varied_action(k));
      // the layout changes what the agent sees, never the world or the reward
      CHECK(ra.reward == rb.reward);
      CHECK(ra.info.speed_mps == rb.info.speed_mps);
      a = ra.obs;
      b = rb.obs;
      if (ra.terminated || ra.truncated) break;
    }
  }
}

TEST_CASE("a batch in the paper's layout reports 12 inputs and fills only those",
          "[sim][env][layout][batch]") {
  env_config cfg{};
  cfg.layout = observation_layout::paper_12;
  platoon_env_batch batch(cfg, 3, 2);
  CHECK(batch.active_observation_size() == 12);
  CHECK(platoon_env_batch(env_config{}, 2).active_observation_size() == 16);
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::vector<observation> obs(3);
  batch.reset(seeds, obs);
  std::vector<int> actions{4, 5, 3};
  std::vector<step_result> out(3);
  batch.step(actions, out);
  for (const step_result& r : out) {
    for (std::size_t i = 12; i < observation_size; ++i) CHECK(r.obs[i] == 0.0F);
    CHECK(r.obs[9] > 0.0F);  // the speed input is there
  }
}

TEST_CASE("the env's accelerations are finite differences of speed over the control step",
          "[sim][env][reward]") {
  // No traffic: the car ahead is always the leader, so both differences can be checked (Eqs. 8-9).
  env_config cfg{};
  cfg.world.traffic_cars = 0;
  platoon_env env{cfg};
  env.reset(5);
  double ego_before = env.sim_world().state().ego.vx_mps;
  double leader_before = env.sim_world().state().leader.vx_mps;
  for (int k = 0; k < 300; ++k) {
    const step_result r = env.step(varied_action(k));
    const world_state& st = env.sim_world().state();
    // (v(R + dR) - v(R)) / dR, dR = 20 ms
    CHECK(r.info.ego_accel_mps2 == Approx((st.ego.vx_mps - ego_before) / control_step_s).margin(1e-9));
    CHECK(r.info.ahead_accel_mps2 ==
          Approx((st.leader.vx_mps - leader_before) / control_step_s).margin(1e-9));
    ego_before = st.ego.vx_mps;
    leader_before = st.leader.vx_mps;
    if (r.terminated || r.truncated) break;
  }
}

TEST_CASE("the response delay is the actuation delay plus one step unless configured", "[sim][env][reward]") {
  env_config cfg{};
  cfg.world.traffic_cars = 0;
  {
    platoon_env env{cfg};
    // no actuation delay: the command acts from the next step, 1 * 20 ms
    CHECK(env.step(4).info.response_delay_s == Approx(0.02).margin(1e-15));
  }
  cfg.world.conditions.actuation_delay_steps = 3;
  {
    platoon_env env{cfg};
    // (3 + 1) * 20 ms = 80 ms
    CHECK(env.step(4).info.response_delay_s == Approx(0.08).margin(1e-15));
  }
  cfg.response_delay_s = 0.3;
  {
    platoon_env env{cfg};
    CHECK(env.step(4).info.response_delay_s == 0.3);
  }
  cfg.response_delay_s = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(platoon_env{cfg}, std::invalid_argument);
}

TEST_CASE("the env computes the paper's reward by default and the previous one on request",
          "[sim][env][reward]") {
  env_config previous_cfg{};
  previous_cfg.reward.form = reward_form::previous;
  platoon_env paper{env_config{}};
  platoon_env previous{previous_cfg};
  paper.reset(9);
  previous.reset(9);
  int following_steps = 0;
  for (int k = 0; k < 500; ++k) {
    const step_result a = paper.step(varied_action(k));
    const step_result b = previous.step(varied_action(k));
    CHECK(b.info.reward.distance == 0.0);
    // the paper's default weights are all 1, so it is the previous reward plus RF_dist
    CHECK(a.reward == Approx(b.reward + a.info.reward.distance).margin(1e-12));
    if (std::isfinite(a.info.gap_m) && a.info.gap_m > a.info.reward.paper_safe_distance_m) {
      CHECK(a.info.reward.distance > 0.0);
      ++following_steps;
    }
    if (a.terminated || a.truncated) break;
  }
  CHECK(following_steps > 100);
}
