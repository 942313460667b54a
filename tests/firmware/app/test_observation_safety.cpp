// The ECU's integer arithmetic against the simulator's float definitions: the observation it builds
// from the SENSOR frames, Eq. 7 of the safety monitor, the action levels; and the telemetry record.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "cpsdrive/fw/app/ecu_core.h"
#include "cpsdrive/fw/app/observation.h"
#include "cpsdrive/fw/app/safety_monitor.h"
#include "cpsdrive/fw/app/telemetry.h"
#include "cpsdrive/hls/ddqn_top.hpp"
#include "cpsdrive/sim/platoon_env.hpp"
#include "cpsdrive/sim/reward.hpp"

using namespace cpsdrive::fw;
namespace sim = cpsdrive::sim;
namespace hls = cpsdrive::hls;

namespace {

// The simulator's normalisation (sim/src/platoon_env.cpp) applied to the physical values the host
// decodes from the same frames, then the accelerator's input type: what the host-side fixed path feeds.
std::vector<int> float_path(const sensor_step& raw) {
  can_frame f[5]{};
  REQUIRE(encode_sensor_ego_raw(raw.ego, &f[0]) == codec_status::ok);
  REQUIRE(encode_sensor_gap_raw(raw.gap, &f[1]) == codec_status::ok);
  REQUIRE(encode_sensor_beams_a_raw(raw.beams_a, &f[2]) == codec_status::ok);
  REQUIRE(encode_sensor_beams_b_raw(raw.beams_b, &f[3]) == codec_status::ok);
  sensor_ego ego{};
  sensor_gap gap{};
  sensor_beams_a a{};
  sensor_beams_b b{};
  REQUIRE(decode_sensor_ego(f[0], &ego) == codec_status::ok);
  REQUIRE(decode_sensor_gap(f[1], &gap) == codec_status::ok);
  REQUIRE(decode_sensor_beams_a(f[2], &a) == codec_status::ok);
  REQUIRE(decode_sensor_beams_b(f[3], &b) == codec_status::ok);
  const double beams[9] = {a.beam_0_m, a.beam_1_m, a.beam_2_m, a.beam_3_m, b.beam_4_m,
                           b.beam_5_m, b.beam_6_m, b.beam_7_m, b.beam_8_m};
  float obs[16];
  for (int i = 0; i < 9; ++i)
    obs[i] = static_cast<float>(std::clamp(beams[i] / sim::obs_range_scale_m, 0.0, 1.0));
  obs[9] = static_cast<float>(ego.speed_mps / sim::obs_speed_scale_mps);
  obs[10] = static_cast<float>(std::clamp(static_cast<double>(ego.brake), 0.0, 1.0));
  obs[11] = static_cast<float>(static_cast<double>(ego.gear) / sim::obs_gear_scale);
  obs[12] = ego.lateral_offset;
  obs[13] = static_cast<float>(std::clamp(ego.heading_error_rad / std::numbers::pi, -1.0, 1.0));
  obs[14] =
      gap.no_vehicle ? 1.0F : static_cast<float>(std::clamp(gap.gap_m / sim::obs_gap_scale_m, 0.0, 1.0));
  obs[15] = gap.no_vehicle
                ? 0.0F
                : static_cast<float>(std::clamp(gap.rel_speed_mps / sim::obs_rel_speed_scale_mps, -1.0, 1.0));
  std::vector<int> out(16);
  for (int i = 0; i < 16; ++i) {
    out[i] = static_cast<int>(hls::to_raw_bits(hls::top_config::in_t(static_cast<double>(obs[i]))));
  }
  return out;
}

}  // namespace

TEST_CASE("integer observation equals the float path within one LSB", "[firmware][app]") {
  std::mt19937 rng(11);
  auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  int exact = 0, total = 0, worst = 0;
  for (int n = 0; n < 3000; ++n) {
    sensor_step s{};
    s.ego.gear = static_cast<std::uint8_t>(uni(0, 6));
    s.ego.speed = static_cast<std::uint16_t>(uni(0, 10000));
    s.ego.brake = static_cast<std::uint16_t>(uni(0, 1000));
    s.ego.lateral_offset = static_cast<std::int16_t>(uni(-2000, 2000));
    s.ego.heading_error = static_cast<std::int16_t>(uni(-1571, 1571));
    s.gap.gap = static_cast<std::uint16_t>(n % 10 == 0 ? 4095 : uni(0, 4000));
    s.gap.rel_speed = static_cast<std::int16_t>(s.gap.gap == 4095 ? 0 : uni(-5000, 5000));
    s.beams_a = {0, static_cast<std::uint16_t>(uni(0, 1000)), static_cast<std::uint16_t>(uni(0, 1000)),
                 static_cast<std::uint16_t>(uni(0, 1000)), static_cast<std::uint16_t>(uni(0, 1000))};
    s.beams_b = {0,
                 static_cast<std::uint16_t>(uni(0, 1000)),
                 static_cast<std::uint16_t>(uni(0, 1000)),
                 static_cast<std::uint16_t>(uni(0, 1000)),
                 static_cast<std::uint16_t>(uni(0, 1000)),
                 static_cast<std::uint16_t>(uni(0, 1000))};
    int16_t obs[16];
    observation_from_sensors(&s, obs);
    const std::vector<int> ref = float_path(s);
    for (int i = 0; i < 16; ++i) {
      const int d = std::abs(obs[i] - ref[i]);
      worst = std::max(worst, d);
      exact += d == 0;
      ++total;
    }
  }
  CHECK(worst <= 1);
  CHECK(exact >= total * 999 / 1000);  // a float rounding near a half is the only difference
}

