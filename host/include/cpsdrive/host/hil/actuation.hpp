// cpsdrive::host::hil what the host does with the ECU's answer: the ACTUATION frame's command as the
// simulator's controls, and the host's fail-safe for a step the ECU did not answer in time.
//
// The fail-safe is the firmware's own (FAIL_SAFE: controlled braking in lane), computed on the host
// from the step's sensor values by the firmware's function (fw::ecu_fail_safe_steer_milli) and its
// brake: brake 0.3, no throttle, steer -(0.3 (lateral offset - held offset) + heading error in rad), at
// most 0.2 either way, where the held offset is the one the car had at the outage's first step (the
// lateral offset is measured from the road's centre; steering it to 0 would cross lanes). So a car
// whose ECU falls silent behaves as one whose ECU has declared its own fail-safe. Part of host/.
#pragma once

#include <cstdint>

#include "cpsdrive/fw/app/ecu_core.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/host/hil/step_frames.hpp"
#include "cpsdrive/sim/vehicle.hpp"

namespace cpsdrive::host::hil {

inline constexpr std::int16_t host_fail_safe_brake_milli = fw::ecu_config{}.fail_safe_brake_milli;

// The command in the simulator's units (0.001 steps, exactly as the nine actions' levels: 120 raw is
// the same double as 0.12); automatic gearbox.
sim::vehicle_controls to_controls(const fw::actuation_raw& a);
// held_lateral_offset: the lateral offset (of the half width) when the outage began.
sim::vehicle_controls fail_safe_controls(const sensor_values& v, double held_lateral_offset);

}  // namespace cpsdrive::host::hil
