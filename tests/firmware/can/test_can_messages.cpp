// The generated message codec (physical path): table invariants, every signal at its boundaries through the
// generic layer, round trips of every message struct, NaN / out-of-range / wrong id / wrong DLC rejection,
// and hand-packed frames (so the bit layout itself is pinned, not only encode-decode symmetry).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "cpsdrive/fw/can_messages.h"

using namespace cpsdrive::fw;

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_value = std::numeric_limits<double>::infinity();

std::vector<double> mid_values(const message_desc& msg) {
  std::vector<double> v;
  for (std::size_t i = 0; i < msg.signal_count; ++i) {
    const signal_desc& s = signal_table[msg.first_signal + i];
    v.push_back(std::round((s.min + s.max) / 2.0 / s.factor) * s.factor);
  }
  return v;
}

can_frame sentinel_frame() {
  can_frame f{};
  f.id = 0x7AB;
  f.dlc = 3;
  for (std::uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(0xA5 ^ i);
  return f;
}

bool same_frame(const can_frame& a, const can_frame& b) {
  return a.id == b.id && a.dlc == b.dlc && std::memcmp(a.data, b.data, 8) == 0;
}

double quantised(const signal_desc& s, double value) {
  return static_cast<double>(std::llround((value - s.offset) / s.factor)) * s.factor + s.offset;
}

// Encodes `value` into signal `index` of `msg` (others mid-range) and expects `expected`; on success
// decodes and expects the quantised value back. Returns a description on failure (empty if fine).
std::string probe(const message_desc& msg, std::size_t index, double value, codec_status expected) {
  std::vector<double> v = mid_values(msg);
  v[index] = value;
  can_frame f = sentinel_frame();
  const can_frame before = f;
  const codec_status st = encode_message(msg.id, v.data(), v.size(), &f);
  const signal_desc& s = signal_table[msg.first_signal + index];
  const std::string where = std::string(msg.name) + "." + s.name + " = " + std::to_string(value) + ": ";
  if (st != expected) return where + "got " + codec_status_name(st) + ", want " + codec_status_name(expected);
  if (st != codec_status::ok) return same_frame(f, before) ? "" : where + "frame modified on error";
  std::vector<double> out(v.size());
  const codec_status dst = decode_message(f, out.data(), out.size());
  if (dst != codec_status::ok) return where + "decode " + codec_status_name(dst);
  if (std::fabs(out[index] - quantised(s, value)) > 1e-9 * (1.0 + std::fabs(value))) {
    return where + "decoded " + std::to_string(out[index]);
  }
  return "";
}

}  // namespace

TEST_CASE("message and signal tables are consistent", "[codec]") {
  REQUIRE(message_count == 10);
  std::size_t total = 0;
  for (const message_desc& m : message_table) {
    INFO(m.name);
    total += m.signal_count;
    CHECK(find_message(m.id) == &m);
    CHECK(m.id <= can_max_std_id);
    if (m.e2e) {
      CHECK(m.data_id == (0x4000 | m.id));
      CHECK(std::string(signal_table[m.first_signal].name) == "crc");
      CHECK(std::string(signal_table[m.first_signal + 1].name) == "alive_counter");
    }
    for (std::size_t i = 0; i < m.signal_count; ++i) {
      const signal_desc& s = signal_table[m.first_signal + i];
      INFO(s.name);
      CHECK(s.message_id == m.id);
      const std::int64_t lo = s.is_signed ? -(std::int64_t{1} << (s.length - 1)) : 0;
      const std::int64_t hi =
          s.is_signed ? (std::int64_t{1} << (s.length - 1)) - 1 : (std::int64_t{1} << s.length) - 1;
      CHECK(signal_raw_min(s) >= lo);
      CHECK(signal_raw_max(s) <= hi);
    }
  }
  CHECK(total == signal_count);
  CHECK(find_message(0x7FF) == nullptr);
}

