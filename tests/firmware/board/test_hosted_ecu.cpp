// The ECU firmware running natively on the assembled board: boot with the committed network, control
// steps over the CAN controller model answered with the accelerator's action, telemetry on each wheel
// revolution over the UART, the watchdog firing and resetting the board when the main loop stops, the
// reset switch, a corrupt network, a bus-off.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <vector>

#include "cpsdrive/board/ecu_board.hpp"
#include "cpsdrive/board/hosted_ecu.hpp"
#include "cpsdrive/fw/app/observation.h"
#include "cpsdrive/fw/app/telemetry.h"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/hls/ddqn_execute.hpp"
#include "cpsdrive/hls/ddqn_top.hpp"
#include "ecu_test_rig.hpp"

using namespace cpsdrive::board;
namespace fw = cpsdrive::fw;
namespace hls = cpsdrive::hls;

using namespace cpsdrive::board::test;

namespace {

struct rig {
  ecu_board board;
  hosted_ecu ecu{board};
  wire bus;
  explicit rig(std::vector<std::uint8_t> image = weights()) : board(ecu_board_options{std::move(image)}) {
    board.can().attach_wire(&bus);
  }
  void step(std::uint32_t k, const fw::test::scene& s = {}) { send_step(board, ecu, k, s); }
};

}  // namespace

TEST_CASE("hosted ecu boots and answers control steps with the accelerator's action", "[firmware][board]") {
  rig r;
  r.ecu.run_until(50 * ms);
  CHECK(r.ecu.app().network_ok);
  CHECK(r.ecu.app().core.state == fw::ecu_state::wait_host);
  CHECK((r.board.gpio().leds() & 0x08) != 0);  // waiting for the host

  // The reference: the kernel with the same image on the observation the ECU computes in integers.
  using C = hls::top_config;
  static hls::ddqn_core<C> ref{};
  const std::vector<std::uint8_t> image = weights("default16.img");
  std::vector<std::int32_t> words(image.size() / 4);
  std::memcpy(words.data(), image.data(), image.size());
  REQUIRE(hls::load_weight_image<C>(ref, words.data(), hls::top_image_words) == hls::DDQN_ST_OK);

  std::vector<std::uint32_t> expected;
  for (std::uint32_t k = 3; k < 28; ++k) {
    fw::test::scene s;
    s.speed_mps = 30.0F + 0.3F * static_cast<float>(k);
    s.gap_m = 45.0F - static_cast<float>(k) * 0.2F;
    s.lateral = 0.01F * static_cast<float>(k % 7) - 0.03F;
    s.beams[4] = 100.0F + static_cast<float>(k);
    // What the ECU should compute: the frames decoded raw, the integer observation, the kernel.
    fw::sensor_step st{};
    const auto frames = fw::test::sensor_frames(s, k);
    REQUIRE(fw::decode_sensor_ego_raw(frames[0], &st.ego) == fw::codec_status::ok);
    REQUIRE(fw::decode_sensor_gap_raw(frames[1], &st.gap) == fw::codec_status::ok);
    REQUIRE(fw::decode_sensor_beams_a_raw(frames[2], &st.beams_a) == fw::codec_status::ok);
    REQUIRE(fw::decode_sensor_beams_b_raw(frames[3], &st.beams_b) == fw::codec_status::ok);
    std::int16_t obs[16];
    fw::observation_from_sensors(&st, obs);
    C::in_t x[16];
    for (int i = 0; i < 16; ++i) x[i] = hls::from_raw_bits<C::in_t>(obs[i]);
    C::q_t q[9];
    expected.push_back(hls::qnet_infer<C>(ref.online, x, q));
    r.step(k, s);
  }
  r.ecu.run_for(2 * ms);  // the last ACTUATION leaves the controller
  const auto acts = r.bus.actuations();
  REQUIRE(acts.size() == expected.size());
  for (std::size_t i = 0; i < acts.size(); ++i) {
    CHECK(acts[i].alive_counter == (i + 3) % 15);
    CHECK(acts[i].action == expected[i]);
  }
  CHECK(r.ecu.app().core.stats.steps == expected.size());
  CHECK(fw::ecu_state_driving(r.ecu.app().core.state));
  // The inference took the modelled latency: 140 accelerator cycles at 200 MHz = 70 board cycles, plus polls.
  CHECK(r.ecu.app().accel.stats.last_cycles >= 70);
  CHECK(r.ecu.app().accel.stats.last_cycles < 200);
  CHECK(r.ecu.cpu().bus_errors() == 0);
  // Heartbeat and status frames every 100 ms.
  int heartbeats = 0;
  for (const auto& f : r.bus.frames) heartbeats += f.id == fw::msg_id_ecu_heartbeat;
  CHECK(heartbeats == 5);
}

