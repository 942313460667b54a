// cpsdrive::base angle wrapping with one convention for the whole project: radians in (-pi, pi].
// std::remainder gives [-pi, pi]; -pi itself is mapped to +pi, so every heading has exactly one
// representation (a heading error of -pi and one of +pi are the same turn).
#pragma once

#include <cmath>
#include <numbers>

namespace cpsdrive::base {

inline double wrap_pi(double angle_rad) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  const double a = std::remainder(angle_rad, two_pi);
  return a <= -std::numbers::pi ? a + two_pi : a;
}

}  // namespace cpsdrive::base