TEST_CASE("safety frames have higher priority than telemetry", "[codec]") {
  // Lower identifier wins arbitration: ACTUATION first, then the sensors, telemetry last.
  for (const message_desc& m : message_table) {
    INFO(m.name);
    if (m.e2e) CHECK(m.id < msg_id_ecu_heartbeat);
    if (m.e2e && m.id != msg_id_actuation) CHECK(m.id > msg_id_actuation);
  }
  CHECK(msg_id_ecu_status > msg_id_host_heartbeat);
}

TEST_CASE("every signal at min max zero and one step inside", "[codec]") {
  for (const message_desc& m : message_table) {
    for (std::size_t i = (m.e2e ? 1 : 0); i < m.signal_count; ++i) {
      const signal_desc& s = signal_table[m.first_signal + i];
      CHECK(probe(m, i, s.min, codec_status::ok) == "");
      CHECK(probe(m, i, s.max, codec_status::ok) == "");
      CHECK(probe(m, i, s.min + s.factor, codec_status::ok) == "");
      CHECK(probe(m, i, s.max - s.factor, codec_status::ok) == "");
      if (s.min <= 0.0 && s.max >= 0.0) CHECK(probe(m, i, 0.0, codec_status::ok) == "");
    }
  }
}

TEST_CASE("every signal at half a resolution step around its limits", "[codec]") {
  for (const message_desc& m : message_table) {
    for (std::size_t i = (m.e2e ? 1 : 0); i < m.signal_count; ++i) {
      const signal_desc& s = signal_table[m.first_signal + i];
      // Rounds onto the limit: accepted, decodes to the limit.
      CHECK(probe(m, i, s.max + 0.49 * s.factor, codec_status::ok) == "");
      CHECK(probe(m, i, s.min - 0.49 * s.factor, codec_status::ok) == "");
      // Rounds beyond the limit: rejected, frame untouched.
      CHECK(probe(m, i, s.max + 0.51 * s.factor, codec_status::out_of_range) == "");
      CHECK(probe(m, i, s.min - 0.51 * s.factor, codec_status::out_of_range) == "");
      CHECK(probe(m, i, s.max + 1000.0 * s.factor, codec_status::out_of_range) == "");
      CHECK(probe(m, i, 1e300, codec_status::out_of_range) == "");
      CHECK(probe(m, i, inf_value, codec_status::out_of_range) == "");
      CHECK(probe(m, i, -inf_value, codec_status::out_of_range) == "");
      CHECK(probe(m, i, nan_value, codec_status::not_a_number) == "");
    }
  }
}

TEST_CASE("the float nearest to a limit still encodes", "[codec]") {
  // 0.1f > 0.1 and 3.142f > 3.142: the rounding rule must accept them.
  sensor_ego ego{};
  ego.speed_mps = 100.0f;
  ego.brake = 1.0f;
  ego.heading_error_rad = 3.142f;
  ego.lateral_offset = -2.0f;
  can_frame f{};
  REQUIRE(encode_sensor_ego(ego, &f) == codec_status::ok);
  sensor_ego back{};
  REQUIRE(decode_sensor_ego(f, &back) == codec_status::ok);
  CHECK(back.heading_error_rad == Approx(3.142f));
  ego.heading_error_rad = 3.14159265358979f;
  CHECK(encode_sensor_ego(ego, &f) == codec_status::ok);
}

TEST_CASE("generic layer rejects unknown ids value counts and null pointers", "[codec]") {
  double v[8] = {};
  can_frame f{};
  CHECK(encode_message(0x7FF, v, 1, &f) == codec_status::unknown_message);
  CHECK(encode_message(msg_id_ecu_heartbeat, v, 2, &f) == codec_status::wrong_value_count);
  CHECK(encode_message(msg_id_ecu_heartbeat, nullptr, 1, &f) == codec_status::null_pointer);
  CHECK(encode_message(msg_id_ecu_heartbeat, v, 1, nullptr) == codec_status::null_pointer);
  REQUIRE(encode_message(msg_id_ecu_heartbeat, v, 1, &f) == codec_status::ok);
  CHECK(decode_message(f, v, 3) == codec_status::wrong_value_count);
  CHECK(decode_message(f, nullptr, 1) == codec_status::null_pointer);
  f.id = 0x7FF;
  CHECK(decode_message(f, v, 1) == codec_status::wrong_id);
}

