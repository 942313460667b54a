// Tests of the vehicle dynamics (sim/include/cpsdrive/sim/vehicle.hpp, docs/sim-vehicle.md).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/vehicle.hpp"

using namespace cpsdrive::sim;

namespace {

constexpr double g = standard_gravity_mps2;
constexpr double substep_s = 0.002;

double wheelbase_m(const vehicle_params& p) {
  return p.cg_to_front_axle_m + p.cg_to_rear_axle_m;
}

// Closed form of dv/dt = -(mu g + Crr g + k v^2) from v0 to rest, k = 0.5 rho CdA / m.
double closed_form_braking_distance_m(const vehicle_params& p, double mu, double v0_mps) {
  const double k = 0.5 * p.air_density_kgpm3 * p.drag_area_m2 / p.mass_kg;
  const double c = mu * g + p.rolling_resistance * g;
  return std::log(1.0 + k * v0_mps * v0_mps / c) / (2.0 * k);
}

// Full brake from v0 in neutral until the car stops; returns the distance travelled.
double simulated_braking_distance_m(const vehicle_params& p, const road_surface& road, double v0_mps) {
  vehicle_state s;
  s.vx_mps = v0_mps;
  vehicle_controls c;
  c.brake = 1.0;
  c.shifting = gear_mode::manual;
  c.gear_request = 0;
  for (int i = 0; i < 100000 && s.vx_mps > 0.0; ++i) s = vehicle_step(p, road, s, c, substep_s);
  REQUIRE(s.vx_mps == 0.0);
  return s.x_m;
}

bool bits_equal(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool bits_equal(const vehicle_state& a, const vehicle_state& b) {
  return bits_equal(a.x_m, b.x_m) && bits_equal(a.y_m, b.y_m) && bits_equal(a.yaw_rad, b.yaw_rad) &&
         bits_equal(a.vx_mps, b.vx_mps) && bits_equal(a.vy_mps, b.vy_mps) &&
         bits_equal(a.yaw_rate_radps, b.yaw_rate_radps) && a.gear == b.gear &&
         bits_equal(a.engine_rpm, b.engine_rpm) && bits_equal(a.steer_rad, b.steer_rad) &&
         bits_equal(a.wheel_rotation_rad, b.wheel_rotation_rad) && bits_equal(a.odometer_m, b.odometer_m) &&
         bits_equal(a.accel_long_mps2, b.accel_long_mps2) && bits_equal(a.accel_lat_mps2, b.accel_lat_mps2);
}

bool all_finite(const vehicle_state& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.yaw_rad) &&
         std::isfinite(s.vx_mps) && std::isfinite(s.vy_mps) && std::isfinite(s.yaw_rate_radps) &&
         std::isfinite(s.engine_rpm) && std::isfinite(s.accel_long_mps2) && std::isfinite(s.accel_lat_mps2);
}

struct circle_run {
  double max_abs_accel_lat_mps2 = 0.0;
  double speed_mps = 0.0;       // mean over the last seconds
  double yaw_rate_radps = 0.0;  // mean over the last seconds
  double curvature_1pm = 0.0;   // heading change per distance over the last seconds
  double accel_lat_mps2 = 0.0;  // mean over the last seconds
};

// Constant steer for a kinematic radius radius_m, speed held near v_mps by a proportional
// throttle/brake controller, automatic gearbox. Measures over the last `measure_s` seconds.
circle_run run_circle(const vehicle_params& p, const road_surface& road, double v_mps, double steer_rad,
                      double duration_s = 15.0, double measure_s = 3.0) {
  vehicle_state s;
  s.vx_mps = v_mps;
  s.gear = 3;
  vehicle_controls c;
  c.steer = steer_rad / p.max_steer_rad;
  const int steps = static_cast<int>(std::lround(duration_s / control_step_s));
  const int measure_from = steps - static_cast<int>(std::lround(measure_s / control_step_s));
  circle_run out;
  double yaw0 = 0.0, odo0 = 0.0;
  int n = 0;
  for (int i = 0; i < steps; ++i) {
    const double err = v_mps - s.vx_mps;
    c.throttle = std::clamp(1.0 * err, 0.0, 1.0);
    c.brake = std::clamp(-0.2 * err, 0.0, 1.0);
    for (int k = 0; k < substeps_per_control_step; ++k) {
      s = vehicle_step(p, road, s, c, substep_s);
      out.max_abs_accel_lat_mps2 = std::max(out.max_abs_accel_lat_mps2, std::abs(s.accel_lat_mps2));
    }
    if (i == measure_from) {
      yaw0 = s.yaw_rad;
      odo0 = s.odometer_m;
    }
    if (i > measure_from) {
      out.speed_mps += std::hypot(s.vx_mps, s.vy_mps);
      out.yaw_rate_radps += s.yaw_rate_radps;
      out.accel_lat_mps2 += s.accel_lat_mps2;
      ++n;
    }
  }
  out.speed_mps /= n;
  out.yaw_rate_radps /= n;
  out.accel_lat_mps2 /= n;
  out.curvature_1pm = (s.yaw_rad - yaw0) / (s.odometer_m - odo0);
  return out;
}

}  // namespace

