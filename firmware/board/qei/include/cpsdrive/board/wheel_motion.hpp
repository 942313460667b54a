// cpsdrive::board the simulated wheel behind the encoder model: its position in encoder ticks
// (quadrature edges) over board time, at a velocity that is constant between host changes. The
// position at time t is the floor of the continuous position: the wheel is "at tick p" from the
// moment it reaches p until it reaches p + 1 (or, turning backward, falls below p). Host-only.
#pragma once

#include <cstdint>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

// Floor division and the matching remainder (0 <= r < d for d > 0): which revolution, and where in
// the quadrature cycle, a tick of either sign is. Shared by the encoder model and its RTL wrapper.
constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) noexcept {
  std::int64_t q = n / d;
  if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
  return q;
}
constexpr std::int64_t floor_mod(std::int64_t n, std::int64_t d) noexcept {
  return n - floor_div(n, d) * d;
}

class wheel_motion {
 public:
  // The tick the wheel is at, at time t (t at or after the last change).
  std::int64_t position_at(cycles t) const;
  double velocity() const noexcept { return v_; }

  // From `now` on the wheel turns at ticks_per_second (its position continues where it was).
  void set_velocity(cycles now, double ticks_per_second);
  // At `now` the wheel is at the start of tick p (the velocity is kept).
  void jump_to(cycles now, std::int64_t p);

  // The first time >= from at which position_at(t) >= target (<= target); `never` if the wheel
  // does not get there (standing, turning the other way, or beyond 2^63 cycles).
  cycles first_time_at_or_above(std::int64_t target, cycles from) const;
  cycles first_time_at_or_below(std::int64_t target, cycles from) const;

 private:
  // The continuous position is p0_ + f0_ + v_ * (t - t0_) / cpu_hz, 0 <= f0_ < 1.
  cycles t0_ = 0;
  std::int64_t p0_ = 0;
  double f0_ = 0.0;
  double v_ = 0.0;
};

}  // namespace cpsdrive::board
