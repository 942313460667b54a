// cpsdrive::host::monitor the run as the telemetry records tell it: the dead-reckoned trajectory and
// the figures of the summary (steps, distance, duration, top speed, overrides). Pure computation on
// fw::telemetry_record values; no I/O.
//
// Dead reckoning from record to record: d = the change of position_mm (odometry: negative when the
// car rolled backward), theta = the mean of the two records' headings (taken the short way round, so
// +-pi is no jump), and x += d cos(theta), y += d sin(theta); the first record is (0, 0). The ECU
// restarting (its uptime going backwards: a reset or the reset switch, which zero its odometry)
// contributes no step: the trajectory carries on from where it was.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "cpsdrive/fw/app/telemetry.h"

namespace cpsdrive::host::monitor {

struct track_point {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct run_stats {
  std::uint64_t records = 0;
  std::optional<std::uint32_t> first_step;  // empty until a record came
  std::optional<std::uint32_t> last_step;
  double distance_m = 0.0;  // path length: the sum of |d| (backward motion counts as distance too)
  double duration_s = 0.0;  // the sum of the uptime's increases from record to record
  // The largest |speed| a record carried (version-2 records only; empty when none carried one).
  std::optional<double> max_speed_mps;
  std::uint32_t overrides = 0;  // the last record's counter: the ECU's safety overrides since its boot
  std::uint32_t restarts = 0;   // times the ECU's uptime went backwards between two records
};

class run_tracker {
 public:
  void add(const fw::telemetry_record& r);
  const run_stats& stats() const { return stats_; }
  // The position at each record added, in order (the same count as stats().records).
  const std::vector<track_point>& track() const { return track_; }
  track_point position() const { return track_.empty() ? track_point{} : track_.back(); }

 private:
  run_stats stats_;
  std::uint64_t distance_mm_ = 0;  // summed in integers: the figures carry no rounding drift
  std::uint64_t duration_ms_ = 0;
  std::vector<track_point> track_;
  std::optional<fw::telemetry_record> last_;
};

// The heading midway between two headings, in rad, taking the shorter arc (result in (-pi, pi]).
double mid_heading_rad(double a_rad, double b_rad);

}  // namespace cpsdrive::host::monitor