TEST_CASE("full braking from 36 m/s stops within 0.5% of the closed-form distance on dry and wet roads",
          "[sim][vehicle]") {
  const vehicle_params p;
  for (const road_surface& road : {dry_road, wet_road}) {
    const double expected = closed_form_braking_distance_m(p, road.mu, 36.0);
    const double simulated = simulated_braking_distance_m(p, road, 36.0);
    INFO(road.name << ": simulated " << simulated << " m, closed form " << expected << " m");
    CHECK(simulated == Approx(expected).epsilon(0.005));
  }
  CHECK(closed_form_braking_distance_m(p, 1.0, 36.0) == Approx(64.17).margin(0.01));
}

TEST_CASE("the wet stopping distance is longer than the dry one by about the friction ratio",
          "[sim][vehicle]") {
  const vehicle_params p;
  const double dry = simulated_braking_distance_m(p, dry_road, 36.0);
  const double wet = simulated_braking_distance_m(p, wet_road, 36.0);
  const double ratio = wet / dry;
  INFO("wet/dry = " << ratio);
  // Friction alone would give 1/0.7 = 1.43; drag and rolling resistance (equal on both) pull it down.
  CHECK(ratio > 1.35);
  CHECK(ratio < 1.0 / 0.7);
  CHECK(ratio ==
        Approx(closed_form_braking_distance_m(p, 0.7, 36.0) / closed_form_braking_distance_m(p, 1.0, 36.0))
            .epsilon(0.005));
}

TEST_CASE("a weak brake pedal below the friction limit decelerates by the brake force, not by mu g",
          "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  s.vx_mps = 10.0;
  vehicle_controls c;
  c.brake = 0.25;  // 4500 N
  c.shifting = gear_mode::manual;
  s = vehicle_step(p, dry_road, s, c, substep_s);
  const double drag_n = 0.5 * p.air_density_kgpm3 * p.drag_area_m2 * 100.0;
  const double expected =
      -(0.25 * p.max_brake_force_n + drag_n + p.rolling_resistance * p.mass_kg * g) / p.mass_kg;
  CHECK(s.accel_long_mps2 == Approx(expected).epsilon(1e-9));
}

TEST_CASE("lateral acceleration on a steady circle never exceeds mu g on dry and wet roads",
          "[sim][vehicle]") {
  const vehicle_params p;
  const double radius_m = 40.0;
  const double steer_rad = std::atan(wheelbase_m(p) / radius_m);
  for (const road_surface& road : {dry_road, wet_road}) {
    double max_seen = 0.0;
    for (double v : {5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0}) {
      const circle_run run = run_circle(p, road, v, steer_rad);
      INFO(road.name << " v=" << v << " max|ay|=" << run.max_abs_accel_lat_mps2);
      CHECK(run.max_abs_accel_lat_mps2 <= road.mu * g * (1.0 + 1e-9));
      max_seen = std::max(max_seen, run.max_abs_accel_lat_mps2);
    }
    // The limit is reached, not merely respected.
    INFO(road.name << " max|ay| over all speeds = " << max_seen);
    CHECK(max_seen > 0.95 * road.mu * g);
  }
}

TEST_CASE("taken too fast into a curve the car slides: yaw rate below v/R and the path radius grows",
          "[sim][vehicle]") {
  const vehicle_params p;
  const double radius_m = 40.0;
  const double steer_rad = std::atan(wheelbase_m(p) / radius_m);
  for (const road_surface& road : {dry_road, wet_road}) {
    const double v_limit = std::sqrt(road.mu * g * radius_m);  // 19.8 m/s dry, 16.6 m/s wet
    // Well below the limit: close to the kinematic request.
    const circle_run slow = run_circle(p, road, 6.0, steer_rad);
    CHECK(slow.yaw_rate_radps == Approx(slow.speed_mps / radius_m).epsilon(0.05));
    // Beyond it: saturated lateral acceleration, yaw rate well below v/R, wider path.
    const double v = 1.4 * v_limit;
    const circle_run fast = run_circle(p, road, v, steer_rad);
    INFO(road.name << " v=" << fast.speed_mps << " r=" << fast.yaw_rate_radps
                   << " v/R=" << fast.speed_mps / radius_m << " ay=" << fast.accel_lat_mps2
                   << " path radius=" << 1.0 / fast.curvature_1pm);
    CHECK(fast.yaw_rate_radps < 0.8 * fast.speed_mps / radius_m);
    CHECK(1.0 / fast.curvature_1pm > 1.5 * radius_m);
    CHECK(fast.accel_lat_mps2 > 0.9 * road.mu * g);
    CHECK(fast.accel_lat_mps2 <= road.mu * g * (1.0 + 1e-9));
  }
}

