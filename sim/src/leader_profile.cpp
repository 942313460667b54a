// Platoon leader speed profile (see sim/include/cpsdrive/sim/leader_profile.hpp).
#include "cpsdrive/sim/leader_profile.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/base/splitmix64.hpp"
#include "fast_trig.hpp"

namespace cpsdrive::sim {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

constexpr base::arg_check require{"leader_profile_params"};

bool finite(double x) {
  return std::isfinite(x);
}

// Long-run mean of the braking dips (positive number subtracted by them on average).
double braking_offset_mps(const leader_profile_params& p) {
  const double mean_depth_mps = 0.5 * (p.braking_min_depth_mps + p.braking_max_depth_mps);
  return p.braking_probability * mean_depth_mps * 0.5 * p.braking_duration_s / p.braking_slot_s;
}

std::array<double, leader_wave_count> wave_phases_rad(std::uint64_t seed) {
  base::splitmix64 rng(seed);
  std::array<double, leader_wave_count> phases{};
  for (double& phase : phases) phase = two_pi * rng.next_unit();
  return phases;
}

std::int64_t slot_of(const leader_profile_params& p, double time_s) {
  return static_cast<std::int64_t>(std::floor(time_s / p.braking_slot_s));
}

struct dip_value {
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
};

dip_value braking_dip(const leader_profile_params& p, std::uint64_t seed, double time_s) {
  const leader_braking_event event = leader_braking_event_in_slot(p, seed, slot_of(p, time_s));
  const double tau_s = time_s - event.start_s;
  if (!event.present || tau_s < 0.0 || tau_s > p.braking_duration_s) return {};
  const double w = two_pi / p.braking_duration_s;
  const detail::sin_cos_pair t = detail::fast_sin_cos(w * tau_s);
  return {-0.5 * event.depth_mps * (1.0 - t.cos), -0.5 * event.depth_mps * w * t.sin};
}

void check_time(double time_s) {
  if (!finite(time_s)) throw std::invalid_argument("leader profile: time_s must be finite");
}

}  // namespace

void validate(const leader_profile_params& p) {
  require(finite(p.mean_speed_mps), "mean_speed_mps", "finite");
  for (int i = 0; i < leader_wave_count; ++i) {
    require(finite(p.wave_amplitude_mps[i]) && p.wave_amplitude_mps[i] >= 0.0, "wave_amplitude_mps", ">= 0");
    require(finite(p.wave_period_s[i]) && p.wave_period_s[i] > 0.0, "wave_period_s", "> 0");
  }
  require(finite(p.braking_slot_s) && p.braking_slot_s > 0.0, "braking_slot_s", "> 0");
  require(finite(p.braking_probability) && p.braking_probability >= 0.0 && p.braking_probability <= 1.0,
          "braking_probability", "in [0, 1]");
  require(finite(p.braking_min_depth_mps) && p.braking_min_depth_mps >= 0.0, "braking_min_depth_mps", ">= 0");
  require(finite(p.braking_max_depth_mps) && p.braking_max_depth_mps >= p.braking_min_depth_mps,
          "braking_max_depth_mps", ">= braking_min_depth_mps");
  require(
      finite(p.braking_duration_s) && p.braking_duration_s > 0.0 && p.braking_duration_s <= p.braking_slot_s,
      "braking_duration_s", "in (0, braking_slot_s]");
}

leader_braking_event leader_braking_event_in_slot(const leader_profile_params& p, std::uint64_t seed,
                                                  std::int64_t slot_index) {
  validate(p);
  base::splitmix64 rng = base::splitmix64_stream(seed, static_cast<std::uint64_t>(slot_index));
  const double u_present = rng.next_unit();
  const double u_start = rng.next_unit();
  const double u_depth = rng.next_unit();
  leader_braking_event event;
  event.present = u_present < p.braking_probability;
  event.start_s = static_cast<double>(slot_index) * p.braking_slot_s +
                  u_start * (p.braking_slot_s - p.braking_duration_s);
  event.depth_mps = p.braking_min_depth_mps + u_depth * (p.braking_max_depth_mps - p.braking_min_depth_mps);
  return event;
}

double leader_speed_mps(const leader_profile_params& p, std::uint64_t seed, double time_s) {
  validate(p);
  check_time(time_s);
  const auto phases = wave_phases_rad(seed);
  double speed = p.mean_speed_mps + braking_offset_mps(p);
  for (int i = 0; i < leader_wave_count; ++i) {
    const double w = two_pi / p.wave_period_s[i];
    speed += p.wave_amplitude_mps[i] * detail::fast_sin_cos(w * time_s + phases[i]).sin;
  }
  return speed + braking_dip(p, seed, time_s).speed_mps;
}

double leader_accel_mps2(const leader_profile_params& p, std::uint64_t seed, double time_s) {
  validate(p);
  check_time(time_s);
  const auto phases = wave_phases_rad(seed);
  double accel = 0.0;
  for (int i = 0; i < leader_wave_count; ++i) {
    const double w = two_pi / p.wave_period_s[i];
    accel += p.wave_amplitude_mps[i] * w * detail::fast_sin_cos(w * time_s + phases[i]).cos;
  }
  return accel + braking_dip(p, seed, time_s).accel_mps2;
}

leader_profile_envelope leader_profile_bounds(const leader_profile_params& p) {
  validate(p);
  double waves_mps = 0.0;
  double waves_accel_mps2 = 0.0;
  for (int i = 0; i < leader_wave_count; ++i) {
    waves_mps += p.wave_amplitude_mps[i];
    waves_accel_mps2 += p.wave_amplitude_mps[i] * two_pi / p.wave_period_s[i];
  }
  const double base = p.mean_speed_mps + braking_offset_mps(p);
  return {base - waves_mps - p.braking_max_depth_mps, base + waves_mps,
          waves_accel_mps2 + std::numbers::pi * p.braking_max_depth_mps / p.braking_duration_s};
}

}  // namespace cpsdrive::sim
