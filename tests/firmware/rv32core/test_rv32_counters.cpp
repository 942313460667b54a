// tests/firmware/rv32core: minstret, mcycle and the timing model: CPI 1, wait cycles, the
// counters' read-before-retire and write-instead-of-increment rules (progs/counters.S, count.S).
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "rv32_test_board.hpp"

using namespace cpsdrive::board;
using cpsdrive::board::testing::rv32_test_board;

TEST_CASE("rv32 core minstret reads count the instructions before the reading one", "[rv32core][counters]") {
  rv32_test_board b;
  b.load("counters");
  REQUIRE(b.run());
  CHECK(b.result(0) == 1u);     // csrr; csrr: the second sees the first retired
  CHECK(b.result(1) == 4u);     // csrr; 3 x nop; csrr
  CHECK(b.result(2) == 1u);     // mcycle at CPI 1
  CHECK(b.result(3) == 1u);     // instret is minstret
  CHECK(b.result(4) == 1u);     // cycle is mcycle
  CHECK(b.result(5) == 1000u);  // csrw minstret, 1000: the write replaces the csrw's own increment
  CHECK(b.result(6) == 1002u);  // two instructions later
  CHECK(b.result(7) == 1000u);  // the same for mcycle
  CHECK(b.result(8) == 5u);     // minstreth written
  CHECK(b.result(9) == 1010u);  // the low word went on counting (a write to minstreth is not an increment)
  CHECK(b.result(10) == 2u);    // time is board time: CPI 1
  CHECK(b.result(11) == 0u);    // mhpmcounter3 is hard-wired to 0
  CHECK(b.result(12) == 0u);    // cycleh: fewer than 2^32 cycles
}

TEST_CASE("rv32 core retires exactly the instructions of a program at one cycle each",
          "[rv32core][counters]") {
  rv32_test_board b;
  b.load("count");
  REQUIRE(b.run());
  CHECK(b.core.instret() == 208u);   // progs/count.S counts them
  CHECK(b.core.cycles() == 208u);    // CPI 1 without wait cycles
  CHECK(b.bus.now() == 208u);        // board time moved with the core
  CHECK(b.finisher.when() == 207u);  // the store ran in the core's 208th cycle
}

TEST_CASE("rv32 core adds the configured wait cycles to loads and stores", "[rv32core][counters]") {
  rv32_timing timing;
  timing.memory_wait = 2;
  timing.mmio_wait = 5;
  rv32_test_board b(timing);
  b.load("count");
  REQUIRE(b.run());
  CHECK(b.core.instret() == 208u);
  CHECK(b.core.cycles() == 208u + 2u + 5u);  // one load from RAM, one store to the finisher
  CHECK(b.core.stats().mmio_writes == 1u);
  CHECK(b.core.stats().mmio_reads == 0u);
}

TEST_CASE("rv32 core counts a trapping instruction's cycle but does not retire it", "[rv32core][counters]") {
  rv32_test_board b;
  // 0x80000000: ecall; 0x80000004: .word 0 (illegal); handler at 0x80000100: j .
  const std::vector<std::uint8_t> code = {0x73, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
  const std::vector<std::uint8_t> idle = {0x6F, 0x00, 0x00, 0x00};
  b.ram.load(0, code);
  b.ram.load(0x100, idle);
  b.core.reset(0x80000000u);
  REQUIRE(b.core.write_csr(rv32::csr::mtvec, 0x80000100u));
  REQUIRE(b.core.step());
  CHECK(b.core.pc() == 0x80000100u);
  CHECK(b.core.instret() == 0u);
  CHECK(b.core.cycles() == 1u);
  std::uint32_t minstret = 1;
  REQUIRE(b.core.read_csr(rv32::csr::minstret, &minstret));
  CHECK(minstret == 0u);
  REQUIRE(b.core.step());  // j . retires
  CHECK(b.core.instret() == 1u);
  b.core.set_pc(0x80000004u);
  REQUIRE(b.core.step());  // the illegal word: a trap again, nothing retired
  CHECK(b.core.instret() == 1u);
  CHECK(b.core.cycles() == 3u);
  CHECK(b.core.stats().traps(rv32::ecall_from_m) == 1u);
  CHECK(b.core.stats().traps(rv32::illegal_instruction) == 1u);
}
