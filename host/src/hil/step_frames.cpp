// cpsdrive::host::hil the step's SENSOR frames (step_frames.hpp).
#include "cpsdrive/host/hil/step_frames.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/angle.hpp"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/sim/sensors.hpp"

namespace cpsdrive::host::hil {
namespace {

// Into [lo, hi] and to float; NaN reads lo (a broken sensor reads as the safe end of its range).
float clamped(double v, double lo, double hi) {
  if (std::isnan(v)) return static_cast<float>(lo);
  return static_cast<float>(std::clamp(v, lo, hi));
}

void check(fw::codec_status s, const char* message) {
  if (s != fw::codec_status::ok) {
    throw std::logic_error(std::string("encoding ") + message + " failed: " + fw::codec_status_name(s));
  }
}

}  // namespace

sensor_values read_sensor_values(const sim::platoon_env& env) {
  const sim::observation& obs = env.current_observation();
  const sim::world& w = env.sim_world();
  const sim::world_state& st = w.state();
  sensor_values v;
  // The noisy readings the policy's observation holds, back in metres and m/s.
  for (std::size_t i = 0; i < sim::observation_beams; ++i) v.beams_m[i] = obs[i] * sim::obs_range_scale_m;
  v.speed_mps = obs[9] * sim::obs_speed_scale_mps;
  v.brake = obs[10];
  v.gear = st.ego.gear;
  // From the world (the paper_12 layout leaves these entries 0, but the ECU's network may use them).
  v.lateral_offset = st.ego_projection.offset_m / w.road().half_width_m();
  v.heading_error_rad = base::wrap_pi(st.ego.yaw_rad - st.ego_projection.heading_rad);
  const sim::lane_neighbor ahead = w.car_ahead(w.ego_lane(), st.ego_projection.s_m);
  v.vehicle_ahead = ahead.present;
  v.gap_m = ahead.present ? ahead.gap_m : 0.0;
  v.rel_speed_mps = ahead.present ? ahead.speed_mps - st.ego.vx_mps : 0.0;
  v.encoder_count = static_cast<std::uint16_t>(sim::encoder_ticks(st.ego) & 0xFFFFu);
  const sim::imu_reading imu = sim::read_imu(st.ego);
  v.yaw_rate_radps = imu.yaw_rate_radps;
  v.accel_long_mps2 = imu.accel_long_mps2;
  v.accel_lat_mps2 = imu.accel_lat_mps2;
  return v;
}

step_frames encode_step_frames(const sensor_values& v, std::uint64_t step) {
  const auto counter = static_cast<std::uint8_t>(step % 15);
  step_frames out{};
  fw::sensor_ego ego{};
  ego.alive_counter = counter;
  ego.gear = static_cast<fw::sensor_ego_gear>(std::clamp(v.gear, 0, 6));
  ego.speed_mps = clamped(v.speed_mps, 0.0, 100.0);
  ego.brake = clamped(v.brake, 0.0, 1.0);
  ego.lateral_offset = clamped(v.lateral_offset, -2.0, 2.0);
  ego.heading_error_rad = clamped(v.heading_error_rad, -3.142, 3.142);
  check(fw::encode_sensor_ego(ego, &out[0]), "SENSOR_EGO");

  fw::sensor_gap gap{};
  gap.alive_counter = counter;
  gap.no_vehicle = !v.vehicle_ahead;
  gap.gap_m = v.vehicle_ahead ? clamped(v.gap_m, 0.0, 200.0) : 0.0F;
  gap.rel_speed_mps = v.vehicle_ahead ? clamped(v.rel_speed_mps, -50.0, 50.0) : 0.0F;
  check(fw::encode_sensor_gap(gap, &out[1]), "SENSOR_GAP");

  fw::sensor_beams_a a{};
  a.alive_counter = counter;
  a.beam_0_m = clamped(v.beams_m[0], 0.0, 200.0);
  a.beam_1_m = clamped(v.beams_m[1], 0.0, 200.0);
  a.beam_2_m = clamped(v.beams_m[2], 0.0, 200.0);
  a.beam_3_m = clamped(v.beams_m[3], 0.0, 200.0);
  check(fw::encode_sensor_beams_a(a, &out[2]), "SENSOR_BEAMS_A");

  fw::sensor_beams_b b{};
  b.alive_counter = counter;
  b.beam_4_m = clamped(v.beams_m[4], 0.0, 200.0);
  b.beam_5_m = clamped(v.beams_m[5], 0.0, 200.0);
  b.beam_6_m = clamped(v.beams_m[6], 0.0, 200.0);
  b.beam_7_m = clamped(v.beams_m[7], 0.0, 200.0);
  b.beam_8_m = clamped(v.beams_m[8], 0.0, 200.0);
  check(fw::encode_sensor_beams_b(b, &out[3]), "SENSOR_BEAMS_B");

  fw::sensor_encoder_imu enc{};
  enc.alive_counter = counter;
  enc.encoder_count = v.encoder_count;
  enc.yaw_rate_radps = clamped(v.yaw_rate_radps, -4.0, 4.0);
  enc.accel_long_mps2 = clamped(v.accel_long_mps2, -25.0, 25.0);
  enc.accel_lat_mps2 = clamped(v.accel_lat_mps2, -25.0, 25.0);
  check(fw::encode_sensor_encoder_imu(enc, &out[4]), "SENSOR_ENCODER_IMU");
  return out;
}

fw::can_frame host_heartbeat_frame(std::uint32_t uptime_ms) {
  fw::can_frame f{};
  fw::host_heartbeat_raw hb{uptime_ms};
  check(fw::encode_host_heartbeat_raw(hb, &f), "HOST_HEARTBEAT");
  return f;
}

}  // namespace cpsdrive::host::hil
