// cpsdrive::sim platoon world (sim/include/cpsdrive/sim/world.hpp). See docs/sim-env.md.
#include "cpsdrive/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "cpsdrive/sim/rng.hpp"

namespace cpsdrive::sim {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

double wrap_angle(double a_rad) {
  return std::remainder(a_rad, two_pi);
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("cpsdrive::sim world: ") + what);
}

// Half extent of a box along the unit axis (ux, uy).
double half_extent(const vehicle_box& b, double ux, double uy) noexcept {
  const double c = std::cos(b.yaw_rad);
  const double s = std::sin(b.yaw_rad);
  return 0.5 * b.length_m * std::abs(c * ux + s * uy) + 0.5 * b.width_m * std::abs(-s * ux + c * uy);
}

// Start gear: the highest gear whose rpm is not below the downshift threshold (1 if none).
int start_gear(const vehicle_params& p, double speed_mps) {
  for (int g = vehicle_forward_gears; g >= 1; --g) {
    if (engine_rpm_at(p, g, speed_mps) >= p.downshift_rpm) return g;
  }
  return 1;
}

vehicle_state car_at(const track& road, const vehicle_params& p, double s_m, double offset_m,
                     double speed_mps) {
  const pose2 pose = road.pose_at(s_m, offset_m);
  vehicle_state st{};
  st.x_m = pose.x_m;
  st.y_m = pose.y_m;
  st.yaw_rad = pose.heading_rad;
  st.vx_mps = speed_mps;
  st.gear = start_gear(p, speed_mps);
  st.engine_rpm = std::clamp(engine_rpm_at(p, st.gear, speed_mps), p.idle_rpm, p.redline_rpm);
  return st;
}

}  // namespace

void accel_to_pedals(const vehicle_params& p, const vehicle_state& state, double desired_accel_mps2,
                     vehicle_controls& out) noexcept {
  const double v = std::max(state.vx_mps, 0.0);
  const int gear = std::clamp(state.gear, 1, vehicle_forward_gears);
  const double rpm = std::clamp(engine_rpm_at(p, gear, v), p.idle_rpm, p.redline_rpm);
  const double ratio = p.gear_ratios[static_cast<std::size_t>(gear - 1)];
  const double drive_max_n =
      engine_torque_nm(p, rpm) * ratio * p.final_drive_ratio * p.driveline_efficiency / p.wheel_radius_m;
  const double resist_n = 0.5 * p.air_density_kgpm3 * p.drag_area_m2 * v * v +
                          (v > 0.1 ? p.rolling_resistance * p.mass_kg * standard_gravity_mps2 : 0.0);
  const double force_n = p.mass_kg * desired_accel_mps2 + resist_n;
  out.throttle = 0.0;
  out.brake = 0.0;
  if (!std::isfinite(force_n)) return;
  if (force_n >= 0.0) {
    out.throttle = drive_max_n > 0.0 ? std::min(1.0, force_n / drive_max_n) : 1.0;
  } else {
    out.brake = std::min(1.0, -force_n / p.max_brake_force_n);
  }
}

double lane_keeping_steer(const track& road, const vehicle_params& p, const stanley_params& gains,
                          const vehicle_state& state, double lane_offset_m, std::size_t& hint) {
  const double fx = state.x_m + p.cg_to_front_axle_m * std::cos(state.yaw_rad);
  const double fy = state.y_m + p.cg_to_front_axle_m * std::sin(state.yaw_rad);
  const track_projection proj = road.project(fx, fy, hint);
  hint = proj.segment;
  const double cross_track_m = lane_offset_m - proj.offset_m;  // > 0: the lane is to the car's left
  const double heading_error_rad = wrap_angle(proj.heading_rad - state.yaw_rad);
  const double denom = 1.0 - proj.curvature_per_m * lane_offset_m;
  const double lane_curvature = denom > 0.0 ? proj.curvature_per_m / denom : proj.curvature_per_m;
  const double wheelbase_m = p.cg_to_front_axle_m + p.cg_to_rear_axle_m;
  // Steady-state cornering feed-forward: kinematic angle plus the understeer of the linear tyres,
  // K = m / L (b / C_f - a / C_r) rad per m/s2 of lateral acceleration v^2 curvature.
  const double understeer_rad_per_mps2 = p.mass_kg / wheelbase_m *
                                         (p.cg_to_rear_axle_m / p.cornering_stiffness_front_npr -
                                          p.cg_to_front_axle_m / p.cornering_stiffness_rear_npr);
  const double v = std::max(state.vx_mps, 0.0);
  const double delta_rad = stanley_steer_rad(gains, heading_error_rad, cross_track_m, state.vx_mps) +
                           std::atan(wheelbase_m * lane_curvature) +
                           understeer_rad_per_mps2 * v * v * lane_curvature;
  return std::clamp(delta_rad / p.max_steer_rad, -1.0, 1.0);
}