TEST_CASE("at low speed and moderate steer the path curvature matches the kinematic bicycle tan(delta)/L",
          "[sim][vehicle]") {
  const vehicle_params p;
  const double steer_rad = 0.1;
  const double kinematic = std::tan(steer_rad) / wheelbase_m(p);
  for (double v : {1.0, 2.5, 5.0}) {  // kinematic, blended and dynamic regimes
    const circle_run run = run_circle(p, dry_road, v, steer_rad, 30.0, 10.0);
    INFO("v=" << v << " curvature=" << run.curvature_1pm << " kinematic=" << kinematic);
    CHECK(run.curvature_1pm == Approx(kinematic).epsilon(0.03));
  }
}

TEST_CASE("full throttle in sixth gear reaches a top speed above 80 mph with the rpm within idle..redline",
          "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  s.vx_mps = 30.0;
  vehicle_controls c;
  c.throttle = 1.0;
  c.shifting = gear_mode::manual;
  c.gear_request = 6;
  for (int i = 0; i < 15000; ++i) {  // 300 s
    s = vehicle_control_step(p, dry_road, s, c);
    REQUIRE(s.engine_rpm >= p.idle_rpm);
    REQUIRE(s.engine_rpm <= p.redline_rpm);
  }
  INFO("top speed " << s.vx_mps << " m/s at " << s.engine_rpm << " rpm");
  CHECK(s.gear == 6);
  CHECK(s.vx_mps > 35.8);
  CHECK(std::abs(s.accel_long_mps2) < 0.01);  // settled at the top speed
  // Power balance at the top speed: wheel force = drag + rolling resistance.
  const double wheel_n = engine_torque_nm(p, s.engine_rpm) * p.gear_ratios[5] * p.final_drive_ratio *
                         p.driveline_efficiency / p.wheel_radius_m;
  const double resist_n =
      0.5 * p.air_density_kgpm3 * p.drag_area_m2 * s.vx_mps * s.vx_mps + p.rolling_resistance * p.mass_kg * g;
  CHECK(wheel_n == Approx(resist_n).epsilon(0.002));
}

TEST_CASE("automatic shifting goes up through all six gears under full throttle", "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  vehicle_controls c;
  c.throttle = 1.0;
  c.shifting = gear_mode::automatic;
  int highest = 0;
  int previous = 0;
  bool monotone = true;
  double speed_at_80mph_s = -1.0;
  for (int i = 0; i < 3000; ++i) {  // 60 s
    s = vehicle_control_step(p, dry_road, s, c);
    if (s.gear < previous) monotone = false;
    previous = s.gear;
    highest = std::max(highest, s.gear);
    REQUIRE(s.engine_rpm >= p.idle_rpm);
    REQUIRE(s.engine_rpm <= p.redline_rpm);
    if (speed_at_80mph_s < 0.0 && s.vx_mps > 35.8) speed_at_80mph_s = (i + 1) * control_step_s;
  }
  INFO("0-80 mph in " << speed_at_80mph_s << " s; after 60 s " << s.vx_mps << " m/s in gear " << s.gear);
  CHECK(monotone);
  CHECK(highest == 6);
  CHECK(speed_at_80mph_s > 0.0);
  CHECK(speed_at_80mph_s < 20.0);
}

TEST_CASE("the automatic gearbox shifts down when the car slows", "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  s.vx_mps = 35.0;
  s.gear = 6;
  vehicle_controls c;
  c.brake = 0.5;
  for (int i = 0; i < 500 && s.vx_mps > 5.0; ++i) s = vehicle_control_step(p, dry_road, s, c);
  CHECK(s.gear <= 2);
  CHECK(s.engine_rpm >= p.idle_rpm);
}

TEST_CASE("the engine torque curve is interpolated linearly and held beyond its ends", "[sim][vehicle]") {
  const vehicle_params p;
  CHECK(engine_torque_nm(p, 0.0) == Approx(170.0));
  CHECK(engine_torque_nm(p, 2000.0) == Approx(255.0));
  CHECK(engine_torque_nm(p, 4000.0) == Approx(310.0));
  CHECK(engine_torque_nm(p, 9000.0) == Approx(250.0));
  CHECK(engine_rpm_at(p, 0, 30.0) == 0.0);
  CHECK(engine_rpm_at(p, 6, 35.8) == Approx(35.8 / 0.31 * 0.69 * 3.9 * 60.0 / (2.0 * 3.14159265358979)));
}

