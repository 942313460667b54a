// Tests of the paper's reward terms (Table 1, Eqs. 6, 7, 10, 20) in sim/include/cpsdrive/sim/reward.hpp;
// every case is a worked example of docs/sim-reward-metrics.md, worked by hand in the comment.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/reward.hpp"

using namespace cpsdrive::sim;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

reward_inputs cruising(double v_mps, double target_mps) {
  reward_inputs in;
  in.ego_speed_mps = v_mps;
  in.target_speed_mps = target_mps;
  return in;
}

// Eq. 7 example B of the docs: the ego at 35 m/s closes on a car at 30 m/s, nobody accelerating,
// R = 0.02 s: (30 + 0 - 35)^2 / (2 * 1 floored) - 0 = 12.5 m, p_dist = 2 + 12.5 = 14.5 m.
reward_inputs closing_example_b(double gap_m) {
  reward_inputs in = cruising(35.0, 35.0);
  in.leader_speed_mps = 30.0;
  in.gap_m = gap_m;
  in.response_delay_s = 0.02;
  return in;
}

paper_safe_distance_inputs eq7(double v_ant, double a_ant, double v_post, double a_post, double delay_s) {
  paper_safe_distance_inputs in;
  in.anterior_speed_mps = v_ant;
  in.anterior_accel_mps2 = a_ant;
  in.posterior_speed_mps = v_post;
  in.posterior_accel_mps2 = a_post;
  in.response_delay_s = delay_s;
  return in;
}

}  // namespace

TEST_CASE("Eq. 6 ratio reading: the speed term is v over the limit and folds back above it",
          "[reward][paper]") {
  // delta1 = 1, rho1 = 0: 30/40 = 0.75, 40/40 = 1, 0/40 = 0
  CHECK(compute_reward(cruising(30.0, 40.0)).speed == Approx(0.75).margin(1e-12));
  CHECK(compute_reward(cruising(40.0, 40.0)).speed == Approx(1.0).margin(1e-12));
  CHECK(compute_reward(cruising(0.0, 40.0)).speed == 0.0);
  // above the limit f(v) = 40 - 1 * (50 - 40) = 30: 0.75; slope 2: 40 - 20 = 20: 0.5
  CHECK(compute_reward(cruising(50.0, 40.0)).speed == Approx(0.75).margin(1e-12));
  reward_weights w;
  w.overspeed_slope = 2.0;
  CHECK(compute_reward(cruising(50.0, 40.0), w).speed == Approx(0.5).margin(1e-12));
  // rho1 = 0.5, delta1 = 2: 2 * (0.75 + 0.5) = 2.5
  w = {};
  w.speed_offset = 0.5;
  w.speed_weight = 2.0;
  CHECK(compute_reward(cruising(30.0, 40.0), w).speed == Approx(2.5).margin(1e-12));
}

TEST_CASE("Eq. 6 difference reading is selectable and is in metres per second", "[reward][paper]") {
  reward_weights w;
  w.speed_form = speed_reading::difference;
  w.speed_weight = 1.0 / 40.0;
  // (30 - 40 + 0) / 40 = -0.25; standing still: -40 / 40 = -1; at the limit 0
  CHECK(compute_reward(cruising(30.0, 40.0), w).speed == Approx(-0.25).margin(1e-12));
  CHECK(compute_reward(cruising(0.0, 40.0), w).speed == Approx(-1.0).margin(1e-12));
  CHECK(compute_reward(cruising(40.0, 40.0), w).speed == Approx(0.0).margin(1e-12));
  // rho1 = v_limit makes it the ratio reading: (30 - 40 + 40) / 40 = 0.75
  w.speed_offset = 40.0;
  CHECK(compute_reward(cruising(30.0, 40.0), w).speed == Approx(0.75).margin(1e-12));
}

TEST_CASE("Eq. 7 at equal speeds without acceleration asks for no distance", "[reward][paper][eq7]") {
  // (35.7632 + 0 - 35.7632)^2 / (2 * 1) - 0 = 0
  CHECK(paper_safe_distance_raw_m(eq7(platoon_leader_speed_mps, 0.0, platoon_leader_speed_mps, 0.0, 0.02)) ==
        Approx(0.0).margin(1e-12));
}

TEST_CASE("Eq. 7 grows with the square of the speed difference", "[reward][paper][eq7]") {
  // example B: (30 - 35)^2 / (2 * 1) = 12.5
  CHECK(paper_safe_distance_raw_m(eq7(30.0, 0.0, 35.0, 0.0, 0.02)) == Approx(12.5).margin(1e-12));
}

