// Test helper: the host side of the control step, as scripted frame sequences for the ECU's logic.
// Builds the five SENSOR frames of step k (physical values, alive counter k mod 15) with the generated
// encoders, and lets a test corrupt, drop or repeat them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cpsdrive/fw/can_messages.h"

namespace cpsdrive::fw::test {

struct scene {
  float speed_mps = 30.0F;
  float brake = 0.0F;
  int gear = 5;
  float lateral = 0.0F;  // of the half width
  float heading_rad = 0.0F;
  bool vehicle_ahead = true;
  float gap_m = 40.0F;
  float rel_speed_mps = 0.0F;
  std::array<float, 9> beams{60, 50, 40, 80, 120, 80, 40, 50, 60};
  std::uint16_t encoder = 0;
  float yaw_rate = 0.0F, accel_long = 0.0F, accel_lat = 0.0F;
};

// The five frames, in the order the host sends them (EGO, GAP, BEAMS_A, BEAMS_B, ENCODER_IMU).
inline std::vector<can_frame> sensor_frames(const scene& s, std::uint32_t step) {
  const auto counter = static_cast<std::uint8_t>(step % 15);
  std::vector<can_frame> out(5);
  sensor_ego ego{};
  ego.alive_counter = counter;
  ego.gear = static_cast<sensor_ego_gear>(s.gear);
  ego.speed_mps = s.speed_mps;
  ego.brake = s.brake;
  ego.lateral_offset = s.lateral;
  ego.heading_error_rad = s.heading_rad;
  sensor_gap gap{};
  gap.alive_counter = counter;
  gap.no_vehicle = !s.vehicle_ahead;
  gap.gap_m = s.vehicle_ahead ? s.gap_m : 0.0F;
  gap.rel_speed_mps = s.vehicle_ahead ? s.rel_speed_mps : 0.0F;
  sensor_beams_a a{};
  a.alive_counter = counter;
  a.beam_0_m = s.beams[0];
  a.beam_1_m = s.beams[1];
  a.beam_2_m = s.beams[2];
  a.beam_3_m = s.beams[3];
  sensor_beams_b b{};
  b.alive_counter = counter;
  b.beam_4_m = s.beams[4];
  b.beam_5_m = s.beams[5];
  b.beam_6_m = s.beams[6];
  b.beam_7_m = s.beams[7];
  b.beam_8_m = s.beams[8];
  sensor_encoder_imu enc{};
  enc.alive_counter = counter;
  enc.encoder_count = s.encoder;
  enc.yaw_rate_radps = s.yaw_rate;
  enc.accel_long_mps2 = s.accel_long;
  enc.accel_lat_mps2 = s.accel_lat;
  bool ok = encode_sensor_ego(ego, &out[0]) == codec_status::ok &&
            encode_sensor_gap(gap, &out[1]) == codec_status::ok &&
            encode_sensor_beams_a(a, &out[2]) == codec_status::ok &&
            encode_sensor_beams_b(b, &out[3]) == codec_status::ok &&
            encode_sensor_encoder_imu(enc, &out[4]) == codec_status::ok;
  if (!ok) out.clear();
  return out;
}

inline can_frame host_heartbeat(std::uint32_t uptime_ms) {
  can_frame f{};
  host_heartbeat_raw hb{uptime_ms};
  (void)encode_host_heartbeat_raw(hb, &f);
  return f;
}

}  // namespace cpsdrive::fw::test
