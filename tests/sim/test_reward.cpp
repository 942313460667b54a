// Tests of the reward terms (sim/include/cpsdrive/sim/reward.hpp, docs/sim-reward-metrics.md).
// Every expected value is worked by hand in the comment next to it.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/reward.hpp"

using namespace cpsdrive::sim;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A step with no car ahead, on the lane centre, no lane change, no crash, at speed v of target vt.
reward_inputs cruising(double v_mps, double target_mps) {
  reward_inputs in;
  in.ego_speed_mps = v_mps;
  in.target_speed_mps = target_mps;
  return in;
}

// Example A of the docs: both cars at 30 m/s, no acceleration, both brake at 6 m/s^2, 0.5 s delay,
// 2 m standstill gap: d_safe = 2 + 30*0.5 + 900/12 - 900/12 = 17 m.
reward_inputs following_example_a(double gap_m) {
  reward_inputs in = cruising(30.0, 30.0);
  in.gap_m = gap_m;
  in.leader_speed_mps = 30.0;
  in.ego_brake_mps2 = 6.0;
  in.leader_brake_mps2 = 6.0;
  in.response_delay_s = 0.5;
  return in;
}

}  // namespace

TEST_CASE("the platoon leader's speed is 80 mph in metres per second", "[reward]") {
  // 80 * 0.44704 = 35.7632
  CHECK(platoon_leader_speed_mps == Approx(35.7632).margin(1e-12));
  CHECK(reward_inputs{}.target_speed_mps == platoon_leader_speed_mps);
}

TEST_CASE("safe distance at equal speeds is the delay travel plus the standstill gap", "[reward][safe]") {
  safe_distance_inputs in;
  in.follower_speed_mps = 30.0;
  in.leader_speed_mps = 30.0;
  in.follower_brake_mps2 = 6.0;
  in.leader_brake_mps2 = 6.0;
  in.response_delay_s = 0.5;
  in.min_gap_m = 2.0;
  // 2 + 30*0.5 + 30^2/12 - 30^2/12 = 17
  CHECK(safe_distance_m(in) == Approx(17.0).margin(1e-12));
}

TEST_CASE("safe distance counts the follower's acceleration during the response delay", "[reward][safe]") {
  safe_distance_inputs in;
  in.follower_speed_mps = 20.0;
  in.follower_accel_mps2 = 1.0;
  in.follower_brake_mps2 = 5.0;
  in.leader_speed_mps = 10.0;
  in.leader_brake_mps2 = 5.0;
  in.response_delay_s = 1.0;
  in.min_gap_m = 2.0;
  // delay: 20*1 + 0.5*1*1 = 20.5 m, speed after delay 21 m/s; 21^2/10 = 44.1; 10^2/10 = 10
  // 2 + 20.5 + 44.1 - 10 = 56.6
  CHECK(safe_distance_m(in) == Approx(56.6).margin(1e-12));
  // Braking during the delay is not credited: a_f = -3 counts as 0.
  // 2 + 20 + 400/10 - 10 = 52
  in.follower_accel_mps2 = -3.0;
  CHECK(safe_distance_m(in) == Approx(52.0).margin(1e-12));
}

TEST_CASE("safe distance never drops below the standstill gap when the leader is faster", "[reward][safe]") {
  safe_distance_inputs in;
  in.follower_speed_mps = 10.0;
  in.leader_speed_mps = 30.0;
  in.follower_brake_mps2 = 6.0;
  in.leader_brake_mps2 = 6.0;
  in.response_delay_s = 0.5;
  in.min_gap_m = 2.0;
  // 5 + 100/12 - 900/12 = -61.67 < 0, so d_safe = d_min = 2
  CHECK(safe_distance_m(in) == Approx(2.0).margin(1e-12));
}

TEST_CASE("safe distance with the default parameters at 80 mph behind the leader", "[reward][safe]") {
  safe_distance_inputs in;
  in.follower_speed_mps = platoon_leader_speed_mps;
  in.leader_speed_mps = platoon_leader_speed_mps;
  // 2 + 35.7632*0.5 + 35.7632^2/12 - 35.7632^2/16 = 2 + 17.8816 + 1279.00647/48 = 46.52757
  CHECK(safe_distance_m(in) == Approx(46.52757).margin(1e-5));
}

