// cpsdrive::host::monitor the CSV of `cpsdrive monitor --csv`: one row per good record, written as it
// arrives (part_file.hpp: "<path>.part", flushed per row, renamed at the end). Columns, units in the
// names:
//   step, uptime_ms, state (name), action (0..8), source (name), position_m, heading_rad,
//   wheel_angle_deg, steer (-1..1), revolutions, overrides, leds (the LED byte, 0..255), speed_mps,
//   x_m, y_m (the dead-reckoned position, run_tracker.hpp)
// Fixed decimals that hold the record's integers exactly (mm, mrad, 0.01 degree, 0.001); leds and
// speed_mps are empty for a version-1 record, which has neither.
#pragma once

#include <filesystem>
#include <string>

#include "cpsdrive/fw/app/telemetry.h"
#include "cpsdrive/host/monitor/part_file.hpp"
#include "cpsdrive/host/monitor/run_tracker.hpp"

namespace cpsdrive::host::monitor {

// The header line and one row, without the newline.
std::string csv_header();
std::string csv_row(const fw::telemetry_record& r, const track_point& at);

class csv_log {
 public:
  // Opens "<path>.part" and writes the header.
  explicit csv_log(const std::filesystem::path& path);
  void add(const fw::telemetry_record& r, const track_point& at);
  void commit() { file_.commit(); }
  const part_file& file() const { return file_; }

 private:
  part_file file_;
};

}  // namespace cpsdrive::host::monitor
