// The ECU's control logic against scripted frame sequences: normal steps, a lost frame, a bad CRC, a
// stale counter, a sensor timeout into the fail-safe state and the recovery out of it, the safety
// monitor's override, accelerator failures, an invalid network, the host heartbeat, periodic frames.
// The accelerator port here returns a scripted action (the board test runs the real one).
#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "cpsdrive/fw/app/ecu_core.h"
#include "sensor_script.hpp"

using namespace cpsdrive::fw;
using test::scene;
using test::sensor_frames;

namespace {

struct harness {
  std::vector<can_frame> sent;
  std::uint32_t next_action = 5;  // straight, accelerate
  ecu_infer_result next_result = ecu_infer_ok;
  std::uint32_t infers = 0;
  std::uint32_t infer_ms = 0;
  ecu_core ecu{};
  std::uint32_t now = 0;

  static bool send(void* ctx, const can_frame* f) {
    static_cast<harness*>(ctx)->sent.push_back(*f);
    return true;
  }
  static std::uint32_t clock(void* ctx) { return static_cast<harness*>(ctx)->now; }
  static ecu_infer_result infer(void* ctx, const int16_t*, std::uint32_t* action, std::uint32_t* cycles) {
    auto* h = static_cast<harness*>(ctx);
    ++h->infers;
    h->now += h->infer_ms;  // a slow accelerator (or a slow step) lets time pass
    *action = h->next_action;
    *cycles = 140;
    return h->next_result;
  }
  explicit harness(ecu_config cfg = {}) {
    const ecu_ports ports{this, &harness::send, &harness::infer, &harness::clock};
    ecu_core_init(&ecu, &cfg, &ports, now);
    ecu_core_boot_done(&ecu, true, now);
    sent.clear();
  }
  // Advances time to t in 1 ms ticks.
  void tick_to(std::uint32_t t) {
    while (now < t) ecu_core_on_tick(&ecu, ++now);
  }
  // Step k: the frames at k * 20 ms (minus those dropped), ticks in between.
  void step(std::uint32_t k, const scene& s = {}, int drop = -1) {
    tick_to(k * 20);
    const std::vector<can_frame> frames = sensor_frames(s, k);
    REQUIRE(frames.size() == 5);
    for (int i = 0; i < 5; ++i) {
      if (i != drop) ecu_core_on_frame(&ecu, &frames[i], now);
    }
  }
  std::vector<actuation_raw> actuations() const {
    std::vector<actuation_raw> out;
    for (const can_frame& f : sent) {
      actuation_raw a{};
      if (f.id == msg_id_actuation && decode_actuation_raw(f, &a) == codec_status::ok) out.push_back(a);
    }
    return out;
  }
  std::vector<can_frame> frames_with(std::uint32_t id) const {
    std::vector<can_frame> out;
    for (const can_frame& f : sent) {
      if (f.id == id) out.push_back(f);
    }
    return out;
  }
};

}  // namespace

TEST_CASE("ecu answers every complete step with its counter and the policy's command", "[firmware][app]") {
  harness h;
  CHECK(h.ecu.state == ecu_state::wait_host);
  for (std::uint32_t k = 1; k <= 20; ++k) h.step(k);
  const auto acts = h.actuations();
  REQUIRE(acts.size() == 20);
  for (std::uint32_t k = 1; k <= 20; ++k) {
    const actuation_raw& a = acts[k - 1];
    CHECK(a.alive_counter == k % 15);
    CHECK(a.action == 5);
    CHECK(a.source == static_cast<std::uint8_t>(actuation_source::policy));
    CHECK(a.steer == 0);
    CHECK(a.throttle == 500);
    CHECK(a.brake == 0);
    CHECK(a.gear_request == 7);
  }
  CHECK(h.ecu.state == ecu_state::running);
  CHECK(h.ecu.active_faults == 0);
  CHECK(h.ecu.stats.steps == 20);
  CHECK(ecu_core_leds(&h.ecu) == 0x01);
}

