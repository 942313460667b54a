// cpsdrive::host::monitor names and units of a telemetry record (record_format.hpp).
#include "cpsdrive/host/monitor/record_format.hpp"

#include <array>

#include "cpsdrive/fw/can_messages.h"

namespace cpsdrive::host::monitor {
namespace {

// The DBC's value tables (firmware/can/cpsdrive.dbc, VAL_ of ECU_STATUS.ecu_state, ACTUATION.source
// and ACTUATION.action); the generated enums pin the numbering.
constexpr std::array<const char*, 6> state_names{"BOOT",      "WAIT_HOST", "RUNNING", "SAFETY_OVERRIDE",
                                                 "FAIL_SAFE", "FAULT"};
static_assert(state_names.size() == fw::ecu_status_ecu_state_count);
static_assert(static_cast<int>(fw::ecu_state::running) == 2 && static_cast<int>(fw::ecu_state::fault) == 5);

constexpr std::array<const char*, 3> source_names{"POLICY", "SAFETY_OVERRIDE", "FAIL_SAFE"};
static_assert(source_names.size() == fw::actuation_source_count);
static_assert(static_cast<int>(fw::actuation_source::fail_safe) == 2);

constexpr std::array<const char*, 9> action_names{"LEFT_BRAKE",     "LEFT_HOLD",     "LEFT_ACCELERATE",
                                                  "STRAIGHT_BRAKE", "STRAIGHT_HOLD", "STRAIGHT_ACCELERATE",
                                                  "RIGHT_BRAKE",    "RIGHT_HOLD",    "RIGHT_ACCELERATE"};
static_assert(action_names.size() == fw::actuation_action_count);
static_assert(static_cast<int>(fw::actuation_action::straight_hold) == 4);

template <std::size_t N>
std::string name_of(const std::array<const char*, N>& names, std::uint8_t v, const char* other) {
  if (v < N) return names[v];
  return std::string(other) + "_" + std::to_string(v);
}

}  // namespace

std::string ecu_state_name(std::uint8_t state) {
  return name_of(state_names, state, "STATE");
}
std::string source_name(std::uint8_t source) {
  return name_of(source_names, source, "SOURCE");
}
std::string action_name(std::uint8_t action) {
  return name_of(action_names, action, "ACTION");
}

std::string led_row(const fw::telemetry_record& r, bool unicode) {
  if (!has_leds_and_speed(r)) return "--------";
  std::string row;
  for (int bit = 0; bit < 8; ++bit) {
    const bool on = (r.leds >> bit) & 1u;
    row += unicode ? (on ? "\u25CF" : "\u25CB") : (on ? "*" : ".");
  }
  return row;
}

}  // namespace cpsdrive::host::monitor