bool boxes_overlap(const vehicle_box& a, const vehicle_box& b) noexcept {
  const double dx = b.x_m - a.x_m;
  const double dy = b.y_m - a.y_m;
  const double yaws[2] = {a.yaw_rad, b.yaw_rad};
  for (double yaw : yaws) {
    const double c = std::cos(yaw);
    const double s = std::sin(yaw);
    const double axes[2][2] = {{c, s}, {-s, c}};
    for (const auto& u : axes) {
      const double dist = std::abs(dx * u[0] + dy * u[1]);
      if (dist > half_extent(a, u[0], u[1]) + half_extent(b, u[0], u[1])) return false;
    }
  }
  return true;
}

world::world(world_config config) : config_(std::move(config)), road_(builtin_track(config_.track_name)) {
  require(config_.traffic_cars >= 0, "traffic_cars must be >= 0");
  require(config_.traffic_cars == 0 || road_.lane_count() >= 2, "traffic cars need a track with >= 2 lanes");
  require(config_.ego_lane >= 0 && config_.ego_lane < road_.lane_count(),
          "ego_lane outside the track's lanes");
  require(std::isfinite(config_.ego_start_s_m), "ego_start_s_m must be finite");
  require(std::isfinite(config_.leader_gap_m) && config_.leader_gap_m > 0.0, "leader_gap_m must be > 0");
  require(config_.max_episode_steps > 0, "max_episode_steps must be > 0");
  require(config_.car_length_m > 0.0 && config_.car_width_m > 0.0, "car size must be > 0");
  require(
      config_.traffic_min_speed_mps > 0.0 && config_.traffic_max_speed_mps >= config_.traffic_min_speed_mps,
      "traffic speeds must satisfy 0 < min <= max");
  require(std::isfinite(config_.leader_speed_gain_per_s) && config_.leader_speed_gain_per_s >= 0.0,
          "leader_speed_gain_per_s must be >= 0");
  validate(config_.leader_profile);
  validate(config_.traffic_idm);
  reset(config_.seed);
}

void world::reset(std::uint64_t seed) {
  seed_ = seed;
  const world_config& c = config_;
  state_ = world_state{};
  const double v0 = leader_speed_mps(c.leader_profile, seed, 0.0);
  const double lane_offset = road_.lane_center_offset_m(c.ego_lane);
  state_.ego = car_at(road_, c.ego_params, c.ego_start_s_m, lane_offset, v0);
  state_.leader =
      car_at(road_, c.leader_params, c.ego_start_s_m + c.leader_gap_m + c.car_length_m, lane_offset, v0);
  state_.ego_projection.segment = track::no_hint;
  state_.leader_projection.segment = track::no_hint;
  leader_front_hint_ = track::no_hint;

  const auto n = static_cast<std::size_t>(c.traffic_cars);
  state_.traffic.assign(n, traffic_car{});
  const double lap_m = road_.length_m();
  for (std::size_t i = 0; i < n; ++i) {
    splitmix64 rng = splitmix64_stream(seed, 1 + i);
    traffic_car& car = state_.traffic[i];
    const double spacing_m = lap_m / static_cast<double>(n + 1);
    car.s_m = road_.wrap_s(c.ego_start_s_m + static_cast<double>(i + 1) * spacing_m +
                           rng.next_uniform(-20.0, 20.0));
    const auto other_lanes = static_cast<std::uint64_t>(road_.lane_count() - 1);
    int lane = static_cast<int>(rng.next() % other_lanes);
    if (lane >= c.ego_lane) ++lane;
    car.lane = lane;
    car.desired_speed_mps = rng.next_uniform(c.traffic_min_speed_mps, c.traffic_max_speed_mps);
    car.speed_mps = car.desired_speed_mps;
  }
  boxes_.assign(n + 1, vehicle_box{});
  traffic_accel_.assign(n, 0.0);
  refresh_derived();
}

double world::signed_ds(double from_s_m, double to_s_m) const {
  double d = road_.wrap_s(to_s_m - from_s_m);
  if (d >= 0.5 * road_.length_m()) d -= road_.length_m();
  return d;
}

vehicle_box world::ego_box() const {
  return vehicle_box{state_.ego.x_m, state_.ego.y_m, state_.ego.yaw_rad, config_.car_length_m,
                     config_.car_width_m};
}

namespace {

// Cars as (s, lane, speed): index 0 = ego, 1 = leader, 2 + i = traffic car i.
struct car_ref {
  double s_m;
  int lane;
  double speed_mps;
};

car_ref car_ref_at(const world_state& st, const track& road, std::size_t index) {
  if (index == 0) return {st.ego_projection.s_m, road.lane_of(st.ego_projection.offset_m), st.ego.vx_mps};
  if (index == 1) {
    return {st.leader_projection.s_m, road.lane_of(st.leader_projection.offset_m), st.leader.vx_mps};
  }
  const traffic_car& t = st.traffic[index - 2];
  return {t.s_m, t.lane, t.speed_mps};
}

}  // namespace

lane_neighbor world::car_ahead(int lane, double s_m) const {
  return nearest_in_lane(lane, s_m, +1.0);
}