TEST_CASE("integer Eq. 7 equals the simulator's within a centimetre", "[firmware][app]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> speed(0.0, 45.0), accel(-9.0, 4.0);
  const safety_config cfg{};
  double worst = 0;
  for (int n = 0; n < 5000; ++n) {
    const double v_ant = speed(rng), v_post = speed(rng), a_ant = accel(rng), a_post = accel(rng);
    // Quantised as the ECU sees them: cm/s and cm/s^2.
    const auto vi_ant = static_cast<int32_t>(std::lround(v_ant * 100)),
               vi_post = static_cast<int32_t>(std::lround(v_post * 100));
    const auto ai_ant = static_cast<int32_t>(std::lround(a_ant * 100)),
               ai_post = static_cast<int32_t>(std::lround(a_post * 100));
    sim::paper_safe_distance_inputs in;
    in.anterior_speed_mps = vi_ant / 100.0;
    in.posterior_speed_mps = vi_post / 100.0;
    in.anterior_accel_mps2 = ai_ant / 100.0;
    in.posterior_accel_mps2 = ai_post / 100.0;
    in.response_delay_s = cfg.response_delay_ms / 1000.0;
    in.min_decel_difference_mps2 = cfg.min_decel_difference_cms2 / 100.0;
    in.closing_only = true;
    const double ref_cm = std::max(0.0, sim::paper_safe_distance_raw_m(in)) * 100.0;
    const int32_t got = safety_required_gap_cm(&cfg, vi_ant, ai_ant, vi_post, ai_post);
    worst = std::max(worst, std::abs(got - ref_cm));
  }
  CHECK(worst <= 2.0);  // truncations of |a| R (cm/s), the quotient and the delay term
}

TEST_CASE("ecu action levels are the simulator's defaults", "[firmware][app]") {
  const ecu_action_levels fw_levels{};
  const sim::action_levels sim_levels{};
  CHECK(fw_levels.steer_milli == std::lround(sim_levels.steer * 1000));
  CHECK(fw_levels.brake_milli == std::lround(sim_levels.brake * 1000));
  CHECK(fw_levels.hold_milli == std::lround(sim_levels.hold_throttle * 1000));
  CHECK(fw_levels.accel_milli == std::lround(sim_levels.accel_throttle * 1000));
  for (int a = 0; a < 9; ++a) {
    const sim::vehicle_controls c = sim::action_to_controls(a, sim_levels);
    int16_t s = 0, t = 0, b = 0;
    ecu_action_controls(&fw_levels, static_cast<std::uint8_t>(a), &s, &t, &b);
    CHECK(s == std::lround(c.steer * 1000));
    CHECK(t == std::lround(c.throttle * 1000));
    CHECK(b == std::lround(c.brake * 1000));
  }
}

TEST_CASE("telemetry records round trip through COBS and the CRC", "[firmware][app]") {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK(crc16_ccitt_false(check, sizeof check) == 0x29B1);
  telemetry_record r{};
  r.ecu_state = 2;
  r.action = 5;
  r.source = 0;
  r.step = 0x01020304;
  r.uptime_ms = 0;  // zeros in the payload exercise COBS
  r.position_mm = -123456;
  r.heading_mrad = 3141;
  r.wheel_angle_cdeg = 35999;
  r.steer_milli = -120;
  r.revolutions = 7;
  r.overrides = 0;
  std::uint8_t buf[telemetry_frame_max];
  const std::size_t n = telemetry_encode(&r, buf, sizeof buf);
  REQUIRE(n > 0);
  CHECK(buf[n - 1] == 0x00);
  for (std::size_t i = 0; i + 1 < n; ++i) CHECK(buf[i] != 0x00);
  telemetry_decoder d;
  telemetry_decoder_init(&d);
  telemetry_record out{};
  // Garbage first: the decoder rejects it at its delimiter and then takes the real record.
  const std::uint8_t junk[] = {0x41, 0x42, 0x00};
  for (std::uint8_t b : junk) (void)telemetry_decoder_feed(&d, b, &out);
  CHECK(d.bad_format == 1);
  int records = 0;
  for (std::size_t i = 0; i < n; ++i)
    records += telemetry_decoder_feed(&d, buf[i], &out) == telemetry_record_ok;
  REQUIRE(records == 1);
  CHECK(out.step == r.step);
  CHECK(out.position_mm == r.position_mm);
  CHECK(out.heading_mrad == r.heading_mrad);
  CHECK(out.wheel_angle_cdeg == r.wheel_angle_cdeg);
  CHECK(out.steer_milli == r.steer_milli);
  CHECK(out.revolutions == 7);
  // One corrupted byte: the CRC (or the COBS structure) rejects the record.
  for (std::size_t at = 0; at + 1 < n; ++at) {
    std::uint8_t bad[telemetry_frame_max];
    std::copy(buf, buf + n, bad);
    bad[at] = static_cast<std::uint8_t>(bad[at] == 0x55 ? 0x56 : 0x55);
    telemetry_decoder_init(&d);
    int ok = 0;
    for (std::size_t i = 0; i < n; ++i) ok += telemetry_decoder_feed(&d, bad[i], &out) == telemetry_record_ok;
    CHECK(ok == 0);
  }
}
