// Tests of the platoon world and the Gym-style environment (sim/include/cpsdrive/sim/world.hpp,
// platoon_env.hpp): reset, determinism, collisions, leaving the road, actions, batch, truncation and
// the IDM follower that seeds the reference driver.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <vector>

#include "cpsdrive/sim/idm.hpp"
#include "cpsdrive/sim/platoon_env.hpp"
#include "cpsdrive/sim/world.hpp"

using namespace cpsdrive::sim;

namespace {

std::size_t allocations = 0;

}  // namespace

// Counts heap allocations (the step loop must not allocate after reset). Not under AddressSanitizer,
// whose own operator new the shared C++ runtime keeps using (mixing the two is reported as a mismatch).
#if defined(__SANITIZE_ADDRESS__)
#define CPSDRIVE_COUNT_ALLOCATIONS 0
#else
#define CPSDRIVE_COUNT_ALLOCATIONS 1
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
#endif

namespace {

bool same_bits(const vehicle_state& a, const vehicle_state& b) {
  return std::memcmp(&a.x_m, &b.x_m, sizeof(double)) == 0 &&
         std::memcmp(&a.y_m, &b.y_m, sizeof(double)) == 0 &&
         std::memcmp(&a.yaw_rad, &b.yaw_rad, sizeof(double)) == 0 &&
         std::memcmp(&a.vx_mps, &b.vx_mps, sizeof(double)) == 0 &&
         std::memcmp(&a.vy_mps, &b.vy_mps, sizeof(double)) == 0 && a.gear == b.gear;
}

bool same_result(const step_result& a, const step_result& b) {
  return a.obs == b.obs && a.reward == b.reward && a.terminated == b.terminated &&
         a.truncated == b.truncated && a.info.collision == b.info.collision &&
         a.info.off_road == b.info.off_road && a.info.lane == b.info.lane;
}

// A fixed, varied action sequence (mostly straight, some weaving).
int action_at(int k) {
  constexpr std::array<int, 10> pattern{{4, 4, 5, 4, 1, 4, 7, 4, 3, 4}};
  return pattern[static_cast<std::size_t>(k) % pattern.size()];
}

// IDM follower (seed of the reference driver): IDM acceleration towards the car ahead, turned into
// pedals by accel_to_pedals, and lane keeping in the ego's lane.
vehicle_controls idm_follower(const platoon_env& env, std::size_t& hint) {
  const world& w = env.sim_world();
  const world_state& st = w.state();
  idm_params p{};
  p.desired_speed_mps = 45.0;
  p.time_headway_s = 1.0;
  p.min_gap_m = 5.0;
  p.max_accel_mps2 = 1.5;
  p.comfort_decel_mps2 = 3.0;
  const lane_neighbor ahead = w.car_ahead(w.config().ego_lane, st.ego_projection.s_m);
  const double accel =
      idm_accel_mps2(p, st.ego.vx_mps, ahead.present ? ahead.gap_m : idm_no_leader_gap_m, ahead.speed_mps);
  vehicle_controls c{};
  accel_to_pedals(w.config().ego_params, st.ego, accel, c);
  c.steer = lane_keeping_steer(w.road(), w.config().ego_params, w.config().lane_keeping, st.ego,
                               w.road().lane_center_offset_m(w.config().ego_lane), hint);
  return c;
}

}  // namespace

TEST_CASE("action table maps the nine DDQN actions and rejects others", "[sim][env]") {
  // The default levels: steer +-0.12, brake 0.2, hold throttle 0.15, accelerate 0.5.
  const vehicle_controls a0 = action_to_controls(0);
  CHECK(a0.steer == 0.12);
  CHECK(a0.brake == 0.2);
  CHECK(a0.throttle == 0.0);
  const vehicle_controls a4 = action_to_controls(4);
  CHECK(a4.steer == 0.0);
  CHECK(a4.throttle == 0.15);
  CHECK(a4.brake == 0.0);
  const vehicle_controls a8 = action_to_controls(8);
  CHECK(a8.steer == -0.12);
  CHECK(a8.throttle == 0.5);
  CHECK(action_to_controls(5).throttle == 0.5);
  CHECK(action_to_controls(6).steer == -0.12);
  CHECK_THROWS_AS(action_to_controls(-1), std::invalid_argument);
  CHECK_THROWS_AS(action_to_controls(9), std::invalid_argument);
  platoon_env env{};
  CHECK_THROWS_AS(env.step(9), std::invalid_argument);
  CHECK_THROWS_AS(env.step(-3), std::invalid_argument);
}

