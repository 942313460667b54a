// cpsdrive::sim curve speed advisory (sim/include/cpsdrive/sim/curve_speed.hpp).
#include "cpsdrive/sim/curve_speed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cpsdrive::sim {

namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

// |curvature| of the lane centre on the inside of a curve of centre-line curvature kappa.
double tightest_lane_curvature(const track& road, double kappa) {
  if (kappa == 0.0) return 0.0;
  double worst = 0.0;
  for (int lane = 0; lane < road.lane_count(); ++lane) {
    const double denom = 1.0 - kappa * road.lane_center_offset_m(lane);
    if (denom <= 0.0) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, std::abs(kappa / denom));
  }
  return worst;
}

}  // namespace

curve_speed_limit::curve_speed_limit(const track& road, const curve_speed_params& p) {
  if (!positive(p.max_lateral_accel_mps2) || !positive(p.approach_decel_mps2) ||
      !positive(p.exit_accel_mps2) || !positive(p.sample_spacing_m) || !positive(p.cap_mps)) {
    throw std::invalid_argument(
        "cpsdrive::sim curve_speed_limit: max_lateral_accel, approach_decel, exit_accel, sample_spacing and "
        "cap must be > 0");
  }
  lap_m_ = road.length_m();
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(lap_m_ / p.sample_spacing_m)));
  spacing_m_ = lap_m_ / static_cast<double>(n);
  inv_spacing_ = 1.0 / spacing_m_;
  speed_mps_.assign(n, p.cap_mps);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) * spacing_m_;
    double kappa = 0.0;
    for (double ds : {-0.5 * spacing_m_, 0.0, 0.5 * spacing_m_}) {
      kappa = std::max(kappa, tightest_lane_curvature(road, road.curvature_at(s + ds)));
    }
    if (kappa > 0.0) speed_mps_[i] = std::min(p.cap_mps, std::sqrt(p.max_lateral_accel_mps2 / kappa));
  }
  // Backward passes around the loop: two laps settle every sample (a limit propagates at most
  // one lap back before it meets a lower one).
  const double two_b_ds = 2.0 * p.approach_decel_mps2 * spacing_m_;
  for (std::size_t k = 2 * n; k-- > 0;) {
    const std::size_t i = k % n;
    const double next = speed_mps_[(i + 1) % n];
    speed_mps_[i] = std::min(speed_mps_[i], std::sqrt(next * next + two_b_ds));
  }
  const double two_a_ds = 2.0 * p.exit_accel_mps2 * spacing_m_;
  for (std::size_t k = 0; k < 2 * n; ++k) {
    const std::size_t i = k % n;
    const double prev = speed_mps_[(i + n - 1) % n];
    speed_mps_[i] = std::min(speed_mps_[i], std::sqrt(prev * prev + two_a_ds));
  }
  min_mps_ = *std::min_element(speed_mps_.begin(), speed_mps_.end());
}

double curve_speed_limit::at(double s_m) const noexcept {
  if (speed_mps_.empty()) return std::numeric_limits<double>::infinity();
  // fmod returns s itself for |s| < lap (nearly every call): skip it there; same result.
  double s = s_m > -lap_m_ && s_m < lap_m_ ? s_m : std::fmod(s_m, lap_m_);
  if (s < 0.0) s += lap_m_;
  const double u = s * inv_spacing_;
  const auto i = std::min(static_cast<std::size_t>(u), speed_mps_.size() - 1);
  const double f = u - static_cast<double>(i);
  // Interpolating v^2 (not v) keeps the deceleration between samples constant, as braking is.
  const double a = speed_mps_[i] * speed_mps_[i];
  const double b = speed_mps_[(i + 1) % speed_mps_.size()] * speed_mps_[(i + 1) % speed_mps_.size()];
  return std::sqrt(a + f * (b - a));
}

}  // namespace cpsdrive::sim
