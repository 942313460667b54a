// cpsdrive::host::hil the ECU's command as controls, and the host's fail-safe (actuation.hpp).
#include "cpsdrive/host/hil/actuation.hpp"

#include <algorithm>
#include <cmath>

namespace cpsdrive::host::hil {

sim::vehicle_controls to_controls(const fw::actuation_raw& a) {
  sim::vehicle_controls c{};
  c.steer = a.steer / 1000.0;
  c.throttle = a.throttle / 1000.0;
  c.brake = a.brake / 1000.0;
  c.shifting = sim::gear_mode::automatic;
  return c;
}

sim::vehicle_controls fail_safe_controls(const sensor_values& v, double held_lateral_offset) {
  // The SENSOR_EGO raw values of what the step sent (lateral in 0.001 of the half width, heading in
  // 0.002 rad), through the firmware's own law.
  const auto raw_lateral = [](double x) {
    return static_cast<std::int32_t>(std::lround(std::clamp(x, -2.0, 2.0) * 1000.0));
  };
  const auto heading_raw =
      static_cast<std::int32_t>(std::lround(std::clamp(v.heading_error_rad, -3.142, 3.142) / 0.002));
  sim::vehicle_controls c{};
  c.steer = fw::ecu_fail_safe_steer_milli(raw_lateral(v.lateral_offset), raw_lateral(held_lateral_offset),
                                          heading_raw) /
            1000.0;
  c.throttle = 0.0;
  c.brake = host_fail_safe_brake_milli / 1000.0;
  c.shifting = sim::gear_mode::automatic;
  return c;
}

}  // namespace cpsdrive::host::hil
