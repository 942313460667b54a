// Tests of the Intelligent Driver Model (sim/include/cpsdrive/sim/idm.hpp, docs/sim-traffic.md).
#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/idm.hpp"

using namespace cpsdrive::sim;

namespace {

// v0 = 30 m/s, the rest the defaults: T 1.5 s, a 1, b 2, s0 2 m, delta 4.
idm_params params_v0_30() {
  idm_params p;
  p.desired_speed_mps = 30.0;
  return p;
}

}  // namespace

TEST_CASE("IDM on a free road accelerates at a from standstill and not at all at v0", "[idm]") {
  const idm_params p = params_v0_30();
  CHECK(idm_accel_mps2(p, 0.0, idm_no_leader_gap_m, 0.0) == Approx(1.0).margin(1e-15));
  CHECK(idm_accel_mps2(p, 30.0, idm_no_leader_gap_m, 0.0) == Approx(0.0).margin(1e-15));
  // a [1 - (15/30)^4] = 1 - 1/16.
  CHECK(idm_accel_mps2(p, 15.0, idm_no_leader_gap_m, 0.0) == Approx(0.9375).epsilon(1e-12));
  CHECK(idm_free_road_accel_mps2(p, 15.0) == Approx(0.9375).epsilon(1e-12));
  // The leader speed is ignored without a leader, even if it is not finite.
  CHECK(idm_accel_mps2(p, 0.0, idm_no_leader_gap_m, std::numeric_limits<double>::infinity()) ==
        Approx(1.0).margin(1e-15));
}

TEST_CASE("IDM above the desired speed brakes: at 2 v0 the free term is 1 - 16 = -15, clamped", "[idm]") {
  idm_params p = params_v0_30();
  CHECK(idm_accel_mps2(p, 33.0, idm_no_leader_gap_m, 0.0) == Approx(1.0 - std::pow(1.1, 4.0)).epsilon(1e-12));
  CHECK(idm_accel_mps2(p, 60.0, idm_no_leader_gap_m, 0.0) == -9.0);
  p.max_decel_mps2 = 20.0;
  CHECK(idm_accel_mps2(p, 60.0, idm_no_leader_gap_m, 0.0) == Approx(-15.0).epsilon(1e-12));
}

