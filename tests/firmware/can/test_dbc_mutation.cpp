// Compiled against the codec generated from a mutated copy of the DBC (mutant_dbc.cmake: SENSOR_GAP
// gains ahead_length at bits 28..35 and rel_speed moves to bits 50..63), with the same generator and
// the same firmware sources as the real build and no hand edit: the new signal exists in the tables and
// the structs, both paths round-trip it, and the moved signal sits at its new bits.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/fw/can_rx.h"

using namespace cpsdrive::fw;

TEST_CASE("the mutated DBC's tables have the added and the moved signal", "[mutation]") {
  const message_desc& gap = message_table[msg_index_sensor_gap];
  CHECK(gap.signal_count == 5);  // crc, alive_counter, gap, ahead_length, rel_speed
  const signal_desc& added = signal_table[sig_sensor_gap_ahead_length];
  CHECK(std::string(added.name) == "ahead_length");
  CHECK(added.start_bit == 28);
  CHECK(added.length == 8);
  CHECK(added.raw_max == 250);
  CHECK(std::string(added.unit) == "m");
  const signal_desc& moved = signal_table[sig_sensor_gap_rel_speed];
  CHECK(moved.start_bit == 50);
  CHECK(moved.length == 14);
  CHECK(signal_count == 49);  // one more than the real set
}

TEST_CASE("the physical path round-trips the added and the moved signal", "[mutation]") {
  sensor_gap g{};
  g.alive_counter = 4;
  g.no_vehicle = false;
  g.gap_m = 37.5f;
  g.ahead_length_m = 4.7f;  // a field the generator made from the new DBC line
  g.rel_speed_mps = -12.34f;
  can_frame f{};
  REQUIRE(encode_sensor_gap(g, &f) == codec_status::ok);
  // rel_speed raw -1234 = 14-bit 0x3B2E at bits 50..63: byte 6 bits 2..7 and byte 7.
  CHECK(unpack_raw(signal_table[sig_sensor_gap_rel_speed], f.data) == -1234);
  CHECK(((f.data[6] >> 2) | (f.data[7] << 6)) == 0x3B2E);
  CHECK(unpack_raw(signal_table[sig_sensor_gap_ahead_length], f.data) == 47);
  CHECK((f.data[3] >> 4) == 0xF);    // raw 47 = 0x2F: low nibble at bits 28..31
  CHECK((f.data[4] & 0x0F) == 0x2);  // high nibble at bits 32..35
  message_rx rx{};
  message_rx_init(&rx, 1);
  sensor_gap back{};
  const rx_result r = receive(&rx, f, &back);
  REQUIRE(r.verdict == rx_verdict::accepted);
  CHECK(back.ahead_length_m == Approx(4.7f).margin(0.05));
  CHECK(back.rel_speed_mps == Approx(-12.34f).margin(0.005));
  CHECK(back.gap_m == Approx(37.5f));
  g.ahead_length_m = 25.1f;  // beyond the new signal's max
  CHECK(encode_sensor_gap(g, &f) == codec_status::out_of_range);
}

TEST_CASE("the raw path round-trips the added and the moved signal", "[mutation]") {
  sensor_gap_raw g{};
  g.alive_counter = 9;
  g.gap = 750;
  g.ahead_length = 250;
  g.rel_speed = 5000;
  can_frame f{};
  REQUIRE(encode_sensor_gap_raw(g, &f) == codec_status::ok);
  sensor_gap_raw back{};
  REQUIRE(decode_sensor_gap_raw(f, &back) == codec_status::ok);
  CHECK(back.ahead_length == 250);
  CHECK(back.rel_speed == 5000);
  CHECK(back.gap == 750);
  g.ahead_length = 251;
  CHECK(encode_sensor_gap_raw(g, &f) == codec_status::out_of_range);
}
