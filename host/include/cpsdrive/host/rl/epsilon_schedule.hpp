// cpsdrive::host::rl linear schedule (exploration epsilon, PER's beta): from `start` to `end` over the
// first `duration` steps, then `end`. Header-only; nothing but <cstdint>.
#pragma once

#include <cstdint>

namespace cpsdrive::host::rl {

class linear_schedule {
 public:
  linear_schedule(double start, double end, std::uint64_t duration)
      : start_(start), end_(end), duration_(duration) {}
  // duration = fraction * total steps (SB3's exploration_fraction), at least one step.
  static linear_schedule over_fraction(double start, double end, double fraction, std::uint64_t total_steps) {
    const auto d = static_cast<std::uint64_t>(fraction * static_cast<double>(total_steps));
    return linear_schedule(start, end, d == 0 ? 1 : d);
  }

  double operator()(std::uint64_t step) const {
    if (duration_ == 0 || step >= duration_) return end_;
    return start_ + (end_ - start_) * (static_cast<double>(step) / static_cast<double>(duration_));
  }

 private:
  double start_, end_;
  std::uint64_t duration_;
};

using epsilon_schedule = linear_schedule;

}  // namespace cpsdrive::host::rl
