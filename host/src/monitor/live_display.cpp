// cpsdrive::host::monitor the status line (live_display.hpp).
#include "cpsdrive/host/monitor/live_display.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "cpsdrive/host/monitor/record_format.hpp"

namespace cpsdrive::host::monitor {
namespace {

constexpr std::chrono::milliseconds redraw_every{100};  // at most 10 redraws a second

}  // namespace

std::string status_line(const fw::telemetry_record& r, const decode_counts& counts, bool unicode) {
  char speed[32] = "-- km/h";
  if (has_leds_and_speed(r)) std::snprintf(speed, sizeof speed, "%.1f km/h", speed_mps(r) * 3.6);
  // The essentials first (a narrow terminal cuts the line's end): step, state, speed, LEDs, counts.
  std::string line = "step " + std::to_string(r.step) + " " + ecu_state_name(r.ecu_state) + "  " + speed +
                     "  LED " + led_row(r, unicode) + "  ok " + std::to_string(counts.records) + " bad " +
                     std::to_string(counts.bad());
  char rest[160];
  std::snprintf(rest, sizeof rest, "  pos %.3f m  hdg %.1f deg  wheel %.2f deg  %s ov %u", position_m(r),
                heading_rad(r) * 180.0 / std::numbers::pi, wheel_angle_deg(r), source_name(r.source).c_str(),
                static_cast<unsigned>(r.overrides));
  return line + rest;
}

std::string waiting_line(const decode_counts& counts) {
  return "waiting for records  ok " + std::to_string(counts.records) + " bad " + std::to_string(counts.bad());
}

std::string cut_to_columns(const std::string& line, std::size_t columns) {
  std::size_t seen = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto byte = static_cast<unsigned char>(line[i]);
    if ((byte & 0xC0) == 0x80) continue;  // a continuation byte: same column
    if (seen++ == columns) return line.substr(0, i);
  }
  return line;
}

live_display::live_display(std::ostream& out, display_mode mode, std::size_t every, bool unicode,
                           std::size_t columns, clock_fn now)
    : out_(out),
      mode_(mode),
      every_(every == 0 ? 1 : every),
      unicode_(unicode),
      columns_(columns),
      now_(now) {}

void live_display::record(const fw::telemetry_record& r, const decode_counts& counts) {
  latest_ = r;
  dirty_ = true;
  if (mode_ == display_mode::plain && ++since_line_ >= every_) {
    since_line_ = 0;
    out_ << status_line(r, counts, unicode_) << '\n' << std::flush;
  }
}

void live_display::tick(const decode_counts& counts) {
  if (mode_ != display_mode::live) return;
  if (counts.bad() != drawn_bad_) dirty_ = true;
  const auto now = now_();
  if (!dirty_ || (drawn_ && now - last_draw_ < redraw_every)) return;
  last_draw_ = now;
  draw(counts);
}

void live_display::finish(const decode_counts& counts) {
  if (mode_ != display_mode::live) return;
  draw(counts);
  out_ << '\n' << std::flush;
}

void live_display::draw(const decode_counts& counts) {
  // Carriage return, the line, erase what a longer earlier line left: the line stays in place.
  std::string line = latest_ ? status_line(*latest_, counts, unicode_) : waiting_line(counts);
  if (columns_ > 1) line = cut_to_columns(line, columns_ - 1);
  out_ << '\r' << line << "\x1b[K" << std::flush;
  drawn_ = true;
  dirty_ = false;
  drawn_bad_ = counts.bad();
}

}  // namespace cpsdrive::host::monitor
