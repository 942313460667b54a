// cpsdrive::sim reward terms of the DDQN driving agent (Alohali et al., PeerJ Comput. Sci. 11:e2823,
// 2025): a speed term, a safe-distance term, three lane-change terms (legitimate, illegitimate,
// irrational = too soon after the previous one), a crash term and a lane-centre term, each returned
// separately with their sum so logs can show the breakdown.
// Part of sim/ but independent of the rest of the project: pure functions of plain data, SI units,
// units in the names. Every formula, its source (paper equation or our choice) and a worked example
// are in docs/sim-reward-metrics.md.
#pragma once

#include <limits>

namespace cpsdrive::sim {

inline constexpr double mps_per_mph = 0.44704;
// The platoon leader's cruise speed in the paper's scenario: 80 mph.
inline constexpr double platoon_leader_speed_mps = 80.0 * mps_per_mph;  // 35.7632 m/s

// Inputs of the safe following distance (docs: "Safe distance").
struct safe_distance_inputs {
  double follower_speed_mps = 0.0;   // ego (following) car, >= 0
  double follower_accel_mps2 = 0.0;  // ego's current acceleration; only its positive part is used
  double follower_brake_mps2 = 6.0;  // braking deceleration the ego can count on, > 0
  double leader_speed_mps = 0.0;     // car ahead, >= 0
  double leader_brake_mps2 = 8.0;    // hardest braking the car ahead may do, > 0
  double response_delay_s = 0.5;     // sensing + decision + actuation delay of the ego, >= 0
  double min_gap_m = 2.0;            // gap still wanted when both cars stand still, >= 0
};

// d_safe = d_min + max(0, v_f t_r + a t_r^2 / 2 + (v_f + a t_r)^2 / (2 b_f) - v_l^2 / (2 b_l)),
// a = max(0, a_f). Throws std::invalid_argument on negative/non-finite speeds, non-positive brakes,
// negative delay or gap.
double safe_distance_m(const safe_distance_inputs& in);

// Weights and parameters of the reward. Weights are magnitudes (>= 0); the terms carry the sign.
struct reward_weights {
  double speed_weight = 1.0;                      // speed term at exactly the target speed
  double safe_distance_weight = 1.0;              // penalty when the gap is zero (scaled by deficit)
  double legitimate_lane_change_reward = 0.2;     // bonus for a safe, motivated lane change
  double illegitimate_lane_change_penalty = 1.0;  // penalty for an unsafe or pointless lane change
  double irrational_lane_change_penalty = 0.5;    // penalty for a lane change too soon after the last
  double min_lane_change_interval_s = 5.0;        // changes closer than this are 'irrational'
  double crash_penalty = 10.0;                    // penalty on the step of a crash; dominates the rest
  double lane_centre_weight = 0.2;                // penalty at (or beyond) half a lane off centre
  double lane_half_width_m = 1.875;               // half of a 3.75 m lane, > 0
  double min_gap_m = 2.0;                         // d_min of the safe distance
};

// One step's situation, as plain data.
struct reward_inputs {
  double ego_speed_mps = 0.0;
  double target_speed_mps = platoon_leader_speed_mps;  // desired speed, > 0
  // Gap (bumper to bumper) to the car ahead in the ego's lane; +infinity = no car ahead.
  double gap_m = std::numeric_limits<double>::infinity();
  double leader_speed_mps = 0.0;
  double ego_accel_mps2 = 0.0;
  double ego_brake_mps2 = 6.0;
  double leader_brake_mps2 = 8.0;
  double response_delay_s = 0.5;
  bool lane_change_started = false;     // the agent began a lane change on this step
  bool lane_change_legitimate = false;  // ...and it was safe and had a reason (set by the caller)
  // Time since the previous lane change began; +infinity = none yet this episode.
  double time_since_last_lane_change_s = std::numeric_limits<double>::infinity();
  bool crashed = false;               // collision or leaving the road on this step
  double lane_centre_offset_m = 0.0;  // signed lateral offset from the centre of the ego's lane
};

// Every term with its sign, plus the total and the safe distance used.
struct reward_terms {
  double speed = 0.0;
  double safe_distance = 0.0;             // <= 0
  double legitimate_lane_change = 0.0;    // >= 0
  double illegitimate_lane_change = 0.0;  // <= 0
  double irrational_lane_change = 0.0;    // <= 0
  double crash = 0.0;                     // <= 0
  double lane_centre = 0.0;               // <= 0
  double total = 0.0;                     // sum of the seven terms above
  double safe_distance_m = 0.0;           // d_safe used by the safe_distance term (diagnostic)
};

// Throws std::invalid_argument on inputs outside the documented ranges.
reward_terms compute_reward(const reward_inputs& in, const reward_weights& w = {});

}  // namespace cpsdrive::sim
