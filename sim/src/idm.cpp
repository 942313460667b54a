// Intelligent Driver Model (see sim/include/cpsdrive/sim/idm.hpp, docs/sim-traffic.md).
#include "cpsdrive/sim/idm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/require.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"idm_params"};

double forward_speed(double speed_mps) {
  return std::max(0.0, speed_mps);
}

double free_term(const idm_params& p, double v) {
  const double x = v / p.desired_speed_mps;
  // The usual exponent 4 as two squarings: std::pow is one of the costlier calls of a world step.
  if (p.delta == 4.0) {
    const double x2 = x * x;
    return 1.0 - x2 * x2;
  }
  return 1.0 - std::pow(x, p.delta);
}

double clamp_accel(const idm_params& p, double accel_mps2) {
  return std::clamp(accel_mps2, -p.max_decel_mps2, p.max_accel_mps2);
}

}  // namespace

void validate(const idm_params& p) {
  require(std::isfinite(p.desired_speed_mps) && p.desired_speed_mps > 0.0, "desired_speed_mps", "> 0");
  require(std::isfinite(p.time_headway_s) && p.time_headway_s >= 0.0, "time_headway_s", ">= 0");
  require(std::isfinite(p.max_accel_mps2) && p.max_accel_mps2 > 0.0, "max_accel_mps2", "> 0");
  require(std::isfinite(p.comfort_decel_mps2) && p.comfort_decel_mps2 > 0.0, "comfort_decel_mps2", "> 0");
  require(std::isfinite(p.min_gap_m) && p.min_gap_m >= 0.0, "min_gap_m", ">= 0");
  require(std::isfinite(p.delta) && p.delta > 0.0, "delta", "> 0");
  require(std::isfinite(p.max_decel_mps2) && p.max_decel_mps2 > 0.0, "max_decel_mps2", "> 0");
}

double idm_desired_gap_m(const idm_params& p, double speed_mps, double leader_speed_mps) {
  const double v = forward_speed(speed_mps);
  const double approach_rate_mps = v - leader_speed_mps;
  const double dynamic_m = v * p.time_headway_s +
                           v * approach_rate_mps / (2.0 * std::sqrt(p.max_accel_mps2 * p.comfort_decel_mps2));
  return p.min_gap_m + std::max(0.0, dynamic_m);
}

double idm_free_road_accel_mps2(const idm_params& p, double speed_mps) {
  validate(p);
  return clamp_accel(p, p.max_accel_mps2 * free_term(p, forward_speed(speed_mps)));
}

double idm_accel_mps2(const idm_params& p, double speed_mps, double gap_m, double leader_speed_mps) {
  validate(p);
  return idm_accel_prevalidated_mps2(p, speed_mps, gap_m, leader_speed_mps);
}

double idm_accel_prevalidated_mps2(const idm_params& p, double speed_mps, double gap_m,
                                   double leader_speed_mps) noexcept {
  if (std::isinf(gap_m) && gap_m > 0.0)
    return clamp_accel(p, p.max_accel_mps2 * free_term(p, forward_speed(speed_mps)));
  if (!(gap_m > 0.0)) return -p.max_decel_mps2;  // touching, overlapping or NaN
  const double v = forward_speed(speed_mps);
  const double ratio = idm_desired_gap_m(p, v, leader_speed_mps) / gap_m;
  return clamp_accel(p, p.max_accel_mps2 * (free_term(p, v) - ratio * ratio));
}

double idm_equilibrium_gap_m(const idm_params& p, double speed_mps) {
  validate(p);
  const double v = forward_speed(speed_mps);
  const double free = free_term(p, v);
  if (!(free > 0.0)) return idm_no_leader_gap_m;
  return (p.min_gap_m + v * p.time_headway_s) / std::sqrt(free);
}

}  // namespace cpsdrive::sim