TEST_CASE("IDM desired gap is s0 + v T + v dv / (2 sqrt(a b)), never below s0", "[idm]") {
  const idm_params p = params_v0_30();
  CHECK(idm_desired_gap_m(p, 20.0, 20.0) == Approx(32.0).epsilon(1e-12));
  // 2 + 30 + 20 * 10 / (2 sqrt 2) = 32 + 70.7107
  CHECK(idm_desired_gap_m(p, 20.0, 10.0) == Approx(32.0 + 200.0 / (2.0 * std::sqrt(2.0))).epsilon(1e-12));
  // Leader pulling away fast: the dynamic part is negative and the max(0, .) keeps s0.
  CHECK(idm_desired_gap_m(p, 10.0, 40.0) == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("IDM at the equilibrium gap behind a leader at the same speed does not accelerate", "[idm]") {
  const idm_params p = params_v0_30();
  // s_e(20) = (2 + 30) / sqrt(1 - (2/3)^4) = 288 / sqrt(65) = 35.7220 m.
  const double s_e = idm_equilibrium_gap_m(p, 20.0);
  CHECK(s_e == Approx(288.0 / std::sqrt(65.0)).epsilon(1e-12));
  CHECK(s_e == Approx(35.7220).epsilon(1e-5));
  CHECK(idm_accel_mps2(p, 20.0, s_e, 20.0) == Approx(0.0).margin(1e-12));
  // Closer than s_e brakes, further away accelerates.
  CHECK(idm_accel_mps2(p, 20.0, s_e - 1.0, 20.0) < 0.0);
  CHECK(idm_accel_mps2(p, 20.0, s_e + 1.0, 20.0) > 0.0);
  // At standstill the equilibrium gap is s0; at or above v0 there is none.
  CHECK(idm_equilibrium_gap_m(p, 0.0) == Approx(2.0).epsilon(1e-12));
  CHECK(std::isinf(idm_equilibrium_gap_m(p, 30.0)));
}

TEST_CASE("IDM approaching a stopped car brakes harder than b when close", "[idm]") {
  const idm_params p = params_v0_30();
  // v 10, leader 0: s* = 2 + 15 + 100 / (2 sqrt 2) = 52.3553 m.
  // gap 40: 1 - (1/3)^4 - (52.3553/40)^2 = 0.98765 - 1.71319 = -0.72552 (gentle, below b).
  const double far = idm_accel_mps2(p, 10.0, 40.0, 0.0);
  CHECK(far == Approx(-0.725521634).epsilon(1e-8));
  CHECK(far > -p.comfort_decel_mps2);
  // gap 20: 0.98765 - (52.3553/20)^2 = 0.98765 - 6.85270 = -5.86505 (harder than b = 2).
  const double near = idm_accel_mps2(p, 10.0, 20.0, 0.0);
  CHECK(near == Approx(-5.865049499).epsilon(1e-8));
  CHECK(near < -p.comfort_decel_mps2);
  // Very close: the demand exceeds the clamp and is held at -max_decel.
  CHECK(idm_accel_mps2(p, 10.0, 5.0, 0.0) == -9.0);
}

TEST_CASE("IDM at gap 0, negative gap, NaN gap or speed 0 stays finite", "[idm]") {
  const idm_params p = params_v0_30();
  CHECK(idm_accel_mps2(p, 0.0, 0.0, 0.0) == -9.0);
  CHECK(idm_accel_mps2(p, 20.0, 0.0, 0.0) == -9.0);
  CHECK(idm_accel_mps2(p, 20.0, -3.0, 25.0) == -9.0);
  CHECK(idm_accel_mps2(p, 20.0, std::numeric_limits<double>::quiet_NaN(), 25.0) == -9.0);
  CHECK(idm_accel_mps2(p, 0.0, std::numeric_limits<double>::denorm_min(), 0.0) == -9.0);
  // Stopped at exactly s0 behind a stopped car: 1 - 0 - (2/2)^2 = 0, it stays put.
  CHECK(idm_accel_mps2(p, 0.0, 2.0, 0.0) == Approx(0.0).margin(1e-15));
  // At standstill with 4 m gap: 1 - (2/4)^2 = 0.75.
  CHECK(idm_accel_mps2(p, 0.0, 4.0, 0.0) == Approx(0.75).epsilon(1e-12));
  // A negative speed is treated as 0.
  CHECK(idm_accel_mps2(p, -1.0, 4.0, 0.0) == Approx(0.75).epsilon(1e-12));
  for (double gap = 0.0; gap < 50.0; gap += 0.25)
    for (double v = 0.0; v < 45.0; v += 1.5) {
      const double acc = idm_accel_mps2(p, v, gap, 0.0);
      REQUIRE(std::isfinite(acc));
      REQUIRE(acc >= -p.max_decel_mps2);
      REQUIRE(acc <= p.max_accel_mps2);
    }
}

TEST_CASE("IDM rejects v0 <= 0 and other invalid parameters with a named error", "[idm]") {
  idm_params p = params_v0_30();
  p.desired_speed_mps = 0.0;
  CHECK_THROWS_WITH(idm_accel_mps2(p, 10.0, 20.0, 10.0), Catch::Contains("desired_speed_mps"));
  CHECK_THROWS_AS(idm_free_road_accel_mps2(p, 10.0), std::invalid_argument);
  p = params_v0_30();
  p.comfort_decel_mps2 = -1.0;
  CHECK_THROWS_WITH(idm_accel_mps2(p, 10.0, 20.0, 10.0), Catch::Contains("comfort_decel_mps2"));
  p = params_v0_30();
  p.delta = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(validate(p), Catch::Contains("delta"));
  CHECK_NOTHROW(validate(idm_params{}));
}
