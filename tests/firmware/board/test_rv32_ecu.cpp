// The ECU firmware's rv32 image on the board's instruction-set model: it boots, answers control steps
// with the same actions as the hosted build of the same sources, and its control step is counted in
// rv32 instructions (docs/firmware.md, "The control step on the soft core"): the figures are printed,
// and bounds on them (deterministic counts, not times) guard against a regression.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cpsdrive/board/ddqn_accel_model.hpp"
#include "cpsdrive/board/ecu_board.hpp"
#include "cpsdrive/board/hosted_ecu.hpp"
#include "cpsdrive/board/rv32_ecu.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/hls/ddqn_status.hpp"
#include "ecu_test_rig.hpp"

using namespace cpsdrive::board;
namespace fw = cpsdrive::fw;

using namespace cpsdrive::board::test;

namespace {

fw::test::scene scene_of(std::uint32_t k) {
  fw::test::scene s;
  s.speed_mps = 28.0F + 0.25F * static_cast<float>(k % 20);
  s.gap_m = 30.0F + static_cast<float>(k % 9);
  s.rel_speed_mps = -0.5F + 0.1F * static_cast<float>(k % 10);
  s.lateral = 0.02F * static_cast<float>(k % 5) - 0.04F;
  s.heading_rad = 0.01F * static_cast<float>(k % 3) - 0.01F;
  s.beams[3] = 70.0F + static_cast<float>(k % 13);
  return s;
}

// Runs `steps` control steps on a runner (hosted_ecu or rv32_ecu) and returns the ACTUATION frames.
template <class Runner>
std::vector<fw::actuation_raw> drive(ecu_board& board, Runner& ecu, wire& w, std::uint32_t steps) {
  for (std::uint32_t k = 1; k <= steps; ++k) send_step(board, ecu, k, scene_of(k));
  ecu.run_for(2 * ms);
  return w.actuations();
}

const std::string elf = CPSDRIVE_ECU_ELF;

}  // namespace

TEST_CASE("rv32 ecu image answers control steps as the hosted build does", "[firmware][board][rv32]") {
  constexpr std::uint32_t steps = 40;
  ecu_board rv_board(ecu_board_options{weights()});
  wire rv_wire;
  rv_board.can().attach_wire(&rv_wire);
  rv32_ecu rv(rv_board, elf);
  const auto rv_acts = drive(rv_board, rv, rv_wire, steps);

  ecu_board host_board(ecu_board_options{weights()});
  wire host_wire;
  host_board.can().attach_wire(&host_wire);
  hosted_ecu host(host_board);
  const auto host_acts = drive(host_board, host, host_wire, steps);

  REQUIRE(rv_acts.size() == steps);
  REQUIRE(host_acts.size() == steps);
  int policy = 0;
  for (std::uint32_t i = 0; i < steps; ++i) {
    CHECK(rv_acts[i].alive_counter == (i + 1) % 15);
    CHECK(rv_acts[i].action == host_acts[i].action);
    CHECK(rv_acts[i].steer == host_acts[i].steer);
    CHECK(rv_acts[i].throttle == host_acts[i].throttle);
    CHECK(rv_acts[i].brake == host_acts[i].brake);
    CHECK(rv_acts[i].source == host_acts[i].source);
    policy += rv_acts[i].source == static_cast<std::uint8_t>(fw::actuation_source::policy);
  }
  CHECK(policy > 0);
  CHECK(rv.core().stats().traps(2) == 0);  // no illegal instruction
  CHECK(rv.core().stats().external_interrupts > 0);
  CHECK(rv_board.bus().errors().empty());
  CHECK(rv_board.accel().runs_completed() == steps + 1);  // the network load and one inference per step
}

struct step_figures {
  std::uint64_t step_instructions, step_cycles, per_period_instructions, awake_cycles, span_cycles;
  std::uint32_t stack_bytes;  // the deepest the stack went (a fill pattern never overwritten)
};

constexpr std::uint32_t stack_size = 2048;  // board.ld's reservation at the top of RAM
constexpr std::uint8_t stack_fill = 0xA5;

// Boots the image, warms up with 20 steps, then counts step 21 from the arrival of its fifth SENSOR
// frame until the core sleeps again (the receive interrupt, the main loop's pass with the whole control
// step, the return to wfi), then a steady second of 50 steps.
step_figures measure(rv32_timing timing) {
  ecu_board board(ecu_board_options{weights()});
  wire w;
  board.can().attach_wire(&w);
  rv32_ecu ecu(board, elf, timing);
  // Paint the stack (the startup code initialises .data and .bss, never the stack).
  const std::vector<std::uint8_t> paint(stack_size, stack_fill);
  board.ram().load(fw::board::ram_size - stack_size, paint);
  constexpr std::uint32_t warm = 20;
  for (std::uint32_t k = 1; k <= warm; ++k) send_step(board, ecu, k, scene_of(k));
  const std::uint32_t k = warm + 1;
  ecu.run_until(cycles{k} * 20 * ms);
  const auto frames = fw::test::sensor_frames(scene_of(k), k);
  for (int i = 0; i < 4; ++i) {
    board.can().deliver(frames[i]);
    board.bus().refresh();
    ecu.run_for(frame_gap);
  }
  // Let the core finish what the fourth frame started and go to sleep.
  for (int n = 0; n < 100000 && !ecu.core().asleep(); ++n) (void)ecu.core().step();
  REQUIRE(ecu.core().asleep());
  step_figures f{};
  const std::uint64_t i0 = ecu.core().instret();
  const cycles t0 = board.bus().now();
  const std::size_t acts_before = w.actuations().size();
  board.can().deliver(frames[4]);
  board.bus().refresh();
  (void)ecu.core().step();  // wakes
  for (int n = 0; n < 1000000 && !ecu.core().asleep(); ++n) (void)ecu.core().step();
  f.step_instructions = ecu.core().instret() - i0;
  f.step_cycles = board.bus().now() - t0;
  ecu.run_for(2 * ms);
  REQUIRE(w.actuations().size() == acts_before + 1);
  const std::uint64_t j0 = ecu.core().instret();
  const std::uint64_t sleep0 = ecu.core().stats().sleep_cycles;
  const cycles s0 = board.bus().now();
  for (std::uint32_t n = k + 1; n <= k + 50; ++n) send_step(board, ecu, n, scene_of(n));
  ecu.run_until(cycles{k + 51} * 20 * ms);
  f.span_cycles = board.bus().now() - s0;
  f.awake_cycles = f.span_cycles - (ecu.core().stats().sleep_cycles - sleep0);
  f.per_period_instructions = (ecu.core().instret() - j0) / 50;
  const auto ram = board.ram().contents();
  std::uint32_t untouched = 0;
  while (untouched < stack_size && ram[fw::board::ram_size - stack_size + untouched] == stack_fill)
    ++untouched;
  f.stack_bytes = stack_size - untouched;
  return f;
}

