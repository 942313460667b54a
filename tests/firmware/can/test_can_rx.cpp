// Tests of the message set's checked receive (firmware/include/cpsdrive/fw/can_rx.h): the verdict for
// every kind of frame a receiver meets, through the generic message_rx_check and the per-message
// receive<M>() on raw and physical structs.
#include <catch2/catch.hpp>

#include <string>

#include "cpsdrive/fw/can_rx.h"

using namespace cpsdrive::fw;

namespace {

can_frame ego_frame(uint8_t counter, float speed) {
  sensor_ego m{};
  m.alive_counter = counter;
  m.gear = sensor_ego_gear::gear_4;
  m.speed_mps = speed;
  m.brake = 0.0f;
  m.lateral_offset = -0.5f;
  m.heading_error_rad = 0.01f;
  can_frame f{};
  REQUIRE(encode_sensor_ego(m, &f) == codec_status::ok);
  return f;
}

}  // namespace

TEST_CASE("message_rx accepts a valid sequence and hands out the decoded values", "[can][rx]") {
  message_rx rx{};
  message_rx_init(&rx, 2);
  double values[max_signals_per_message] = {};
  rx_result r = message_rx_check(&rx, ego_frame(0, 30.0f), values, max_signals_per_message);
  CHECK(r.verdict == rx_verdict::accepted);
  CHECK(r.e2e == e2e_status::initial);
  REQUIRE(r.message != nullptr);
  CHECK(std::string(r.message->name) == "SENSOR_EGO");
  CHECK(values[2] == 4.0);                         // gear
  CHECK(values[3] == Approx(30.0).margin(0.005));  // speed
  r = message_rx_check(&rx, ego_frame(1, 31.0f), values, max_signals_per_message);
  CHECK(r.verdict == rx_verdict::accepted);
  CHECK(r.e2e == e2e_status::ok);
  r = message_rx_check(&rx, ego_frame(3, 31.0f), values, max_signals_per_message);  // one lost
  CHECK(r.verdict == rx_verdict::accepted);
  CHECK(r.e2e == e2e_status::ok_some_lost);
}

TEST_CASE("message_rx rejects repeats, jumps, bad CRCs, wrong lengths and unknown ids", "[can][rx]") {
  message_rx rx{};
  message_rx_init(&rx, 1);
  CHECK(message_rx_check(&rx, ego_frame(5, 20.0f), nullptr, 0).verdict == rx_verdict::accepted);
  // The same frame again: stale.
  rx_result r = message_rx_check(&rx, ego_frame(5, 20.0f), nullptr, 0);
  CHECK(r.verdict == rx_verdict::e2e_rejected);
  CHECK(r.e2e == e2e_status::repeated);
  // A jump beyond max delta 1.
  r = message_rx_check(&rx, ego_frame(8, 20.0f), nullptr, 0);
  CHECK(r.verdict == rx_verdict::e2e_rejected);
  CHECK(r.e2e == e2e_status::wrong_sequence);
  // A flipped bit: the CRC fails.
  can_frame bad = ego_frame(9, 20.0f);
  bad.data[4] ^= 0x10;
  r = message_rx_check(&rx, bad, nullptr, 0);
  CHECK(r.verdict == rx_verdict::e2e_rejected);
  CHECK(r.e2e == e2e_status::wrong_crc);
  // Seven bytes of SENSOR_EGO.
  can_frame short_frame = ego_frame(9, 20.0f);
  short_frame.dlc = 7;
  r = message_rx_check(&rx, short_frame, nullptr, 0);
  CHECK(r.verdict == rx_verdict::wrong_dlc);
  CHECK(r.codec == codec_status::wrong_dlc);
  // Not ours.
  can_frame stranger{};
  stranger.id = 0x7AB;
  stranger.dlc = 8;
  r = message_rx_check(&rx, stranger, nullptr, 0);
  CHECK(r.verdict == rx_verdict::unknown_id);
  CHECK(r.message == nullptr);
  // Unprotected messages are decoded without E2E.
  ecu_heartbeat hb{1234};
  can_frame hbf{};
  REQUIRE(encode_ecu_heartbeat(hb, &hbf) == codec_status::ok);
  double v[1] = {};
  CHECK(message_rx_check(&rx, hbf, v, 1).verdict == rx_verdict::accepted);
  CHECK(v[0] == 1234.0);
  CHECK(std::string(rx_verdict_name(rx_verdict::e2e_rejected)) == "e2e_rejected");
}

