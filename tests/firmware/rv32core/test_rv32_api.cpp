// tests/firmware/rv32core: the core's programming interface: reset state, registers, run bounds,
// halts, board time, and the memory path (what the bus decodes, not what the region holds).
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "rv32_test_board.hpp"

using namespace cpsdrive::board;
using cpsdrive::board::testing::rv32_test_board;

namespace {
// addi x1, x1, 1; j -4: an endless counting loop at 0x80000000.
const std::vector<std::uint8_t> counting_loop = {0x93, 0x80, 0x10, 0x00, 0xF5, 0xBF};
}  // namespace

TEST_CASE("rv32 core reset clears registers and CSRs and starts at the given pc", "[rv32core][api]") {
  rv32_test_board b;
  b.core.set_reg(5, 123);
  b.core.write_csr(rv32::csr::mtvec, 0x80000100u);
  b.core.reset(0x80000010u);
  CHECK(b.core.pc() == 0x80000010u);
  CHECK(b.core.reg(5) == 0u);
  std::uint32_t v = 1;
  REQUIRE(b.core.read_csr(rv32::csr::mtvec, &v));
  CHECK(v == 0u);
  REQUIRE(b.core.read_csr(rv32::csr::mstatus, &v));
  CHECK(v == 0x1800u);
  CHECK(b.core.instret() == 0u);
  CHECK_FALSE(b.core.halted());
  CHECK_FALSE(b.core.read_csr(0x7C0, &v));               // no such CSR
  CHECK_FALSE(b.core.write_csr(rv32::csr::mhartid, 1));  // read-only
  b.core.set_reg(0, 99);
  CHECK(b.core.reg(0) == 0u);  // x0 is hard-wired
}

TEST_CASE("rv32 core run stops after the requested number of instructions", "[rv32core][api]") {
  rv32_test_board b;
  b.ram.load(0, counting_loop);
  b.core.reset(0x80000000u);
  CHECK(b.core.run(1001) == 1001u);
  CHECK(b.core.instret() == 1001u);
  CHECK(b.core.reg(1) == 501u);  // addi, j, addi, ...: 501 additions in 1001 instructions
  CHECK(b.bus.now() == 1001u);
}

TEST_CASE("rv32 core run_until stops at a board time", "[rv32core][api]") {
  rv32_test_board b;
  b.ram.load(0, counting_loop);
  b.core.reset(0x80000000u);
  b.core.run_until(500);
  CHECK(b.bus.now() == 500u);
  CHECK(b.core.instret() == 500u);
  // Board time moved on by someone else (the board's other clients): the core continues from there.
  b.bus.advance_to(1000);
  b.core.run_until(1100);
  CHECK(b.bus.now() == 1100u);
  CHECK(b.core.instret() == 600u);
  CHECK(b.core.cycles() == 600u);  // the core's own cycles, not board time
}

TEST_CASE("rv32 core request_halt stops it and resume continues", "[rv32core][api]") {
  rv32_test_board b;
  b.ram.load(0, counting_loop);
  b.core.reset(0x80000000u);
  b.core.run(10);
  b.core.request_halt();
  CHECK(b.core.why_halted() == halt_reason::requested);
  CHECK_FALSE(b.core.step());
  CHECK(b.core.run(10) == 0u);
  b.core.resume();
  CHECK(b.core.run(10) == 10u);
}

TEST_CASE("rv32 core reaches memory only as far as the bus window maps it", "[rv32core][api]") {
  board_bus bus;
  memory_region ram("ram", 0x1000, false);
  bus.map(0x80000000u, 0x800, ram);  // only the first half of the region is on the bus
  rv32_core core(bus);
  // lw a0, 0(a1)
  const std::vector<std::uint8_t> lw = {0x03, 0xA5, 0x05, 0x00};
  ram.load(0, lw);
  ram.load(0x900, lw);  // in the region, but not on the bus
  core.reset(0x80000000u);
  core.set_reg(11, 0x80000900u);
  REQUIRE(core.step());
  CHECK(core.stats().traps(rv32::load_access_fault) == 1u);
  std::uint32_t mtval = 0;
  core.read_csr(rv32::csr::mtval, &mtval);
  CHECK(mtval == 0x80000900u);
  CHECK(bus.errors().size() == 1u);
}

TEST_CASE("rv32 core fetches and accesses peripherals through the bus at the current time",
          "[rv32core][api]") {
  rv32_test_board b;
  // lb a0, 5(a1): the console's LSR; sb a0, 0(a1): its THR
  const std::vector<std::uint8_t> code = {0x03, 0x85, 0x55, 0x00, 0x23, 0x80, 0xA5, 0x00};
  b.ram.load(0, code);
  b.core.reset(0x80000000u);
  b.core.set_reg(11, 0x10000000u);
  REQUIRE(b.core.run(2) == 2u);
  CHECK(b.core.reg(10) == 0x60u);
  CHECK(b.console.output() == std::string(1, '\x60'));
  CHECK(b.core.stats().mmio_reads == 1u);
  CHECK(b.core.stats().mmio_writes == 1u);
}
