// Reward of the DDQN driving agent; formulas, readings and sources in docs/sim-reward-metrics.md.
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

// RF_speed, Eq. 6, before the group weight. Eq. 6 alone rises with v for ever; the paper's intent
// ("as fast as possible without exceeding the limit") needs the fold f above the limit.
double speed_term(const reward_inputs& in, const reward_weights& w) {
  const double v = in.ego_speed_mps;
  const double v_limit = in.target_speed_mps;
  const double slope = w.form == reward_form::previous ? 1.0 : w.overspeed_slope;
  const double folded = v <= v_limit ? v : v_limit - slope * (v - v_limit);
  if (w.form == reward_form::paper && w.speed_form == speed_reading::difference) {
    return w.speed_weight * (folded - v_limit + w.speed_offset);
  }
  // The clamp keeps a runaway speed from outweighing the crash term.
  const double offset = w.form == reward_form::previous ? 0.0 : w.speed_offset;
  return w.speed_weight * (std::clamp(folded / v_limit, -1.0, 1.0) + offset);
}

// RF_dist, Eq. 10, before the group weight, with p = the p_dist in use.
double distance_term(double p_m, double gap_m, const reward_weights& w) {
  double margin = 0.0;
  if (w.distance_form == distance_reading::ratio) {
    // a_dist = 0 (contact) is the worst case whatever p is; +infinity (no car ahead) gives p / a = 0,
    // the limit of an ever larger gap, so the term has no jump when the car ahead drops out of sight.
    const double ratio = gap_m > 0.0 ? p_m / gap_m : std::numeric_limits<double>::infinity();
    margin = w.distance_offset - ratio;
  } else {
    margin = w.distance_offset - 1.0 + (gap_m - p_m) / w.distance_difference_scale_m;
  }
  return w.distance_weight * std::clamp(margin, -1.0, 1.0);
}

}  // namespace