TEST_CASE("Eq. 7 as printed asks the same distance of an opening gap unless closing_only is set",
          "[reward][paper][eq7]") {
  // the car ahead at 35 m/s pulls away from the ego at 30: (35 + 0 - 30)^2 / 2 = 12.5 as printed
  paper_safe_distance_inputs in = eq7(35.0, 0.0, 30.0, 0.0, 0.02);
  CHECK(paper_safe_distance_raw_m(in) == Approx(12.5).margin(1e-12));
  in.closing_only = true;
  CHECK(paper_safe_distance_raw_m(in) == 0.0);
  // the reward sets closing_only by default: p_dist = 2 + 0; as printed 2 + 12.5 = 14.5
  reward_inputs r = cruising(30.0, 35.0);
  r.leader_speed_mps = 35.0;
  r.gap_m = 29.0;
  CHECK(compute_reward(r).paper_safe_distance_m == Approx(2.0).margin(1e-12));
  reward_weights w;
  w.eq7_closing_only = false;
  CHECK(compute_reward(r, w).paper_safe_distance_m == Approx(14.5).margin(1e-12));
  // a closing gap is the same either way (example B)
  CHECK(compute_reward(closing_example_b(29.0)).paper_safe_distance_m ==
        compute_reward(closing_example_b(29.0), w).paper_safe_distance_m);
}

TEST_CASE("Eq. 7 with the front car braking harder and both sign readings", "[reward][paper][eq7]") {
  // example C: v_ant 25, a_ant -4, v_post 30, a_post -1, R 0.5: D = 4 - 1 = 3,
  // (25 + 4 * 0.5 - 30)^2 / 6 = 9 / 6 = 1.5; delay term 4 * 0.25 / 2 = 0.5
  paper_safe_distance_inputs in = eq7(25.0, -4.0, 30.0, -1.0, 0.5);
  CHECK(paper_safe_distance_raw_m(in) == Approx(1.0).margin(1e-12));  // minus reading: 1.5 - 0.5
  in.delay_sign = eq7_delay_sign::plus;
  CHECK(paper_safe_distance_raw_m(in) == Approx(2.0).margin(1e-12));  // plus reading: 1.5 + 0.5
}

TEST_CASE("Eq. 7 with equal decelerations uses the floored denominator", "[reward][paper][eq7]") {
  // example D: v_ant 20, v_post 25, both at -2 m/s^2, R 0.5: D = 0 -> +1 (the floor):
  // (20 + 2 * 0.5 - 25)^2 / 2 - 2 * 0.25 / 2 = 16 / 2 - 0.25 = 7.75
  paper_safe_distance_inputs in = eq7(20.0, -2.0, 25.0, -2.0, 0.5);
  CHECK(paper_safe_distance_raw_m(in) == Approx(7.75).margin(1e-12));
  CHECK(std::isfinite(paper_safe_distance_raw_m(in)));
  // floor 0.5: 16 / 1 - 0.25 = 15.75
  in.min_decel_difference_mps2 = 0.5;
  CHECK(paper_safe_distance_raw_m(in) == Approx(15.75).margin(1e-12));
  // a small negative difference keeps its sign: a_post -2.5, D = -0.5 -> -1: 16 / -2 - 0.25 = -8.25
  in = eq7(20.0, -2.0, 25.0, -2.5, 0.5);
  CHECK(paper_safe_distance_raw_m(in) == Approx(-8.25).margin(1e-12));
  // the floor must be positive
  in.min_decel_difference_mps2 = 0.0;
  CHECK_THROWS_AS(paper_safe_distance_raw_m(in), std::invalid_argument);
}

TEST_CASE("a negative Eq. 7 asks for no more than the standstill gap", "[reward][paper][eq7]") {
  // example E: the ego at 32 m/s brakes at 5 m/s^2 behind a car cruising at 30: D = 0 - 5 = -5,
  // (30 - 32)^2 / -10 - 0 = -0.4; p_dist = 2 + max(0, -0.4) = 2
  CHECK(paper_safe_distance_raw_m(eq7(30.0, 0.0, 32.0, -5.0, 0.02)) == Approx(-0.4).margin(1e-12));
  reward_inputs in = cruising(32.0, 32.0);
  in.leader_speed_mps = 30.0;
  in.ego_accel_mps2 = -5.0;
  in.gap_m = 10.0;
  const reward_terms r = compute_reward(in);
  CHECK(r.paper_safe_distance_m == Approx(2.0).margin(1e-12));
  // 1 - 2 / 10 = 0.8
  CHECK(r.distance == Approx(0.8).margin(1e-12));
}

