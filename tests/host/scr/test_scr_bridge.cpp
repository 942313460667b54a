// The world through scr_server's sensors and SCR controls as vehicle controls
// (host/include/cpsdrive/host/scr/scr_bridge.hpp). Expected values come from the geometry of the oval
// (3 lanes of 3.7 m, the ego in the rightmost one, the leader 40 m ahead) and from scr_server's
// conventions, not from the code under test.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "cpsdrive/host/scr/scr_bridge.hpp"

using namespace cpsdrive::sim;
using namespace cpsdrive::host::scr;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

world fresh_world(const char* track_name = "oval") {
  world_config c;
  c.track_name = track_name;
  world w(c);
  w.reset(7);
  return w;
}
}  // namespace

TEST_CASE("scr opponent sectors run clockwise from straight behind as in scr_server", "[sim][scr]") {
  CHECK(opponent_sector(179.0 * deg) == 0);  // behind, slightly left
  CHECK(opponent_sector(180.0 * deg) == 0);  // straight behind
  CHECK(opponent_sector(-180.0 * deg) == 0);
  CHECK(opponent_sector(165.0 * deg) == 1);
  CHECK(opponent_sector(90.0 * deg) == 9);  // left
  CHECK(opponent_sector(85.0 * deg) == 9);
  CHECK(opponent_sector(5.0 * deg) == 17);                           // ahead, slightly left
  CHECK(opponent_sector(0.0) == 18);                                 // straight ahead
  CHECK(opponent_sector(-5.0 * deg) == 18);                          // ahead, slightly right
  CHECK(opponent_sector(-90.0 * deg) == 27);                         // right
  CHECK(opponent_sector(-179.0 * deg) == 35);                        // behind, slightly right
  CHECK(opponent_sector(5.0 * deg + 4.0 * std::numbers::pi) == 17);  // wrapped
}

TEST_CASE("scr controls map to vehicle controls with manual or automatic gears", "[sim][scr]") {
  scr_controls c;
  c.accel = 0.7;
  c.brake = 0.2;
  c.steer = -0.4;
  c.clutch = 0.5;
  c.gear = 3;
  vehicle_controls v = to_vehicle_controls(c);
  CHECK(v.throttle == 0.7);
  CHECK(v.brake == 0.2);
  CHECK(v.steer == -0.4);  // both +1 = full left
  CHECK(v.shifting == gear_mode::manual);
  CHECK(v.gear_request == 3);
  c.gear = -1;  // reverse: not modelled, neutral
  CHECK(to_vehicle_controls(c).gear_request == 0);
  c.gear = 0;
  CHECK(to_vehicle_controls(c).gear_request == 0);
  c.gear = 6;
  CHECK(to_vehicle_controls(c).gear_request == 6);
  v = to_vehicle_controls(c, scr_gearbox::automatic);
  CHECK(v.shifting == gear_mode::automatic);
  CHECK(v.throttle == 0.7);
}

TEST_CASE("scr sensors of the reset state on the oval", "[sim][scr]") {
  const world w = fresh_world();
  scr_race_clock clock;
  advance_race_clock(clock, w);
  const range_beams beams = make_track_beams(scr_init::default_angles());
  scr_sensors s;
  fill_sensors(w, clock, beams, s);
  const vehicle_state& ego = w.state().ego;

  CHECK(s.angle_rad == Approx(0.0).margin(1e-9));
  CHECK(s.dist_from_start_m == Approx(0.0).margin(1e-9));
  CHECK(s.dist_raced_m == 0.0);
  CHECK(s.cur_lap_time_s == 0.0);
  CHECK(s.gear == ego.gear);
  CHECK(s.rpm == Approx(ego.engine_rpm * 2.0 * std::numbers::pi / 60.0 * 10.0));
  CHECK(s.speed_x_kmh == Approx(ego.vx_mps * 3.6));
  CHECK(s.speed_x_kmh > 50.0);  // the world starts the cars at the leader's speed
  CHECK(s.track_pos == Approx(-3.7 / 5.55));
  // Track sensors from the car's centre: -90 (left) to the left edge 9.25 m, +90 (right) 1.85 m.
  CHECK(s.track_m[0] == Approx(9.25).margin(1e-6));
  CHECK(s.track_m[18] == Approx(1.85).margin(1e-6));
  CHECK(s.track_m[9] == Approx(200.0));
  CHECK(s.track_m[8] == Approx(9.25 / std::sin(10.0 * deg)).margin(1e-6));   // -10 (left): 53.3 m
  CHECK(s.track_m[10] == Approx(1.85 / std::sin(10.0 * deg)).margin(1e-6));  // +10 (right): 10.7 m
  CHECK(s.track_m[1] == Approx(9.25 / std::sin(80.0 * deg)).margin(1e-6));   // -80 (left)
  // Only the leader is within 200 m: centre to centre 40 m gap + 4.5 m car, straight ahead.
  for (std::size_t i = 0; i < opponent_sensor_count; ++i) {
    if (i == 18) {
      CHECK(s.opponents_m[i] == Approx(44.5).margin(1e-6));
    } else {
      CHECK(s.opponents_m[i] == 200.0);
    }
  }
  for (double v : s.wheel_spin_vel_radps) CHECK(v == Approx(ego.vx_mps / 0.31));
  for (double v : s.focus_m) CHECK(v == -1.0);
  CHECK(s.z_m == Approx(0.55));
  CHECK(s.race_pos == 1);
}

