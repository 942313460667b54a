// Tests of the MOBIL lane-change decision (sim/include/cpsdrive/sim/mobil.hpp, docs/sim-traffic.md).
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/mobil.hpp"

using namespace cpsdrive::sim;

TEST_CASE("MOBIL takes a clearly beneficial safe change", "[mobil]") {
  const mobil_params p;  // p 0.3, b_safe 4, a_th 0.2
  mobil_accels a;
  a.ego_before_mps2 = -1.0;
  a.ego_after_mps2 = 0.8;
  a.new_follower_before_mps2 = 0.2;
  a.new_follower_after_mps2 = -0.5;
  a.old_follower_before_mps2 = 0.0;
  a.old_follower_after_mps2 = 0.3;
  // 1.8 + 0.3 (-0.7 + 0.3) - 0.2 = 1.48
  const mobil_decision d = mobil_decide(p, a, lane_change_direction::left);
  CHECK(d.safe);
  CHECK(d.change);
  CHECK(d.incentive_mps2 == Approx(1.48).epsilon(1e-12));
}

TEST_CASE("MOBIL refuses a change that would make the new follower brake harder than b_safe", "[mobil]") {
  const mobil_params p;
  mobil_accels a;
  a.ego_before_mps2 = -3.0;
  a.ego_after_mps2 = 1.0;
  a.new_follower_after_mps2 = -4.5;
  const mobil_decision d = mobil_decide(p, a, lane_change_direction::left);
  CHECK_FALSE(d.safe);
  CHECK_FALSE(d.change);
  CHECK(d.incentive_mps2 == Approx(4.0 + 0.3 * -4.5 - 0.2).epsilon(1e-12));  // attractive, still refused
  // Exactly -b_safe is still safe.
  a.new_follower_after_mps2 = -4.0;
  CHECK(mobil_decide(p, a, lane_change_direction::left).safe);
}

TEST_CASE("MOBIL politeness turns a borderline change down", "[mobil]") {
  mobil_accels a;
  a.ego_after_mps2 = 0.5;            // ego gains 0.5
  a.new_follower_after_mps2 = -1.2;  // new follower loses 1.2 (safe)
  mobil_params p;
  p.politeness = 0.1;  // 0.5 - 0.12 - 0.2 = 0.18 > 0
  mobil_decision d = mobil_decide(p, a, lane_change_direction::left);
  CHECK(d.change);
  CHECK(d.incentive_mps2 == Approx(0.18).epsilon(1e-12));
  p.politeness = 0.3;  // 0.5 - 0.36 - 0.2 = -0.06 < 0
  d = mobil_decide(p, a, lane_change_direction::left);
  CHECK_FALSE(d.change);
  CHECK(d.safe);
  CHECK(d.incentive_mps2 == Approx(-0.06).epsilon(1e-12));
  p.politeness = 0.0;  // selfish: 0.5 - 0.2 = 0.3
  CHECK(mobil_decide(p, a, lane_change_direction::left).change);
}

TEST_CASE("MOBIL keep-right bias lowers the threshold to the right and raises it to the left", "[mobil]") {
  mobil_params p;
  p.keep_right_bias_mps2 = 0.2;
  mobil_accels a;
  a.ego_after_mps2 = 0.1;                                          // net 0.1: below a_th = 0.2 without bias
  CHECK(mobil_decide(p, a, lane_change_direction::right).change);  // 0.1 > 0.2 - 0.2
  CHECK(mobil_decide(p, a, lane_change_direction::right).incentive_mps2 == Approx(0.1).epsilon(1e-12));
  CHECK_FALSE(mobil_decide(p, a, lane_change_direction::left).change);  // 0.1 < 0.2 + 0.2
  p.keep_right_bias_mps2 = 0.0;
  CHECK_FALSE(mobil_decide(p, a, lane_change_direction::right).change);
}

TEST_CASE("MOBIL accelerations come from IDM with the gaps re-joined across the ego", "[mobil]") {
  const idm_params idm;  // v0 35.76
  lane_change_situation s;
  s.ego_speed_mps = 30.0;
  s.ego_length_m = 4.5;
  s.current_leader = {50.0, 25.0};
  s.current_follower = {10.0, 28.0};
  s.target_leader = {};  // empty lane ahead
  s.target_follower = {40.0, 30.0};
  const mobil_accels a = mobil_accelerations(idm, idm, s);
  CHECK(a.ego_before_mps2 == idm_accel_mps2(idm, 30.0, 50.0, 25.0));
  CHECK(a.ego_after_mps2 == idm_free_road_accel_mps2(idm, 30.0));
  CHECK(a.new_follower_before_mps2 == idm_free_road_accel_mps2(idm, 30.0));  // no target leader
  CHECK(a.new_follower_after_mps2 == idm_accel_mps2(idm, 30.0, 40.0, 30.0));
  CHECK(a.old_follower_before_mps2 == idm_accel_mps2(idm, 28.0, 10.0, 30.0));
  CHECK(a.old_follower_after_mps2 == idm_accel_mps2(idm, 28.0, 10.0 + 4.5 + 50.0, 25.0));
  // Hand values: free 1 - (30/35.76)^4 = 0.504670; behind the ego at 40 m, same speed:
  // s* = 2 + 45 = 47, 0.504670 - (47/40)^2 = -0.875955.
  CHECK(a.ego_after_mps2 == Approx(0.504669605).epsilon(1e-8));
  CHECK(a.new_follower_after_mps2 == Approx(-0.875955395).epsilon(1e-8));
  CHECK(a.ego_before_mps2 == Approx(-3.497971518).epsilon(1e-8));
  const mobil_decision d = mobil_decide_lane_change(mobil_params{}, idm, idm, s, lane_change_direction::left);
  CHECK(d.safe);
  CHECK(d.change);
}

TEST_CASE("MOBIL refuses to cut in right in front of a faster target-lane follower", "[mobil]") {
  const idm_params idm;
  lane_change_situation s;
  s.ego_speed_mps = 30.0;
  s.current_leader = {30.0, 25.0};
  s.target_follower = {3.0, 35.0};
  const mobil_accels a = mobil_accelerations(idm, idm, s);
  CHECK(a.new_follower_after_mps2 == -idm.max_decel_mps2);
  CHECK(a.old_follower_before_mps2 == 0.0);  // no current follower
  CHECK(a.old_follower_after_mps2 == 0.0);
  const mobil_decision d = mobil_decide_lane_change(mobil_params{}, idm, idm, s, lane_change_direction::left);
  CHECK_FALSE(d.safe);
  CHECK_FALSE(d.change);
}

TEST_CASE("MOBIL rejects negative politeness with a named error", "[mobil]") {
  mobil_params p;
  p.politeness = -0.1;
  CHECK_THROWS_WITH(mobil_decide(p, mobil_accels{}, lane_change_direction::left),
                    Catch::Contains("politeness"));
  CHECK_THROWS_AS(validate(p), std::invalid_argument);
}
