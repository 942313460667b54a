// Tests of the platoon leader's speed profile (sim/include/cpsdrive/sim/leader_profile.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/leader_profile.hpp"

using namespace cpsdrive::sim;

namespace {

constexpr double mean_80_mph_mps = 35.76;
constexpr double ten_minutes_s = 600.0;
constexpr double sample_step_s = 0.02;  // the TORCS robot tick

}  // namespace

TEST_CASE("leader profile is deterministic per seed and differs between seeds", "[leader]") {
  const leader_profile_params p;
  int differing = 0;
  for (double t = 0.0; t < 120.0; t += 0.37) {
    REQUIRE(leader_speed_mps(p, 1234, t) == leader_speed_mps(p, 1234, t));
    REQUIRE(leader_accel_mps2(p, 1234, t) == leader_accel_mps2(p, 1234, t));
    if (std::abs(leader_speed_mps(p, 1234, t) - leader_speed_mps(p, 1235, t)) > 1e-3) ++differing;
  }
  CHECK(differing > 300);  // of 325 samples
}

TEST_CASE("leader profile averages 80 mph within 0.5 m/s over 10 minutes", "[leader]") {
  const leader_profile_params p;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < static_cast<int>(ten_minutes_s / sample_step_s); ++i, ++n)
      sum += leader_speed_mps(p, seed, i * sample_step_s);
    INFO("seed " << seed);
    CHECK(std::abs(sum / n - mean_80_mph_mps) < 0.5);
  }
}

TEST_CASE("leader profile stays within +-5 m/s of the mean with |accel| <= 2 m/s2", "[leader]") {
  const leader_profile_params p;
  const leader_profile_envelope env = leader_profile_bounds(p);
  CHECK(env.min_speed_mps == Approx(mean_80_mph_mps + 0.0625 - 2.4 - 2.5).epsilon(1e-12));
  CHECK(env.max_speed_mps == Approx(mean_80_mph_mps + 0.0625 + 2.4).epsilon(1e-12));
  CHECK(env.max_abs_accel_mps2 == Approx(1.3299162237).epsilon(1e-9));
  CHECK(env.min_speed_mps >= mean_80_mph_mps - 5.0);
  CHECK(env.max_speed_mps <= mean_80_mph_mps + 5.0);
  CHECK(env.max_abs_accel_mps2 <= 2.0);
  for (std::uint64_t seed : {0ULL, 1ULL, 99ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    double lo = 1e9, hi = -1e9, max_accel = 0.0, max_fd_accel = 0.0, max_fd_mismatch = 0.0;
    double prev = leader_speed_mps(p, seed, 0.0);
    for (int i = 1; i <= static_cast<int>(ten_minutes_s / sample_step_s); ++i) {
      const double t = i * sample_step_s;
      const double v = leader_speed_mps(p, seed, t);
      const double a = leader_accel_mps2(p, seed, t);
      const double fd = (v - prev) / sample_step_s;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      max_accel = std::max(max_accel, std::abs(a));
      max_fd_accel = std::max(max_fd_accel, std::abs(fd));
      // The analytic derivative matches the finite difference: midpoint, O(h^2) where smooth;
      // at the ends of a dip the jerk jumps by D/2 (2 pi/Td)^2 <= 0.77 m/s3, so the error there
      // is up to about h * 0.77 / 8 = 2e-3.
      max_fd_mismatch =
          std::max(max_fd_mismatch, std::abs(fd - leader_accel_mps2(p, seed, t - 0.5 * sample_step_s)));
      prev = v;
    }
    INFO("seed " << seed);
    CHECK(lo >= env.min_speed_mps);
    CHECK(hi <= env.max_speed_mps);
    CHECK(hi - lo > 2.0);  // it does vary
    CHECK(max_accel <= env.max_abs_accel_mps2);
    CHECK(max_fd_accel <= 2.0);
    CHECK(max_fd_mismatch < 3e-3);
  }
}

TEST_CASE("leader braking events occur in about half the slots, each inside its slot", "[leader]") {
  const leader_profile_params p;
  int events = 0;
  for (std::int64_t k = 0; k < 200; ++k) {
    const leader_braking_event e = leader_braking_event_in_slot(p, 5, k);
    if (!e.present) continue;
    ++events;
    REQUIRE(e.start_s >= static_cast<double>(k) * p.braking_slot_s);
    REQUIRE(e.start_s + p.braking_duration_s <= static_cast<double>(k + 1) * p.braking_slot_s);
    REQUIRE(e.depth_mps >= p.braking_min_depth_mps);
    REQUIRE(e.depth_mps <= p.braking_max_depth_mps);
  }
  CHECK(events > 70);
  CHECK(events < 130);
}

TEST_CASE("leader braking dip lowers the speed by its depth at mid-event", "[leader]") {
  leader_profile_params p;
  p.wave_amplitude_mps = {0.0, 0.0, 0.0};
  p.braking_probability = 1.0;  // every slot
  p.braking_min_depth_mps = p.braking_max_depth_mps = 2.0;
  const leader_braking_event e = leader_braking_event_in_slot(p, 3, 0);
  REQUIRE(e.present);
  // offset = 1 * 2 * 8 / 2 / 60 = 2/15
  const double base = mean_80_mph_mps + 2.0 / 15.0;
  CHECK(leader_speed_mps(p, 3, e.start_s - 0.1) == Approx(base).epsilon(1e-12));
  CHECK(leader_speed_mps(p, 3, e.start_s + 4.0) == Approx(base - 2.0).epsilon(1e-12));
  CHECK(leader_accel_mps2(p, 3, e.start_s + 4.0) == Approx(0.0).margin(1e-12));
  // Steepest braking at a quarter: -D/2 * 2 pi / Td = -pi/4.
  CHECK(leader_accel_mps2(p, 3, e.start_s + 2.0) == Approx(-std::acos(-1.0) / 4.0).epsilon(1e-12));
}

TEST_CASE("leader profile rejects invalid parameters and times with a named error", "[leader]") {
  leader_profile_params p;
  p.braking_duration_s = 90.0;  // longer than the slot
  CHECK_THROWS_WITH(leader_speed_mps(p, 0, 1.0), Catch::Contains("braking_duration_s"));
  p = leader_profile_params{};
  p.braking_probability = 1.5;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("braking_probability"));
  CHECK_THROWS_AS(leader_speed_mps(leader_profile_params{}, 0, std::nan("")), std::invalid_argument);
}
