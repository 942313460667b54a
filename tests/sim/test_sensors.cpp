// Tests of the sensors: ray vs box, range beams on the built-in oval with and without other cars,
// the noise model, the wheel encoder and the IMU (sim/include/cpsdrive/sim/sensors.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "cpsdrive/sim/sensors.hpp"

using namespace cpsdrive::sim;
namespace base = cpsdrive::base;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180.0;

// Index of a beam angle (degrees) in the default nine beams.
std::size_t beam_index(double angle_deg) {
  const std::vector<double> a = default_beam_angles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::abs(a[i] - angle_deg * deg) < 1e-12) return i;
  }
  throw std::logic_error("no such beam");
}

}  // namespace

TEST_CASE("a ray head-on to a box hits its near face at the centre distance minus half its length",
          "[sim][sensors]") {
  // Box centred 20 m ahead, length 4.5: near face at 20 - 2.25 = 17.75 m.
  CHECK(cast_ray_to_box(0.0, 0.0, 0.0, vehicle_box{20.0, 0.0, 0.0}) == Approx(17.75).margin(1e-12));
  // Same box turned 90 degrees: now its width (1.8) faces the ray, near face at 20 - 0.9 = 19.1 m.
  CHECK(cast_ray_to_box(0.0, 0.0, 0.0, vehicle_box{20.0, 0.0, pi / 2.0}) == Approx(19.1).margin(1e-9));
  // Ray pointing west at a box 20 m to the west, from a shifted origin (5, -3): 20 - 2.25 = 17.75.
  CHECK(cast_ray_to_box(5.0, -3.0, pi, vehicle_box{-15.0, -3.0, 0.0}) == Approx(17.75).margin(1e-9));
}

TEST_CASE("a ray at 45 degrees enters a box through the face it crosses last", "[sim][sensors]") {
  // Ray y = x from the origin, box centred (10, 10), axis-aligned: x in [7.75, 12.25], y in [9.1, 10.9].
  // x enters at t = 7.75 sqrt2, y enters at t = 9.1 sqrt2 = 12.8693...; the later one is the hit.
  CHECK(cast_ray_to_box(0.0, 0.0, pi / 4.0, vehicle_box{10.0, 10.0, 0.0}) ==
        Approx(9.1 * std::sqrt(2.0)).margin(1e-9));
  // A box yawed 45 degrees on the ray's line: its length lies along the ray, near end at 20 - 2.25.
  CHECK(cast_ray_to_box(0.0, 0.0, pi / 4.0,
                        vehicle_box{20.0 / std::sqrt(2.0), 20.0 / std::sqrt(2.0), pi / 4.0}) ==
        Approx(17.75).margin(1e-9));
}

TEST_CASE("a ray that misses a box, or reaches it beyond max range, reads max range", "[sim][sensors]") {
  // Box at (20, 3): its y extent [2.1, 3.9] does not contain the ray y = 0.
  CHECK(cast_ray_to_box(0.0, 0.0, 0.0, vehicle_box{20.0, 3.0, 0.0}) == 200.0);
  // Box behind the origin.
  CHECK(cast_ray_to_box(0.0, 0.0, 0.0, vehicle_box{-20.0, 0.0, 0.0}) == 200.0);
  // Grazing parallel just outside the side face (y = 0.9 + 1e-9).
  CHECK(cast_ray_to_box(0.0, 0.9 + 1e-9, 0.0, vehicle_box{20.0, 0.0, 0.0}) == 200.0);
  // Box ahead at 17.75 m but the range is 10 m.
  CHECK(cast_ray_to_box(0.0, 0.0, 0.0, vehicle_box{20.0, 0.0, 0.0}, 10.0) == 10.0);
}

TEST_CASE("a ray starting inside a box reads zero in every direction", "[sim][sensors]") {
  const vehicle_box box{20.0, 0.0, 0.3};
  for (double a = -pi; a < pi; a += 0.5) CHECK(cast_ray_to_box(20.5, 0.2, a, box) == 0.0);
}

TEST_CASE("the default beams are nine from -90 to 90 degrees and the SCR set is nineteen in steps of 10",
          "[sim][sensors]") {
  const std::vector<double> nine = default_beam_angles();
  const double want[] = {-90, -60, -30, -10, 0, 10, 30, 60, 90};
  REQUIRE(nine.size() == 9);
  for (std::size_t i = 0; i < 9; ++i) CHECK(nine[i] == Approx(want[i] * deg));
  const std::vector<double> scr = scr_default_angles();
  REQUIRE(scr.size() == 19);
  for (std::size_t i = 0; i < 19; ++i) CHECK(scr[i] == Approx((-90.0 + 10.0 * static_cast<double>(i)) * deg));
  const range_beams beams;
  CHECK(beams.max_range_m == 200.0);
  CHECK(beams.mount_forward_m == 2.25);
}