TEST_CASE("action levels are configurable per env and checked", "[sim][env]") {
  const action_levels coarse{0.25, 0.6, 0.2, 0.9};
  const vehicle_controls a1 = action_to_controls(1, coarse);
  CHECK(a1.steer == 0.25);
  CHECK(a1.throttle == 0.2);
  CHECK(action_to_controls(6, coarse).brake == 0.6);
  CHECK(action_to_controls(8, coarse).throttle == 0.9);
  env_config cfg{};
  cfg.actions = coarse;
  platoon_env a{cfg}, b{};
  a.reset(3);
  b.reset(3);
  step_result ra{}, rb{};
  for (int k = 0; k < 50; ++k) {
    ra = a.step(2);
    rb = b.step(2);
  }
  CHECK(ra.obs[12] != rb.obs[12]);  // steering 0.25 and 0.12 take the car to different offsets
  for (const action_levels bad : {action_levels{0.0, 0.5, 0.35, 0.8}, action_levels{0.12, 1.5, 0.35, 0.8},
                                  action_levels{0.12, 0.5, 0.8, 0.35}}) {
    env_config c{};
    c.actions = bad;
    CHECK_THROWS_AS(platoon_env{c}, std::invalid_argument);
  }
}

TEST_CASE("reset gives sixteen finite observations and the leader at the configured gap", "[sim][env]") {
  env_config cfg{};
  cfg.world.leader_gap_m = 40.0;
  platoon_env env{cfg};
  const observation obs = env.reset(7);
  REQUIRE(obs.size() == 16);
  for (float v : obs) CHECK(std::isfinite(v));
  for (std::size_t i = 0; i < 9; ++i) {
    CHECK(obs[i] >= 0.0F);
    CHECK(obs[i] <= 1.0F);
  }
  // The forward beam (index 4) sees the leader's rear: 40 m from the ego's front (clear weather's
  // beam noise is 0.05 m: allow 4 sigma).
  CHECK(obs[4] == Approx(40.0 / 200.0).margin(4 * 0.05 / 200.0));
  const world_state& st = env.sim_world().state();
  CHECK(obs[9] == Approx(st.ego.vx_mps / 50.0));
  // The start line is the end of the oval's last curve: the cars start at the curve advisory, below
  // the profile's speed.
  CHECK(st.ego.vx_mps == Approx(env.sim_world().speed_advisory().at(0.0)));
  CHECK(st.ego.vx_mps == Approx(st.leader.vx_mps));
  CHECK(st.ego.vx_mps <= leader_speed_mps(cfg.world.leader_profile, 7, 0.0));
  CHECK(obs[10] == 0.0F);
  CHECK(obs[11] > 0.0F);
  CHECK(obs[11] <= 1.0F);
  const double lane0 = env.sim_world().road().lane_center_offset_m(0);
  CHECK(obs[12] == Approx(lane0 / env.sim_world().road().half_width_m()).margin(1e-6));
  CHECK(obs[13] == Approx(0.0).margin(1e-6));
  CHECK(obs[14] == Approx(40.0 / 200.0).margin(1e-6));
  CHECK(obs[15] == Approx(0.0).margin(1e-6));
  const lane_neighbor ahead = env.sim_world().car_ahead(0, st.ego_projection.s_m);
  REQUIRE(ahead.present);
  CHECK(ahead.gap_m == Approx(40.0).margin(1e-6));
  CHECK_FALSE(st.collision);
  CHECK_FALSE(st.off_road);
  // Six traffic cars, none in the ego's lane.
  REQUIRE(st.traffic.size() == 6);
  for (const traffic_car& t : st.traffic) CHECK(t.lane != 0);
}

TEST_CASE("same seed gives bit-identical trajectories over 500 steps", "[sim][env]") {
  platoon_env a{};
  platoon_env b{};
  a.reset(42);
  b.reset(42);
  int steps = 0;
  for (int k = 0; k < 500; ++k) {
    const step_result ra = a.step(action_at(k));
    const step_result rb = b.step(action_at(k));
    REQUIRE(same_result(ra, rb));
    REQUIRE(same_bits(a.sim_world().state().ego, b.sim_world().state().ego));
    REQUIRE(same_bits(a.sim_world().state().leader, b.sim_world().state().leader));
    ++steps;
    if (ra.terminated || ra.truncated) break;
  }
  CHECK(steps > 100);
  // A reset with the same seed replays the same episode.
  const observation o1 = a.reset(42);
  const observation o2 = b.reset(42);
  CHECK(o1 == o2);
}

