// cpsdrive::host::monitor the CSV of good records (csv_log.hpp).
#include "cpsdrive/host/monitor/csv_log.hpp"

#include <cmath>
#include <cstdio>

#include "cpsdrive/host/monitor/record_format.hpp"

namespace cpsdrive::host::monitor {
namespace {

// Rounded to `decimals` first, so a value that rounds to zero prints "0.000", never "-0.000".
double tidy(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

}  // namespace

std::string csv_header() {
  return "step,uptime_ms,state,action,source,position_m,heading_rad,wheel_angle_deg,steer,revolutions,"
         "overrides,leds,speed_mps,x_m,y_m";
}

std::string csv_row(const fw::telemetry_record& r, const track_point& at) {
  char fixed[160];
  std::snprintf(fixed, sizeof fixed, "%.3f,%.3f,%.2f,%.3f,%u,%u", tidy(position_m(r), 3),
                tidy(heading_rad(r), 3), tidy(wheel_angle_deg(r), 2), tidy(steer(r), 3),
                static_cast<unsigned>(r.revolutions), static_cast<unsigned>(r.overrides));
  char optional[48] = ",";
  if (has_leds_and_speed(r)) {
    std::snprintf(optional, sizeof optional, "%u,%.3f", static_cast<unsigned>(r.leds), tidy(speed_mps(r), 3));
  }
  char where[64];
  std::snprintf(where, sizeof where, "%.3f,%.3f", tidy(at.x_m, 3), tidy(at.y_m, 3));
  return std::to_string(r.step) + "," + std::to_string(r.uptime_ms) + "," + ecu_state_name(r.ecu_state) +
         "," + std::to_string(r.action) + "," + source_name(r.source) + "," + fixed + "," + optional + "," +
         where;
}

csv_log::csv_log(const std::filesystem::path& path) : file_(path, "csv") {
  file_.write_line(csv_header());
}

void csv_log::add(const fw::telemetry_record& r, const track_point& at) {
  file_.write_line(csv_row(r, at));
}

}  // namespace cpsdrive::host::monitor
