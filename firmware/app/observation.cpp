// cpsdrive::fw integer observation (observation.h).
#include "cpsdrive/fw/app/observation.h"

namespace cpsdrive::fw {
namespace {

int16_t saturate16(int32_t v) {
  return static_cast<int16_t>(v > 32767 ? 32767 : (v < -32768 ? -32768 : v));
}
int32_t clamp(int32_t v, int32_t lo, int32_t hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}
// A beam's raw value (0.2 m) over 200 m is raw / 1000.
int16_t beam(uint16_t raw) {
  return saturate16(div_round(static_cast<int32_t>(raw) * observation_one, 1000));
}

}  // namespace

void observation_from_sensors(const sensor_step* s, int16_t obs[observation_elements]) {
  const sensor_beams_a_raw& a = s->beams_a;
  const sensor_beams_b_raw& b = s->beams_b;
  obs[0] = beam(a.beam_0);
  obs[1] = beam(a.beam_1);
  obs[2] = beam(a.beam_2);
  obs[3] = beam(a.beam_3);
  obs[4] = beam(b.beam_4);
  obs[5] = beam(b.beam_5);
  obs[6] = beam(b.beam_6);
  obs[7] = beam(b.beam_7);
  obs[8] = beam(b.beam_8);
  const sensor_ego_raw& e = s->ego;
  // speed raw 0.01 m/s over 50 m/s = raw / 5000 (not clamped, as the simulator's; in_t saturates).
  obs[9] = saturate16(div_round(static_cast<int32_t>(e.speed) * observation_one, 5000));
  obs[10] = saturate16(div_round(static_cast<int32_t>(e.brake) * observation_one, 1000));
  obs[11] = saturate16(div_round(static_cast<int32_t>(e.gear) * observation_one, 6));
  obs[12] = saturate16(div_round(static_cast<int32_t>(e.lateral_offset) * observation_one, 1000));
  // heading raw 0.002 rad over pi: raw * 0.002 / pi * 1024 = raw * 2.048 / pi, with 2.048 / pi in Q24
  // (10937044): a 32 x 32 -> 64-bit product (mul and mulh on rv32, no division), rounded to nearest.
  const int64_t h = static_cast<int64_t>(e.heading_error) * 10937044;
  const int32_t heading = static_cast<int32_t>(h >= 0 ? (h + (1 << 23)) >> 24 : -((-h + (1 << 23)) >> 24));
  obs[13] = static_cast<int16_t>(clamp(heading, -observation_one, observation_one));
  const sensor_gap_raw& g = s->gap;
  if (g.gap == gap_no_vehicle_raw) {
    obs[14] = static_cast<int16_t>(observation_one);
    obs[15] = 0;
  } else {
    // gap raw 0.05 m over 200 m = raw / 4000; rel_speed raw 0.01 m/s over 20 m/s = raw / 2000.
    obs[14] = static_cast<int16_t>(
        clamp(div_round(static_cast<int32_t>(g.gap) * observation_one, 4000), 0, observation_one));
    obs[15] = static_cast<int16_t>(clamp(div_round(static_cast<int32_t>(g.rel_speed) * observation_one, 2000),
                                         -observation_one, observation_one));
  }
}

}  // namespace cpsdrive::fw