TEST_CASE("receive yields the typed message or the verdict, in the order id length E2E ranges", "[can][rx]") {
  message_rx rx{};
  message_rx_init(&rx, 1);
  sensor_ego ego{};
  rx_result r = receive(&rx, ego_frame(2, 25.0f), &ego);
  REQUIRE(r.verdict == rx_verdict::accepted);
  CHECK(r.e2e == e2e_status::initial);
  CHECK(ego.alive_counter == 2);
  CHECK(ego.gear == sensor_ego_gear::gear_4);
  CHECK(ego.speed_mps == Approx(25.0f).margin(0.005));
  CHECK(ego.lateral_offset == Approx(-0.5f).margin(0.0005));
  // The raw struct through the same call: integers as on the wire.
  sensor_ego_raw raw{};
  r = receive(&rx, ego_frame(3, 25.0f), &raw);
  REQUIRE(r.verdict == rx_verdict::accepted);
  CHECK(r.e2e == e2e_status::ok);
  CHECK(raw.speed == 2500);
  CHECK(raw.lateral_offset == -500);
  CHECK(raw.heading_error == 5);
  // Another message of the set: wrong_id, and the other message's E2E state is not touched.
  actuation act{};
  act.action = actuation_action::straight_hold;  // written only when accepted
  r = receive(&rx, ego_frame(4, 25.0f), &act);
  CHECK(r.verdict == rx_verdict::wrong_id);
  CHECK(act.action == actuation_action::straight_hold);
  r = receive(&rx, ego_frame(4, 25.0f), &ego);
  CHECK(r.verdict == rx_verdict::accepted);  // counter 4 follows 3: the wrong_id frame did not count
  CHECK(r.e2e == e2e_status::ok);
  // Not in the set at all.
  can_frame stranger{};
  stranger.id = 0x7AB;
  stranger.dlc = 8;
  CHECK(receive(&rx, stranger, &ego).verdict == rx_verdict::unknown_id);
  // Length before E2E: a short frame is wrong_dlc and leaves the counter where it was.
  can_frame short_frame = ego_frame(5, 25.0f);
  short_frame.dlc = 6;
  CHECK(receive(&rx, short_frame, &ego).verdict == rx_verdict::wrong_dlc);
  // E2E before ranges: a repeat is rejected by E2E even though its values are fine.
  r = receive(&rx, ego_frame(4, 25.0f), &ego);
  CHECK(r.verdict == rx_verdict::e2e_rejected);
  CHECK(r.e2e == e2e_status::repeated);
  // Ranges last: a correctly protected frame with gear raw 7 (max 6) is bad_value; ego untouched.
  can_frame bad = ego_frame(5, 26.0f);
  bad.data[1] = static_cast<uint8_t>((bad.data[1] & 0x0F) | 0x70);
  REQUIRE(e2e_protect(&bad, message_table[msg_index_sensor_ego].data_id, 5));
  ego.speed_mps = -1.0f;
  r = receive(&rx, bad, &ego);
  CHECK(r.verdict == rx_verdict::bad_value);
  CHECK(r.codec == codec_status::raw_out_of_range);
  CHECK(r.e2e == e2e_status::ok);
  CHECK(ego.speed_mps == -1.0f);
  CHECK(std::string(rx_verdict_name(rx_verdict::wrong_id)) == "wrong_id");
}

TEST_CASE("receive of an unprotected message checks id length and ranges only", "[can][rx]") {
  message_rx rx{};
  message_rx_init(&rx, 1);
  can_frame f{};
  REQUIRE(encode_ecu_status(ecu_status{ecu_state::running, to_status_signal(e2e_status::ok), 3, 412, 0},
                            &f) == codec_status::ok);
  ecu_status st{};
  for (int i = 0; i < 3; ++i) {  // the same frame again is fine: no alive counter
    const rx_result r = receive(&rx, f, &st);
    CHECK(r.verdict == rx_verdict::accepted);
  }
  CHECK(st.ecu_state == ecu_state::running);
  CHECK(st.inference_time_us == 412);
  f.data[0] = static_cast<uint8_t>((f.data[0] & 0xF0) | 0x06);  // ecu_state raw 6 > 5
  CHECK(receive(&rx, f, &st).verdict == rx_verdict::bad_value);
}
