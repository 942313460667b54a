// cpsdrive::sim platoon world (sim/include/cpsdrive/sim/world.hpp). See docs/sim-env.md.
#include "cpsdrive/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "cpsdrive/sim/sensors.hpp"

#include "cpsdrive/base/angle.hpp"
#include "cpsdrive/base/normal_draw.hpp"
#include "cpsdrive/base/require.hpp"
#include "cpsdrive/base/splitmix64.hpp"
#include "fast_trig.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"cpsdrive::sim world"};

// A box with its heading's cosine and sine, worked out once per test rather than once per axis.
struct oriented_box {
  const vehicle_box& box;
  double c;
  double s;
};

oriented_box orient(const vehicle_box& b) noexcept {
  const detail::sin_cos_pair t = detail::fast_sin_cos(b.yaw_rad);
  return {b, t.cos, t.sin};
}

// Half extent of a box along the unit axis (ux, uy).
double half_extent(const oriented_box& o, double ux, double uy) noexcept {
  return 0.5 * o.box.length_m * std::abs(o.c * ux + o.s * uy) +
         0.5 * o.box.width_m * std::abs(-o.s * ux + o.c * uy);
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
  const detail::sin_cos_pair yaw = detail::fast_sin_cos(state.yaw_rad);
  const double fx = state.x_m + p.cg_to_front_axle_m * yaw.cos;
  const double fy = state.y_m + p.cg_to_front_axle_m * yaw.sin;
  const track_projection proj = road.project(fx, fy, hint);
  hint = proj.segment;
  const double cross_track_m = lane_offset_m - proj.offset_m;  // > 0: the lane is to the car's left
  const double heading_error_rad = base::wrap_pi(proj.heading_rad - state.yaw_rad);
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

mobil_neighbor to_mobil(const lane_neighbor& n) noexcept {
  return n.present ? mobil_neighbor{n.gap_m, n.speed_mps} : mobil_neighbor{};
}

double lane_change_offset_m(double from_m, double to_m, double progress) noexcept {
  const double p = std::clamp(progress, 0.0, 1.0);
  return from_m + (to_m - from_m) * (p * p * (3.0 - 2.0 * p));
}

bool boxes_overlap(const vehicle_box& a, const vehicle_box& b) noexcept {
  const double dx = b.x_m - a.x_m;
  const double dy = b.y_m - a.y_m;
  // Boxes whose circumscribed circles are apart (with a margin far above rounding) cannot overlap:
  // the separating-axis test below would find a separating axis, so skip its trigonometry.
  const double reach = 0.5 * (std::sqrt(a.length_m * a.length_m + a.width_m * a.width_m) +
                              std::sqrt(b.length_m * b.length_m + b.width_m * b.width_m));
  if (dx * dx + dy * dy > reach * reach * (1.0 + 1e-6) + 1e-6) return false;
  const oriented_box boxes[2] = {orient(a), orient(b)};
  for (const oriented_box& o : boxes) {
    const double axes[2][2] = {{o.c, o.s}, {-o.s, o.c}};
    for (const auto& u : axes) {
      const double dist = std::abs(dx * u[0] + dy * u[1]);
      if (dist > half_extent(boxes[0], u[0], u[1]) + half_extent(boxes[1], u[0], u[1])) return false;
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
  require(std::isfinite(config_.curve_lateral_fraction) && config_.curve_lateral_fraction > 0.0 &&
              config_.curve_lateral_fraction <= 1.0,
          "curve_lateral_fraction must be in (0, 1]");
  require(std::isfinite(config_.curve_approach_decel_mps2) && config_.curve_approach_decel_mps2 > 0.0,
          "curve_approach_decel_mps2 must be > 0");
  require(std::isfinite(config_.mobil_interval_s) && config_.mobil_interval_s > 0.0,
          "mobil_interval_s must be > 0");
  require(std::isfinite(config_.lane_change_duration_s) && config_.lane_change_duration_s > 0.0 &&
              std::isfinite(config_.sudden_lane_change_duration_s) &&
              config_.sudden_lane_change_duration_s > 0.0,
          "lane change durations must be > 0");
  require(std::isfinite(config_.sudden_safe_decel_mps2) && config_.sudden_safe_decel_mps2 > 0.0,
          "sudden_safe_decel_mps2 must be > 0");
  require(std::isfinite(config_.platoon_lane_exit_bias_mps2) && config_.platoon_lane_exit_bias_mps2 >= 0.0,
          "platoon_lane_exit_bias_mps2 must be >= 0");
  validate(config_.leader_profile);
  validate(config_.traffic_idm);
  validate(config_.traffic_mobil);
  validate(config_.conditions);
  for (int w = 0; w < weather_count; ++w) {
    curve_speed_params cp{};
    cp.max_lateral_accel_mps2 = config_.curve_lateral_fraction *
                                effects_of(static_cast<weather>(w)).surface.mu * standard_gravity_mps2;
    cp.approach_decel_mps2 = config_.curve_approach_decel_mps2;
    advisories_[static_cast<std::size_t>(w)] = curve_speed_limit(road_, cp);
  }
  reset(config_.seed);
}

double world::traffic_desired_speed_mps(const traffic_car& t) const {
  return std::min(t.desired_speed_mps * state_.conditions.effects.speed_factor, speed_advisory().at(t.s_m));
}

idm_params world::traffic_idm_for(const traffic_car& t) const {
  idm_params p = config_.traffic_idm;
  p.desired_speed_mps = std::max(1.0, traffic_desired_speed_mps(t));
  return p;
}

// The one formula of the leader's target speed: its profile speed scaled by the weather, capped by the
// curve advisory at `look_s`.
double world::leader_target_mps(double profile_mps, double look_s) const {
  return std::min(profile_mps * state_.conditions.effects.speed_factor, speed_advisory().at(look_s));
}

// The leader's target now: the advisory half a second ahead of the leader (its pedals lag the target
// by about that much).
double world::leader_target_speed_mps() const {
  // step() worked out the profile at this time already (same function, same time: same value).
  const double profile = state_.time_s == next_profile_time_s_
                             ? next_profile_mps_
                             : leader_speed_mps(config_.leader_profile, seed_, state_.time_s);
  const double look_s = state_.leader_projection.s_m + 0.5 * std::max(state_.leader.vx_mps, 0.0);
  return leader_target_mps(profile, look_s);
}

void world::reset(std::uint64_t seed) {
  seed_ = seed;
  const world_config& c = config_;
  state_ = world_state{};
  next_profile_time_s_ = -1.0;  // no cached profile: times are >= 0
  state_.conditions = resolve_conditions(c.conditions, seed);
  const double lane_offset = road_.lane_center_offset_m(c.ego_lane);
  const double leader_s = c.ego_start_s_m + c.leader_gap_m + c.car_length_m;
  // Both cars start at the leader's target, within the advisory at the ego's position too.
  const double v0 = std::min(leader_target_mps(leader_speed_mps(c.leader_profile, seed, 0.0), leader_s),
                             speed_advisory().at(c.ego_start_s_m));
  state_.ego = car_at(road_, c.ego_params, c.ego_start_s_m, lane_offset, v0);
  state_.leader = car_at(road_, c.leader_params, leader_s, lane_offset, v0);
  state_.ego_projection.segment = track::no_hint;
  state_.leader_projection.segment = track::no_hint;
  leader_front_hint_ = track::no_hint;

  const auto n = static_cast<std::size_t>(c.traffic_cars);
  state_.traffic.assign(n, traffic_car{});
  traffic_rng_.assign(n, base::splitmix64{0});
  const double lap_m = road_.length_m();
  for (std::size_t i = 0; i < n; ++i) {
    base::splitmix64 rng = base::splitmix64_stream(seed, 1 + i);
    traffic_car& car = state_.traffic[i];
    const double spacing_m = lap_m / static_cast<double>(n + 1);
    car.s_m = road_.wrap_s(c.ego_start_s_m + static_cast<double>(i + 1) * spacing_m +
                           rng.next_uniform(-20.0, 20.0));
    const auto other_lanes = static_cast<std::uint64_t>(road_.lane_count() - 1);
    int lane = static_cast<int>(rng.next() % other_lanes);
    if (lane >= c.ego_lane) ++lane;
    car.lane = lane;
    car.from_lane = lane;
    car.offset_m = road_.lane_center_offset_m(lane);
    car.desired_speed_mps = rng.next_uniform(c.traffic_min_speed_mps, c.traffic_max_speed_mps);
    car.speed_mps = traffic_desired_speed_mps(car);
    car.next_decision_s = rng.next_uniform(0.0, c.mobil_interval_s);
    traffic_rng_[i] = rng;
  }
  boxes_.assign(n + 1, vehicle_box{});
  slots_.assign(n + 2, car_slot{});
  traffic_accel_.assign(n, 0.0);
  sensor_rng_ = base::splitmix64_stream(seed, sensor_stream_id);
  command_queue_.assign(static_cast<std::size_t>(state_.conditions.actuation_delay_steps) + 1,
                        vehicle_controls{});
  command_head_ = 0;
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

lane_neighbor world::car_ahead(int lane, double s_m) const {
  return nearest_in_lane(lane, s_m, +1.0, 0, true);
}

lane_neighbor world::car_behind(int lane, double s_m) const {
  return nearest_in_lane(lane, s_m, -1.0, 0, true);
}

lane_neighbor world::nearest_in_lane(int lane, double s_m, double direction, std::size_t skip,
                                     bool skip_ego) const {
  lane_neighbor best{};
  double best_distance = 0.0;
  for (std::size_t i = skip_ego ? 1 : 0; i < slots_.size(); ++i) {
    const car_slot& r = slots_[i];
    if (i == skip || lane < r.lane_lo || lane > r.lane_hi) continue;
    const double distance = direction * signed_ds(s_m, r.s_m);
    if (distance > 0.0 && (!best.present || distance < best_distance)) {
      best = {true, std::max(0.0, distance - config_.car_length_m), r.speed_mps, static_cast<int>(i)};
      best_distance = distance;
    }
  }
  return best;
}

// Starts a lane change of traffic car i to target_lane if it is allowed and safe. Discretionary:
// MOBIL with the platoon-lane rules of world_config. Sudden: the car cut in front of must not have to
// brake harder than sudden_safe_decel (by IDM) and the gaps must be positive beyond the jam distance.
bool world::try_lane_change(std::size_t i, int target_lane, bool sudden) {
  const world_config& c = config_;
  traffic_car& t = state_.traffic[i];
  if (target_lane < 0 || target_lane >= road_.lane_count() || target_lane == t.lane) return false;
  const bool into_platoon = target_lane == c.ego_lane;
  const bool out_of_platoon = t.lane == c.ego_lane;
  if (!sudden && into_platoon) return false;
  const std::size_t self = i + 2;
  lane_change_situation sit{};
  sit.ego_speed_mps = t.speed_mps;
  sit.ego_length_m = c.car_length_m;
  sit.current_leader = to_mobil(nearest_in_lane(t.lane, t.s_m, +1.0, self, false));
  sit.current_follower = to_mobil(nearest_in_lane(t.lane, t.s_m, -1.0, self, false));
  sit.target_leader = to_mobil(nearest_in_lane(target_lane, t.s_m, +1.0, self, false));
  sit.target_follower = to_mobil(nearest_in_lane(target_lane, t.s_m, -1.0, self, false));
  const idm_params own = traffic_idm_for(t);
  const idm_params followers = c.traffic_idm;
  const lane_change_direction dir =
      target_lane > t.lane ? lane_change_direction::left : lane_change_direction::right;
  if (sudden) {
    const mobil_accels acc = mobil_accelerations(own, followers, sit);
    const double min_gap = c.traffic_idm.min_gap_m;
    if (sit.target_leader.gap_m < min_gap || sit.target_follower.gap_m < min_gap) return false;
    if (acc.new_follower_after_mps2 < -c.sudden_safe_decel_mps2) return false;
  } else {
    const mobil_decision d = mobil_decide_lane_change(c.traffic_mobil, own, followers, sit, dir);
    const double bias = out_of_platoon ? c.platoon_lane_exit_bias_mps2 : 0.0;
    if (!d.safe || d.incentive_mps2 + bias <= 0.0) return false;
  }
  t.from_lane = t.lane;
  t.lane = target_lane;
  t.changing = true;
  t.sudden = sudden;
  t.change_elapsed_s = 0.0;
  t.change_duration_s = sudden ? c.sudden_lane_change_duration_s : c.lane_change_duration_s;
  ++t.lane_changes;
  if (sudden) ++t.sudden_lane_changes;
  if (sudden && into_platoon) ++state_.platoon_lane_cut_ins;
  return true;
}

// Each traffic car not already changing lanes draws, every step, whether to start a sudden change
// (two uniforms, always drawn, so the stream does not depend on the traffic) and, at its MOBIL decision
// times, weighs a change to either neighbouring lane (the right one first, as keep-right habits go).
void world::plan_traffic_lane_changes() {
  const world_config& c = config_;
  const double p_sudden = state_.conditions.sudden_lane_change_per_min / 60.0 * control_step_s;
  for (std::size_t i = 0; i < state_.traffic.size(); ++i) {
    traffic_car& t = state_.traffic[i];
    const double u_sudden = traffic_rng_[i].next_unit();
    const double u_side = traffic_rng_[i].next_unit();
    if (t.changing) continue;
    if (u_sudden < p_sudden) {
      const int first = u_side < 0.5 ? t.lane - 1 : t.lane + 1;
      const int second = u_side < 0.5 ? t.lane + 1 : t.lane - 1;
      if (try_lane_change(i, first, true) || try_lane_change(i, second, true)) continue;
    }
    if (state_.time_s + 1e-9 >= t.next_decision_s) {
      // Keep the car's phase: after a long lane change skip the missed decision times, don't burst.
      while (t.next_decision_s <= state_.time_s + 1e-9) t.next_decision_s += c.mobil_interval_s;
      if (!try_lane_change(i, t.lane - 1, false)) try_lane_change(i, t.lane + 1, false);
    }
  }
}

void world::move_traffic(std::size_t i, double accel_mps2) {
  traffic_car& t = state_.traffic[i];
  const double v_new = std::max(0.0, t.speed_mps + accel_mps2 * control_step_s);
  t.s_m = road_.wrap_s(t.s_m + 0.5 * (t.speed_mps + v_new) * control_step_s);
  t.speed_mps = v_new;
  t.accel_mps2 = accel_mps2;
  if (t.changing) {
    t.change_elapsed_s += control_step_s;
    const double p = std::min(1.0, t.change_elapsed_s / t.change_duration_s);
    const double from = road_.lane_center_offset_m(t.from_lane);
    const double to = road_.lane_center_offset_m(t.lane);
    t.offset_m = lane_change_offset_m(from, to, p);
    if (p >= 1.0) {
      t.changing = false;
      t.sudden = false;
      t.from_lane = t.lane;
      t.offset_m = to;
    }
  }
}

void world::step(const vehicle_controls& ego_command) {
  const world_config& c = config_;
  // Actuation delay: a ring of delay + 1 commands; the oldest one reaches the car.
  const std::size_t ring = command_queue_.size();
  command_queue_[command_head_] = ego_command;
  const vehicle_controls applied = command_queue_[(command_head_ + 1) % ring];
  command_head_ = (command_head_ + 1) % ring;
  state_.ego_command = ego_command;
  state_.ego_controls = applied;

  // Leader: P controller on its target speed, with the target's rate of change as feed-forward, and
  // IDM braking when a car ahead in its lane (a cut-in, or the ego) comes too close.
  // The target as refresh_derived() stored it: nothing it depends on has changed since.
  const double v_ref = state_.leader_target_speed_mps;
  // The profile at the next step's time, as that step will compute its time (kept for it).
  next_profile_time_s_ = static_cast<double>(state_.step + 1) * control_step_s;
  next_profile_mps_ = leader_speed_mps(c.leader_profile, seed_, next_profile_time_s_);
  const double profile_next = next_profile_mps_;
  const double look_next = state_.leader_projection.s_m + 0.5 * std::max(state_.leader.vx_mps, 0.0) +
                           std::max(state_.leader.vx_mps, 0.0) * control_step_s;
  const double v_ref_next = leader_target_mps(profile_next, look_next);
  double leader_accel =
      (v_ref_next - v_ref) / control_step_s + c.leader_speed_gain_per_s * (v_ref - state_.leader.vx_mps);
  const lane_neighbor leader_ahead =
      nearest_in_lane(c.ego_lane, state_.leader_projection.s_m, +1.0, 1, false);
  if (leader_ahead.present) {
    idm_params p = c.traffic_idm;
    p.desired_speed_mps = std::max(1.0, v_ref + 5.0);  // the free-road term must not bind near v_ref
    leader_accel = std::min(
        leader_accel,
        idm_accel_prevalidated_mps2(p, state_.leader.vx_mps, leader_ahead.gap_m, leader_ahead.speed_mps));
  }
  vehicle_controls lc{};
  accel_to_pedals(c.leader_params, state_.leader, leader_accel, lc);
  lc.steer = lane_keeping_steer(road_, c.leader_params, c.lane_keeping, state_.leader,
                                road_.lane_center_offset_m(c.ego_lane), leader_front_hint_);
  state_.leader_controls = lc;

  // Traffic: IDM accelerations from the current state, all at once; during a lane change the car
  // heeds the cars ahead in both lanes. (IDM params: the validated config with a desired speed
  // >= 1 m/s, so the per-call validation is skipped.)
  for (std::size_t i = 0; i < state_.traffic.size(); ++i) {
    const traffic_car& t = state_.traffic[i];
    const idm_params p = traffic_idm_for(t);
    const lane_neighbor ahead = nearest_in_lane(t.lane, t.s_m, +1.0, i + 2, false);
    double a = idm_accel_prevalidated_mps2(p, t.speed_mps, ahead.present ? ahead.gap_m : idm_no_leader_gap_m,
                                           ahead.speed_mps);
    if (t.changing) {
      const lane_neighbor old_ahead = nearest_in_lane(t.from_lane, t.s_m, +1.0, i + 2, false);
      if (old_ahead.present)
        a = std::min(a, idm_accel_prevalidated_mps2(p, t.speed_mps, old_ahead.gap_m, old_ahead.speed_mps));
    }
    traffic_accel_[i] = a;
  }
  if (c.traffic_lane_changes) plan_traffic_lane_changes();

  const road_surface& surface = state_.conditions.effects.surface;
  vehicle_control_step_pair(c.ego_params, state_.ego, applied, c.leader_params, state_.leader, lc, surface);
  for (std::size_t i = 0; i < state_.traffic.size(); ++i) move_traffic(i, traffic_accel_[i]);
  ++state_.step;
  state_.time_s = static_cast<double>(state_.step) * control_step_s;
  refresh_derived();
}

void world::sense_ego_ranges(const range_beams& beams, std::span<double> out) {
  sense_ranges(road_, state_.ego.x_m, state_.ego.y_m, state_.ego.yaw_rad, beams, boxes_, out);
  apply_range_noise(out, state_.conditions.effects.beam_noise, sensor_rng_, beams.max_range_m);
}

double world::sense_ego_speed_mps() {
  // Drawn whatever sigma is, so the stream's use is fixed per call.
  const double z = base::next_standard_normal(sensor_rng_, detail::fast_cosine{});
  return std::max(0.0, state_.ego.vx_mps + state_.conditions.speed_sensor_sigma_mps * z);
}

void world::refresh_derived() {
  const world_config& c = config_;
  state_.ego_projection = road_.project(state_.ego.x_m, state_.ego.y_m, state_.ego_projection.segment);
  state_.leader_projection =
      road_.project(state_.leader.x_m, state_.leader.y_m, state_.leader_projection.segment);
  state_.leader_target_speed_mps = leader_target_speed_mps();
  const double half_w = 0.5 * c.car_width_m;
  const auto lanes_of = [&](car_slot& slot, double offset_m) {
    const double lo = offset_m - half_w;
    const double hi = offset_m + half_w;
    if (hi < road_.right_edge_offset_m() || lo > road_.left_edge_offset_m()) {
      slot.lane_lo = 0;
      slot.lane_hi = -1;
      return;
    }
    slot.lane_lo = road_.lane_of(std::max(lo, road_.right_edge_offset_m()));
    slot.lane_hi = road_.lane_of(std::min(hi, road_.left_edge_offset_m()));
  };
  slots_[0].s_m = state_.ego_projection.s_m;
  slots_[0].speed_mps = state_.ego.vx_mps;
  lanes_of(slots_[0], state_.ego_projection.offset_m);
  slots_[1].s_m = state_.leader_projection.s_m;
  slots_[1].speed_mps = state_.leader.vx_mps;
  lanes_of(slots_[1], state_.leader_projection.offset_m);
  boxes_[0] =
      vehicle_box{state_.leader.x_m, state_.leader.y_m, state_.leader.yaw_rad, c.car_length_m, c.car_width_m};
  for (std::size_t i = 0; i < state_.traffic.size(); ++i) {
    const traffic_car& t = state_.traffic[i];
    const pose2 pose = road_.pose_at(t.s_m, t.offset_m);
    double yaw = pose.heading_rad;
    if (t.changing && t.speed_mps > 0.1) {
      // Heading follows the lateral velocity of the smoothstep: d offset / dt = 6 p (1 - p) dy / T.
      const double p = std::min(1.0, t.change_elapsed_s / t.change_duration_s);
      const double dy = road_.lane_center_offset_m(t.lane) - road_.lane_center_offset_m(t.from_lane);
      yaw += std::atan2(6.0 * p * (1.0 - p) * dy / t.change_duration_s, t.speed_mps);
    }
    boxes_[i + 1] = vehicle_box{pose.x_m, pose.y_m, yaw, c.car_length_m, c.car_width_m};
    car_slot& slot = slots_[i + 2];
    slot.s_m = t.s_m;
    slot.speed_mps = t.speed_mps;
    lanes_of(slot, t.offset_m);
  }
  const vehicle_box ego = ego_box();
  state_.collision = false;
  state_.collided_car = -1;
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    if (boxes_overlap(ego, boxes_[k])) {
      state_.collision = true;
      state_.collided_car = static_cast<int>(k) + 1;  // boxes_: the leader, then traffic
      break;
    }
  }
  state_.off_road = !road_.on_road(state_.ego_projection.offset_m);
}

}  // namespace cpsdrive::sim
