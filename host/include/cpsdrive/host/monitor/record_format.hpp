// cpsdrive::host::monitor a telemetry record in words and SI units: the names of the ECU's states,
// actuation sources and actions (the DBC's value tables), the conversions of the record's integer
// fields, and the LED byte as a row of eight symbols. Pure functions; no I/O.
#pragma once

#include <cstdint>
#include <string>

#include "cpsdrive/fw/app/telemetry.h"

namespace cpsdrive::host::monitor {

// "BOOT", "WAIT_HOST", "RUNNING", "SAFETY_OVERRIDE", "FAIL_SAFE", "FAULT"; "STATE_<n>" otherwise.
std::string ecu_state_name(std::uint8_t state);
// "POLICY", "SAFETY_OVERRIDE", "FAIL_SAFE"; "SOURCE_<n>" otherwise.
std::string source_name(std::uint8_t source);
// "STRAIGHT_HOLD" and the like (actions 0..8); "ACTION_<n>" otherwise.
std::string action_name(std::uint8_t action);

// The record's fields in SI units (and degrees where the display wants them).
inline double position_m(const fw::telemetry_record& r) {
  return r.position_mm / 1000.0;
}
inline double heading_rad(const fw::telemetry_record& r) {
  return r.heading_mrad / 1000.0;
}
inline double wheel_angle_deg(const fw::telemetry_record& r) {
  return r.wheel_angle_cdeg / 100.0;
}
inline double steer(const fw::telemetry_record& r) {
  return r.steer_milli / 1000.0;
}  // -1 .. 1
inline double speed_mps(const fw::telemetry_record& r) {
  return r.speed_mmps / 1000.0;
}
// Whether the record carries leds and speed (version 2 and later).
inline bool has_leds_and_speed(const fw::telemetry_record& r) {
  return r.version >= fw::telemetry_version;
}

// The LED bits, LED 0 first (the firmware's numbering: 0 driving, 1 override or fail-safe, 2 fault,
// 3 waiting for the host, 4 a fault active, 5 CAN bus-off, 6 watchdog reset, 7 alive blink).
// unicode: "●" on, "○" off; otherwise "*" and ".". A record without leds: eight "-".
std::string led_row(const fw::telemetry_record& r, bool unicode);

}  // namespace cpsdrive::host::monitor