TEST_CASE("safe distance rejects impossible inputs", "[reward][safe]") {
  safe_distance_inputs in;
  in.follower_brake_mps2 = 0.0;
  CHECK_THROWS_AS(safe_distance_m(in), std::invalid_argument);
  in = {};
  in.follower_speed_mps = -1.0;
  CHECK_THROWS_AS(safe_distance_m(in), std::invalid_argument);
  in = {};
  in.response_delay_s = std::nan("");
  CHECK_THROWS_AS(safe_distance_m(in), std::invalid_argument);
}

TEST_CASE("the speed term is maximal at the target speed", "[reward][speed]") {
  // 1 - |35.7632 - 35.7632| / 35.7632 = 1
  CHECK(compute_reward(cruising(platoon_leader_speed_mps, platoon_leader_speed_mps)).speed == 1.0);
  const double at_target = compute_reward(cruising(40.0, 40.0)).speed;
  for (double v : {0.0, 20.0, 39.0, 41.0, 60.0, 200.0}) {
    CHECK(compute_reward(cruising(v, 40.0)).speed < at_target);
  }
}

TEST_CASE("the speed term falls linearly with the relative speed error and is clamped at -1",
          "[reward][speed]") {
  // 1 - |30 - 40| / 40 = 0.75 ; 1 - |50 - 40| / 40 = 0.75 (symmetric)
  CHECK(compute_reward(cruising(30.0, 40.0)).speed == Approx(0.75).margin(1e-12));
  CHECK(compute_reward(cruising(50.0, 40.0)).speed == Approx(0.75).margin(1e-12));
  // standing still: 1 - 40/40 = 0
  CHECK(compute_reward(cruising(0.0, 40.0)).speed == Approx(0.0).margin(1e-12));
  // 1 - 80/40 = -1 at three times the target; 1 - 120/40 = -2 clamps to -1
  CHECK(compute_reward(cruising(120.0, 40.0)).speed == Approx(-1.0).margin(1e-12));
  CHECK(compute_reward(cruising(160.0, 40.0)).speed == Approx(-1.0).margin(1e-12));
  // scaled by the weight: 2 * 0.75 = 1.5
  reward_weights w;
  w.speed_weight = 2.0;
  CHECK(compute_reward(cruising(30.0, 40.0), w).speed == Approx(1.5).margin(1e-12));
}

TEST_CASE("a gap shorter than the safe distance is penalised in proportion to the deficit", "[reward][gap]") {
  // d_safe = 17 m (example A)
  const reward_terms half = compute_reward(following_example_a(8.5));
  CHECK(half.safe_distance_m == Approx(17.0).margin(1e-12));
  // -1 * (17 - 8.5) / 17 = -0.5
  CHECK(half.safe_distance == Approx(-0.5).margin(1e-12));
  // touching: -1 * (17 - 0) / 17 = -1
  CHECK(compute_reward(following_example_a(0.0)).safe_distance == Approx(-1.0).margin(1e-12));
  // exactly the safe distance or more: no penalty
  CHECK(compute_reward(following_example_a(17.0)).safe_distance == 0.0);
  CHECK(compute_reward(following_example_a(100.0)).safe_distance == 0.0);
  // no car ahead (+infinity): no penalty
  CHECK(compute_reward(following_example_a(inf)).safe_distance == 0.0);
  // closer is always worse
  CHECK(compute_reward(following_example_a(4.0)).safe_distance < half.safe_distance);
}

TEST_CASE("a legitimate lane change earns a bonus and an illegitimate one a penalty", "[reward][lane]") {
  reward_inputs in = cruising(30.0, 30.0);
  in.lane_change_started = true;
  in.time_since_last_lane_change_s = 10.0;  // > 5 s: not irrational
  in.lane_change_legitimate = true;
  const reward_terms legit = compute_reward(in);
  CHECK(legit.legitimate_lane_change == Approx(0.2).margin(1e-12));
  CHECK(legit.illegitimate_lane_change == 0.0);
  CHECK(legit.irrational_lane_change == 0.0);
  // total: speed 1 + RF_dist 1 (no car ahead) + 0.2 = 2.2 (1.2 before RF_dist, issue 10)
  CHECK(legit.total == Approx(2.2).margin(1e-12));

  in.lane_change_legitimate = false;
  const reward_terms illegit = compute_reward(in);
  CHECK(illegit.legitimate_lane_change == 0.0);
  CHECK(illegit.illegitimate_lane_change == Approx(-1.0).margin(1e-12));
  CHECK(illegit.irrational_lane_change == 0.0);
  // total: 1 + 1 - 1 = 1
  CHECK(illegit.total == Approx(1.0).margin(1e-12));
  CHECK(illegit.total < legit.total);
}