TEST_CASE("actuation round trip and hand-packed layout", "[codec]") {
  actuation a{};
  a.alive_counter = 7;
  a.action = actuation_action::right_accelerate;
  a.steer = -1.0f;
  a.throttle = 0.8f;
  a.brake = 0.0f;
  a.gear_request = gear_request_auto;
  a.source = actuation_source::safety_override;
  can_frame f{};
  REQUIRE(encode_actuation(a, &f) == codec_status::ok);
  CHECK(f.id == 0x100);
  CHECK(f.dlc == 8);
  // byte 1: action 8 in the high nibble, counter 7 in the low nibble.
  CHECK(f.data[1] == 0x87);
  // steer -1 -> raw -1000 -> 12-bit two's complement 0xC18 at bits 16..27;
  // throttle 0.8 -> raw 800 = 0x320 at bits 28..37: byte 3 = 0x0C | (0x320 & 0xF) << 4, byte 4 = 0x32.
  CHECK(f.data[2] == 0x18);
  CHECK(f.data[3] == 0x0C);
  CHECK(f.data[4] == 0x32);
  // brake 0 at 38..47; gear 7 at 48..50, source 1 at 51..52: byte 6 = 0x07 | 1 << 3.
  CHECK(f.data[5] == 0x00);
  CHECK(f.data[6] == 0x0F);
  CHECK(f.data[7] == 0x00);
  CHECK(f.data[0] == e2e_frame_crc(f, 0x4100));
  actuation b{};
  REQUIRE(decode_actuation(f, &b) == codec_status::ok);
  CHECK(b.alive_counter == 7);
  CHECK(b.action == actuation_action::right_accelerate);
  CHECK(b.steer == Approx(-1.0f));
  CHECK(b.throttle == Approx(0.8f).margin(0.0005));
  CHECK(b.brake == 0.0f);
  CHECK(b.gear_request == actuation_gear_request::automatic);
  CHECK(b.source == actuation_source::safety_override);
}

TEST_CASE("actuation rejects action 9 source 3 counter 15 and NaN steer", "[codec]") {
  actuation a{};
  can_frame f = sentinel_frame();
  const can_frame before = f;
  a.action = static_cast<actuation_action>(9);
  CHECK(encode_actuation(a, &f) == codec_status::out_of_range);
  a.action = actuation_action::straight_hold;
  a.source = static_cast<actuation_source>(3);
  CHECK(encode_actuation(a, &f) == codec_status::out_of_range);
  a.source = actuation_source::policy;
  a.alive_counter = 15;
  CHECK(encode_actuation(a, &f) == codec_status::out_of_range);
  a.alive_counter = 0;
  a.steer = std::numeric_limits<float>::quiet_NaN();
  CHECK(encode_actuation(a, &f) == codec_status::not_a_number);
  a.steer = 1.001f;
  CHECK(encode_actuation(a, &f) == codec_status::out_of_range);
  CHECK(same_frame(f, before));
}

TEST_CASE("decode rejects raw values outside the range", "[codec]") {
  actuation a{};
  can_frame f{};
  REQUIRE(encode_actuation(a, &f) == codec_status::ok);
  can_frame g = f;
  g.data[1] = static_cast<std::uint8_t>(0x90 | (g.data[1] & 0x0F));  // action raw 9
  actuation out{};
  out.action = static_cast<actuation_action>(42);
  CHECK(decode_actuation(g, &out) == codec_status::raw_out_of_range);
  CHECK(out.action == static_cast<actuation_action>(42));  // untouched
  sensor_beams_a beams{};
  REQUIRE(encode_sensor_beams_a(beams, &f) == codec_status::ok);
  f.data[1] = static_cast<std::uint8_t>(f.data[1] | 0xF0);  // beam_0 raw low bits
  f.data[2] = static_cast<std::uint8_t>(f.data[2] | 0x3F);  // beam_0 raw = 1023 > 1000
  sensor_beams_a beams_out{};
  CHECK(decode_sensor_beams_a(f, &beams_out) == codec_status::raw_out_of_range);
  // ACTUATION steer raw -2048 (bits 16..27 = 0x800) is outside -1000..1000.
  can_frame act{};
  REQUIRE(encode_actuation(a, &act) == codec_status::ok);
  act.data[2] = 0x00;
  act.data[3] = static_cast<std::uint8_t>((act.data[3] & 0xF0) | 0x08);
  CHECK(decode_actuation(act, &out) == codec_status::raw_out_of_range);
}