TEST_CASE(
    "on the oval straight the side beams read the road edges and the forward beam the outer edge of the "
    "curve",
    "[sim][sensors]") {
  const track oval = builtin_track("oval");
  // Ego centre (400, 0), heading east along the first straight (x 0..500), in the middle lane (offset 0).
  REQUIRE(oval.lane_center_offset_m(1) == Approx(0.0).margin(1e-12));
  const range_beams beams;
  std::vector<double> r(beams.angles_rad.size());
  sense_ranges(oval, 400.0, 0.0, 0.0, beams, {}, r);
  // Edges at +-3 lanes * 3.7 m / 2 = +-5.55 m; the sensor sits on the centre line at x = 402.25.
  CHECK(r[beam_index(90)] == Approx(5.55).margin(1e-9));
  CHECK(r[beam_index(-90)] == Approx(5.55).margin(1e-9));
  // 30 degrees left: 5.55 / sin 30 = 11.1 m (still on the straight: x = 402.25 + 11.1 cos 30 < 500).
  CHECK(r[beam_index(30)] == Approx(11.1).margin(1e-9));
  // Forward: the left arc (centre (500, 160), radius 160) has its outer (right) edge at radius 165.55.
  // The line y = 0 meets it at x = 500 + sqrt(165.55^2 - 160^2) = 500 + 42.50650 = 542.50650;
  // from x = 402.25 that is 140.25650 m (< 200). The inner edge (radius 154.45) is never reached.
  CHECK(r[beam_index(0)] == Approx(140.2564995030).margin(1e-6));
  // Further back (ego at x = 100) the same point is 440.26 m away: beyond 200, so max range.
  sense_ranges(oval, 100.0, 0.0, 0.0, beams, {}, r);
  CHECK(r[beam_index(0)] == 200.0);
}

TEST_CASE("a car 30 m ahead in the same lane shortens only the beams that hit it", "[sim][sensors]") {
  const track oval = builtin_track("oval");
  const range_beams beams;
  std::vector<double> free_road(beams.angles_rad.size());
  std::vector<double> r(beams.angles_rad.size());
  sense_ranges(oval, 400.0, 0.0, 0.0, beams, {}, free_road);
  const std::vector<vehicle_box> cars{{430.0, 0.0, 0.0}, {380.0, 3.7, 0.0}};  // ahead; and behind-left
  sense_ranges(oval, 400.0, 0.0, 0.0, beams, cars, r);
  // 30 m centre to centre - 2.25 (its half length) - 2.25 (mounting offset) = 25.5 m.
  CHECK(r[beam_index(0)] == Approx(25.5).margin(1e-9));
  // The +-10 degree beams pass the car's rear face (25.5 m ahead) at 25.5 tan 10 = 4.50 m > 0.9 m off its
  // axis, so they still read the edge (5.55 / sin 10 = 31.96 m); the car behind-left is behind the sensor.
  for (double a : {-90.0, -60.0, -30.0, -10.0, 10.0, 30.0, 60.0, 90.0}) {
    CHECK(r[beam_index(a)] == free_road[beam_index(a)]);
  }
  CHECK_THROWS_AS(sense_ranges(oval, 400.0, 0.0, 0.0, beams, cars, std::span<double>(r).first(3)),
                  std::invalid_argument);
}

TEST_CASE("zero noise leaves the ranges unchanged", "[sim][sensors]") {
  std::vector<double> r{5.55, 11.1, 25.5, 140.25, 200.0};
  const std::vector<double> before = r;
  base::splitmix64 rng(42);
  apply_range_noise(r, sensor_noise{}, rng);
  CHECK(r == before);
  CHECK(rng.state() == 42 + 3 * 5 * base::splitmix64::golden_gamma);  // three draws per beam, whatever happens
}

