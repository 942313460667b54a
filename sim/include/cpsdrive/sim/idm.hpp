// cpsdrive::sim Intelligent Driver Model (Treiber, Hennecke, Helbing 2000): the longitudinal
// acceleration of a traffic car from its speed, the gap to its leader and the leader's speed.
// Part of sim/: pure functions of plain numbers; knows nothing of the track, the vehicle
// dynamics, CAN, firmware or the network. Formulas as implemented: docs/sim-traffic.md.
#pragma once

#include <limits>

namespace cpsdrive::sim {

// Gap to pass when there is no leader: the free-road acceleration results.
inline constexpr double idm_no_leader_gap_m = std::numeric_limits<double>::infinity();

struct idm_params {
  double desired_speed_mps = 35.76;  // v0, must be > 0 (80 mph by default)
  double time_headway_s = 1.5;       // T, must be >= 0
  double max_accel_mps2 = 1.0;       // a, must be > 0
  double comfort_decel_mps2 = 2.0;   // b, must be > 0 (typical 1.5 to 3)
  double min_gap_m = 2.0;            // s0, jam distance, must be >= 0
  double delta = 4.0;                // acceleration exponent, must be > 0
  // Not part of IDM: the returned acceleration is clamped to >= -max_decel_mps2 (about the
  // friction limit), so a vanishing or negative gap gives a large finite braking demand.
  double max_decel_mps2 = 9.0;  // must be > 0
};

// Throws std::invalid_argument naming the first field that is out of range (or not finite).
void validate(const idm_params& params);

// s* = s0 + max(0, v T + v dv / (2 sqrt(a b))), dv = v - v_leader (> 0 when closing in).
double idm_desired_gap_m(const idm_params& params, double speed_mps, double leader_speed_mps);

// a [1 - (v/v0)^delta], the acceleration on an empty road (clamped like idm_accel_mps2).
double idm_free_road_accel_mps2(const idm_params& params, double speed_mps);

// a [1 - (v/v0)^delta - (s*/s)^2], clamped to [-max_decel, a].
// - gap_m = idm_no_leader_gap_m (+inf): free road; leader_speed_mps is then ignored.
// - gap_m <= 0 (touching or overlapping) or NaN: -max_decel_mps2, never NaN or inf.
// - speed_mps < 0 is treated as 0 (IDM describes forward driving).
// - Throws std::invalid_argument when params are invalid (see validate), e.g. v0 <= 0.
double idm_accel_mps2(const idm_params& params, double speed_mps, double gap_m, double leader_speed_mps);
// The same without validate(params), for inner loops whose params were validated once (the world's
// traffic: its config is validated at construction). Invalid params give meaningless numbers.
double idm_accel_prevalidated_mps2(const idm_params& params, double speed_mps, double gap_m,
                                   double leader_speed_mps) noexcept;

// Equilibrium gap behind a leader at the same speed v (0 <= v < v0):
// s_e(v) = (s0 + v T) / sqrt(1 - (v/v0)^delta); +inf for v >= v0.
double idm_equilibrium_gap_m(const idm_params& params, double speed_mps);

}  // namespace cpsdrive::sim
