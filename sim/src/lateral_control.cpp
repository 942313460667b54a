// Pure pursuit and Stanley steering (see sim/include/cpsdrive/sim/lateral_control.hpp).
#include "cpsdrive/sim/lateral_control.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/angle.hpp"
#include "cpsdrive/base/require.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"cpsdrive::sim lateral_control"};

double clamp_steer(double steer_rad, double max_steer_rad) {
  return std::clamp(steer_rad, -max_steer_rad, max_steer_rad);
}

}  // namespace

double pure_pursuit_lookahead_m(const pure_pursuit_params& p, double speed_mps) {
  return p.lookahead_gain_s * std::max(0.0, speed_mps) + p.min_lookahead_m;
}

double pure_pursuit_steer_rad(const pure_pursuit_params& p, double target_x_m, double target_y_m) {
  require(std::isfinite(p.wheelbase_m) && p.wheelbase_m > 0.0, "pure_pursuit_params.wheelbase_m must be > 0");
  require(std::isfinite(p.max_steer_rad) && p.max_steer_rad > 0.0,
          "pure_pursuit_params.max_steer_rad must be > 0");
  const double distance_m = std::hypot(target_x_m, target_y_m);
  if (!(distance_m > 0.0)) return 0.0;
  const double alpha_rad = std::atan2(target_y_m, target_x_m);
  return clamp_steer(std::atan(2.0 * p.wheelbase_m * std::sin(alpha_rad) / distance_m), p.max_steer_rad);
}

double stanley_steer_rad(const stanley_params& p, double heading_error_rad, double cross_track_error_m,
                         double speed_mps) {
  require(std::isfinite(p.gain_k) && p.gain_k >= 0.0, "stanley_params.gain_k must be >= 0");
  require(std::isfinite(p.softening_speed_mps) && p.softening_speed_mps > 0.0,
          "stanley_params.softening_speed_mps must be > 0");
  require(std::isfinite(p.max_steer_rad) && p.max_steer_rad > 0.0,
          "stanley_params.max_steer_rad must be > 0");
  const double speed = std::max(0.0, speed_mps) + p.softening_speed_mps;
  const double steer = base::wrap_pi(heading_error_rad) + std::atan(p.gain_k * cross_track_error_m / speed);
  return clamp_steer(steer, p.max_steer_rad);
}

}  // namespace cpsdrive::sim