TEST_CASE("different seeds give different episodes", "[sim][env]") {
  platoon_env a{};
  platoon_env b{};
  a.reset(1);
  b.reset(2);
  CHECK(a.sim_world().state().traffic[0].s_m != b.sim_world().state().traffic[0].s_m);
  for (int k = 0; k < 200; ++k) {
    a.step(4);
    b.step(4);
  }
  CHECK(a.sim_world().state().leader.x_m != b.sim_world().state().leader.x_m);
  CHECK(a.current_observation() != b.current_observation());
}

TEST_CASE("full throttle straight into the leader ends in a collision", "[sim][env]") {
  env_config cfg{};
  cfg.actions.accel_throttle = 1.0;  // full throttle reaches the leader before the first curve
  platoon_env env{cfg};
  env.reset(3);
  step_result r{};
  int k = 0;
  for (; k < 3000; ++k) {
    r = env.step(5);  // straight, throttle 1
    if (r.terminated || r.truncated) break;
  }
  CHECK(r.terminated);
  CHECK_FALSE(r.truncated);
  CHECK(r.info.collision);
  CHECK_FALSE(r.info.off_road);
  CHECK(r.info.gap_m == Approx(0.0).margin(1e-9));
  CHECK(r.info.reward.crash < 0.0);
  CHECK(k < 1000);  // within 20 s
  CHECK_THROWS_AS(env.step(4), std::logic_error);
  env.reset(3);
  CHECK_NOTHROW(env.step(4));
}

TEST_CASE("steering hard off the road ends off road", "[sim][env]") {
  env_config cfg{};
  cfg.world.traffic_cars = 0;
  platoon_env env{cfg};
  env.reset(5);
  step_result r{};
  for (int k = 0; k < 1000; ++k) {
    r = env.step(6);  // right, brake 0.2: lane 0 is the rightmost, the edge is 1.85 m away
    if (r.terminated || r.truncated) break;
  }
  CHECK(r.terminated);
  CHECK(r.info.off_road);
  CHECK_FALSE(r.info.collision);
  CHECK(r.info.lane == track::off_road_lane);
  CHECK(std::abs(r.obs[12]) > 1.0F);
  CHECK(r.info.reward.crash < 0.0);
}

TEST_CASE("off road does not terminate when its flag is off", "[sim][env]") {
  env_config cfg{};
  cfg.world.traffic_cars = 0;
  cfg.world.terminate_on_off_road = false;
  platoon_env env{cfg};
  env.reset(5);
  bool seen_off_road = false;
  for (int k = 0; k < 300; ++k) {
    const step_result r = env.step(6);
    REQUIRE_FALSE(r.terminated);
    seen_off_road = seen_off_road || r.info.off_road;
  }
  CHECK(seen_off_road);
}

TEST_CASE("truncated after max episode steps", "[sim][env]") {
  env_config cfg{};
  cfg.world.max_episode_steps = 50;
  platoon_env env{cfg};
  env.reset(9);
  step_result r{};
  for (int k = 0; k < 50; ++k) {
    r = env.step(4);
    REQUIRE_FALSE(r.terminated);
    if (k < 49) REQUIRE_FALSE(r.truncated);
  }
  CHECK(r.truncated);
  CHECK(r.info.step == 50);
  CHECK(r.info.time_s == Approx(1.0));
  CHECK_THROWS_AS(env.step(4), std::logic_error);
}

TEST_CASE("a batch of four equals four single envs stepped alike", "[sim][env]") {
  const env_config cfg{};
  platoon_env_batch batch{cfg, 4};
  std::vector<platoon_env> singles(4, platoon_env{cfg});
  const std::array<std::uint64_t, 4> seeds{{11, 12, 13, 14}};
  std::array<observation, 4> obs{};
  batch.reset(seeds, obs);
  for (std::size_t i = 0; i < 4; ++i) CHECK(obs[i] == singles[i].reset(seeds[i]));
  std::array<step_result, 4> out{};
  std::array<bool, 4> done{};
  for (int k = 0; k < 300; ++k) {
    const std::array<int, 4> actions{{action_at(k), action_at(k + 1), action_at(k + 3), 4}};
    if (std::any_of(done.begin(), done.end(), [](bool d) { return d; })) break;
    batch.step(actions, out);
    for (std::size_t i = 0; i < 4; ++i) {
      const step_result single = singles[i].step(actions[i]);
      REQUIRE(same_result(out[i], single));
      done[i] = single.terminated || single.truncated;
    }
  }
  const std::array<int, 3> short_actions{{4, 4, 4}};
  CHECK_THROWS_AS(batch.step(short_actions, out), std::invalid_argument);
}

