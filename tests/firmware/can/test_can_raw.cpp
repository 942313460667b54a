// The generated raw path (encode_<msg>_raw / decode_<msg>_raw): integers as on the wire, no floating
// point, what the rv32 firmware packs and checks frames with. This test links only cpsdrive_fw_can (the
// integer-only library, compiled with -mgeneral-regs-only where available), so it also shows that the
// raw path needs nothing of the physical one.
#include <catch2/catch.hpp>

#include <cstdint>

#include "cpsdrive/fw/can_rx.h"

using namespace cpsdrive::fw;

TEST_CASE("raw actuation packs the same bytes as the hand-packed layout", "[codec][raw]") {
  actuation_raw a{};
  a.alive_counter = 7;
  a.action = 8;
  a.steer = -1000;
  a.throttle = 800;
  a.brake = 0;
  a.gear_request = 7;
  a.source = 1;
  can_frame f{};
  REQUIRE(encode_actuation_raw(a, &f) == codec_status::ok);
  CHECK(f.id == 0x100);
  CHECK(f.dlc == 8);
  CHECK(f.data[1] == 0x87);  // action 8 high nibble, counter 7 low nibble
  CHECK(f.data[2] == 0x18);  // steer -1000 = 0xC18 at bits 16..27
  CHECK(f.data[3] == 0x0C);
  CHECK(f.data[4] == 0x32);  // throttle 800 = 0x320 at bits 28..37
  CHECK(f.data[5] == 0x00);
  CHECK(f.data[6] == 0x0F);  // gear 7, source 1 << 3
  CHECK(f.data[7] == 0x00);
  CHECK(f.data[0] == e2e_frame_crc(f, 0x4100));
  actuation_raw b{};
  REQUIRE(decode_actuation_raw(f, &b) == codec_status::ok);
  CHECK(b.alive_counter == 7);
  CHECK(b.action == 8);
  CHECK(b.steer == -1000);
  CHECK(b.throttle == 800);
  CHECK(b.gear_request == 7);
  CHECK(b.source == 1);
}

TEST_CASE("raw encode rejects values outside the raw range and leaves the frame alone", "[codec][raw]") {
  can_frame f{};
  f.id = 0x7AB;
  const can_frame before = f;
  actuation_raw a{};
  a.action = 9;
  CHECK(encode_actuation_raw(a, &f) == codec_status::out_of_range);
  a.action = 8;
  a.alive_counter = 15;
  CHECK(encode_actuation_raw(a, &f) == codec_status::out_of_range);
  a.alive_counter = 0;
  a.steer = 1001;
  CHECK(encode_actuation_raw(a, &f) == codec_status::out_of_range);
  a.steer = -1001;
  CHECK(encode_actuation_raw(a, &f) == codec_status::out_of_range);
  CHECK(f.id == before.id);
  CHECK(encode_actuation_raw(a, nullptr) == codec_status::null_pointer);
}

TEST_CASE("raw gap accepts its sentinel and rejects the values between max and sentinel", "[codec][raw]") {
  sensor_gap_raw g{};
  g.alive_counter = 1;
  g.gap = 4095;  // NO_VEHICLE
  g.rel_speed = -5000;
  can_frame f{};
  REQUIRE(encode_sensor_gap_raw(g, &f) == codec_status::ok);
  sensor_gap_raw back{};
  REQUIRE(decode_sensor_gap_raw(f, &back) == codec_status::ok);
  CHECK(back.gap == 4095);
  CHECK(back.rel_speed == -5000);
  g.gap = 4001;
  CHECK(encode_sensor_gap_raw(g, &f) == codec_status::out_of_range);
  g.gap = 4000;
  CHECK(encode_sensor_gap_raw(g, &f) == codec_status::ok);
}

TEST_CASE("raw decode rejects wrong ids lengths and raw values out of range", "[codec][raw]") {
  sensor_beams_b_raw b{};
  b.alive_counter = 3;
  b.beam_8 = 1000;
  can_frame f{};
  REQUIRE(encode_sensor_beams_b_raw(b, &f) == codec_status::ok);
  sensor_beams_b_raw out{};
  can_frame wrong = f;
  wrong.id = msg_id_sensor_beams_a;
  CHECK(decode_sensor_beams_b_raw(wrong, &out) == codec_status::wrong_id);
  wrong = f;
  wrong.dlc = 7;
  CHECK(decode_sensor_beams_b_raw(wrong, &out) == codec_status::wrong_dlc);
  wrong = f;
  wrong.data[7] = static_cast<uint8_t>(wrong.data[7] | 0x3F);  // beam_8 raw 1023 > 1000 (bits 52..61)
  wrong.data[6] = static_cast<uint8_t>(wrong.data[6] | 0xF0);
  CHECK(decode_sensor_beams_b_raw(wrong, &out) == codec_status::raw_out_of_range);
  REQUIRE(decode_sensor_beams_b_raw(f, &out) == codec_status::ok);
  CHECK(out.beam_8 == 1000);
}

TEST_CASE("the checked receive works on the raw path alone", "[codec][raw]") {
  message_rx rx{};
  message_rx_init(&rx, 1);
  sensor_encoder_imu_raw s{};
  s.encoder_count = 51234;
  s.yaw_rate = -2000;
  can_frame f{};
  sensor_encoder_imu_raw got{};
  for (uint8_t k = 0; k < 16; ++k) {
    s.alive_counter = static_cast<uint8_t>(k % 15);
    REQUIRE(encode_sensor_encoder_imu_raw(s, &f) == codec_status::ok);
    const rx_result r = receive(&rx, f, &got);
    CHECK(r.verdict == rx_verdict::accepted);
    CHECK(r.e2e == (k == 0 ? e2e_status::initial : e2e_status::ok));
  }
  CHECK(got.encoder_count == 51234);
  CHECK(got.yaw_rate == -2000);
  CHECK(got.alive_counter == 0);
}