TEST_CASE("hosted ecu sends a telemetry record on each wheel revolution", "[firmware][board]") {
  rig r;
  r.ecu.run_until(10 * ms);
  r.board.qei().set_velocity(4 * 1024.0);   // 4 revolutions per second
  r.board.imu().set_sample(0.0, 0.0, 0.1);  // turning left at 0.1 rad/s
  r.board.bus().refresh();
  r.ecu.run_until(10 * ms + 2010 * ms);  // a little over 2 s: 8 revolutions
  const std::vector<std::uint8_t> bytes = r.board.uart().transmitted_bytes();
  fw::telemetry_decoder d;
  fw::telemetry_decoder_init(&d);
  std::vector<fw::telemetry_record> recs;
  fw::telemetry_record rec{};
  for (std::uint8_t b : bytes) {
    if (fw::telemetry_decoder_feed(&d, b, &rec) == fw::telemetry_record_ok) recs.push_back(rec);
  }
  CHECK(d.bad_crc == 0);
  CHECK(d.bad_format == 0);
  REQUIRE(recs.size() == 8);
  for (std::size_t i = 0; i < recs.size(); ++i) {
    CHECK(recs[i].revolutions == i + 1);
    // Position at the n-th index: n circumferences (1947.787 mm), to a few counts of the driver's timing.
    CHECK(std::abs(recs[i].position_mm - static_cast<std::int32_t>(static_cast<double>(i + 1) * 1947.787)) <
          5);
    CHECK(recs[i].wheel_angle_cdeg < 100);  // just after the index line
    CHECK(recs[i].version == fw::telemetry_version);
    // Speed from the velocity capture: 4 rev/s are 4096 ticks/s, 40.96 per 10 ms period, so a period
    // holds 40 or 41 ticks: 4000 or 4100 ticks/s, 7608 or 7798 mm/s (exactly 7791).
    CHECK(recs[i].speed_mmps >= 7608);
    CHECK(recs[i].speed_mmps <= 7798);
    // The LEDs the board shows: waiting for the host (bit 3), not driving, no fault.
    CHECK((recs[i].leds & 0x7F) == 0x08);
  }
  // The alive blink (bit 7, 1 Hz) is on in some records and off in others (one every 250 ms).
  int blink_on = 0;
  for (const auto& rr : recs) blink_on += (rr.leds & 0x80) != 0;
  CHECK(blink_on > 0);
  CHECK(blink_on < static_cast<int>(recs.size()));
  // Heading: 0.1 rad/s for about 2 s.
  CHECK(std::abs(recs.back().heading_mrad - 200) < 15);
  CHECK(recs.back().uptime_ms > recs.front().uptime_ms);
}

