// cpsdrive::sim speed profile of the platoon leader ("master car at about 80 mph with a varying
// speed profile"): a deterministic, smooth function of (params, seed, time) made of a few
// low-frequency sinusoids with seeded phases plus occasional seeded braking dips. Part of sim/:
// depends only on base/'s splitmix64; knows nothing of the track, the vehicle dynamics, CAN, firmware
// or the network. See docs/sim-traffic.md.
//
// speed(t) = mean + offset + sum_i A_i sin(2 pi t / P_i + phi_i) + dip(t)
//   phi_i       = 2 pi u_i, u_0..u_2 = the first three next_unit() of splitmix64(seed)
//   dip(t)      = -D (1 - cos(2 pi tau / Td)) / 2 for tau = t - event start in [0, Td], else 0
//   time is cut into slots of braking_slot_s; slot k = floor(t / slot) draws, from
//   splitmix64_stream(seed, k): u < braking_probability -> an event, its start
//   k slot + u' (slot - Td) and its depth D = min + u'' (max - min). Events never cross slots.
//   offset      = braking_probability * mean(D) * Td / 2 / slot, the long-run mean of -dip, so the
//                 long-run mean speed is exactly mean_speed_mps.
// The integer draws are platform-independent; the speeds go through std::sin/std::cos, whose last
// bit may differ between C libraries.
#pragma once

#include <array>
#include <cstdint>

namespace cpsdrive::sim {

inline constexpr int leader_wave_count = 3;

struct leader_profile_params {
  double mean_speed_mps = 35.76;                                              // 80 mph
  std::array<double, leader_wave_count> wave_amplitude_mps{{1.2, 0.8, 0.4}};  // A_i >= 0
  std::array<double, leader_wave_count> wave_period_s{{97.0, 41.0, 17.0}};    // P_i > 0
  double braking_slot_s = 60.0;         // at most one braking event per slot, > 0
  double braking_probability = 0.5;     // chance that a slot holds an event, 0..1
  double braking_min_depth_mps = 1.25;  // speed drop of an event, uniform in [min, max]
  double braking_max_depth_mps = 2.5;
  double braking_duration_s = 8.0;  // Td, 0 < Td <= slot; peak decel pi D / Td (0.98 m/s2 at D 2.5)
};

// Throws std::invalid_argument naming the first field that is out of range (or not finite).
void validate(const leader_profile_params& params);

struct leader_braking_event {
  bool present = false;
  double start_s = 0.0;  // absolute time the dip begins (inside its slot)
  double depth_mps = 0.0;
};

// The braking event (if any) of slot floor(t / braking_slot_s) = slot_index.
leader_braking_event leader_braking_event_in_slot(const leader_profile_params& params, std::uint64_t seed,
                                                  std::int64_t slot_index);

// Leader speed and its exact time derivative at time_s (finite; t < 0 is allowed and continues
// the pattern). Throw std::invalid_argument for invalid params or a non-finite time.
double leader_speed_mps(const leader_profile_params& params, std::uint64_t seed, double time_s);
double leader_accel_mps2(const leader_profile_params& params, std::uint64_t seed, double time_s);

// Guaranteed envelope for every seed and time (the worst cases of the parts added up):
// max = mean + offset + sum A_i, min = mean + offset - sum A_i - max_depth,
// |accel| <= sum A_i 2 pi / P_i + pi max_depth / Td.
// Defaults: offset 0.0625 m/s, speed within [30.92, 38.22] m/s (mean -4.84/+2.46),
// |accel| <= 1.33 m/s2.
struct leader_profile_envelope {
  double min_speed_mps = 0.0;
  double max_speed_mps = 0.0;
  double max_abs_accel_mps2 = 0.0;
};
leader_profile_envelope leader_profile_bounds(const leader_profile_params& params);

}  // namespace cpsdrive::sim
