// MOBIL lane-change decision (see sim/include/cpsdrive/sim/mobil.hpp, docs/sim-traffic.md).
#include "cpsdrive/sim/mobil.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/require.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"mobil_params"};

// Bumper-to-bumper gap from `follower` to `leader` once the ego (between them) has left.
double gap_across_ego_m(const mobil_neighbor& follower, double ego_length_m, const mobil_neighbor& leader) {
  if (!leader.present()) return idm_no_leader_gap_m;
  return follower.gap_m + ego_length_m + leader.gap_m;
}

}  // namespace

void validate(const mobil_params& p) {
  require(std::isfinite(p.politeness) && p.politeness >= 0.0, "politeness", ">= 0");
  require(std::isfinite(p.safe_decel_mps2) && p.safe_decel_mps2 >= 0.0, "safe_decel_mps2", ">= 0");
  require(std::isfinite(p.threshold_mps2), "threshold_mps2", "finite");
  require(std::isfinite(p.keep_right_bias_mps2) && p.keep_right_bias_mps2 >= 0.0, "keep_right_bias_mps2",
          ">= 0");
}

mobil_decision mobil_decide(const mobil_params& p, const mobil_accels& a, lane_change_direction direction) {
  validate(p);
  mobil_decision d;
  d.safe = a.new_follower_after_mps2 >= -p.safe_decel_mps2;
  const double ego_gain = a.ego_after_mps2 - a.ego_before_mps2;
  const double others_gain = (a.new_follower_after_mps2 - a.new_follower_before_mps2) +
                             (a.old_follower_after_mps2 - a.old_follower_before_mps2);
  const double bias =
      direction == lane_change_direction::right ? p.keep_right_bias_mps2 : -p.keep_right_bias_mps2;
  d.incentive_mps2 = ego_gain + p.politeness * others_gain - (p.threshold_mps2 - bias);
  d.change = d.safe && d.incentive_mps2 > 0.0;
  return d;
}

mobil_accels mobil_accelerations(const idm_params& ego_idm, const idm_params& follower_idm,
                                 const lane_change_situation& s) {
  mobil_accels a;
  const double v = s.ego_speed_mps;
  a.ego_before_mps2 = idm_accel_mps2(ego_idm, v, s.current_leader.gap_m, s.current_leader.speed_mps);
  a.ego_after_mps2 = idm_accel_mps2(ego_idm, v, s.target_leader.gap_m, s.target_leader.speed_mps);
  if (s.target_follower.present()) {
    const mobil_neighbor& f = s.target_follower;
    a.new_follower_before_mps2 =
        idm_accel_mps2(follower_idm, f.speed_mps, gap_across_ego_m(f, s.ego_length_m, s.target_leader),
                       s.target_leader.speed_mps);
    a.new_follower_after_mps2 = idm_accel_mps2(follower_idm, f.speed_mps, f.gap_m, v);
  }
  if (s.current_follower.present()) {
    const mobil_neighbor& f = s.current_follower;
    a.old_follower_before_mps2 = idm_accel_mps2(follower_idm, f.speed_mps, f.gap_m, v);
    a.old_follower_after_mps2 =
        idm_accel_mps2(follower_idm, f.speed_mps, gap_across_ego_m(f, s.ego_length_m, s.current_leader),
                       s.current_leader.speed_mps);
  }
  return a;
}

mobil_decision mobil_decide_lane_change(const mobil_params& params, const idm_params& ego_idm,
                                        const idm_params& follower_idm,
                                        const lane_change_situation& situation,
                                        lane_change_direction direction) {
  return mobil_decide(params, mobil_accelerations(ego_idm, follower_idm, situation), direction);
}

}  // namespace cpsdrive::sim