TEST_CASE("ecu maps the nine actions to the simulator's levels", "[firmware][app]") {
  const ecu_action_levels lv{};
  int16_t s = 0, t = 0, b = 0;
  ecu_action_controls(&lv, 0, &s, &t, &b);
  CHECK((s == 120 && t == 0 && b == 200));
  ecu_action_controls(&lv, 4, &s, &t, &b);
  CHECK((s == 0 && t == 150 && b == 0));
  ecu_action_controls(&lv, 8, &s, &t, &b);
  CHECK((s == -120 && t == 500 && b == 0));
}

TEST_CASE("ecu skips a step with a lost frame and counts the mismatch", "[firmware][app]") {
  harness h;
  h.step(1);
  h.step(2);
  h.step(3, {}, 1);  // SENSOR_GAP of step 3 lost
  CHECK(h.actuations().size() == 2);
  h.step(4);
  const auto acts = h.actuations();
  REQUIRE(acts.size() == 3);
  CHECK(acts.back().alive_counter == 4);
  CHECK(h.ecu.stats.incomplete_steps == 1);
  CHECK(h.ecu.stats.e2e_some_lost == 1);  // SENSOR_GAP's counter jumped from 2 to 4
  CHECK(h.ecu.last_fault == fault_code::sensor_step_mismatch);
  // Step 4 was complete but not clean (the mismatch was raised while assembling it); step 5 clears it.
  CHECK(h.ecu.state == ecu_state::running);
  h.step(5);
  CHECK(h.ecu.active_faults == 0);
  CHECK(h.ecu.fault_count == 1);
}

TEST_CASE("ecu rejects a frame with a bad CRC", "[firmware][app]") {
  harness h;
  h.step(1);
  h.tick_to(40);
  std::vector<can_frame> frames = sensor_frames({}, 2);
  frames[2].data[4] ^= 0x01;  // a flipped bit in SENSOR_BEAMS_A
  for (const can_frame& f : frames) ecu_core_on_frame(&h.ecu, &f, h.now);
  CHECK(h.ecu.stats.e2e_crc == 1);
  CHECK(h.actuations().size() == 1);
  CHECK((h.ecu.active_faults & fault_bit(fault_code::sensor_e2e_crc)) != 0);
  h.step(3);
  CHECK(h.actuations().size() == 2);
  CHECK(h.ecu.stats.incomplete_steps == 1);
}

TEST_CASE("ecu rejects a stale repeated frame", "[firmware][app]") {
  harness h;
  h.step(1);
  h.step(2);
  const std::vector<can_frame> old = sensor_frames({}, 2);
  ecu_core_on_frame(&h.ecu, &old[0], h.now);  // SENSOR_EGO of step 2 again
  CHECK(h.ecu.stats.e2e_repeated == 1);
  CHECK(h.ecu.last_fault == fault_code::sensor_e2e_sequence);
  h.step(3);
  CHECK(h.actuations().size() == 3);
  CHECK(h.ecu.stats.incomplete_steps == 0);
}