void print(const char* title, const step_figures& f) {
  std::printf("%s\n", title);
  std::printf(
      "  control step (5th SENSOR frame in -> ACTUATION queued -> asleep): %llu instructions, %llu cycles = "
      "%.1f us\n",
      static_cast<unsigned long long>(f.step_instructions), static_cast<unsigned long long>(f.step_cycles),
      static_cast<double>(f.step_cycles) / 100.0);
  std::printf(
      "  per 20 ms period (5 receive interrupts, 20 ticks, the step, periodic frames): %llu instructions\n",
      static_cast<unsigned long long>(f.per_period_instructions));
  std::printf("  deepest stack: %u of %u bytes\n", f.stack_bytes, stack_size);
  std::printf("  awake: %.3f %% of the control period (%.1f us of 20 ms)\n",
              100.0 * static_cast<double>(f.awake_cycles) / static_cast<double>(f.span_cycles),
              static_cast<double>(f.awake_cycles) / 50.0 / 100.0);
}

TEST_CASE("rv32 ecu control step in instructions and the share of the control period",
          "[firmware][board][rv32]") {
  const cycles accel_latency = ddqn_accel_model::latency(cpsdrive::hls::DDQN_OP_INFER, 0, 0);
  std::printf("rv32 ECU at %u MHz, accelerator inference (ap_start to ap_done): %llu cycles = %.2f us\n",
              fw::board::cpu_hz / 1000000u, static_cast<unsigned long long>(accel_latency),
              static_cast<double>(accel_latency) / 100.0);
  const step_figures ideal = measure(rv32_timing{});
  print("CPI 1, no wait states:", ideal);
  rv32_timing axi{};
  axi.mmio_wait = 5;  // an AXI4-Lite round trip through an interconnect: about 5 extra cycles
  const step_figures slow = measure(axi);
  print("CPI 1, 5 wait cycles per peripheral access:", slow);
  // The same code either way; only the polling loops (ap_done, the CAN controller's status) turn a
  // different number of times when every access is slower.
  CHECK(std::abs(static_cast<long long>(ideal.step_instructions) -
                 static_cast<long long>(slow.step_instructions)) < 200);
  CHECK(slow.step_cycles > ideal.step_cycles);
  // Regression bounds (counts, not times): the step well under 1 % of the period, the whole period
  // under 5 % awake even with the wait states.
  CHECK(ideal.step_instructions > 1000);
  CHECK(ideal.step_instructions < 20000);
  CHECK(ideal.step_cycles >= accel_latency);
  CHECK(ideal.stack_bytes > 64);                  // the pattern is really overwritten where the stack is used
  CHECK(ideal.stack_bytes < stack_size * 3 / 4);  // a quarter of the reservation to spare
  CHECK(static_cast<double>(slow.awake_cycles) / static_cast<double>(slow.span_cycles) < 0.05);
}

TEST_CASE("rv32 ecu watchdog resets the board when the image stops making progress",
          "[firmware][board][rv32]") {
  ecu_board board(ecu_board_options{weights()});
  wire w;
  board.can().attach_wire(&w);
  rv32_ecu ecu(board, elf);
  ecu.run_until(200 * ms);
  CHECK(board.resets() == 0);
  // Corrupt the main loop's return: an illegal instruction where the loop goes next stops it in the
  // firmware's exception handler (interrupts off), as a crashed firmware would.
  ecu.core().set_pc(fw::board::ram_base + 0x10);  // RAM holds data, not code: decodes as garbage or traps
  ecu.run_until(200 * ms + 150 * ms);
  CHECK(board.resets() == 1);
  ecu.run_until(200 * ms + 300 * ms);
  // After the reset the image boots again and reports the watchdog reset in its fault frame.
  bool reported = false;
  for (const auto& f : w.frames) {
    fw::fault_codes_raw c{};
    if (f.id == fw::msg_id_fault_codes && fw::decode_fault_codes_raw(f, &c) == fw::codec_status::ok &&
        c.last_fault == static_cast<std::uint8_t>(fw::fault_code::watchdog_reset)) {
      reported = true;
    }
  }
  CHECK(reported);
}
