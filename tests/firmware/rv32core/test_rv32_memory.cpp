// tests/firmware/rv32core: loads and stores of every width (progs/loadstore.S), and what the
// core does with read-only memory.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "rv32_test_board.hpp"

using namespace cpsdrive::board;
using cpsdrive::board::testing::rv32_test_board;

TEST_CASE("rv32 core sign-extends lb and lh and merges sb and sh into memory", "[rv32core]") {
  rv32_test_board b;
  b.load("loadstore");
  REQUIRE(b.run());
  const std::vector<std::uint32_t> expected = {
      0xFFFFFF80u,  // 0: lb 0x80
      0x00000080u,  // 1: lbu 0x80
      0x0000007Fu,  // 2: lb 0x7f
      0x000001FFu,  // 3: lh 0x01ff
      0xFFFF8000u,  // 4: lh 0x8000
      0x00008000u,  // 5: lhu 0x8000
      0x80001234u,  // 6: lw
      0x01FF7F80u,  // 7: lw, little-endian
      0xAABB44DDu,  // 8: sb into byte 1 of 0xaabbccdd
      0x334444DDu,  // 9: sh into bytes 2..3
      0x334444DDu,  // 10: lw with a negative offset
      0x000000AAu,  // 11: lbu of the top byte
      0u,           // 12: a load into x0 leaves it 0
      0xFFFFFFAAu,  // 13: lb with a negative offset, sign-extended
  };
  for (unsigned i = 0; i < expected.size(); ++i) {
    INFO("result word " << i);
    CHECK(b.result(i) == expected[i]);
  }
  CHECK(b.result(16) == 0x004444DDu);  // sb zero into byte 3
  CHECK(b.result(18) == 0x0000CCDDu);  // sh stores only the low half
}

TEST_CASE("rv32 core stores to read-only memory are refused by the memory not trapped", "[rv32core]") {
  board_bus bus;
  memory_region rom("rom", 0x100, true);
  bus.map(0x80000000u, 0x100, rom);
  // sw a0, 0(a1); lw a2, 0(a1) at 0x80000000, 0x80000004
  const std::vector<std::uint8_t> code = {0x23, 0xA0, 0xA5, 0x00, 0x03, 0xA6, 0x05, 0x00};
  rom.load(0, code);
  rv32_core core(bus);
  core.reset(0x80000000u);
  core.set_reg(10, 0x12345678u);
  core.set_reg(11, 0x80000080u);
  REQUIRE(core.run(2) == 2);
  CHECK(rom.refused_writes() == 1);
  CHECK(core.reg(12) == 0u);
  CHECK(core.stats().traps(rv32::store_access_fault) == 0);
}