TEST_CASE("Eq. 10 ratio reading: the distance term is 1 - p_dist over the gap clamped to -1..1",
          "[reward][paper][eq10]") {
  // p_dist = 14.5 m (example B)
  const reward_terms r = compute_reward(closing_example_b(29.0));
  CHECK(r.paper_safe_distance_m == Approx(14.5).margin(1e-12));
  CHECK(r.distance == Approx(0.5).margin(1e-12));  // 1 - 14.5 / 29
  CHECK(compute_reward(closing_example_b(14.5)).distance == Approx(0.0).margin(1e-12));
  // 1 - 14.5 / 9.6666667 = 1 - 1.5 = -0.5
  CHECK(compute_reward(closing_example_b(14.5 / 1.5)).distance == Approx(-0.5).margin(1e-12));
  // 1 - 14.5 / 5 = -1.9, clamped to -1; contact (a_dist = 0) is -1 too
  CHECK(compute_reward(closing_example_b(5.0)).distance == Approx(-1.0).margin(1e-12));
  CHECK(compute_reward(closing_example_b(0.0)).distance == Approx(-1.0).margin(1e-12));
  // no car ahead: p / infinity = 0, the full term
  CHECK(compute_reward(closing_example_b(inf)).distance == Approx(1.0).margin(1e-12));
  // delta2 = 2, rho2 = 1.2: 2 * (1.2 - 0.5) = 1.4
  reward_weights w;
  w.distance_weight = 2.0;
  w.distance_offset = 1.2;
  CHECK(compute_reward(closing_example_b(29.0), w).distance == Approx(1.4).margin(1e-12));
}

TEST_CASE("the distance term is credited only while driving unless switched off", "[reward][paper][eq10]") {
  // example B at gap 29 m (1 - 14.5/29 = 0.5) with the ego at 17.5 of 35 m/s: 0.5 * 0.5 = 0.25
  reward_inputs in = closing_example_b(29.0);
  in.ego_speed_mps = 17.5;
  in.leader_speed_mps = 12.5;  // the same 5 m/s closing speed, so p_dist stays 14.5 m
  CHECK(compute_reward(in).paper_safe_distance_m == Approx(14.5).margin(1e-12));
  CHECK(compute_reward(in).distance == Approx(0.25).margin(1e-12));
  // standing still far behind a car: nothing to earn (Eq. 10 alone would give 1 - 2/500 = 0.996)
  reward_inputs stopped = cruising(0.0, 35.0);
  stopped.gap_m = 500.0;
  CHECK(compute_reward(stopped).distance == 0.0);
  reward_weights w;
  w.distance_needs_speed = false;
  CHECK(compute_reward(stopped, w).distance == Approx(0.996).margin(1e-12));
  CHECK(compute_reward(in, w).distance == Approx(0.5).margin(1e-12));
  // a deficit is never reduced by the gate: 1 - 14.5/5 clamps to -1 at any speed
  in.gap_m = 5.0;
  CHECK(compute_reward(in).distance == Approx(-1.0).margin(1e-12));
}

TEST_CASE("Eq. 10 difference reading is selectable and scaled per metre", "[reward][paper][eq10]") {
  reward_weights w;
  w.distance_form = distance_reading::difference;
  // scale 20 m: (29 - 14.5) / 20 = 0.725; (4.5 - 14.5) / 20 = -0.5; far or none: clamped at 1
  CHECK(compute_reward(closing_example_b(29.0), w).distance == Approx(0.725).margin(1e-12));
  CHECK(compute_reward(closing_example_b(4.5), w).distance == Approx(-0.5).margin(1e-12));
  CHECK(compute_reward(closing_example_b(500.0), w).distance == Approx(1.0).margin(1e-12));
  CHECK(compute_reward(closing_example_b(inf), w).distance == Approx(1.0).margin(1e-12));
}

TEST_CASE("sign conventions: speed and distance reward, the other paper terms penalise", "[reward][paper]") {
  for (double v : {0.0, 10.0, 35.7632, 60.0}) {
    for (double gap : {3.0, 20.0, 80.0, inf}) {
      for (bool legitimate : {false, true}) {
        for (double since : {1.0, 10.0}) {
          reward_inputs in = cruising(v, platoon_leader_speed_mps);
          in.leader_speed_mps = 30.0;
          in.gap_m = gap;
          in.lane_change_started = true;
          in.lane_change_legitimate = legitimate;
          in.time_since_last_lane_change_s = since;
          in.crashed = gap < 5.0;
          in.lane_centre_offset_m = 0.5;
          const reward_terms r = compute_reward(in);
          CHECK(r.speed >= 0.0);  // between standstill and twice the limit
          // beyond p_dist: positive while moving, 0 at standstill (distance_needs_speed)
          if (gap > r.paper_safe_distance_m && v > 0.0) CHECK(r.distance > 0.0);
          if (gap > r.paper_safe_distance_m && v == 0.0) CHECK(r.distance == 0.0);
          CHECK(r.legitimate_lane_change >= 0.0);
          CHECK(r.illegitimate_lane_change <= 0.0);
          CHECK(r.irrational_lane_change <= 0.0);
          CHECK(r.crash <= 0.0);
          CHECK(r.safe_distance <= 0.0);
          CHECK(r.lane_centre <= 0.0);
        }
      }
    }
  }
}

