// cpsdrive::base angle wrapping with one convention for the whole project: radians in (-pi, pi].
// std::remainder gives [-pi, pi]; -pi itself is mapped to +pi, so every heading has exactly one
// representation (a heading error of -pi and one of +pi are the same turn).
#pragma once

#include <cmath>
#include <numbers>

namespace cpsdrive::base {

inline double wrap_pi(double angle_rad) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  // Nearly every angle is already in range, and remainder() would return it unchanged: skip the call
  // (it costs tens of cycles in the simulator's inner loops).
  if (angle_rad > -std::numbers::pi && angle_rad <= std::numbers::pi) return angle_rad;
  const double a = std::remainder(angle_rad, two_pi);
  return a <= -std::numbers::pi ? a + two_pi : a;
}

}  // namespace cpsdrive::base
