// Tests of the reference driver's steering (sim/include/cpsdrive/sim/lateral_control.hpp).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/lateral_control.hpp"

using namespace cpsdrive::sim;

TEST_CASE("pure pursuit lookahead is 0.1 v + 2 m", "[lateral]") {
  const pure_pursuit_params p;
  CHECK(pure_pursuit_lookahead_m(p, 0.0) == Approx(2.0).epsilon(1e-12));
  CHECK(pure_pursuit_lookahead_m(p, 35.76) == Approx(5.576).epsilon(1e-12));
  CHECK(pure_pursuit_lookahead_m(p, -5.0) == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("pure pursuit does not steer for a point straight ahead", "[lateral]") {
  const pure_pursuit_params p;
  CHECK(pure_pursuit_steer_rad(p, 10.0, 0.0) == 0.0);
  CHECK(pure_pursuit_steer_rad(p, 0.0, 0.0) == 0.0);  // degenerate point
}

TEST_CASE("pure pursuit steers left (positive) for a point to the left, by the hand value", "[lateral]") {
  const pure_pursuit_params p;  // W = 2.7 m
  // (10, 2): l^2 = 104, sin(alpha) = 2 / sqrt(104); delta = atan(2 * 2.7 * 2 / 104) = atan(0.1038462)
  //        = 0.1034753 rad.
  const double left = pure_pursuit_steer_rad(p, 10.0, 2.0);
  CHECK(left == Approx(0.1034752576).epsilon(1e-9));
  CHECK(left == Approx(std::atan(10.8 / 104.0)).epsilon(1e-12));
  CHECK(pure_pursuit_steer_rad(p, 10.0, -2.0) == Approx(-left).epsilon(1e-12));
  // A point on a circle of radius R through the rear axle gives delta = atan(W / R):
  // R = 20, point at angle 0.5 rad of arc: (20 sin 0.5, 20 (1 - cos 0.5)).
  CHECK(pure_pursuit_steer_rad(p, 20.0 * std::sin(0.5), 20.0 * (1.0 - std::cos(0.5))) ==
        Approx(std::atan(2.7 / 20.0)).epsilon(1e-12));
}

TEST_CASE("pure pursuit clamps to the maximum steer angle", "[lateral]") {
  const pure_pursuit_params p;  // max 0.5 rad
  CHECK(pure_pursuit_steer_rad(p, 0.5, 5.0) == 0.5);
  CHECK(pure_pursuit_steer_rad(p, -1.0, -0.5) == -0.5);  // point behind, to the right
  pure_pursuit_params bad;
  bad.wheelbase_m = 0.0;
  CHECK_THROWS_WITH(pure_pursuit_steer_rad(bad, 10.0, 1.0), Catch::Contains("wheelbase_m"));
}

TEST_CASE("Stanley adds the heading error and atan(k e / (v + eps)), by the hand value", "[lateral]") {
  const stanley_params p;  // k 1, eps 1 m/s
  // 0.1 + atan(0.5 / 11) = 0.1 + 0.0454233 = 0.1454233
  CHECK(stanley_steer_rad(p, 0.1, 0.5, 10.0) == Approx(0.1454232794).epsilon(1e-9));
  CHECK(stanley_steer_rad(p, 0.0, 0.0, 20.0) == 0.0);
  CHECK(stanley_steer_rad(p, -0.1, -0.5, 10.0) == Approx(-0.1454232794).epsilon(1e-9));
  // Heading error only (on the path): steer = heading error.
  CHECK(stanley_steer_rad(p, 0.2, 0.0, 10.0) == Approx(0.2).epsilon(1e-12));
  // At standstill the softening speed keeps it finite: atan(1 * 0.3 / 1).
  CHECK(stanley_steer_rad(p, 0.0, 0.3, 0.0) == Approx(std::atan(0.3)).epsilon(1e-12));
}

TEST_CASE("Stanley wraps the heading error and clamps to the maximum steer angle", "[lateral]") {
  const stanley_params p;
  CHECK(stanley_steer_rad(p, 0.1 + 2.0 * std::numbers::pi, 0.0, 10.0) == Approx(0.1).epsilon(1e-12));
  CHECK(stanley_steer_rad(p, 0.0, 100.0, 1.0) == 0.5);
  CHECK(stanley_steer_rad(p, -1.0, 0.0, 10.0) == -0.5);
  stanley_params bad;
  bad.softening_speed_mps = 0.0;
  CHECK_THROWS_AS(stanley_steer_rad(bad, 0.0, 0.1, 0.0), std::invalid_argument);
}