TEST_CASE("ecu goes to the safe state on a sensor timeout and recovers", "[firmware][app]") {
  harness h;
  scene s;
  s.lateral = 0.4F;  // left of the road's centre: in the left lane, which the fail-safe holds
  for (std::uint32_t k = 1; k <= 5; ++k) h.step(k, s);
  h.tick_to(100 + 61);  // no frames for more than 60 ms
  CHECK(h.ecu.state == ecu_state::fail_safe);
  CHECK(h.ecu.last_fault == fault_code::sensor_timeout);
  CHECK((ecu_core_leds(&h.ecu) & 0x02) != 0);
  const std::size_t before = h.actuations().size();
  // The host comes back: the first recovery_steps - 1 steps are answered with the fail-safe command.
  // Its first command holds the offset it finds (0.4: no steering, not back to the road's centre);
  // then the car drifts 0.1 further left and is steered back right by 0.3 per full offset.
  h.step(9, s);
  s.lateral = 0.5F;
  for (std::uint32_t k = 10; k <= 12; ++k) h.step(k, s);
  auto acts = h.actuations();
  REQUIRE(acts.size() == before + 4);
  for (std::size_t i = before; i < acts.size(); ++i) {
    CHECK(acts[i].source == static_cast<std::uint8_t>(actuation_source::fail_safe));
    CHECK(acts[i].brake == 300);
    CHECK(acts[i].throttle == 0);
    CHECK(acts[i].steer == (i == before ? 0 : -30));
  }
  CHECK(h.ecu.state == ecu_state::fail_safe);
  h.step(13, s);  // the fifth good step in a row ends the safe state
  CHECK(h.ecu.state == ecu_state::running);
  CHECK(h.ecu.stats.recoveries == 1);
  CHECK(h.ecu.active_faults == 0);
  h.step(14, s);
  acts = h.actuations();
  CHECK(acts.back().source == static_cast<std::uint8_t>(actuation_source::policy));
  // The fault frame sent on recovery shows no active fault, and the history.
  const auto faults = h.frames_with(msg_id_fault_codes);
  REQUIRE_FALSE(faults.empty());
  fault_codes_raw fc{};
  REQUIRE(decode_fault_codes_raw(faults.back(), &fc) == codec_status::ok);
  CHECK(fc.active_faults == 0);
  CHECK(fc.last_fault == static_cast<std::uint8_t>(fault_code::sensor_timeout));
}

TEST_CASE("ecu safety monitor overrides an unsafe policy action", "[firmware][app]") {
  harness h;
  h.next_action = 2;  // left, accelerate
  scene s;
  s.gap_m = 3.0F;  // under the 5 m minimum
  h.step(1, s);
  auto acts = h.actuations();
  REQUIRE(acts.size() == 1);
  CHECK(acts[0].source == static_cast<std::uint8_t>(actuation_source::safety_override));
  CHECK(acts[0].action == 2);   // the policy's choice is reported
  CHECK(acts[0].brake == 200);  // left, brake (action 0) is applied
  CHECK(acts[0].throttle == 0);
  CHECK(acts[0].steer == 120);
  CHECK(h.ecu.state == ecu_state::safety_override);
  CHECK(h.ecu.safety.stats.gap == 1);
  s.gap_m = 40.0F;
  h.step(2, s);
  CHECK(h.ecu.state == ecu_state::running);
  CHECK(h.actuations().back().source == static_cast<std::uint8_t>(actuation_source::policy));
  // Closing at 15 m/s on a car 20 m ahead: 1.33 s to collision, under 1.5 s.
  s.gap_m = 20.0F;
  s.rel_speed_mps = -15.0F;
  h.step(3, s);
  CHECK(h.ecu.safety.stats.ttc == 1);
  CHECK(h.actuations().back().brake == 200);
  // Beyond the left lane edge and still heading left: steer right.
  scene edge;
  edge.lateral = 0.9F;
  edge.heading_rad = 0.02F;
  h.next_action = 4;
  h.step(4, edge);
  CHECK(h.ecu.safety.stats.lane_edge == 1);
  CHECK(h.actuations().back().steer == -120);
  // Safety off: the same scene goes through unchanged.
  ecu_config off{};
  off.safety_enabled = false;
  harness h2(off);
  h2.next_action = 2;
  h2.step(1, s);
  CHECK(h2.actuations().back().source == static_cast<std::uint8_t>(actuation_source::policy));
}