TEST_CASE("sensor ego round trip", "[codec]") {
  sensor_ego e{};
  e.alive_counter = 14;
  e.gear = sensor_ego_gear::gear_6;
  e.speed_mps = 33.337f;
  e.brake = 0.25f;
  e.lateral_offset = -0.4567f;
  e.heading_error_rad = 0.1234f;
  can_frame f{};
  REQUIRE(encode_sensor_ego(e, &f) == codec_status::ok);
  sensor_ego b{};
  REQUIRE(decode_sensor_ego(f, &b) == codec_status::ok);
  CHECK(b.alive_counter == 14);
  CHECK(b.gear == sensor_ego_gear::gear_6);
  CHECK(b.speed_mps == Approx(33.337f).margin(0.005));
  CHECK(b.brake == Approx(0.25f).margin(0.0005));
  CHECK(b.lateral_offset == Approx(-0.4567f).margin(0.0005));
  CHECK(b.heading_error_rad == Approx(0.1234f).margin(0.001));
  e.gear = static_cast<sensor_ego_gear>(7);
  CHECK(encode_sensor_ego(e, &f) == codec_status::out_of_range);
  e.gear = sensor_ego_gear::gear_3;
  e.speed_mps = -0.01f;
  CHECK(encode_sensor_ego(e, &f) == codec_status::out_of_range);
  e.speed_mps = std::numeric_limits<float>::quiet_NaN();
  CHECK(encode_sensor_ego(e, &f) == codec_status::not_a_number);
}

TEST_CASE("sensor gap round trip and the no vehicle encoding", "[codec]") {
  sensor_gap g{};
  g.alive_counter = 3;
  g.no_vehicle = false;
  g.gap_m = 200.0f;
  g.rel_speed_mps = -50.0f;
  can_frame f{};
  REQUIRE(encode_sensor_gap(g, &f) == codec_status::ok);
  sensor_gap b{};
  REQUIRE(decode_sensor_gap(f, &b) == codec_status::ok);
  CHECK_FALSE(b.no_vehicle);
  CHECK(b.gap_m == Approx(200.0f));
  CHECK(b.rel_speed_mps == Approx(-50.0f));
  g.no_vehicle = true;
  g.gap_m = std::numeric_limits<float>::quiet_NaN();  // ignored when there is no vehicle
  g.rel_speed_mps = 0.0f;
  REQUIRE(encode_sensor_gap(g, &f) == codec_status::ok);
  CHECK(f.data[2] == 0xFF);  // gap raw 4095 at bits 16..27
  CHECK((f.data[3] & 0x0F) == 0x0F);
  REQUIRE(decode_sensor_gap(f, &b) == codec_status::ok);
  CHECK(b.no_vehicle);
  CHECK(b.gap_m == gap_none_decoded_m);
  // A present vehicle must not smuggle in the none value (204.75 m).
  g.no_vehicle = false;
  g.gap_m = 204.75f;
  CHECK(encode_sensor_gap(g, &f) == codec_status::out_of_range);
  g.gap_m = 200.03f;
  CHECK(encode_sensor_gap(g, &f) == codec_status::out_of_range);
  g.gap_m = std::numeric_limits<float>::quiet_NaN();
  CHECK(encode_sensor_gap(g, &f) == codec_status::not_a_number);
  g.gap_m = -std::numeric_limits<float>::infinity();
  CHECK(encode_sensor_gap(g, &f) == codec_status::out_of_range);
}