TEST_CASE("fuel is cut at the redline: no drive force above it", "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  s.vx_mps = 20.0;  // 1st gear would be ~8300 rpm
  vehicle_controls c;
  c.throttle = 1.0;
  c.shifting = gear_mode::manual;
  c.gear_request = 1;
  s = vehicle_step(p, dry_road, s, c, substep_s);
  CHECK(s.engine_rpm == p.redline_rpm);
  CHECK(s.accel_long_mps2 < 0.0);  // only drag and rolling resistance
}

TEST_CASE("a car at rest with zero controls stays exactly at rest, also with steer and NaN inputs",
          "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  vehicle_controls c;
  for (int i = 0; i < 500; ++i) s = vehicle_control_step(p, dry_road, s, c);
  c.steer = 1.0;
  c.brake = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 500; ++i) s = vehicle_control_step(p, wet_road, s, c);
  c.throttle = std::numeric_limits<double>::quiet_NaN();
  c.steer = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 500; ++i) s = vehicle_control_step(p, wet_road, s, c);
  CHECK(all_finite(s));
  CHECK(s.x_m == 0.0);
  CHECK(s.y_m == 0.0);
  CHECK(s.yaw_rad == 0.0);
  CHECK(s.vx_mps == 0.0);
  CHECK(s.vy_mps == 0.0);
  CHECK(s.yaw_rate_radps == 0.0);
  CHECK(s.odometer_m == 0.0);
  CHECK(s.wheel_rotation_rad == 0.0);
  CHECK(s.accel_long_mps2 == 0.0);
  CHECK(s.accel_lat_mps2 == 0.0);
  CHECK(s.engine_rpm == p.idle_rpm);
}

TEST_CASE("a car braking to a stop while steering comes to rest without reversing or NaN", "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  s.vx_mps = 8.0;
  vehicle_controls c;
  c.steer = 0.6;
  c.brake = 0.3;
  for (int i = 0; i < 500; ++i) {
    s = vehicle_control_step(p, dry_road, s, c);
    REQUIRE(all_finite(s));
    REQUIRE(s.vx_mps >= 0.0);
  }
  CHECK(s.vx_mps == 0.0);
  CHECK(s.vy_mps == 0.0);
  CHECK(s.yaw_rate_radps == 0.0);
}

TEST_CASE("the wheel encoder and odometer accumulate the distance travelled", "[sim][vehicle]") {
  const vehicle_params p;
  vehicle_state s;
  s.vx_mps = 20.0;
  vehicle_controls c;
  c.throttle = 0.3;
  for (int i = 0; i < 250; ++i) s = vehicle_control_step(p, dry_road, s, c);
  CHECK(s.odometer_m == Approx(s.x_m).epsilon(1e-12));
  CHECK(s.wheel_rotation_rad * p.wheel_radius_m == Approx(s.odometer_m).epsilon(1e-12));
}

TEST_CASE("the same inputs give bit-identical states", "[sim][vehicle]") {
  const vehicle_params p;
  auto run = [&p]() {
    vehicle_state s;
    vehicle_controls c;
    for (int i = 0; i < 2000; ++i) {
      c.throttle = (i % 300) < 200 ? 0.8 : 0.0;
      c.brake = (i % 300) >= 250 ? 0.6 : 0.0;
      c.steer = 0.4 * std::sin(0.01 * i);
      s = vehicle_control_step(p, (i / 500) % 2 == 0 ? dry_road : wet_road, s, c);
    }
    return s;
  };
  const vehicle_state a = run();
  const vehicle_state b = run();
  CHECK(a.odometer_m > 100.0);
  CHECK(bits_equal(a, b));
}

TEST_CASE("a 20 ms control step equals ten 2 ms substeps", "[sim][vehicle]") {
  const vehicle_params p;
  REQUIRE(control_step_s / substeps_per_control_step == substep_s);
  vehicle_state control;
  control.vx_mps = 25.0;
  control.gear = 4;
  vehicle_state sub = control;
  vehicle_controls c;
  c.throttle = 0.7;
  c.steer = 0.2;
  for (int i = 0; i < 200; ++i) {
    control = vehicle_control_step(p, dry_road, control, c);
    for (int k = 0; k < 10; ++k) sub = vehicle_step(p, dry_road, sub, c, 0.002);
    REQUIRE(bits_equal(control, sub));
  }
  // A configurable substep count: 20 substeps of 1 ms stay close to 10 of 2 ms.
  vehicle_state fine;
  fine.vx_mps = 25.0;
  fine.gear = 4;
  for (int i = 0; i < 200; ++i) fine = vehicle_control_step(p, dry_road, fine, c, control_step_s, 20);
  CHECK(fine.x_m == Approx(control.x_m).epsilon(1e-3));
  CHECK(fine.y_m == Approx(control.y_m).epsilon(1e-2));
}
