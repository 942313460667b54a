// Reward terms of the DDQN driving agent; formulas and sources in docs/sim-reward-metrics.md.
#include "cpsdrive/sim/reward.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/require.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"cpsdrive::sim reward"};

bool finite_non_negative(double x) {
  return std::isfinite(x) && x >= 0.0;
}
bool finite_positive(double x) {
  return std::isfinite(x) && x > 0.0;
}
// >= 0, +infinity allowed, NaN rejected.
bool non_negative_or_inf(double x) {
  return !std::isnan(x) && x >= 0.0;
}

}  // namespace

double safe_distance_m(const safe_distance_inputs& in) {
  require(finite_non_negative(in.follower_speed_mps), "follower speed must be finite and >= 0");
  require(std::isfinite(in.follower_accel_mps2), "follower acceleration must be finite");
  require(finite_positive(in.follower_brake_mps2), "follower braking must be finite and > 0");
  require(finite_non_negative(in.leader_speed_mps), "leader speed must be finite and >= 0");
  require(finite_positive(in.leader_brake_mps2), "leader braking must be finite and > 0");
  require(finite_non_negative(in.response_delay_s), "response delay must be finite and >= 0");
  require(finite_non_negative(in.min_gap_m), "minimum gap must be finite and >= 0");

  const double t = in.response_delay_s;
  const double a = std::max(0.0, in.follower_accel_mps2);  // braking during the delay is not credited
  const double v_f = in.follower_speed_mps;
  const double v_after_delay = v_f + a * t;
  const double delay_travel_m = v_f * t + 0.5 * a * t * t;
  const double follower_stop_m = v_after_delay * v_after_delay / (2.0 * in.follower_brake_mps2);
  const double leader_stop_m = in.leader_speed_mps * in.leader_speed_mps / (2.0 * in.leader_brake_mps2);
  return in.min_gap_m + std::max(0.0, delay_travel_m + follower_stop_m - leader_stop_m);
}

reward_terms compute_reward(const reward_inputs& in, const reward_weights& w) {
  require(finite_non_negative(w.speed_weight) && finite_non_negative(w.safe_distance_weight) &&
              finite_non_negative(w.legitimate_lane_change_reward) &&
              finite_non_negative(w.illegitimate_lane_change_penalty) &&
              finite_non_negative(w.irrational_lane_change_penalty) && finite_non_negative(w.crash_penalty) &&
              finite_non_negative(w.lane_centre_weight),
          "weights must be finite and >= 0");
  require(finite_non_negative(w.min_lane_change_interval_s), "lane-change interval must be finite and >= 0");
  require(finite_positive(w.lane_half_width_m), "lane half width must be finite and > 0");
  require(finite_positive(in.target_speed_mps), "target speed must be finite and > 0");
  require(non_negative_or_inf(in.gap_m), "gap must be >= 0 (+infinity = no car ahead)");
  require(non_negative_or_inf(in.time_since_last_lane_change_s),
          "time since last lane change must be >= 0 (+infinity = none)");
  require(std::isfinite(in.lane_centre_offset_m), "lane-centre offset must be finite");

  reward_terms r;

  // Speed: maximal (= speed_weight) at the target speed, falling linearly with |v - v*| / v*.
  require(finite_non_negative(in.ego_speed_mps), "ego speed must be finite and >= 0");
  const double rel_error = std::abs(in.ego_speed_mps - in.target_speed_mps) / in.target_speed_mps;
  r.speed = w.speed_weight * std::clamp(1.0 - rel_error, -1.0, 1.0);

  // Safe distance: penalty proportional to the fraction of d_safe that is missing.
  safe_distance_inputs sd;
  sd.follower_speed_mps = in.ego_speed_mps;
  sd.follower_accel_mps2 = in.ego_accel_mps2;
  sd.follower_brake_mps2 = in.ego_brake_mps2;
  sd.leader_speed_mps = in.leader_speed_mps;
  sd.leader_brake_mps2 = in.leader_brake_mps2;
  sd.response_delay_s = in.response_delay_s;
  sd.min_gap_m = w.min_gap_m;
  r.safe_distance_m = safe_distance_m(sd);
  if (std::isfinite(in.gap_m) && in.gap_m < r.safe_distance_m) {
    r.safe_distance = -w.safe_distance_weight * (r.safe_distance_m - in.gap_m) / r.safe_distance_m;
  }

  // Lane changes: judged on the step the change begins.
  if (in.lane_change_started) {
    const bool irrational = in.time_since_last_lane_change_s < w.min_lane_change_interval_s;
    if (irrational) r.irrational_lane_change = -w.irrational_lane_change_penalty;
    if (!in.lane_change_legitimate) {
      r.illegitimate_lane_change = -w.illegitimate_lane_change_penalty;
    } else if (!irrational) {
      r.legitimate_lane_change = w.legitimate_lane_change_reward;
    }
  }

  if (in.crashed) r.crash = -w.crash_penalty;

  r.lane_centre =
      -w.lane_centre_weight * std::min(1.0, std::abs(in.lane_centre_offset_m) / w.lane_half_width_m);

  r.total = r.speed + r.safe_distance + r.legitimate_lane_change + r.illegitimate_lane_change +
            r.irrational_lane_change + r.crash + r.lane_centre;
  return r;
}

}  // namespace cpsdrive::sim