TEST_CASE("lane changes too close together are irrational and earn no bonus", "[reward][lane]") {
  reward_inputs in = cruising(30.0, 30.0);
  in.lane_change_started = true;
  in.lane_change_legitimate = true;
  in.time_since_last_lane_change_s = 2.0;  // < 5 s
  const reward_terms soon = compute_reward(in);
  CHECK(soon.irrational_lane_change == Approx(-0.5).margin(1e-12));
  CHECK(soon.legitimate_lane_change == 0.0);
  // illegitimate and too soon: -1 - 0.5 = -1.5 in lane-change terms
  in.lane_change_legitimate = false;
  const reward_terms soon_bad = compute_reward(in);
  CHECK(soon_bad.illegitimate_lane_change + soon_bad.irrational_lane_change == Approx(-1.5).margin(1e-12));
  // exactly at the interval is not 'too soon'
  in.lane_change_legitimate = true;
  in.time_since_last_lane_change_s = 5.0;
  CHECK(compute_reward(in).irrational_lane_change == 0.0);
  // first lane change of the episode (+infinity since the last) is never irrational
  in.time_since_last_lane_change_s = inf;
  CHECK(compute_reward(in).irrational_lane_change == 0.0);
}

TEST_CASE("no lane-change term is paid on a step without a lane change", "[reward][lane]") {
  reward_inputs in = cruising(30.0, 30.0);
  in.time_since_last_lane_change_s = 0.1;
  in.lane_change_legitimate = false;
  const reward_terms r = compute_reward(in);
  CHECK(r.legitimate_lane_change == 0.0);
  CHECK(r.illegitimate_lane_change == 0.0);
  CHECK(r.irrational_lane_change == 0.0);
}

TEST_CASE("a crash dominates every other term", "[reward][crash]") {
  // Best possible step with a crash: speed 1, RF_dist 1 (no car ahead), safe gap 0, legitimate change
  // 0.2, centred: 2.2 - 10 = -7.8
  reward_inputs best = cruising(30.0, 30.0);
  best.lane_change_started = true;
  best.lane_change_legitimate = true;
  best.crashed = true;
  const reward_terms crash = compute_reward(best);
  CHECK(crash.crash == Approx(-10.0).margin(1e-12));
  CHECK(crash.total == Approx(-7.8).margin(1e-12));
  // Worst possible step without a crash: speed -1 (3x target), touching (RF_dist -1, safe gap -1),
  // illegitimate and irrational change (-1.5), a lane off centre (-0.2): -4.7 > -7.8
  reward_inputs worst = following_example_a(0.0);
  worst.ego_speed_mps = 90.0;
  worst.target_speed_mps = 30.0;
  worst.lane_change_started = true;
  worst.time_since_last_lane_change_s = 0.0;
  worst.lane_centre_offset_m = 3.75;
  const reward_terms no_crash = compute_reward(worst);
  CHECK(no_crash.distance == Approx(-1.0).margin(1e-12));
  CHECK(no_crash.total == Approx(-4.7).margin(1e-12));
  CHECK(crash.total < no_crash.total);
}

TEST_CASE("the lane-centre term grows with the offset up to half a lane", "[reward][lane_centre]") {
  reward_inputs in = cruising(30.0, 30.0);
  CHECK(compute_reward(in).lane_centre == 0.0);
  // -0.2 * 0.9375 / 1.875 = -0.1 ; sign of the offset does not matter
  in.lane_centre_offset_m = 0.9375;
  CHECK(compute_reward(in).lane_centre == Approx(-0.1).margin(1e-12));
  in.lane_centre_offset_m = -0.9375;
  CHECK(compute_reward(in).lane_centre == Approx(-0.1).margin(1e-12));
  // beyond half a lane: clamped at -0.2
  in.lane_centre_offset_m = -3.0;
  CHECK(compute_reward(in).lane_centre == Approx(-0.2).margin(1e-12));
}