TEST_CASE("the Eq. 20 group weights scale the terms of their group", "[reward][paper][weights]") {
  // A step that fires every term: closing example B at gap 29 (RF_dist 0.5, RSS deficit), speed 1,
  // an illegitimate change 2 s after the last (-1 and -0.5), a crash (-10), offset 0.9375 m (-0.1).
  reward_inputs in = closing_example_b(29.0);
  in.lane_change_started = true;
  in.time_since_last_lane_change_s = 2.0;
  in.crashed = true;
  in.lane_centre_offset_m = 0.9375;
  const reward_terms one = compute_reward(in);
  reward_weights w;
  w.safe_group_weight = 2.0;
  w.speed_group_weight = 3.0;
  w.legitimate_group_weight = 0.5;
  w.efficiency_group_weight = 4.0;
  const reward_terms scaled = compute_reward(in, w);
  CHECK(scaled.distance == Approx(2.0 * one.distance).margin(1e-12));
  CHECK(scaled.crash == Approx(2.0 * one.crash).margin(1e-12));
  CHECK(scaled.safe_distance == Approx(2.0 * one.safe_distance).margin(1e-12));
  CHECK(scaled.speed == Approx(3.0 * one.speed).margin(1e-12));
  CHECK(scaled.illegitimate_lane_change == Approx(0.5 * one.illegitimate_lane_change).margin(1e-12));
  CHECK(scaled.lane_centre == Approx(0.5 * one.lane_centre).margin(1e-12));
  CHECK(scaled.irrational_lane_change == Approx(4.0 * one.irrational_lane_change).margin(1e-12));
  CHECK(scaled.total == Approx(2.0 * one.safe_group + 3.0 * one.speed_group + 0.5 * one.legitimate_group +
                               4.0 * one.efficiency_group)
                            .margin(1e-12));
  // the unweighted values: 0.5, -10, speed 1, -1, -0.1, -0.5
  CHECK(one.distance == Approx(0.5).margin(1e-12));
  CHECK(one.speed == Approx(1.0).margin(1e-12));
  CHECK(one.irrational_lane_change == Approx(-0.5).margin(1e-12));
  // a zero group weight switches its group off
  w = {};
  w.efficiency_group_weight = 0.0;
  CHECK(compute_reward(in, w).irrational_lane_change == 0.0);
}

TEST_CASE("per-step reward stays O(1) and a crash is worse than any step without one",
          "[reward][paper][scale]") {
  // steady following at 80 mph, 50 m behind (beyond the RSS 46.53 m): speed 1, RF_dist 1 - 2/50 = 0.96,
  // no other term
  reward_inputs follow = cruising(platoon_leader_speed_mps, platoon_leader_speed_mps);
  follow.leader_speed_mps = platoon_leader_speed_mps;
  follow.gap_m = 50.0;
  const reward_terms steady = compute_reward(follow);
  CHECK(steady.total == Approx(1.96).margin(1e-12));
  // the discounted return of that step for ever, 1.96 / (1 - 0.99) = 196, fits the kernel's reward
  // type fixed<24,10> (+-512)
  CHECK(steady.total / (1.0 - 0.99) < 512.0);
  // the crash step of the same situation is negative and worse than the worst crash-free step (-4.7)
  follow.crashed = true;
  CHECK(compute_reward(follow).total == Approx(1.96 - 10.0).margin(1e-12));
  CHECK(compute_reward(follow).total < -4.7);
}

TEST_CASE("compute_reward rejects bad paper parameters", "[reward][paper]") {
  reward_weights w;
  w.min_decel_difference_mps2 = 0.0;
  CHECK_THROWS_AS(compute_reward(cruising(30.0, 30.0), w), std::invalid_argument);
  w = {};
  w.distance_difference_scale_m = 0.0;
  CHECK_THROWS_AS(compute_reward(cruising(30.0, 30.0), w), std::invalid_argument);
  w = {};
  w.safe_group_weight = -1.0;
  CHECK_THROWS_AS(compute_reward(cruising(30.0, 30.0), w), std::invalid_argument);
  w = {};
  w.speed_offset = std::nan("");
  CHECK_THROWS_AS(compute_reward(cruising(30.0, 30.0), w), std::invalid_argument);
  CHECK_THROWS_AS(paper_safe_distance_raw_m(eq7(-1.0, 0.0, 10.0, 0.0, 0.02)), std::invalid_argument);
  CHECK_THROWS_AS(paper_safe_distance_raw_m(eq7(10.0, 0.0, 10.0, 0.0, -0.1)), std::invalid_argument);
}
