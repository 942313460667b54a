// cpsdrive::sim reference "conventional driver": the human proxy of the paper's behaviour similarity
// metric and the demonstrator for imitation. IDM on the car ahead (speed capped by the curve
// advisory), Stanley lane keeping with curvature feed-forward, and MOBIL lane changes that prefer
// the platoon lane (it leaves the leader's lane only to escape a car that would make it brake hard,
// and comes back when it can). It reads the world's true state (a human sees the road, not the
// noisy beams); its controls go through the world's actuation delay like any other.
// Part of sim/: knows nothing of CAN, firmware, the network or hls/. See docs/sim-reference-driver.md.
#pragma once

#include <cstddef>
#include <cstdint>

#include "cpsdrive/sim/idm.hpp"
#include "cpsdrive/sim/lateral_control.hpp"
#include "cpsdrive/sim/metrics.hpp"
#include "cpsdrive/sim/mobil.hpp"
#include "cpsdrive/sim/platoon_env.hpp"
#include "cpsdrive/sim/track.hpp"
#include "cpsdrive/sim/vehicle.hpp"
#include "cpsdrive/sim/world.hpp"

namespace cpsdrive::sim {

struct reference_driver_params {
  // T 1 s and s0 5 m: about 50 m behind a leader at 80 mph; v0 45 m/s so it closes up on the leader.
  idm_params idm{45.0, 1.0, 1.5, 3.0, 5.0, 4.0, 9.0};
  stanley_params lane_keeping{4.0, 1.0, 0.5};
  bool lane_changes = true;
  mobil_params mobil{0.3, 4.0, 0.2, 0.0};
  double decision_interval_s = 1.0;     // > 0
  double lane_change_duration_s = 3.0;  // > 0: the lateral target moves over this time
  double platoon_lane_bias_mps2 = 1.5;  // >= 0: extra advantage needed to leave the platoon lane,
                                        // and given for returning to it
  double advisory_lookahead_s = 0.5;    // >= 0: speed cap read this far ahead
};

// Throws std::invalid_argument naming the first field out of range.
void validate(const reference_driver_params& params);

class reference_driver {
 public:
  explicit reference_driver(reference_driver_params params = {});

  // Forget the previous episode: drive in the ego's current lane, decide at the next interval.
  void reset(const world& w);
  // The controls for the world's current state (automatic gearbox).
  vehicle_controls act(const world& w);

  int target_lane() const { return target_lane_; }
  bool changing_lanes() const { return changing_; }
  int lane_changes() const { return lane_changes_; }
  const reference_driver_params& params() const { return params_; }

 private:
  void decide_lane_change(const world& w);

  reference_driver_params params_;
  std::size_t steer_hint_ = track::no_hint;
  int target_lane_ = 0;
  int from_lane_ = 0;
  bool changing_ = false;
  double change_elapsed_s_ = 0.0;
  double next_decision_s_ = 0.0;
  double last_time_s_ = 0.0;
  int lane_changes_ = 0;
};

// The metrics' normalised action of continuous controls: steer in [-1, 1], throttle and brake in
// [0, 1] (the channels of Eq. 16; driving_action::accel() gives throttle - brake).
driving_action to_driving_action(const vehicle_controls& controls) noexcept;

// The DDQN action (0..8, see action_to_controls) closest to continuous controls, per channel: steer
// beyond half the steer level is left / right, else straight; brake beyond half the brake level is
// "brake", else throttle beyond the middle of hold and accelerate is "accelerate", else "hold". Used to
// label demonstrations with discrete actions.
int nearest_action(const vehicle_controls& controls, const action_levels& levels = {}) noexcept;

}  // namespace cpsdrive::sim