TEST_CASE("hosted ecu watchdog fires when the main loop stops and the next boot reports it",
          "[firmware][board]") {
  rig r;
  // The legacy watchdog's first stage comes every interval (2^22 cycles = 41.9 ms); kicked in time,
  // it never reaches the second. 500 ms of a live main loop: about 12 first stages, no reset.
  r.ecu.run_until(500 * ms);
  CHECK(r.board.wdt().first_stages() >= 10);
  CHECK(r.board.resets() == 0);
  CHECK(r.ecu.boots() == 1);
  const std::uint64_t seen = r.board.wdt().first_stages();
  const std::uint32_t isr_calls = r.ecu.app().stats.watchdog_first_stage;
  CHECK(isr_calls == seen);  // one handler call per first stage: the line is masked until the kick
  r.ecu.stall(true);
  r.ecu.run_until(500 * ms + 100 * ms);  // within two intervals of the stall: first stage, then reset
  CHECK(r.board.resets() == 1);
  r.ecu.stall(false);
  r.ecu.run_until(500 * ms + 200 * ms);
  CHECK(r.ecu.boots() == 2);
  CHECK(r.ecu.app().stats.boots == 1);  // the board reset cleared the application's RAM
  CHECK(r.ecu.app().core.last_fault == fw::fault_code::watchdog_reset);
  CHECK((r.board.gpio().leds() & 0x40) != 0);
  const auto faults = r.bus.faults();
  REQUIRE_FALSE(faults.empty());
  CHECK(faults.back().last_fault == static_cast<std::uint8_t>(fw::fault_code::watchdog_reset));
  CHECK(r.board.resets() == 1);  // kicked again after the reboot
}

TEST_CASE("hosted ecu reset switch restarts the application cleanly", "[firmware][board]") {
  rig r;
  for (std::uint32_t k = 1; k <= 10; ++k) r.step(k);
  CHECK(r.ecu.app().core.stats.steps == 10);
  CHECK(fw::ecu_state_driving(r.ecu.app().core.state));
  r.board.set_reset_switch(true);
  r.ecu.run_for(50 * ms);
  r.board.set_reset_switch(false);
  r.ecu.run_for(10 * ms);
  CHECK(r.ecu.app().stats.boots == 2);
  CHECK(r.board.resets() == 0);  // the application restarted, not the board
  CHECK(r.ecu.app().core.state == fw::ecu_state::wait_host);
  CHECK(r.ecu.app().core.stats.steps == 0);
  CHECK(r.ecu.app().network_ok);
  // It drives again.
  const std::size_t before = r.bus.actuations().size();
  for (std::uint32_t k = 14; k <= 16; ++k) r.step(k);
  r.ecu.run_for(2 * ms);
  CHECK(r.bus.actuations().size() == before + 3);
}

TEST_CASE("hosted ecu with a corrupt network stays in FAULT and answers fail-safe", "[firmware][board]") {
  std::vector<std::uint8_t> image = weights("default16.img");
  image[2000] ^= 0x04;
  rig r(image);
  r.ecu.run_until(10 * ms);
  CHECK_FALSE(r.ecu.app().network_ok);
  CHECK(r.ecu.app().accel.stats.last_status == hls::DDQN_ST_BAD_CHECKSUM);
  for (std::uint32_t k = 1; k <= 5; ++k) r.step(k);
  r.ecu.run_for(2 * ms);
  CHECK(r.ecu.app().core.state == fw::ecu_state::fault);
  const auto acts = r.bus.actuations();
  REQUIRE(acts.size() == 5);
  for (const auto& a : acts) CHECK(a.source == static_cast<std::uint8_t>(fw::actuation_source::fail_safe));
  CHECK((r.board.gpio().leds() & 0x04) != 0);
}

TEST_CASE("hosted ecu reports a CAN bus-off and recovers from it", "[firmware][board]") {
  rig r;
  for (std::uint32_t k = 1; k <= 5; ++k) r.step(k);
  // Bit errors on every transmission: +8 each (an error-passive node's missing acknowledge would not
  // count, as the CAN rules say), bus-off after 32.
  r.board.can().fail_transmissions(40, can_tx_fault::bit_error);
  for (std::uint32_t k = 6; k <= 30; ++k) r.step(k);
  CHECK(r.ecu.app().can.stats.bus_offs == 1);
  CHECK(r.ecu.app().core.last_fault == fw::fault_code::can_bus_off);
  CHECK(r.ecu.app().stats.bus_off_recoveries == 1);
  for (std::uint32_t k = 31; k <= 45; ++k) r.step(k);
  r.ecu.run_for(2 * ms);
  CHECK(r.ecu.app().can.state == fw::sja1000_error_active);
  CHECK(r.ecu.app().core.state == fw::ecu_state::running);  // the fail-safe state ended after the recovery
  CHECK(r.bus.actuations().back().alive_counter == 45 % 15);
}