double paper_safe_distance_raw_m(const paper_safe_distance_inputs& in) {
  require(finite_non_negative(in.anterior_speed_mps), "anterior speed must be finite and >= 0");
  require(finite_non_negative(in.posterior_speed_mps), "posterior speed must be finite and >= 0");
  require(std::isfinite(in.anterior_accel_mps2) && std::isfinite(in.posterior_accel_mps2),
          "accelerations must be finite");
  require(finite_non_negative(in.response_delay_s), "response delay must be finite and >= 0");
  require(finite_positive(in.min_decel_difference_mps2),
          "deceleration difference floor must be finite and > 0");

  const double r = in.response_delay_s;
  const double b_ant = std::abs(in.anterior_accel_mps2);
  const double b_post = std::abs(in.posterior_accel_mps2);
  // At D = 0 Eq. 7 has a pole (+inf on one side, -inf on the other); both cars cruising is exactly that
  // case, so the magnitude is floored. D = 0 goes to the + side, where a distance is required: the
  // cautious choice when the formula cannot tell.
  double d = b_ant - b_post;
  if (std::abs(d) < in.min_decel_difference_mps2) {
    d = d < 0.0 ? -in.min_decel_difference_mps2 : in.min_decel_difference_mps2;
  }
  // As printed, the bracket is >= 0 when the gap opens (or holds); only its square enters.
  const double bracket_mps = in.anterior_speed_mps + b_ant * r - in.posterior_speed_mps;
  const double first = in.closing_only && bracket_mps >= 0.0 ? 0.0 : bracket_mps * bracket_mps / (2.0 * d);
  const double delay_term = 0.5 * b_ant * r * r;
  const double sign = in.delay_sign == eq7_delay_sign::minus ? -1.0 : 1.0;
  return first + sign * delay_term;
}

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
              finite_non_negative(w.distance_weight) &&
              finite_non_negative(w.legitimate_lane_change_reward) &&
              finite_non_negative(w.illegitimate_lane_change_penalty) &&
              finite_non_negative(w.irrational_lane_change_penalty) && finite_non_negative(w.crash_penalty) &&
              finite_non_negative(w.lane_centre_weight) && finite_non_negative(w.safe_group_weight) &&
              finite_non_negative(w.speed_group_weight) && finite_non_negative(w.legitimate_group_weight) &&
              finite_non_negative(w.efficiency_group_weight),
          "weights must be finite and >= 0");
  require(std::isfinite(w.speed_offset) && std::isfinite(w.distance_offset), "offsets rho must be finite");
  require(finite_non_negative(w.overspeed_slope), "overspeed slope must be finite and >= 0");
  require(finite_positive(w.distance_difference_scale_m), "distance difference scale must be finite and > 0");
  require(finite_non_negative(w.paper_min_gap_m), "paper minimum gap must be finite and >= 0");
  require(finite_positive(w.min_decel_difference_mps2),
          "deceleration difference floor must be finite and > 0");
  require(finite_non_negative(w.safe_distance_response_delay_s),
          "safe-distance delay must be finite and >= 0");
  require(finite_non_negative(w.min_lane_change_interval_s), "lane-change interval must be finite and >= 0");
  require(finite_positive(w.lane_half_width_m), "lane half width must be finite and > 0");
  require(finite_positive(in.target_speed_mps), "target speed must be finite and > 0");
  require(finite_non_negative(in.ego_speed_mps), "ego speed must be finite and >= 0");
  require(non_negative_or_inf(in.gap_m), "gap must be >= 0 (+infinity = no car ahead)");
  require(non_negative_or_inf(in.time_since_last_lane_change_s),
          "time since last lane change must be >= 0 (+infinity = none)");
  require(std::isfinite(in.lane_centre_offset_m), "lane-centre offset must be finite");

  const bool paper = w.form == reward_form::paper;
  // The previous reward had no group weights: every term counted once.
  const double v1 = paper ? w.safe_group_weight : 1.0;
  const double v2 = paper ? w.speed_group_weight : 1.0;
  const double v3 = paper ? w.legitimate_group_weight : 1.0;
  const double v4 = paper ? w.efficiency_group_weight : 1.0;

  reward_terms r;
  r.speed = v2 * speed_term(in, w);

  // RF_dist from Eq. 7. A negative Eq. 7 (the rear car decelerates harder, or the delay term outweighs
  // the closing term) asks for no distance, not for an overlap: it is clamped at 0 before the
  // standstill gap is added, so p_dist >= paper_min_gap_m and a_dist = 0 is never 'safe'.
  paper_safe_distance_inputs pd;
  pd.anterior_speed_mps = std::max(0.0, in.leader_speed_mps);
  pd.anterior_accel_mps2 = in.leader_accel_mps2;
  pd.posterior_speed_mps = in.ego_speed_mps;
  pd.posterior_accel_mps2 = in.ego_accel_mps2;
  pd.response_delay_s = in.response_delay_s;
  pd.min_decel_difference_mps2 = w.min_decel_difference_mps2;
  pd.delay_sign = w.delay_sign;
  pd.closing_only = w.eq7_closing_only;
  if (std::isfinite(in.gap_m)) {
    r.paper_safe_distance_m = w.paper_min_gap_m + std::max(0.0, paper_safe_distance_raw_m(pd));
  } else {
    r.paper_safe_distance_m = w.paper_min_gap_m;
  }
  if (paper) {
    double d = distance_term(r.paper_safe_distance_m, in.gap_m, w);
    if (w.distance_needs_speed && d > 0.0) d *= std::min(1.0, in.ego_speed_mps / in.target_speed_mps);
    r.distance = v1 * d;
  }

  // Addition: RSS-style safe gap, penalty proportional to the fraction of d_safe that is missing.
  safe_distance_inputs sd;
  sd.follower_speed_mps = in.ego_speed_mps;
  sd.follower_accel_mps2 = in.ego_accel_mps2;
  sd.follower_brake_mps2 = in.ego_brake_mps2;
  sd.leader_speed_mps = in.leader_speed_mps;
  sd.leader_brake_mps2 = in.leader_brake_mps2;
  sd.response_delay_s = w.safe_distance_response_delay_s;
  sd.min_gap_m = w.min_gap_m;
  r.safe_distance_m = safe_distance_m(sd);
  if (std::isfinite(in.gap_m) && in.gap_m < r.safe_distance_m) {
    r.safe_distance = -v1 * w.safe_distance_weight * (r.safe_distance_m - in.gap_m) / r.safe_distance_m;
  }

  // Lane changes: judged on the step the change begins.
  if (in.lane_change_started) {
    const bool irrational = in.time_since_last_lane_change_s < w.min_lane_change_interval_s;
    if (irrational) r.irrational_lane_change = -v4 * w.irrational_lane_change_penalty;
    if (!in.lane_change_legitimate) {
      r.illegitimate_lane_change = -v3 * w.illegitimate_lane_change_penalty;
    } else if (!irrational) {
      r.legitimate_lane_change = v3 * w.legitimate_lane_change_reward;
    }
  }

  if (in.crashed) r.crash = -v1 * w.crash_penalty;

  r.lane_centre =
      -v3 * w.lane_centre_weight * std::min(1.0, std::abs(in.lane_centre_offset_m) / w.lane_half_width_m);

  r.safe_group = r.distance + r.crash + r.safe_distance;
  r.speed_group = r.speed;
  r.legitimate_group = r.legitimate_lane_change + r.illegitimate_lane_change + r.lane_centre;
  r.efficiency_group = r.irrational_lane_change;
  r.total = r.safe_group + r.speed_group + r.legitimate_group + r.efficiency_group;
  return r;
}

}  // namespace cpsdrive::sim
