// cpsdrive::sim reward of the DDQN driving agent (Alohali et al., PeerJ Comput. Sci. 11:e2823, 2025):
// the six terms of the paper's Table 1 (speed Eq. 6, distance Eqs. 7 and 10, legitimate, illegitimate
// and irrational lane changes, crash) grouped and weighted as in Eq. 20, plus two named additions of
// ours (an RSS-style safe-gap penalty and a lane-centre penalty). Every term is returned separately,
// already weighted, so that logs can show the breakdown and the terms sum to the total.
// Part of sim/ but independent of the rest of the project: pure functions of plain data, SI units,
// units in the names. Every formula, the reading chosen where the paper's text allows two, its source
// (paper equation or our choice) and worked examples are in docs/sim-reward-metrics.md.
#pragma once

#include <limits>

namespace cpsdrive::sim {

inline constexpr double mps_per_mph = 0.44704;
// The platoon leader's cruise speed in the paper's scenario: 80 mph.
inline constexpr double platoon_leader_speed_mps = 80.0 * mps_per_mph;  // 35.7632 m/s

// ---------------------------------------------------------------------------------------------------
// Eq. 7: the paper's safe distance between an anterior (front) and a posterior (rear) vehicle.
// ---------------------------------------------------------------------------------------------------

// The sign of Eq. 7's last term, which the text extraction lost.
enum class eq7_delay_sign {
  minus,  // - |a_ant| R^2 / 2: the reading chosen (the lost operators elsewhere are minus signs)
  plus,   // + |a_ant| R^2 / 2: the other reading
};

struct paper_safe_distance_inputs {
  double anterior_speed_mps = 0.0;    // front car, >= 0
  double anterior_accel_mps2 = 0.0;   // its acceleration now (Eq. 9); only |a| enters Eq. 7
  double posterior_speed_mps = 0.0;   // rear car (the ego), >= 0
  double posterior_accel_mps2 = 0.0;  // its acceleration now (Eq. 9); only |a| enters Eq. 7
  double response_delay_s = 0.02;     // R_delay, >= 0
  // The denominator 2 (|a_ant| - |a_post|) is used with at least this magnitude (> 0): Eq. 7 has a
  // pole at equal decelerations, which is the common case (both cars cruising, a = 0).
  double min_decel_difference_mps2 = 1.0;
  eq7_delay_sign delay_sign = eq7_delay_sign::minus;
  // Ours, off here (Eq. 7 as printed): drop the squared term when the gap opens (v_ant + |a_ant| R >=
  // v_post). The square forgets the sign of the speed difference, so as printed a car pulling away
  // asks for as much distance as one being closed on.
  bool closing_only = false;
};

// Eq. 7 as written, before any clamping (it can be negative):
//   p = (v_ant + |a_ant| R - v_post)^2 / (2 D) -+ |a_ant| R^2 / 2,
//   D = |a_ant| - |a_post| if |D| >= min_decel_difference, else +-min_decel_difference with the sign
//   of D (+ when D = 0: the side on which a distance is required); the first term is 0 when
//   closing_only is set and the gap opens.
// Throws std::invalid_argument on negative / non-finite speeds, a negative delay or a floor <= 0.
double paper_safe_distance_raw_m(const paper_safe_distance_inputs& in);

// ---------------------------------------------------------------------------------------------------
// Our addition: the RSS-style worst-case following distance (the form this project used before the
// paper's Eq. 7 was readable; kept as the safe_distance term).
// ---------------------------------------------------------------------------------------------------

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

// ---------------------------------------------------------------------------------------------------
// The reward.
// ---------------------------------------------------------------------------------------------------

// Eq. 6 has two readings: delta1 (v / v_limit + rho1) and delta1 (v - v_limit + rho1).
enum class speed_reading {
  ratio,       // chosen: bounded and scale-free (docs: "Scale and learnability")
  difference,  // in m/s: delta1 must be about 1 / v_limit to be O(1), and it is unbounded below
};

// Eq. 10 has two readings: delta2 (p_dist / a_dist + rho2) and delta2 (p_dist - a_dist + rho2).
enum class distance_reading {
  ratio,       // chosen: dimensionless, same meaning at every speed
  difference,  // in metres, normalised here by distance_difference_scale_m
};

// Which reward the env computes: the paper's (default) or the one before issue 10 (no RF_dist, no
// group weights). Everything else is shared, so the switch isolates what the paper adds.
enum class reward_form { paper, previous };

// Weights and parameters of the reward. Weights are magnitudes (>= 0); the terms carry the sign.
struct reward_weights {
  reward_form form = reward_form::paper;

  // Eq. 20 group weights: RF = v1 safe + v2 speed + v3 legitimate + v4 efficiency. Group members:
  //   safe        = RF_dist + RF_crash + safe_distance (addition)
  //   speed       = RF_speed
  //   legitimate  = RF_legitimate + RF_illegitimate + lane_centre (addition)
  //   efficiency  = RF_irrational
  double safe_group_weight = 1.0;        // v1
  double speed_group_weight = 1.0;       // v2
  double legitimate_group_weight = 1.0;  // v3
  double efficiency_group_weight = 1.0;  // v4

