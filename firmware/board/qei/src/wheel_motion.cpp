// cpsdrive::board the encoder model's wheel: position over board time (wheel_motion.hpp).
#include "cpsdrive/board/wheel_motion.hpp"

#include <cmath>

#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board {
namespace {

constexpr double hz = static_cast<double>(fw::board::cpu_hz);
constexpr double far_future = 9.0e18;  // cycles: beyond this a crossing counts as never

// Refines a double estimate of the first time a monotonic predicate holds to the exact cycle:
// the position function, not the estimate, decides, so the result agrees with position_at.
template <class Pred>
cycles refine(double estimate, cycles from, Pred holds) {
  if (!(estimate < far_future)) return never;
  cycles t = estimate <= static_cast<double>(from) ? from : static_cast<cycles>(std::ceil(estimate));
  while (!holds(t)) ++t;
  while (t > from && holds(t - 1)) --t;
  return t;
}

}  // namespace

std::int64_t wheel_motion::position_at(cycles t) const {
  if (t <= t0_ || v_ == 0.0) return p0_ + static_cast<std::int64_t>(std::floor(f0_));
  // v * dt first: exact for integral speeds and spans below 2^53, so whole-tick motions land exactly.
  const double x = f0_ + v_ * static_cast<double>(t - t0_) / hz;
  return p0_ + static_cast<std::int64_t>(std::floor(x));
}

void wheel_motion::set_velocity(cycles now, double ticks_per_second) {
  if (now > t0_ && v_ != 0.0) {
    const double x = f0_ + v_ * static_cast<double>(now - t0_) / hz;
    const double whole = std::floor(x);
    p0_ += static_cast<std::int64_t>(whole);
    f0_ = x - whole;
  }
  t0_ = now;
  v_ = std::isfinite(ticks_per_second) ? ticks_per_second : 0.0;
}

void wheel_motion::jump_to(cycles now, std::int64_t p) {
  t0_ = now;
  p0_ = p;
  f0_ = 0.0;
}

cycles wheel_motion::first_time_at_or_above(std::int64_t target, cycles from) const {
  if (position_at(from) >= target) return from;
  if (v_ <= 0.0) return never;
  // Reached when f0 + v dt / hz >= target - p0.
  const double estimate = static_cast<double>(t0_) + (static_cast<double>(target - p0_) - f0_) * hz / v_;
  return refine(estimate, from, [&](cycles t) { return position_at(t) >= target; });
}

cycles wheel_motion::first_time_at_or_below(std::int64_t target, cycles from) const {
  if (position_at(from) <= target) return from;
  if (v_ >= 0.0) return never;
  // position <= target once the continuous position is below target + 1.
  const double estimate = static_cast<double>(t0_) + (static_cast<double>(target + 1 - p0_) - f0_) * hz / v_;
  return refine(estimate, from, [&](cycles t) { return position_at(t) <= target; });
}

}  // namespace cpsdrive::board
