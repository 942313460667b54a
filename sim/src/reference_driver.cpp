// cpsdrive::sim reference driver (sim/include/cpsdrive/sim/reference_driver.hpp).
#include "cpsdrive/sim/reference_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "cpsdrive/base/require.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"cpsdrive::sim reference_driver_params"};

}  // namespace

void validate(const reference_driver_params& p) {
  validate(p.idm);
  validate(p.mobil);
  require(std::isfinite(p.decision_interval_s) && p.decision_interval_s > 0.0,
          "decision_interval_s must be > 0");
  require(std::isfinite(p.lane_change_duration_s) && p.lane_change_duration_s > 0.0,
          "lane_change_duration_s must be > 0");
  require(std::isfinite(p.platoon_lane_bias_mps2) && p.platoon_lane_bias_mps2 >= 0.0,
          "platoon_lane_bias_mps2 must be >= 0");
  require(std::isfinite(p.advisory_lookahead_s) && p.advisory_lookahead_s >= 0.0,
          "advisory_lookahead_s must be >= 0");
}

reference_driver::reference_driver(reference_driver_params params) : params_(std::move(params)) {
  validate(params_);
}

void reference_driver::reset(const world& w) {
  steer_hint_ = track::no_hint;
  const int lane = w.ego_lane();
  target_lane_ = lane == track::off_road_lane ? w.config().ego_lane : lane;
  from_lane_ = target_lane_;
  changing_ = false;
  change_elapsed_s_ = 0.0;
  next_decision_s_ = w.state().time_s + params_.decision_interval_s;
  last_time_s_ = w.state().time_s;
  lane_changes_ = 0;
}

// MOBIL on both neighbouring lanes with the platoon-lane preference; the larger biased incentive wins.
void reference_driver::decide_lane_change(const world& w) {
  const world_state& st = w.state();
  const track& road = w.road();
  const int platoon_lane = w.config().ego_lane;
  const double s = st.ego_projection.s_m;
  lane_change_situation sit{};
  sit.ego_speed_mps = st.ego.vx_mps;
  sit.ego_length_m = w.config().car_length_m;
  sit.current_leader = to_mobil(w.car_ahead(target_lane_, s));
  sit.current_follower = to_mobil(w.car_behind(target_lane_, s));
  int best_lane = target_lane_;
  double best_incentive = 0.0;
  for (int candidate : {target_lane_ - 1, target_lane_ + 1}) {
    if (candidate < 0 || candidate >= road.lane_count()) continue;
    sit.target_leader = to_mobil(w.car_ahead(candidate, s));
    sit.target_follower = to_mobil(w.car_behind(candidate, s));
    const lane_change_direction dir =
        candidate > target_lane_ ? lane_change_direction::left : lane_change_direction::right;
    const mobil_decision d = mobil_decide_lane_change(params_.mobil, params_.idm, params_.idm, sit, dir);
    double incentive = d.incentive_mps2;
    if (target_lane_ == platoon_lane) incentive -= params_.platoon_lane_bias_mps2;
    if (candidate == platoon_lane) incentive += params_.platoon_lane_bias_mps2;
    if (d.safe && incentive > best_incentive) {
      best_incentive = incentive;
      best_lane = candidate;
    }
  }
  if (best_lane != target_lane_) {
    from_lane_ = target_lane_;
    target_lane_ = best_lane;
    changing_ = true;
    change_elapsed_s_ = 0.0;
    ++lane_changes_;
  }
}

vehicle_controls reference_driver::act(const world& w) {
  const world_state& st = w.state();
  const track& road = w.road();
  const vehicle_params& car = w.config().ego_params;
  const double dt = std::max(0.0, st.time_s - last_time_s_);
  last_time_s_ = st.time_s;

  if (changing_) {
    change_elapsed_s_ += dt;
    if (change_elapsed_s_ >= params_.lane_change_duration_s) {
      changing_ = false;
      from_lane_ = target_lane_;
    }
  }
  if (params_.lane_changes && !changing_ && st.time_s + 1e-9 >= next_decision_s_) {
    next_decision_s_ = st.time_s + params_.decision_interval_s;
    decide_lane_change(w);
  }

  // Longitudinal: IDM on the car ahead in the target lane (and in the lane being left, while
  // changing), desired speed capped by the curve advisory a little ahead.
  const double s = st.ego_projection.s_m;
  const double v = std::max(st.ego.vx_mps, 0.0);
  idm_params p = params_.idm;
  p.desired_speed_mps = std::max(
      1.0, std::min(p.desired_speed_mps, w.speed_advisory().at(s + params_.advisory_lookahead_s * v)));
  const lane_neighbor ahead = w.car_ahead(target_lane_, s);
  double accel = idm_accel_mps2(p, v, ahead.present ? ahead.gap_m : idm_no_leader_gap_m, ahead.speed_mps);
  if (changing_) {
    const lane_neighbor old_ahead = w.car_ahead(from_lane_, s);
    if (old_ahead.present)
      accel = std::min(accel, idm_accel_mps2(p, v, old_ahead.gap_m, old_ahead.speed_mps));
  }
  vehicle_controls c{};
  accel_to_pedals(car, st.ego, accel, c);

  // Lateral: Stanley on a target offset that glides from the old lane's centre to the new one's.
  double offset = road.lane_center_offset_m(target_lane_);
  if (changing_) {
    const double from = road.lane_center_offset_m(from_lane_);
    const double progress = std::min(1.0, change_elapsed_s_ / params_.lane_change_duration_s);
    offset = lane_change_offset_m(from, offset, progress);
  }
  c.steer = lane_keeping_steer(road, car, params_.lane_keeping, st.ego, offset, steer_hint_);
  c.shifting = gear_mode::automatic;
  return c;
}

driving_action to_driving_action(const vehicle_controls& c) noexcept {
  return driving_action{std::clamp(c.steer, -1.0, 1.0), std::clamp(c.throttle, 0.0, 1.0),
                        std::clamp(c.brake, 0.0, 1.0)};
}

int nearest_action(const vehicle_controls& c, const action_levels& levels) noexcept {
  const double half_steer = 0.5 * levels.steer;
  const int steer_index = c.steer > half_steer ? 0 : (c.steer < -half_steer ? 2 : 1);
  const double accel_above = 0.5 * (levels.hold_throttle + levels.accel_throttle);
  const int longitudinal_index = c.brake > 0.5 * levels.brake ? 0 : (c.throttle > accel_above ? 2 : 1);
  return 3 * steer_index + longitudinal_index;
}

}  // namespace cpsdrive::sim