  // RF_speed (Eq. 6): delta1 (f(v) / v_limit + rho1) in the ratio reading, f folding overspeed back.
  speed_reading speed_form = speed_reading::ratio;
  double speed_weight = 1.0;     // delta1 (ratio reading: the term at exactly the limit)
  double speed_offset = 0.0;     // rho1 (in the difference reading: m/s)
  double overspeed_slope = 1.0;  // f(v) = v_limit - slope (v - v_limit) above the limit, >= 0
  // RF_dist (Eqs. 7, 10): delta2 clamp(rho2 - p / a, -1, 1) in the ratio reading.
  distance_reading distance_form = distance_reading::ratio;
  double distance_weight = 1.0;               // delta2
  double distance_offset = 1.0;               // rho2: 1 puts the term's zero at a_dist = p_dist
  double distance_difference_scale_m = 20.0;  // difference reading: metres per unit of the term, > 0
  double paper_min_gap_m = 2.0;               // added to max(0, Eq. 7): the gap wanted at standstill
  double min_decel_difference_mps2 = 1.0;     // Eq. 7's denominator floor (see paper_safe_distance_inputs)
  eq7_delay_sign delay_sign = eq7_delay_sign::minus;
  bool eq7_closing_only = true;  // ours (see paper_safe_distance_inputs::closing_only); false = as printed
  // Ours: the positive part of RF_dist is scaled by min(1, v / v_limit), so that a distance is only
  // credited while driving. Without it a car standing still far behind earns the full term every step
  // (docs: "Scale and learnability"); false = Eq. 10 alone.
  bool distance_needs_speed = true;

  double legitimate_lane_change_reward = 0.2;     // RF_legitimate: a safe, motivated lane change
  double illegitimate_lane_change_penalty = 1.0;  // RF_illegitimate: an unsafe or pointless lane change
  double irrational_lane_change_penalty = 0.5;    // RF_irrational: a lane change too soon after the last
  double min_lane_change_interval_s = 5.0;        // changes closer than this are 'irrational'
  double crash_penalty = 10.0;                    // RF_crash, on the step of a crash; dominates the rest

  // Addition: RSS-style safe-gap penalty (safe_distance term), in [-weight, 0].
  double safe_distance_weight = 1.0;            // penalty when the gap is zero (scaled by deficit)
  double min_gap_m = 2.0;                       // d_min of the RSS safe distance
  double safe_distance_response_delay_s = 0.5;  // its t_r: a design margin, not the measured delay
  // Addition: lane-centre penalty, in [-weight, 0].
  double lane_centre_weight = 0.2;   // penalty at (or beyond) half a lane off centre
  double lane_half_width_m = 1.875;  // half of a 3.75 m lane, > 0
};

// One step's situation, as plain data.
struct reward_inputs {
  double ego_speed_mps = 0.0;
  double target_speed_mps = platoon_leader_speed_mps;  // v_limit of Eq. 6, > 0
  // Gap (bumper to bumper) to the car ahead in the ego's lane; +infinity = no car ahead.
  double gap_m = std::numeric_limits<double>::infinity();
  double leader_speed_mps = 0.0;        // car ahead (unused without one)
  double ego_accel_mps2 = 0.0;          // Eq. 9 finite difference (the env) or any estimate
  double leader_accel_mps2 = 0.0;       // of the car ahead, the same way
  double response_delay_s = 0.02;       // R_delay of Eq. 7: the env gives (actuation delay + 1) steps
  double ego_brake_mps2 = 6.0;          // RSS addition: braking the ego can count on
  double leader_brake_mps2 = 8.0;       // RSS addition: hardest braking of the car ahead
  bool lane_change_started = false;     // the agent began a lane change on this step
  bool lane_change_legitimate = false;  // ...and it was safe and had a reason (set by the caller)
  // Time since the previous lane change began; +infinity = none yet this episode.
  double time_since_last_lane_change_s = std::numeric_limits<double>::infinity();
  bool crashed = false;               // collision or leaving the road on this step
  double lane_centre_offset_m = 0.0;  // signed lateral offset from the centre of the ego's lane
};

// Every term with its sign and its group weight applied, the group sums, the total and diagnostics.
struct reward_terms {
  // The paper's six terms (Table 1).
  double speed = 0.0;                     // RF_speed, > 0 between standstill and twice the limit
  double distance = 0.0;                  // RF_dist, in [-1, 1] x weights, > 0 beyond p_dist if moving
  double legitimate_lane_change = 0.0;    // RF_legitimate, >= 0
  double illegitimate_lane_change = 0.0;  // RF_illegitimate, <= 0
  double irrational_lane_change = 0.0;    // RF_irrational, <= 0
  double crash = 0.0;                     // RF_crash, <= 0
  // Our additions.
  double safe_distance = 0.0;  // RSS-style safe-gap penalty, <= 0
  double lane_centre = 0.0;    // <= 0
  // Eq. 20 groups (sums of the terms above).
  double safe_group = 0.0;
  double speed_group = 0.0;
  double legitimate_group = 0.0;
  double efficiency_group = 0.0;
  double total = 0.0;  // sum of the eight terms = sum of the four groups
  // Diagnostics.
  double paper_safe_distance_m = 0.0;  // p_dist used by RF_dist: paper_min_gap + max(0, Eq. 7)
  double safe_distance_m = 0.0;        // d_safe used by the safe_distance term
};

// Throws std::invalid_argument on inputs outside the documented ranges.
reward_terms compute_reward(const reward_inputs& in, const reward_weights& w = {});

}  // namespace cpsdrive::sim