TEST_CASE("scr track sensors follow custom init angles and read -1 off the road", "[sim][scr]") {
  world w = fresh_world();
  std::array<double, track_sensor_count> angles{};
  for (std::size_t i = 0; i < angles.size(); ++i) angles[i] = (i % 2 == 0) ? -45.0 : 45.0;
  const range_beams beams = make_track_beams(angles);
  scr_race_clock clock;
  scr_sensors s;
  fill_sensors(w, clock, beams, s);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    CHECK(s.track_m[i] == Approx(i % 2 == 0 ? 9.25 * std::sqrt(2.0) : 1.85 * std::sqrt(2.0)).margin(1e-6));
  }

  // Steer hard right until the car's centre leaves the road.
  vehicle_controls right;
  right.steer = -1.0;
  int steps = 0;
  while (!w.state().off_road && steps < 200) {
    w.step(right);
    ++steps;
  }
  REQUIRE(w.state().off_road);
  fill_sensors(w, clock, beams, s);
  CHECK(s.track_pos < -1.0);
  for (double v : s.track_m) CHECK(v == -1.0);
  CHECK(s.angle_rad > 0.0);  // pointing right of the track axis: positive, as scr_server's angle
}

TEST_CASE("scr race clock accumulates distance over a lap and times it", "[sim][scr]") {
  world w = fresh_world();
  const vehicle_params& p = w.config().ego_params;
  const double lane = w.road().lane_center_offset_m(0);
  std::size_t hint = track::no_hint;
  scr_race_clock clock;
  advance_race_clock(clock, w);
  double crossing_time = -1.0;
  double prev_s = w.state().ego_projection.s_m;
  for (int i = 0; i < 4000 && clock.laps_completed == 0; ++i) {
    vehicle_controls c;
    accel_to_pedals(p, w.state().ego, 0.5 * (30.0 - w.state().ego.vx_mps), c);
    c.steer = lane_keeping_steer(w.road(), p, stanley_params{4.0, 1.0, 0.5}, w.state().ego, lane, hint);
    w.step(c);
    if (w.state().ego_projection.s_m < prev_s) crossing_time = w.state().time_s;
    prev_s = w.state().ego_projection.s_m;
    advance_race_clock(clock, w);
  }
  REQUIRE(clock.laps_completed == 1);
  CHECK(clock.last_lap_time_s == Approx(crossing_time));
  CHECK(clock.cur_lap_time_s == 0.0);
  // distRaced is measured along the centre line; the car drives the rightmost lane, the outer one
  // of the oval's left turns, so its odometer reads a little more.
  CHECK(clock.dist_raced_m == Approx(w.road().length_m() + w.state().ego_projection.s_m).epsilon(1e-9));
  CHECK(clock.dist_raced_m == Approx(w.state().ego.odometer_m).epsilon(0.03));
  const range_beams beams = make_track_beams(scr_init::default_angles());
  scr_sensors s;
  fill_sensors(w, clock, beams, s);
  CHECK(s.dist_raced_m == clock.dist_raced_m);
  CHECK(s.last_lap_time_s == clock.last_lap_time_s);
  CHECK(s.dist_from_start_m < 5.0);
}