TEST_CASE("sensor beams round trip at 0 resolution and 200 m", "[codec]") {
  sensor_beams_a a{};
  a.alive_counter = 5;
  float* const beams_a[4] = {&a.beam_0_m, &a.beam_1_m, &a.beam_2_m, &a.beam_3_m};
  const float va[4] = {0.0f, 0.2f, 199.8f, 200.0f};
  for (int i = 0; i < 4; ++i) *beams_a[i] = va[i];
  sensor_beams_b b{};
  b.alive_counter = 5;
  float* const beams_b[5] = {&b.beam_4_m, &b.beam_5_m, &b.beam_6_m, &b.beam_7_m, &b.beam_8_m};
  const float vb[5] = {200.0f, 0.1f, 0.29f, 100.1f, 12.345f};
  for (int i = 0; i < 5; ++i) *beams_b[i] = vb[i];
  can_frame fa{};
  can_frame fb{};
  REQUIRE(encode_sensor_beams_a(a, &fa) == codec_status::ok);
  REQUIRE(encode_sensor_beams_b(b, &fb) == codec_status::ok);
  sensor_beams_a da{};
  sensor_beams_b db{};
  REQUIRE(decode_sensor_beams_a(fa, &da) == codec_status::ok);
  REQUIRE(decode_sensor_beams_b(fb, &db) == codec_status::ok);
  const float got_a[4] = {da.beam_0_m, da.beam_1_m, da.beam_2_m, da.beam_3_m};
  const float got_b[5] = {db.beam_4_m, db.beam_5_m, db.beam_6_m, db.beam_7_m, db.beam_8_m};
  for (int i = 0; i < 4; ++i) CHECK(got_a[i] == Approx(va[i]).margin(0.1 + 1e-4));
  for (int i = 0; i < 5; ++i) CHECK(got_b[i] == Approx(vb[i]).margin(0.1 + 1e-4));
  CHECK(db.beam_5_m == Approx(0.2f));  // 0.1 rounds half away from zero to one step
  b.beam_8_m = 200.2f;
  CHECK(encode_sensor_beams_b(b, &fb) == codec_status::out_of_range);
  b.beam_8_m = std::numeric_limits<float>::quiet_NaN();
  CHECK(encode_sensor_beams_b(b, &fb) == codec_status::not_a_number);
}

TEST_CASE("sensor encoder imu round trip", "[codec]") {
  sensor_encoder_imu s{};
  s.alive_counter = 0;
  s.encoder_count = 65535;
  s.yaw_rate_radps = -4.0f;
  s.accel_long_mps2 = 25.0f;
  s.accel_lat_mps2 = -9.81f;
  can_frame f{};
  REQUIRE(encode_sensor_encoder_imu(s, &f) == codec_status::ok);
  CHECK(f.data[2] == 0xFF);
  CHECK(f.data[3] == 0xFF);
  sensor_encoder_imu b{};
  REQUIRE(decode_sensor_encoder_imu(f, &b) == codec_status::ok);
  CHECK(b.encoder_count == 65535);
  CHECK(b.yaw_rate_radps == Approx(-4.0f));
  CHECK(b.accel_long_mps2 == Approx(25.0f));
  CHECK(b.accel_lat_mps2 == Approx(-9.81f).margin(0.025));
  s.accel_lat_mps2 = 25.1f;
  CHECK(encode_sensor_encoder_imu(s, &f) == codec_status::out_of_range);
}

