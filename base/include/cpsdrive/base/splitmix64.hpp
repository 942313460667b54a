// cpsdrive::base seeded random stream: SplitMix64 (Steele, Lea, Flood 2014). Fully specified integer
// arithmetic, so a seed gives the same sequence on every platform and compiler (std:: distributions
// do not). The simulator's streams and the golden model's weight initialisation both draw from it.
// Header-only, depends on nothing but <cstdint>.
#pragma once

#include <cstdint>

namespace cpsdrive::base {

// The SplitMix64 output function (a 64-bit bijective mixer): the value returned for a state
// that has just been advanced to `z`.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// SplitMix64: state += 0x9E3779B97F4A7C15 (golden gamma), output = splitmix64_mix(state).
// Seed 0 yields 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4, 0x06C45D188009454F, ...
class splitmix64 {
 public:
  static constexpr std::uint64_t golden_gamma = 0x9E3779B97F4A7C15ULL;

  constexpr explicit splitmix64(std::uint64_t seed) : state_(seed) {}

  constexpr std::uint64_t next() {
    state_ += golden_gamma;
    return splitmix64_mix(state_);
  }

  // Uniform double in [0, 1): the top 53 bits of next() times 2^-53 (exact, platform-independent).
  constexpr double next_unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform double in [lo, hi).
  constexpr double next_uniform(double lo, double hi) { return lo + (hi - lo) * next_unit(); }

  // Uniform integer in [0, n), as floor(next_unit() * n): one draw, no rejection loop, so every call
  // advances the stream by exactly one step (the bias is below n * 2^-53).
  constexpr std::uint32_t next_below(std::uint32_t n) { return static_cast<std::uint32_t>(next_unit() * n); }

  constexpr std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

// An independent stream for (seed, stream_id), e.g. one per time slot or per car: the two
// numbers are mixed so that neighbouring ids give unrelated sequences.
constexpr splitmix64 splitmix64_stream(std::uint64_t seed, std::uint64_t stream_id) {
  return splitmix64(splitmix64_mix(seed + splitmix64::golden_gamma) ^
                    splitmix64_mix(stream_id * splitmix64::golden_gamma + 0xD1B54A32D192ED03ULL));
}

}  // namespace cpsdrive::base