TEST_CASE("step does not allocate after reset", "[sim][env]") {
  platoon_env env{};
  env.reset(21);
  platoon_env_batch batch{env_config{}, 2};
  const std::array<std::uint64_t, 2> seeds{{1, 2}};
  std::array<observation, 2> obs{};
  batch.reset(seeds, obs);
  std::array<step_result, 2> out{};
  const std::array<int, 2> actions{{4, 3}};
  const std::size_t before = allocations;
  double sum = 0.0;
  for (int k = 0; k < 200; ++k) {
    sum += env.step(k % 2 == 0 ? 4 : 5).reward;
    batch.step(actions, out);
  }
  const std::size_t after = allocations;
  if (CPSDRIVE_COUNT_ALLOCATIONS) CHECK(after == before);
  CHECK(std::isfinite(sum));
}

TEST_CASE("boxes overlap by the separating axis test", "[sim][env]") {
  const vehicle_box a{0.0, 0.0, 0.0, 4.5, 1.8};
  CHECK(boxes_overlap(a, vehicle_box{4.4, 0.0, 0.0, 4.5, 1.8}));
  CHECK_FALSE(boxes_overlap(a, vehicle_box{4.6, 0.0, 0.0, 4.5, 1.8}));
  CHECK_FALSE(boxes_overlap(a, vehicle_box{0.0, 1.9, 0.0, 4.5, 1.8}));
  // Rotated 45 degrees: the separating axis is the rotated box's lateral normal, along which the gap
  // of the centres x / sqrt(2) must exceed (2.25 + 0.9) / sqrt(2) + 0.9 = 3.127 m: x > 4.423 m.
  CHECK(boxes_overlap(a, vehicle_box{4.40, 0.0, 0.785398, 4.5, 1.8}));
  CHECK_FALSE(boxes_overlap(a, vehicle_box{4.45, 0.0, 0.785398, 4.5, 1.8}));
  // Corner to corner: rotated box beside the first one's corner but outside it.
  CHECK_FALSE(boxes_overlap(a, vehicle_box{3.9, 2.6, 0.785398, 4.5, 1.8}));
}

TEST_CASE("IDM follower keeps following the leader for 30 s on the oval without collision", "[sim][env]") {
  // The seed of the reference driver: IDM on the gap + accel_to_pedals + Stanley lane keeping.
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    platoon_env env{};
    env.reset(seed);
    std::size_t hint = track::no_hint;
    double min_gap = 1e9;
    double max_gap = 0.0;
    double max_offset_error = 0.0;
    double max_leader_speed_error = 0.0;
    for (int k = 0; k < 1500; ++k) {
      const step_result r = env.step_controls(idm_follower(env, hint));
      REQUIRE_FALSE(r.terminated);
      REQUIRE_FALSE(r.truncated);
      REQUIRE(r.info.lane == 0);
      min_gap = std::min(min_gap, r.info.gap_m);
      max_gap = std::max(max_gap, r.info.gap_m);
      const world_state& st = env.sim_world().state();
      max_offset_error = std::max(max_offset_error, std::abs(st.ego_projection.offset_m -
                                                             env.sim_world().road().lane_center_offset_m(0)));
      if (k > 100) {
        max_leader_speed_error =
            std::max(max_leader_speed_error, std::abs(st.leader.vx_mps - st.leader_target_speed_mps));
      }
    }
    CHECK(env.sim_world().state().time_s == Approx(30.0));
    INFO("seed " << seed << " gap " << min_gap << ".." << max_gap << " offset err " << max_offset_error
                 << " leader speed err " << max_leader_speed_error);
    CHECK(min_gap > 10.0);
    CHECK(max_gap < 80.0);  // IDM equilibrium at 36 m/s (T 1 s, s0 5 m, v0 45 m/s): 53 m
    CHECK(max_offset_error < 0.4);
    CHECK(max_leader_speed_error < 0.75);
    // The ego went past the first arc (the straight is 500 m).
    CHECK(env.sim_world().state().ego.odometer_m > 900.0);
  }
}