TEST_CASE("heartbeats status and fault codes round trip", "[codec]") {
  can_frame f{};
  ecu_heartbeat hb{0xFFFFFFFFu};
  REQUIRE(encode_ecu_heartbeat(hb, &f) == codec_status::ok);
  CHECK(f.dlc == 4);
  ecu_heartbeat hb2{};
  REQUIRE(decode_ecu_heartbeat(f, &hb2) == codec_status::ok);
  CHECK(hb2.uptime_ms == 0xFFFFFFFFu);
  host_heartbeat hh{0x12345678u};
  REQUIRE(encode_host_heartbeat(hh, &f) == codec_status::ok);
  CHECK(f.id == 0x201);
  CHECK(f.data[0] == 0x78);  // Intel: least significant byte first
  CHECK(f.data[3] == 0x12);
  host_heartbeat hh2{};
  REQUIRE(decode_host_heartbeat(f, &hh2) == codec_status::ok);
  CHECK(hh2.uptime_ms == 0x12345678u);

  ecu_status st{ecu_state::fault, to_status_signal(e2e_status::wrong_crc), 65535, 1234, 7};
  REQUIRE(encode_ecu_status(st, &f) == codec_status::ok);
  CHECK(f.data[0] == 0x65);  // e2e status 6 in the high nibble, state 5 in the low nibble
  ecu_status st2{};
  REQUIRE(decode_ecu_status(f, &st2) == codec_status::ok);
  CHECK(st2.ecu_state == ecu_state::fault);
  CHECK(st2.sensor_e2e_status == to_status_signal(e2e_status::wrong_crc));
  CHECK(st2.deadline_misses == 65535);
  CHECK(st2.inference_time_us == 1234);
  CHECK(st2.override_count == 7);
  st.ecu_state = static_cast<ecu_state>(6);
  CHECK(encode_ecu_status(st, &f) == codec_status::out_of_range);

  fault_codes fc{fault_bit(fault_code::deadline_miss) | fault_bit(fault_code::can_bus_off),
                 fault_code::can_bus_off, 2};
  REQUIRE(encode_fault_codes(fc, &f) == codec_status::ok);
  fault_codes fc2{};
  REQUIRE(decode_fault_codes(f, &fc2) == codec_status::ok);
  CHECK(fc2.active_faults == ((1u << 5) | (1u << 10)));
  CHECK(fc2.last_fault == fault_code::can_bus_off);
  CHECK(fc2.fault_count == 2);
  fc.last_fault = static_cast<fault_code>(13);
  CHECK(encode_fault_codes(fc, &f) == codec_status::out_of_range);
}

TEST_CASE("every decode rejects a wrong id and a wrong dlc", "[codec]") {
  // One valid frame per message, then the id or the length changed.
  can_frame frames[10]{};
  REQUIRE(encode_actuation(actuation{}, &frames[0]) == codec_status::ok);
  REQUIRE(encode_fault_codes(fault_codes{}, &frames[1]) == codec_status::ok);
  REQUIRE(encode_sensor_ego(sensor_ego{}, &frames[2]) == codec_status::ok);
  REQUIRE(encode_sensor_gap(sensor_gap{}, &frames[3]) == codec_status::ok);
  REQUIRE(encode_sensor_beams_a(sensor_beams_a{}, &frames[4]) == codec_status::ok);
  REQUIRE(encode_sensor_beams_b(sensor_beams_b{}, &frames[5]) == codec_status::ok);
  REQUIRE(encode_sensor_encoder_imu(sensor_encoder_imu{}, &frames[6]) == codec_status::ok);
  REQUIRE(encode_ecu_heartbeat(ecu_heartbeat{}, &frames[7]) == codec_status::ok);
  REQUIRE(encode_host_heartbeat(host_heartbeat{}, &frames[8]) == codec_status::ok);
  REQUIRE(encode_ecu_status(ecu_status{}, &frames[9]) == codec_status::ok);
  auto decode_any = [](std::size_t which, const can_frame& f) {
    switch (which) {
      case 0: {
        actuation m{};
        return decode_actuation(f, &m);
      }
      case 1: {
        fault_codes m{};
        return decode_fault_codes(f, &m);
      }
      case 2: {
        sensor_ego m{};
        return decode_sensor_ego(f, &m);
      }
      case 3: {
        sensor_gap m{};
        return decode_sensor_gap(f, &m);
      }
      case 4: {
        sensor_beams_a m{};
        return decode_sensor_beams_a(f, &m);
      }
      case 5: {
        sensor_beams_b m{};
        return decode_sensor_beams_b(f, &m);
      }
      case 6: {
        sensor_encoder_imu m{};
        return decode_sensor_encoder_imu(f, &m);
      }
      case 7: {
        ecu_heartbeat m{};
        return decode_ecu_heartbeat(f, &m);
      }
      case 8: {
        host_heartbeat m{};
        return decode_host_heartbeat(f, &m);
      }
      default: {
        ecu_status m{};
        return decode_ecu_status(f, &m);
      }
    }
  };
  for (std::size_t i = 0; i < 10; ++i) {
    INFO("message " << i << " id " << frames[i].id);
    CHECK(frames[i].id == message_table[i].id);
    CHECK(decode_any(i, frames[i]) == codec_status::ok);
    can_frame wrong_id = frames[i];
    wrong_id.id = frames[(i + 1) % 10].id;  // a real id of another message
    CHECK(decode_any(i, wrong_id) == codec_status::wrong_id);
    for (std::uint8_t dlc = 0; dlc <= 8; ++dlc) {
      if (dlc == frames[i].dlc) continue;
      can_frame wrong_dlc = frames[i];
      wrong_dlc.dlc = dlc;
      CHECK(decode_any(i, wrong_dlc) == codec_status::wrong_dlc);
    }
  }
  actuation m{};
  CHECK(decode_actuation(frames[0], nullptr) == codec_status::null_pointer);
  CHECK(encode_actuation(m, nullptr) == codec_status::null_pointer);
}