TEST_CASE("the total is the sum of the terms (worked example of the docs)", "[reward]") {
  // speed 30/40 = 0.75; Eq. 7 at equal speeds and no acceleration: 0, so p_dist = 2 m and
  // RF_dist = (1 - 2/8.5) * min(1, 30/40) = 13/17 * 3/4 = 39/68; RSS d_safe 17 m with gap 8.5 m:
  // -0.5; legitimate change: +0.2; offset 0.9375 m: -0.1. Total 0.35 + 39/68 = 0.9235294.
  reward_inputs in = following_example_a(8.5);
  in.target_speed_mps = 40.0;
  in.lane_change_started = true;
  in.lane_change_legitimate = true;
  in.time_since_last_lane_change_s = 10.0;
  in.lane_centre_offset_m = 0.9375;
  const reward_terms r = compute_reward(in);
  CHECK(r.speed == Approx(0.75).margin(1e-12));
  CHECK(r.paper_safe_distance_m == Approx(2.0).margin(1e-12));
  CHECK(r.distance == Approx(39.0 / 68.0).margin(1e-12));
  CHECK(r.safe_distance == Approx(-0.5).margin(1e-12));
  CHECK(r.legitimate_lane_change == Approx(0.2).margin(1e-12));
  CHECK(r.lane_centre == Approx(-0.1).margin(1e-12));
  CHECK(r.total == Approx(0.35 + 39.0 / 68.0).margin(1e-12));
  CHECK(r.total == Approx(r.speed + r.distance + r.safe_distance + r.legitimate_lane_change +
                          r.illegitimate_lane_change + r.irrational_lane_change + r.crash + r.lane_centre)
                       .margin(1e-15));
  // The groups of Eq. 20: safe = 39/68 - 0.5, speed 0.75, legitimate 0.2 - 0.1, efficiency 0.
  CHECK(r.safe_group == Approx(39.0 / 68.0 - 0.5).margin(1e-12));
  CHECK(r.speed_group == Approx(0.75).margin(1e-12));
  CHECK(r.legitimate_group == Approx(0.1).margin(1e-12));
  CHECK(r.efficiency_group == 0.0);
  CHECK(r.total ==
        Approx(r.safe_group + r.speed_group + r.legitimate_group + r.efficiency_group).margin(1e-15));
}

TEST_CASE("the previous reward form has no RF_dist and keeps the old worked total", "[reward]") {
  // The same step as the worked example without RF_dist: 0.75 - 0.5 + 0.2 - 0.1 = 0.35.
  reward_inputs in = following_example_a(8.5);
  in.target_speed_mps = 40.0;
  in.lane_change_started = true;
  in.lane_change_legitimate = true;
  in.time_since_last_lane_change_s = 10.0;
  in.lane_centre_offset_m = 0.9375;
  reward_weights w;
  w.form = reward_form::previous;
  w.safe_group_weight = 5.0;  // ignored: the previous form had no group weights
  const reward_terms r = compute_reward(in, w);
  CHECK(r.distance == 0.0);
  CHECK(r.safe_distance == Approx(-0.5).margin(1e-12));
  CHECK(r.total == Approx(0.35).margin(1e-12));
}

TEST_CASE("compute_reward rejects inputs outside the documented ranges", "[reward]") {
  reward_inputs in = cruising(30.0, 30.0);
  in.target_speed_mps = 0.0;
  CHECK_THROWS_AS(compute_reward(in), std::invalid_argument);
  in = cruising(30.0, 30.0);
  in.gap_m = -1.0;
  CHECK_THROWS_AS(compute_reward(in), std::invalid_argument);
  in = cruising(30.0, 30.0);
  in.gap_m = std::nan("");
  CHECK_THROWS_AS(compute_reward(in), std::invalid_argument);
  in = cruising(-1.0, 30.0);
  CHECK_THROWS_AS(compute_reward(in), std::invalid_argument);
  reward_weights w;
  w.crash_penalty = -10.0;
  CHECK_THROWS_AS(compute_reward(cruising(30.0, 30.0), w), std::invalid_argument);
  w = {};
  w.lane_half_width_m = 0.0;
  CHECK_THROWS_AS(compute_reward(cruising(30.0, 30.0), w), std::invalid_argument);
}
