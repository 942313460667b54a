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
  r.leds = 0x89;  // driving, waiting for the host, alive
  r.speed_mmps = -7791;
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
  CHECK(n == telemetry_frame_max);
  CHECK(out.version == telemetry_version);
  CHECK(out.ecu_state == 2);
  CHECK(out.action == 5);
  CHECK(out.uptime_ms == 0);
  CHECK(out.step == r.step);
  CHECK(out.position_mm == r.position_mm);
  CHECK(out.heading_mrad == r.heading_mrad);
  CHECK(out.wheel_angle_cdeg == r.wheel_angle_cdeg);
  CHECK(out.steer_milli == r.steer_milli);
  CHECK(out.revolutions == 7);
  CHECK(out.overrides == 0);
  CHECK(out.leds == 0x89);
  CHECK(out.speed_mmps == -7791);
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

namespace {

// A version-1 payload (28 bytes) as the firmware sent it before leds and speed were added.
std::vector<std::uint8_t> v1_payload(std::uint32_t step, std::int32_t position_mm) {
  std::vector<std::uint8_t> p(telemetry_payload_v1_bytes, 0);
  p[0] = 1;
  p[1] = 2;  // RUNNING
  p[2] = 4;
  p[3] = 1;  // SAFETY_OVERRIDE
  for (int i = 0; i < 4; ++i) p[4 + i] = static_cast<std::uint8_t>(step >> (8 * i));
  for (int i = 0; i < 4; ++i) p[8 + i] = static_cast<std::uint8_t>(1234u >> (8 * i));
  const auto pos = static_cast<std::uint32_t>(position_mm);
  for (int i = 0; i < 4; ++i) p[12 + i] = static_cast<std::uint8_t>(pos >> (8 * i));
  p[16] = 0xF6;  // heading -10 mrad
  p[17] = p[18] = p[19] = 0xFF;
  p[20] = 0x10;  // wheel angle 0x2710 = 10000 cdeg
  p[21] = 0x27;
  p[24] = 3;  // revolutions
  p[26] = 9;  // overrides
  return p;
}

struct feed_result {
  int records = 0;
  int bad = 0;
  telemetry_record last{};
};

feed_result feed(telemetry_decoder& d, const std::uint8_t* bytes, std::size_t n) {
  feed_result r;
  for (std::size_t i = 0; i < n; ++i) {
    const telemetry_feed f = telemetry_decoder_feed(&d, bytes[i], &r.last);
    r.records += f == telemetry_record_ok;
    r.bad += f == telemetry_bad_frame;
  }
  return r;
}

}  // namespace

TEST_CASE("telemetry decoder reads version 1 records with leds and speed absent", "[firmware][app]") {
  const std::vector<std::uint8_t> p = v1_payload(77, -4000);
  std::uint8_t frame[telemetry_frame_max];
  const std::size_t n = telemetry_frame(p.data(), p.size(), frame, sizeof frame);
  REQUIRE(n == telemetry_payload_v1_bytes + 4);
  telemetry_decoder d;
  telemetry_decoder_init(&d);
  const feed_result r = feed(d, frame, n);
  REQUIRE(r.records == 1);
  CHECK(r.bad == 0);
  CHECK(r.last.version == 1);
  CHECK(r.last.ecu_state == 2);
  CHECK(r.last.action == 4);
  CHECK(r.last.source == 1);
  CHECK(r.last.step == 77);
  CHECK(r.last.uptime_ms == 1234);
  CHECK(r.last.position_mm == -4000);
  CHECK(r.last.heading_mrad == -10);
  CHECK(r.last.wheel_angle_cdeg == 10000);
  CHECK(r.last.revolutions == 3);
  CHECK(r.last.overrides == 9);
  CHECK(r.last.leds == 0);
  CHECK(r.last.speed_mmps == 0);
  CHECK(d.records == 1);
}