TEST_CASE("ecu treats an accelerator timeout as a fault into the safe state", "[firmware][app]") {
  harness h;
  h.step(1);
  h.next_result = ecu_infer_timeout;
  h.step(2);
  CHECK(h.ecu.state == ecu_state::fail_safe);
  CHECK(h.ecu.last_fault == fault_code::accel_timeout);
  CHECK(h.actuations().back().source == static_cast<std::uint8_t>(actuation_source::fail_safe));
  // Still failing: no recovery, however many steps come.
  for (std::uint32_t k = 3; k <= 10; ++k) h.step(k);
  CHECK(h.ecu.state == ecu_state::fail_safe);
  h.next_result = ecu_infer_ok;
  for (std::uint32_t k = 11; k <= 15; ++k) h.step(k);
  CHECK(h.ecu.state == ecu_state::running);
}

TEST_CASE("ecu with an invalid network stays in FAULT and answers fail-safe", "[firmware][app]") {
  harness h;
  ecu_config cfg{};
  const ecu_ports ports{&h, &harness::send, &harness::infer, &harness::clock};
  ecu_core_init(&h.ecu, &cfg, &ports, 0);
  ecu_core_boot_done(&h.ecu, false, 0);
  CHECK(h.ecu.state == ecu_state::fault);
  CHECK(h.ecu.last_fault == fault_code::network_invalid);
  for (std::uint32_t k = 1; k <= 10; ++k) h.step(k);
  CHECK(h.ecu.state == ecu_state::fault);
  for (const actuation_raw& a : h.actuations())
    CHECK(a.source == static_cast<std::uint8_t>(actuation_source::fail_safe));
  CHECK(ecu_core_leds(&h.ecu) == (0x04 | 0x10));
}

TEST_CASE("ecu goes to the safe state when the host heartbeat stops", "[firmware][app]") {
  harness h;
  const can_frame hb = test::host_heartbeat(1);
  ecu_core_on_frame(&h.ecu, &hb, h.now);
  for (std::uint32_t k = 1; k <= 10; ++k) h.step(k);  // 200 ms: heartbeat 200 ms old, still fine
  CHECK(h.ecu.state == ecu_state::running);
  for (std::uint32_t k = 11; k <= 20; ++k) h.step(k);  // 400 ms without a heartbeat
  CHECK(h.ecu.state == ecu_state::fail_safe);
  CHECK(h.ecu.last_fault == fault_code::host_heartbeat_lost);
}

TEST_CASE("ecu sends heartbeat status and fault frames every 100 ms", "[firmware][app]") {
  harness h;
  for (std::uint32_t k = 1; k <= 25; ++k) h.step(k);  // 500 ms
  const auto hbs = h.frames_with(msg_id_ecu_heartbeat);
  REQUIRE(hbs.size() == 5);
  ecu_heartbeat_raw hb{};
  REQUIRE(decode_ecu_heartbeat_raw(hbs[2], &hb) == codec_status::ok);
  CHECK(hb.uptime == 300);
  const auto sts = h.frames_with(msg_id_ecu_status);
  REQUIRE(sts.size() == 5);
  ecu_status_raw st{};
  REQUIRE(decode_ecu_status_raw(sts.back(), &st) == codec_status::ok);
  CHECK(st.ecu_state == static_cast<std::uint8_t>(ecu_state::running));
  CHECK(st.inference_time == 1);  // 140 cycles at 100 MHz = 1.4 us
  CHECK(h.frames_with(msg_id_fault_codes).size() == 5);
}

TEST_CASE("ecu counts a step whose actuation leaves after its deadline", "[firmware][app]") {
  harness h;
  h.step(1);
  h.infer_ms = 12;  // over the 10 ms deadline
  h.step(2);
  CHECK(h.ecu.stats.deadline_misses == 1);
  CHECK(h.ecu.last_fault == fault_code::deadline_miss);
  CHECK(h.actuations().size() == 2);  // sent anyway
  h.infer_ms = 9;                     // within it
  h.step(3);
  CHECK(h.ecu.stats.deadline_misses == 1);
  h.infer_ms = 0;
  h.step(4);
  CHECK(h.ecu.active_faults == 0);  // transient: cleared by the clean step
}
