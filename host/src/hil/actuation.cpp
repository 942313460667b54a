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
  // The firmware's law on the SENSOR_EGO raw values: lateral in 0.001 of the half width, heading in
  // 0.002 rad; steer = -((lateral - held) * 3 / 10 + heading_mrad) in 0.001, clamped to +-200.
  const auto raw_lateral = [](double x) {
    return static_cast<std::int32_t>(std::lround(std::clamp(x, -2.0, 2.0) * 1000.0));
  };
  const std::int32_t lat = raw_lateral(v.lateral_offset) - raw_lateral(held_lateral_offset);
  const auto heading_raw =
      static_cast<std::int32_t>(std::lround(std::clamp(v.heading_error_rad, -3.142, 3.142) / 0.002));
  const std::int32_t steer = std::clamp(-(lat * 3 / 10 + heading_raw * 2), -200, 200);
  sim::vehicle_controls c{};
  c.steer = steer / 1000.0;
  c.throttle = 0.0;
  c.brake = host_fail_safe_brake_milli / 1000.0;
  c.shifting = sim::gear_mode::automatic;
  return c;
}

}  // namespace cpsdrive::host::hil
