// cpsdrive::host::monitor dead reckoning and run figures (run_tracker.hpp).
#include "cpsdrive/host/monitor/run_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cpsdrive/host/monitor/record_format.hpp"

namespace cpsdrive::host::monitor {

double mid_heading_rad(double a_rad, double b_rad) {
  constexpr double pi = std::numbers::pi;
  double diff = std::remainder(b_rad - a_rad, 2.0 * pi);  // in [-pi, pi]
  double mid = a_rad + diff / 2.0;
  mid = std::remainder(mid, 2.0 * pi);
  if (mid <= -pi) mid += 2.0 * pi;
  return mid;
}

void run_tracker::add(const fw::telemetry_record& r) {
  track_point p = position();
  if (last_) {
    const fw::telemetry_record& prev = *last_;
    if (r.uptime_ms < prev.uptime_ms) {
      ++stats_.restarts;  // the ECU started again: its odometry and uptime begin anew
    } else {
      const std::int64_t d_mm = static_cast<std::int64_t>(r.position_mm) - prev.position_mm;
      const double d = static_cast<double>(d_mm) / 1000.0;
      const double theta = mid_heading_rad(heading_rad(prev), heading_rad(r));
      p.x_m += d * std::cos(theta);
      p.y_m += d * std::sin(theta);
      distance_mm_ += static_cast<std::uint64_t>(d_mm < 0 ? -d_mm : d_mm);
      duration_ms_ += r.uptime_ms - prev.uptime_ms;
      stats_.distance_m = static_cast<double>(distance_mm_) / 1000.0;
      stats_.duration_s = static_cast<double>(duration_ms_) / 1000.0;
    }
  }
  track_.push_back(p);
  ++stats_.records;
  if (!stats_.first_step) stats_.first_step = r.step;
  stats_.last_step = r.step;
  if (has_leds_and_speed(r)) {
    const double v = std::abs(speed_mps(r));
    stats_.max_speed_mps = std::max(stats_.max_speed_mps.value_or(0.0), v);
  }
  stats_.overrides = r.overrides;
  last_ = r;
}

}  // namespace cpsdrive::host::monitor