lane_neighbor world::car_behind(int lane, double s_m) const {
  return nearest_in_lane(lane, s_m, -1.0);
}

// The nearest car (other than the ego) in `lane` ahead of s_m (direction +1) or behind it
// (direction -1), with its bumper-to-bumper gap.
lane_neighbor world::nearest_in_lane(int lane, double s_m, double direction) const {
  lane_neighbor best{};
  double best_distance = 0.0;
  const std::size_t count = state_.traffic.size() + 2;
  for (std::size_t i = 1; i < count; ++i) {
    const car_ref r = car_ref_at(state_, road_, i);
    if (r.lane != lane) continue;
    const double distance = direction * signed_ds(s_m, r.s_m);
    if (distance > 0.0 && (!best.present || distance < best_distance)) {
      best = {true, std::max(0.0, distance - config_.car_length_m), r.speed_mps};
      best_distance = distance;
    }
  }
  return best;
}

void world::step(const vehicle_controls& ego_controls) {
  const world_config& c = config_;
  state_.ego_controls = ego_controls;

  // Leader: P controller on the profile speed (with the profile's acceleration as feed-forward) and
  // lane keeping in its own lane.
  const double v_ref = leader_speed_mps(c.leader_profile, seed_, state_.time_s);
  const double a_ref = leader_accel_mps2(c.leader_profile, seed_, state_.time_s);
  vehicle_controls lc{};
  accel_to_pedals(c.leader_params, state_.leader,
                  a_ref + c.leader_speed_gain_per_s * (v_ref - state_.leader.vx_mps), lc);
  lc.steer = lane_keeping_steer(road_, c.leader_params, c.lane_keeping, state_.leader,
                                road_.lane_center_offset_m(c.ego_lane), leader_front_hint_);
  state_.leader_controls = lc;

  // Traffic: IDM accelerations from the current state, all at once (the ego and leader count as
  // leaders when their centre is in the traffic car's lane).
  const std::size_t count = state_.traffic.size() + 2;
  for (std::size_t i = 0; i < state_.traffic.size(); ++i) {
    const traffic_car& t = state_.traffic[i];
    double gap_m = idm_no_leader_gap_m;
    double lead_speed = 0.0;
    double best_ds = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
      if (j == i + 2) continue;
      const car_ref r = car_ref_at(state_, road_, j);
      if (r.lane != t.lane) continue;
      const double ds = signed_ds(t.s_m, r.s_m);
      if (ds > 0.0 && (gap_m == idm_no_leader_gap_m || ds < best_ds)) {
        best_ds = ds;
        gap_m = std::max(0.0, ds - c.car_length_m);
        lead_speed = r.speed_mps;
      }
    }
    idm_params p = c.traffic_idm;
    p.desired_speed_mps = t.desired_speed_mps;
    traffic_accel_[i] = idm_accel_mps2(p, t.speed_mps, gap_m, lead_speed);
  }

  state_.ego = vehicle_control_step(c.ego_params, c.surface, state_.ego, ego_controls);
  state_.leader = vehicle_control_step(c.leader_params, c.surface, state_.leader, lc);
  for (std::size_t i = 0; i < state_.traffic.size(); ++i) {
    traffic_car& t = state_.traffic[i];
    const double v_new = std::max(0.0, t.speed_mps + traffic_accel_[i] * control_step_s);
    t.s_m = road_.wrap_s(t.s_m + 0.5 * (t.speed_mps + v_new) * control_step_s);
    t.speed_mps = v_new;
    t.accel_mps2 = traffic_accel_[i];
  }
  ++state_.step;
  state_.time_s = static_cast<double>(state_.step) * control_step_s;
  refresh_derived();
}

void world::refresh_derived() {
  const world_config& c = config_;
  state_.ego_projection = road_.project(state_.ego.x_m, state_.ego.y_m, state_.ego_projection.segment);
  state_.leader_projection =
      road_.project(state_.leader.x_m, state_.leader.y_m, state_.leader_projection.segment);
  state_.leader_target_speed_mps = leader_speed_mps(c.leader_profile, seed_, state_.time_s);
  boxes_[0] =
      vehicle_box{state_.leader.x_m, state_.leader.y_m, state_.leader.yaw_rad, c.car_length_m, c.car_width_m};
  for (std::size_t i = 0; i < state_.traffic.size(); ++i) {
    const traffic_car& t = state_.traffic[i];
    const pose2 pose = road_.pose_at(t.s_m, road_.lane_center_offset_m(t.lane));
    boxes_[i + 1] = vehicle_box{pose.x_m, pose.y_m, pose.heading_rad, c.car_length_m, c.car_width_m};
  }
  const vehicle_box ego = ego_box();
  state_.collision = false;
  for (const vehicle_box& b : boxes_) {
    if (boxes_overlap(ego, b)) {
      state_.collision = true;
      break;
    }
  }
  state_.off_road = !road_.on_road(state_.ego_projection.offset_m);
}

}  // namespace cpsdrive::sim