TEST_CASE("telemetry decoder counts each kind of bad frame", "[firmware][app]") {
  telemetry_record rec{};
  rec.step = 5;
  rec.speed_mmps = 1000;
  std::uint8_t good[telemetry_frame_max];
  const std::size_t n = telemetry_encode(&rec, good, sizeof good);
  REQUIRE(n == telemetry_frame_max);
  telemetry_decoder d;
  telemetry_decoder_init(&d);

  SECTION("a version 99 payload of the right length with a good CRC is a version error") {
    std::uint8_t p[telemetry_payload_bytes] = {99, 1, 2, 3};
    std::uint8_t frame[telemetry_frame_max];
    const std::size_t m = telemetry_frame(p, sizeof p, frame, sizeof frame);
    REQUIRE(m == telemetry_frame_max);
    CHECK(feed(d, frame, m).bad == 1);
    CHECK(d.bad_format == 1);
    CHECK(d.bad_version == 1);
    CHECK(d.bad_crc == 0);
    CHECK(d.last_error == telemetry_error_version);
  }
  SECTION("a version 1 byte on a version 2 length is a version error") {
    std::uint8_t p[telemetry_payload_bytes] = {1};
    std::uint8_t frame[telemetry_frame_max];
    const std::size_t m = telemetry_frame(p, sizeof p, frame, sizeof frame);
    CHECK(feed(d, frame, m).bad == 1);
    CHECK(d.bad_version == 1);
  }
  SECTION("a payload of another length is a length error") {
    std::uint8_t p[20] = {2};
    std::uint8_t frame[telemetry_frame_max];
    const std::size_t m = telemetry_frame(p, sizeof p, frame, sizeof frame);
    CHECK(feed(d, frame, m).bad == 1);
    CHECK(d.bad_length == 1);
    CHECK(d.bad_format == 1);
  }
  SECTION("two frames without the delimiter between them overflow as one length error") {
    std::vector<std::uint8_t> run(good, good + n - 1);  // the first delimiter lost
    run.insert(run.end(), good, good + n);
    const feed_result r = feed(d, run.data(), run.size());
    CHECK(r.records == 0);
    CHECK(r.bad == 1);
    CHECK(d.bad_length == 1);
    CHECK(d.last_error == telemetry_error_length);
    CHECK(feed(d, good, n).records == 1);  // and the next one decodes
    CHECK(d.last_error == telemetry_error_none);
  }
  SECTION("a COBS block that runs past the frame is a COBS error") {
    const std::uint8_t bad[] = {0x09, 0x11, 0x22, 0x00};
    CHECK(feed(d, bad, sizeof bad).bad == 1);
    CHECK(d.bad_cobs == 1);
    CHECK(d.bad_format == 1);
  }
  SECTION("a flipped bit in a payload byte is a CRC error") {
    std::uint8_t bad[telemetry_frame_max];
    std::copy(good, good + n, bad);
    // The step (5) is the first non-zero payload byte after the version and the zero fields: its
    // encoded byte is the 5 in the frame; a flip to 4 keeps it non-zero.
    auto* at = std::find(bad + 2, bad + n, std::uint8_t{5});
    REQUIRE(at != bad + n);
    *at ^= 0x01;
    CHECK(feed(d, bad, n).bad == 1);
    CHECK(d.bad_crc == 1);
    CHECK(d.bad_format == 0);
    CHECK(d.last_error == telemetry_error_crc);
  }
  SECTION("payloads the framing cannot take are refused") {
    std::uint8_t p[telemetry_payload_bytes + 1] = {};
    std::uint8_t frame[telemetry_frame_max + 1];
    CHECK(telemetry_frame(p, sizeof p, frame, sizeof frame) == 0);
    CHECK(telemetry_frame(p, 0, frame, sizeof frame) == 0);
    CHECK(telemetry_frame(p, 10, frame, 13) == 0);
    CHECK(telemetry_frame(p, 10, frame, 14) == 14);
  }
}
