// cpsdrive::sim MOBIL lane-change decision ("Minimizing Overall Braking Induced by Lane changes",
// Kesting, Treiber, Helbing 2007), symmetric rules with an optional keep-right bias, on top of
// the IDM accelerations (idm.hpp). Part of sim/: pure functions of plain numbers; knows nothing
// of the track, the vehicle dynamics, CAN, firmware or the network. See docs/sim-traffic.md.
#pragma once

#include "cpsdrive/sim/idm.hpp"

namespace cpsdrive::sim {

struct mobil_params {
  double politeness = 0.3;       // p, 0 (selfish) to about 0.5; must be >= 0
  double safe_decel_mps2 = 4.0;  // b_safe: the new follower may be made to brake at most this hard
  double threshold_mps2 = 0.2;   // a_th: minimum net advantage to change (hysteresis)
  // a_bias >= 0: changes to the right need a net advantage > a_th - a_bias, changes to the left
  // > a_th + a_bias (keep-right rule). 0 = symmetric.
  double keep_right_bias_mps2 = 0.0;
};

// Throws std::invalid_argument naming the first field that is out of range (or not finite).
void validate(const mobil_params& params);

enum class lane_change_direction { left, right };

// IDM accelerations before and after the candidate change. "New follower" = the car behind the
// ego in the target lane, "old follower" = the car behind the ego in its current lane. An absent
// follower contributes 0 before and after.
struct mobil_accels {
  double ego_before_mps2 = 0.0;
  double ego_after_mps2 = 0.0;
  double new_follower_before_mps2 = 0.0;
  double new_follower_after_mps2 = 0.0;
  double old_follower_before_mps2 = 0.0;
  double old_follower_after_mps2 = 0.0;
};

struct mobil_decision {
  bool change = false;          // safe and incentive above the (biased) threshold
  bool safe = false;            // new_follower_after >= -b_safe
  double incentive_mps2 = 0.0;  // net advantage minus the (biased) threshold; change needs > 0
};

// safe:      a_nf_after >= -b_safe
// incentive: (a_ego_after - a_ego_before)
//            + p (a_nf_after - a_nf_before + a_of_after - a_of_before) > a_th -/+ a_bias
// (- for a change to the right, + for a change to the left).
mobil_decision mobil_decide(const mobil_params& params, const mobil_accels& accels,
                            lane_change_direction direction);

// One neighbour of the ego. gap_m is bumper to bumper along the lane: from the ego's front to a
// leader's rear, or from a follower's front to the ego's rear. Absent = infinite gap.
struct mobil_neighbor {
  double gap_m = idm_no_leader_gap_m;
  double speed_mps = 0.0;
  bool present() const { return gap_m < idm_no_leader_gap_m; }
};

struct lane_change_situation {
  double ego_speed_mps = 0.0;
  double ego_length_m = 4.5;
  mobil_neighbor current_leader;
  mobil_neighbor current_follower;
  mobil_neighbor target_leader;
  mobil_neighbor target_follower;
};

// The six IDM accelerations of a candidate change. Before it, the target follower follows the
// target leader across the gap target_follower.gap + ego_length + target_leader.gap; after it,
// the old follower follows the current leader across current_follower.gap + ego_length +
// current_leader.gap. ego_idm drives the ego, follower_idm both followers.
mobil_accels mobil_accelerations(const idm_params& ego_idm, const idm_params& follower_idm,
                                 const lane_change_situation& situation);

// mobil_decide(params, mobil_accelerations(ego_idm, follower_idm, situation), direction).
mobil_decision mobil_decide_lane_change(const mobil_params& params, const idm_params& ego_idm,
                                        const idm_params& follower_idm,
                                        const lane_change_situation& situation,
                                        lane_change_direction direction);

}  // namespace cpsdrive::sim
