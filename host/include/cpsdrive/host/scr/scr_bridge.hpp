// cpsdrive::host::scr bridge: the world seen through TORCS' scr_server sensors, and SCR control
// messages turned into vehicle controls. Pure functions, no sockets: the UDP server
// (`cpsdrive scr-server`, host/scr/) calls them once per tick. This is the one place where the
// simulator's SI units become TORCS' units (km/h, engine rad/s x 10, degrees) and back.
// Semantics and their sources: docs/scr-protocol.md, section "UDP server".
#pragma once

#include <array>
#include <cstddef>

#include "cpsdrive/host/scr/scr_codec.hpp"
#include "cpsdrive/sim/sensors.hpp"
#include "cpsdrive/sim/vehicle.hpp"
#include "cpsdrive/sim/world.hpp"

namespace cpsdrive::host::scr {

// The simulator's types this bridge converts from and to.
using sim::range_beams;
using sim::vehicle_controls;
using sim::world;

// The race bookkeeping that scr_server keeps next to the car (lap times, distance raced). The
// caller owns one per session, resets it (= {}) when the race restarts and advances it once per
// state message, as scr_server's drive() does.
struct scr_race_clock {
  double cur_lap_time_s = 0.0;
  double last_lap_time_s = 0.0;  // 0 until the first lap is complete
  double dist_raced_m = 0.0;     // signed: driving backwards reduces it
  int laps_completed = 0;
  double lap_start_time_s = 0.0;
  double prev_dist_from_start_m = -1.0;  // < 0: no tick observed yet (scr_server's prevDist = -1)
};

// Moves the clock to the world's current state: distRaced grows by the change of distFromStart,
// unwrapped across the start line with scr_server's rule (a jump of more than 100 m is a crossing);
// a forward crossing completes a lap. The first call after a reset only records the position.
void advance_race_clock(scr_race_clock& clock, const world& w) noexcept;

// The 19 track range finders at the given angles (degrees, negative = left, as in the init message;
// converted here to the simulator's + = left radians), from the car's centre (TORCS measures from
// the car's position), reaching default_max_range_m. Built once per identification.
range_beams make_track_beams(const std::array<double, track_sensor_count>& angles_deg);

// Opponent sector of a car seen at `bearing_rad` from the ego's centre (relative to the ego's heading,
// + = left, any value: wrapped here). scr_server's ObstacleSensors convention: 36 sectors of 10
// degrees, clockwise seen from above, starting straight behind: sector 0 covers bearings
// (170, 180] degrees (behind, slightly left), 9 is the left side, 17 is (0, 10] (ahead, slightly
// left), 18 is (-10, 0] (ahead, slightly right), 27 the right side, 35 is (-180, -170).
std::size_t opponent_sector(double bearing_rad) noexcept;

// Fills every field of `out` from the world: angle (track axis minus heading, as scr_server
// computes it: positive when the car points right of the track), times and distance from the
// clock, gear, rpm (rad/s x 10), speeds (km/h, car frame), track (road edges only, never cars; all
// -1 when the car's centre is off the road), opponents (centre-to-centre distance per sector, 200
// when none within range), trackPos (+1 left edge, -1 right edge), wheelSpinVel, z; focus is -1
// (focus sensors are not modelled), damage and fuel 0, racePos 1. `beams` from make_track_beams.
void fill_sensors(const world& w, const scr_race_clock& clock, const range_beams& beams, scr_sensors& out);

// How the SCR gear command reaches the gearbox.
enum class scr_gearbox : unsigned char {
  manual,     // the client's gear is applied (TORCS' behaviour: SCR clients shift themselves)
  automatic,  // the client's gear is ignored and the simulator's automatic gearbox shifts
};

// accel -> throttle, brake -> brake, steer -> steer (both +1 = full lock left); gear: manual passes
// 0..6 on, reverse (-1) becomes neutral (0) because the vehicle model has no reverse gear; clutch
// and focus have no counterpart in the vehicle model and are ignored; meta is the server's business.
vehicle_controls to_vehicle_controls(const scr_controls& c,
                                     scr_gearbox gearbox = scr_gearbox::manual) noexcept;

}  // namespace cpsdrive::host::scr
