// cpsdrive::fw the accelerator's input from the step's SENSOR frames, in integers: the 16-element
// observation as the accelerator's in_t raw bits (fixed<16,6>: 10 fractional bits, rounded to
// nearest, saturated), computed from the frames' raw values without floating point. It is the
// normalisation the simulator applies (sim/src/platoon_env.cpp; docs/can-messages.md, "Observation
// mapping"): beams / 200 m, speed / 50 m/s, brake, gear / 6, lateral offset, heading error / pi,
// gap / 200 m (1 when no vehicle), relative speed / 20 m/s clamped to +-1 (0 when no vehicle).
// Freestanding.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/can_db.h"

namespace cpsdrive::fw {

inline constexpr unsigned observation_elements = 16;
inline constexpr int32_t observation_one = 1 << 10;  // 1.0 in in_t raw bits

// The NO_VEHICLE sentinel of SENSOR_GAP.gap, from the generated table (the DBC's VAL_).
inline constexpr uint16_t gap_no_vehicle_raw =
    static_cast<uint16_t>(signal_table[sig_sensor_gap_gap].none_raw);

// The five SENSOR messages of one control step (all with the same alive counter).
struct sensor_step {
  sensor_ego_raw ego;
  sensor_gap_raw gap;
  sensor_beams_a_raw beams_a;
  sensor_beams_b_raw beams_b;
  sensor_encoder_imu_raw encoder_imu;
};

void observation_from_sensors(const sensor_step* s, int16_t obs[observation_elements]);

// round(num / den) for den > 0, halves away from zero (the exact quotient is never a half here).
inline int32_t div_round(int32_t num, int32_t den) {
  return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}

}  // namespace cpsdrive::fw
