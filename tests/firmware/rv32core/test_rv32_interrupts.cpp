// tests/firmware/rv32core: the machine external interrupt and wfi (progs/interrupt.S), and the
// same line driven from the test between steps.
#include <catch2/catch.hpp>

#include <cstdint>

#include "rv32_test_board.hpp"

using namespace cpsdrive::board;
using cpsdrive::board::testing::rv32_test_board;

namespace {
constexpr std::uint32_t mpp_m = 0x1800u;
struct irq_record {
  std::uint32_t mcause, mepc, mstatus, mip;
};
irq_record record(const rv32_test_board& b, unsigned k) {
  return {b.result(64 + 4 * k), b.result(65 + 4 * k), b.result(66 + 4 * k), b.result(67 + 4 * k)};
}
}  // namespace

TEST_CASE("rv32 core takes the external interrupt only with MIE and MEIE and returns with mret",
          "[rv32core][irq]") {
  rv32_test_board b;
  b.load("interrupt");
  REQUIRE(b.run());
  CHECK(b.result(0) == rv32::mip_meip);  // pending, visible in mip while masked
  CHECK(b.result(1) == 0u);              // not taken with mstatus.MIE = 0
  const irq_record first = record(b, 0);
  CHECK(first.mcause == 0x8000000Bu);
  CHECK(first.mepc == b.result(2));  // taken right after csrsi mstatus: mepc = the next instruction
  CHECK(first.mstatus == (mpp_m | rv32::mstatus_mpie));  // MPIE <- MIE = 1, MIE <- 0
  CHECK(first.mip == rv32::mip_meip);
  CHECK(b.result(3) == 1u);                                                // handled once
  CHECK(b.result(4) == (mpp_m | rv32::mstatus_mpie | rv32::mstatus_mie));  // mret: MIE <- MPIE
  CHECK(b.result(5) == 0u);                                                // the handler lowered the line
}

TEST_CASE("rv32 core takes a later interrupt at an instruction boundary of a running loop",
          "[rv32core][irq]") {
  rv32_test_board b;
  b.load("interrupt");
  REQUIRE(b.run());
  const irq_record delayed = record(b, 1);
  CHECK(delayed.mcause == 0x8000000Bu);
  const std::uint32_t loop = b.result(7);
  CHECK((delayed.mepc == loop || delayed.mepc == loop + 4));  // one of the loop's two instructions
  // The line rose 200 cycles after the store; at CPI 1 the two-instruction loop ran about 100 times.
  CHECK(b.result(6) >= 98u);
  CHECK(b.result(6) <= 101u);
}

TEST_CASE("rv32 core enters vectored interrupts at mtvec base plus 4 times the cause", "[rv32core][irq]") {
  rv32_test_board b;
  b.load("interrupt");
  REQUIRE(b.run());
  CHECK(b.result(8) == 3u);                  // the interrupt went through vector 11 to the handler
  CHECK(b.result(9) == rv32::ecall_from_m);  // the exception went to the base
  CHECK(record(b, 2).mcause == 0x8000000Bu);
}

TEST_CASE("rv32 core wfi sleeps until the interrupt is pending with or without MIE", "[rv32core][irq][wfi]") {
  rv32_test_board b;
  b.load("interrupt");
  REQUIRE(b.run());
  // MIE = 0: wfi returned when the line rose, 5000 cycles after the store, without a trap. The
  // mcycle read ran 1 cycle after the store and the one after wfi ran at the rising edge itself:
  // 4999 cycles apart, of which 3 were instructions (csrr, csrr, wfi) and 4996 sleep.
  CHECK(b.result(10) == 4999u);
  CHECK(b.result(11) == 3u);  // minstret: the csrr of a1 itself, wfi, the csrr of a2
  CHECK(b.result(12) == 3u);
  // MIE = 1: wfi retires, then the interrupt is taken with mepc = the instruction after it.
  CHECK(b.result(13) == 4u);
  const irq_record after_wfi = record(b, 3);
  CHECK(after_wfi.mcause == 0x8000000Bu);
  CHECK(after_wfi.mepc == b.result(14));
  CHECK(b.core.stats().wfi == 2u);
  CHECK(b.core.stats().wfi_timeouts == 0u);
  CHECK(b.core.stats().sleep_cycles >= 4996u + 2990u);
  CHECK(b.core.stats().external_interrupts == 4u);
  CHECK(b.core.stats().traps(rv32::machine_external_interrupt) == 4u);
}

TEST_CASE("rv32 core wfi with nothing to wake it returns after max_sleep", "[rv32core][wfi]") {
  board_bus bus;
  memory_region ram("ram", 0x100, false);
  bus.map(0x80000000u, 0x100, ram);
  const std::vector<std::uint8_t> wfi = {0x73, 0x00, 0x50, 0x10};  // wfi
  ram.load(0, wfi);
  rv32_timing timing;
  timing.max_sleep = 1000;
  rv32_core core(bus, timing);
  core.reset(0x80000000u);
  REQUIRE(core.step());  // wfi retires and the hart falls asleep
  CHECK(core.asleep());
  CHECK(core.instret() == 1u);
  CHECK(bus.now() == 1u);
  REQUIRE(core.step());  // no model has an event: the sleep runs to its bound in one step
  CHECK_FALSE(core.asleep());
  CHECK(bus.now() == 1001u);
  CHECK(core.cycles() == 1001u);
  CHECK(core.stats().wfi_timeouts == 1u);
  CHECK(core.pc() == 0x80000004u);
}

TEST_CASE("rv32 core sees an interrupt line raised from outside between steps", "[rv32core][irq]") {
  board_bus bus;
  memory_region ram("ram", 0x1000, false);
  bus.map(0x80000000u, 0x1000, ram);
  // 0x80000000: j . (an idle loop); handler at 0x80000100: j .
  const std::vector<std::uint8_t> loop = {0x6F, 0x00, 0x00, 0x00};
  ram.load(0, loop);
  ram.load(0x100, loop);
  irq_line line;
  rv32_core core(bus);
  core.connect_irq(&line);
  core.reset(0x80000000u);
  REQUIRE(core.write_csr(rv32::csr::mtvec, 0x80000100u));
  REQUIRE(core.write_csr(rv32::csr::mie, rv32::mie_meie));
  REQUIRE(core.write_csr(rv32::csr::mstatus, rv32::mstatus_mie));
  core.run(10);
  CHECK(core.pc() == 0x80000000u);
  line.set(true);
  REQUIRE(core.step());  // the interrupt entry: no instruction retires
  CHECK(core.pc() == 0x80000100u);
  CHECK(core.instret() == 10u);
  std::uint32_t mepc = 0, mip = 0, mstatus = 0;
  core.read_csr(rv32::csr::mepc, &mepc);
  core.read_csr(rv32::csr::mip, &mip);
  core.read_csr(rv32::csr::mstatus, &mstatus);
  CHECK(mepc == 0x80000000u);
  CHECK(mip == rv32::mip_meip);
  CHECK(mstatus == (0x1800u | rv32::mstatus_mpie));
  core.run(5);  // MIE is 0 in the handler: the level-high line is not taken again
  CHECK(core.stats().external_interrupts == 1u);
}
