// cpsdrive::sim curve speed advisory: the highest speed at each point of a track at which a car in
// its tightest lane stays below a lateral-acceleration budget in the curves, and which it can still
// reach by braking at a comfortable rate before the next curve. The platoon leader, the traffic and
// the reference driver drive no faster than this, as people do (TORCS' robots do the same).
// Part of sim/: depends only on the track. See docs/sim-conditions.md.
#pragma once

#include <vector>

#include "cpsdrive/sim/track.hpp"

namespace cpsdrive::sim {

struct curve_speed_params {
  double max_lateral_accel_mps2 = 7.35;  // > 0; the world uses 0.75 mu g
  double approach_decel_mps2 = 2.0;      // > 0; braking before a curve
  double exit_accel_mps2 = 1.0;          // > 0; speeding up after it (what a car can follow)
  double sample_spacing_m = 2.0;         // > 0
  double cap_mps = 100.0;                // > 0; the advisory on straights
};

class curve_speed_limit {
 public:
  // No limit: at() returns +infinity.
  curve_speed_limit() = default;
  // Samples the track every sample_spacing_m: v_curve = sqrt(a_lat / |kappa_lane|), kappa_lane the
  // curvature of the lane centre on the inside of the curve (the tightest), taken as the largest
  // |kappa| at the sample and half a spacing either side (so no arc is stepped over); then, backwards
  // around the closed loop, v_i = min(v_curve_i, sqrt(v_{i+1}^2 + 2 b ds)), and forwards,
  // v_i = min(v_i, sqrt(v_{i-1}^2 + 2 a ds)), so the advisory never asks for more than b of braking or
  // a of acceleration. Throws std::invalid_argument for a parameter outside its range.
  curve_speed_limit(const track& road, const curve_speed_params& params);

  // Interpolates v^2 linearly between samples (constant acceleration); s is wrapped onto the lap.
  // No allocation.
  double at(double s_m) const noexcept;
  double min_mps() const noexcept { return min_mps_; }

 private:
  std::vector<double> speed_mps_;
  double spacing_m_ = 1.0;
  double inv_spacing_ = 1.0;  // 1 / spacing_m_: at() multiplies (it runs for every car every step)
  double lap_m_ = 0.0;
  double min_mps_ = 0.0;
};

}  // namespace cpsdrive::sim