TEST_CASE("the same seed gives the same noise and another seed different noise", "[sim][sensors]") {
  const sensor_noise noise{0.5, 0.1, 1.0};
  std::vector<double> a(50, 40.0), b(50, 40.0), c(50, 40.0);
  base::splitmix64 ra(7), rb(7), rc(8);
  apply_range_noise(a, noise, ra);
  apply_range_noise(b, noise, rb);
  apply_range_noise(c, noise, rc);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("dropout 1 makes every beam read max range and fog caps the readings", "[sim][sensors]") {
  std::vector<double> r{1.0, 50.0, 150.0, 200.0};
  base::splitmix64 rng(1);
  apply_range_noise(r, sensor_noise{0.0, 1.0, 1.0}, rng);
  CHECK(r == std::vector<double>{200.0, 200.0, 200.0, 200.0});
  // Fog: range_scale 0.5 -> effective max 100 m; a dropped beam then reads 100.
  r = {1.0, 50.0, 150.0, 200.0};
  apply_range_noise(r, sensor_noise{0.0, 0.0, 0.5}, rng);
  CHECK(r == std::vector<double>{1.0, 50.0, 100.0, 100.0});
  r = {1.0, 50.0};
  apply_range_noise(r, sensor_noise{0.0, 1.0, 0.5}, rng);
  CHECK(r == std::vector<double>{100.0, 100.0});
}

TEST_CASE("noisy readings have the configured standard deviation and dropout rate", "[sim][sensors]") {
  constexpr std::size_t n = 20000;
  std::vector<double> r(n, 50.0);  // far from 0 and the max, so clamping never acts (100 sigma)
  base::splitmix64 rng(2024);
  apply_range_noise(r, sensor_noise{0.5, 0.0, 1.0}, rng);
  double sum = 0.0, sum_sq = 0.0;
  for (double v : r) sum += v;
  const double mean = sum / static_cast<double>(n);
  for (double v : r) sum_sq += (v - mean) * (v - mean);
  const double std_dev = std::sqrt(sum_sq / static_cast<double>(n - 1));
  CHECK(std::abs(std_dev - 0.5) < 0.05 * 0.5);
  CHECK(std::abs(mean - 50.0) < 0.02);  // 4 standard errors (0.5 / sqrt(20000) = 0.0035)
  std::vector<double> d(n, 50.0);
  apply_range_noise(d, sensor_noise{0.0, 0.25, 1.0}, rng);
  std::size_t dropped = 0;
  for (double v : d) dropped += v == 200.0 ? 1 : 0;
  CHECK(static_cast<double>(dropped) / static_cast<double>(n) == Approx(0.25).margin(0.02));
}

TEST_CASE("one wheel revolution is ticks_per_rev encoder ticks", "[sim][sensors]") {
  vehicle_state s;
  CHECK(encoder_ticks(s) == 0u);
  s.wheel_rotation_rad = 2.0 * pi;
  CHECK(encoder_ticks(s) == 1024u);
  s.wheel_rotation_rad = pi;  // half a turn
  CHECK(encoder_ticks(s) == 512u);
  CHECK(encoder_ticks(s, wheel_encoder{4096}) == 2048u);
  // 10.4 revolutions at 1024: floor(10649.6) = 10649 (whole ticks only).
  s.wheel_rotation_rad = 10.4 * 2.0 * pi;
  CHECK(encoder_ticks(s) == 10649u);
}

TEST_CASE("the encoder counter wraps at 2^32 like a 32-bit hardware counter", "[sim][sensors]") {
  vehicle_state s;
  // 2^32 / 1024 = 4194304 revolutions fill the counter; one more revolution and half a tick:
  // 2^32 + 1024.5 ticks -> floor and wrap -> 1024.
  s.wheel_rotation_rad = (4194304.0 + 1.0 + 0.5 / 1024.0) * 2.0 * pi;
  CHECK(encoder_ticks(s) == 1024u);
  // Just below the wrap: 2^32 - 0.5 ticks -> 2^32 - 1.
  s.wheel_rotation_rad = (4194304.0 - 0.5 / 1024.0) * 2.0 * pi;
  CHECK(encoder_ticks(s) == 0xFFFFFFFFu);
  // Differences across the wrap stay right.
  CHECK(encoder_delta_ticks(0xFFFFFFF0u, 0x00000010u) == 32);
  CHECK(encoder_delta_ticks(0x00000010u, 0xFFFFFFF0u) == -32);
  CHECK(encoder_delta_ticks(5u, 5u) == 0);
}

TEST_CASE("the IMU reads the yaw rate and body accelerations of the state", "[sim][sensors]") {
  vehicle_state s;
  s.yaw_rate_radps = 0.25;
  s.accel_long_mps2 = -3.5;
  s.accel_lat_mps2 = 1.75;
  const imu_reading imu = read_imu(s);
  CHECK(imu.yaw_rate_radps == 0.25);
  CHECK(imu.accel_long_mps2 == -3.5);
  CHECK(imu.accel_lat_mps2 == 1.75);
}
