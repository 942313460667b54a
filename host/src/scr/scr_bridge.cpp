// The world through scr_server's eyes. Each conversion below names the scr_server expression it
// reproduces (gym_torcs' vtorcs-RL-color/src/drivers/scr_server/scr_server.cpp, ObstacleSensors.cpp,
// sensors.cpp), so the numbers a client sees mean what they mean under TORCS.
#include "cpsdrive/host/scr/scr_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "cpsdrive/base/angle.hpp"

namespace cpsdrive::host::scr {
using namespace cpsdrive::sim;  // this file converts the simulator's state: its names read as its own

namespace {

constexpr double pi = std::numbers::pi;
constexpr double deg_per_rad = 180.0 / pi;
constexpr double kmh_per_mps = 3.6;
// scr_server sends car->_enginerpm (rad/s) * 10 under the name rpm; the vehicle model keeps rev/min.
constexpr double scr_rpm_per_rev_per_min = 2.0 * pi / 60.0 * 10.0;
// scr_server's unwrap of distFromStart between two ticks (a larger jump is a start-line crossing).
constexpr double start_line_jump_m = 100.0;

}  // namespace

void advance_race_clock(scr_race_clock& clock, const world& w) noexcept {
  const world_state& st = w.state();
  const double s = st.ego_projection.s_m;
  if (clock.prev_dist_from_start_m < 0.0) {
    clock.prev_dist_from_start_m = s;
    clock.lap_start_time_s = st.time_s;
  }
  double ds = s - clock.prev_dist_from_start_m;
  const double lap_m = w.road().length_m();
  if (ds > start_line_jump_m) ds -= lap_m;  // backwards over the line
  if (ds < -start_line_jump_m) {            // forwards over the line: a lap is complete
    ds += lap_m;
    clock.last_lap_time_s = st.time_s - clock.lap_start_time_s;
    clock.lap_start_time_s = st.time_s;
    ++clock.laps_completed;
  }
  clock.dist_raced_m += ds;
  clock.prev_dist_from_start_m = s;
  clock.cur_lap_time_s = st.time_s - clock.lap_start_time_s;
}

range_beams make_track_beams(const std::array<double, track_sensor_count>& angles_deg) {
  range_beams beams;
  beams.angles_rad.resize(track_sensor_count);
  // SCR angles are negative to the left; the simulator's beams are positive to the left.
  for (std::size_t i = 0; i < track_sensor_count; ++i) beams.angles_rad[i] = -angles_deg[i] / deg_per_rad;
  beams.max_range_m = sensor_range_m;
  beams.mount_forward_m = 0.0;
  return beams;
}

std::size_t opponent_sector(double bearing_rad) noexcept {
  // scr_server: car_angle = yaw - absolute angle to the opponent, in [-180, 180), sensor_angle =
  // 180 + car_angle, sector = (int)(sensor_angle / 10). car_angle is minus our left-positive bearing.
  const double car_angle_deg = -base::wrap_pi(bearing_rad) * deg_per_rad;
  const double sensor_angle_deg = 180.0 + car_angle_deg;
  const auto sector = static_cast<long>(std::floor(sensor_angle_deg / 10.0));
  return static_cast<std::size_t>(std::clamp(sector, 0L, static_cast<long>(opponent_sensor_count) - 1));
}

void fill_sensors(const world& w, const scr_race_clock& clock, const range_beams& beams, scr_sensors& out) {
  const world_state& st = w.state();
  const vehicle_state& ego = st.ego;
  const track& road = w.road();
  const vehicle_params& params = w.config().ego_params;

  out = scr_sensors{};
  // angle = RtTrackSideTgAngleL(trkPos) - yaw, normalised to -pi..pi.
  out.angle_rad = base::wrap_pi(st.ego_projection.heading_rad - ego.yaw_rad);
  out.cur_lap_time_s = clock.cur_lap_time_s;
  out.dist_from_start_m = st.ego_projection.s_m;
  out.dist_raced_m = clock.dist_raced_m;
  out.gear = ego.gear;
  out.last_lap_time_s = clock.last_lap_time_s;
  out.rpm = ego.engine_rpm * scr_rpm_per_rev_per_min;
  out.speed_x_kmh = ego.vx_mps * kmh_per_mps;
  out.speed_y_kmh = ego.vy_mps * kmh_per_mps;
  out.speed_z_kmh = 0.0;  // flat world
  // dist_to_middle = 2 toMiddle / width.
  out.track_pos = st.ego_projection.offset_m / road.half_width_m();
  // Every wheel rolls at vx / r in the vehicle model (no wheel slip state).
  out.wheel_spin_vel_radps.fill(ego.vx_mps / params.wheel_radius_m);
  out.z_m = params.cg_height_m;

  // Track sensors: only while |trackPos| <= 1, and against the edges only (an empty box list).
  if (out.track_pos <= 1.0 && out.track_pos >= -1.0 && beams.angles_rad.size() == track_sensor_count) {
    sense_ranges(road, ego.x_m, ego.y_m, ego.yaw_rad, beams, std::span<const vehicle_box>{},
                 std::span<double>(out.track_m));
  }

  // Opponents: distance between centres, nearest per sector, only within (0, range).
  for (const vehicle_box& b : w.other_boxes()) {
    const double dx = b.x_m - ego.x_m;
    const double dy = b.y_m - ego.y_m;
    const double dist = std::hypot(dx, dy);
    if (!(dist > 0.0 && dist < sensor_range_m)) continue;
    const std::size_t k = opponent_sector(std::atan2(dy, dx) - ego.yaw_rad);
    out.opponents_m[k] = std::min(out.opponents_m[k], dist);
  }
}

vehicle_controls to_vehicle_controls(const scr_controls& c, scr_gearbox gearbox) noexcept {
  vehicle_controls v;
  v.throttle = std::clamp(c.accel, 0.0, 1.0);
  v.brake = std::clamp(c.brake, 0.0, 1.0);
  v.steer = std::clamp(c.steer, -1.0, 1.0);
  if (gearbox == scr_gearbox::manual) {
    v.shifting = gear_mode::manual;
    v.gear_request = std::clamp(c.gear, 0, vehicle_forward_gears);
  } else {
    v.shifting = gear_mode::automatic;
    v.gear_request = 0;
  }
  return v;
}

}  // namespace cpsdrive::host::scr
