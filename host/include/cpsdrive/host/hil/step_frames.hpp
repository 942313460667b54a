// cpsdrive::host::hil what the host puts on the bus for one control step: the five SENSOR frames of
// the ego's state (the message set's physical values, clamped into their DBC ranges, E2E-protected with
// the step's alive counter k mod 15) and the HOST_HEARTBEAT. The values come from the observation the
// simulator's sensors produced (noise and weather included) turned back into physical units, so the
// ECU sees what the float policy sees, quantised by the DBC; the wheel encoder and the IMU come from
// the ego's vehicle state. Part of host/.
#pragma once

#include <array>
#include <cstdint>

#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/sim/platoon_env.hpp"

namespace cpsdrive::host::hil {

inline constexpr std::size_t sensor_frames_per_step = 5;
using step_frames = std::array<fw::can_frame, sensor_frames_per_step>;

// The physical content of the five frames (what encode_step_frames packs).
struct sensor_values {
  std::array<double, sim::observation_beams> beams_m{};
  double speed_mps = 0, brake = 0;
  int gear = 0;
  double lateral_offset = 0, heading_error_rad = 0;
  bool vehicle_ahead = false;
  double gap_m = 0, rel_speed_mps = 0;
  std::uint16_t encoder_count = 0;
  double yaw_rate_radps = 0, accel_long_mps2 = 0, accel_lat_mps2 = 0;
};

// The env's current observation and world state in physical units.
sensor_values read_sensor_values(const sim::platoon_env& env);

// SENSOR_EGO, _GAP, _BEAMS_A, _BEAMS_B, _ENCODER_IMU of step k, in that order (the order the ECU's
// step assembly expects last: ENCODER_IMU completes the set). Values outside a signal's range are
// clamped to it. Throws std::logic_error if the codec refuses a clamped value (a DBC change the
// clamping does not know).
step_frames encode_step_frames(const sensor_values& values, std::uint64_t step);
fw::can_frame host_heartbeat_frame(std::uint32_t uptime_ms);

}  // namespace cpsdrive::host::hil
