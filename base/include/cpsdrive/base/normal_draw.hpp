// cpsdrive::base standard normal draws by the Box-Muller transform, from a splitmix64 stream.
// Exactly two uniforms per draw, whatever the caller does with the result, so a stream's position
// after N draws never depends on the values (the simulator's determinism rests on that).
#pragma once

#include <cmath>
#include <numbers>

#include "cpsdrive/base/splitmix64.hpp"

namespace cpsdrive::base {

// The cosine std:: gives; a caller with its own (the simulator's platform-independent one) passes it.
struct std_cosine {
  double operator()(double a) const { return std::cos(a); }
};

// z = sqrt(-2 ln u1) cos(2 pi u2) for u1 in (0, 1], u2 in [0, 1).
template <class Cosine = std_cosine>
double box_muller(double u1, double u2, Cosine cosine = {}) {
  return std::sqrt(-2.0 * std::log(u1)) * cosine(2.0 * std::numbers::pi * u2);
}

// One N(0, 1) value: u1 = 1 - next_unit() (in (0, 1], so the log is finite), then u2 = next_unit().
template <class Cosine = std_cosine>
double next_standard_normal(splitmix64& rng, Cosine cosine = {}) {
  const double u1 = 1.0 - rng.next_unit();
  const double u2 = rng.next_unit();
  return box_muller(u1, u2, cosine);
}

}  // namespace cpsdrive::base