TEST_CASE("encoded sensor frames of one step pass their E2E receivers", "[codec]") {
  e2e_receiver rx{};
  const message_desc* ego = find_message(msg_id_sensor_ego);
  REQUIRE(ego != nullptr);
  e2e_receiver_init(&rx, ego->data_id, 2);
  sensor_ego e{};
  can_frame f{};
  for (std::uint8_t k = 0; k < 20; ++k) {
    e.alive_counter = static_cast<std::uint8_t>(k % 15);
    e.speed_mps = static_cast<float>(k);
    REQUIRE(encode_sensor_ego(e, &f) == codec_status::ok);
    CHECK(e2e_receiver_check(&rx, f) == (k == 0 ? e2e_status::initial : e2e_status::ok));
  }
  // The gap receiver (another DataID) refuses an ego frame even with a matching id forged.
  e2e_receiver gap_rx{};
  e2e_receiver_init(&gap_rx, find_message(msg_id_sensor_gap)->data_id, 2);
  f.id = msg_id_sensor_gap;
  CHECK(e2e_receiver_check(&gap_rx, f) == e2e_status::wrong_crc);
}

TEST_CASE("motorola packing matches hand-worked bytes", "[codec]") {
  // No message uses Motorola yet; the packer supports it so a future big-endian signal is one table row.
  const signal_desc s16{"m16", 0, 7, 16, byte_order::motorola, false, 1, 0, 0, 65535, "", -1};
  std::uint8_t data[8] = {};
  pack_raw(s16, 0x1234, data);
  CHECK(data[0] == 0x12);
  CHECK(data[1] == 0x34);
  CHECK(unpack_raw(s16, data) == 0x1234);
  const signal_desc s8{"m8", 0, 3, 8, byte_order::motorola, true, 1, 0, -128, 127, "", -1};
  std::uint8_t d2[8] = {};
  pack_raw(s8, 0xAB, d2);  // MSB nibble in byte 0 bits 3..0, LSB nibble in byte 1 bits 7..4
  CHECK(d2[0] == 0x0A);
  CHECK(d2[1] == 0xB0);
  CHECK(unpack_raw(s8, d2) == static_cast<std::int8_t>(0xAB));  // signed: -85
}

TEST_CASE("codec statuses have names", "[codec]") {
  CHECK(std::string(codec_status_name(codec_status::ok)) == "OK");
  CHECK(std::string(codec_status_name(codec_status::out_of_range)) == "OUT_OF_RANGE");
  CHECK(std::string(codec_status_name(codec_status::not_a_number)) == "NOT_A_NUMBER");
  CHECK(std::string(codec_status_name(codec_status::wrong_dlc)) == "WRONG_DLC");
  CHECK(std::string(codec_status_name(static_cast<codec_status>(200))) == "UNKNOWN_CODEC_STATUS");
  CHECK(std::string(node_name(node::host)) == "HOST");
  CHECK(std::string(node_name(node::ecu)) == "ECU");
}
