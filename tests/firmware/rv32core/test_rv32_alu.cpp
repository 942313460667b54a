// tests/firmware/rv32core: RV32I integer computation and the M extension (progs/alu.S,
// progs/muldiv.S), checked word by word against what the specification defines.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "rv32_test_board.hpp"

using cpsdrive::board::testing::rv32_test_board;

namespace {
void check_results(const rv32_test_board& b, const std::vector<std::uint32_t>& expected) {
  for (unsigned i = 0; i < expected.size(); ++i) {
    INFO("result word " << i);
    CHECK(b.result(i) == expected[i]);
  }
}
}  // namespace

TEST_CASE("rv32 core computes RV32I integer results as the specification defines", "[rv32core]") {
  rv32_test_board b;
  b.load("alu");
  REQUIRE(b.run());
  check_results(b, {
                       0x80000000u,  // 0: 0x7fffffff + 1 wraps
                       0xFFFFFFFFu,  // 1: 0 - 1
                       1u,           // 2: slt -1 < 1
                       0u,           // 3: sltu 0xffffffff < 1
                       1u,           // 4: slti -1 < 0
                       1u,           // 5: sltiu 1 < 0xffffffff (the immediate is sign-extended)
                       0u,           // 6: sltiu 0xffffffff < 0xffffffff
                       0xFFFFFFFFu,  // 7: srai 0x80000001 >> 31
                       1u,           // 8: srli 0x80000001 >> 31
                       0x80000000u,  // 9: slli 1 << 31
                       2u,           // 10: sll by 33 uses the low five bits: << 1
                       0xFFFFFFFFu,  // 11: sra by 31
                       1u,           // 12: srl by 31
                       0xF0F0F0F0u,  // 13: xori -1 is not
                       0x0F0F0F00u,  // 14: andi -16
                       0x0F0F0FFFu,  // 15: ori 0x7f0
                       0xFFFFF000u,  // 16: lui 0xfffff
                       0x1000u,      // 17: auipc 1 = its own address + 0x1000
                       0xFFFFF800u,  // 18: addi -2048
                       0xF0F0F0F0u,  // 19: xor
                       0xFFF0FFF0u,  // 20: or
                       0x0F000F00u,  // 21: and
                       0u,           // 22: x0 stays 0 after add x0
                       0xFF00FF00u,  // 23: sra by x0 = by 0
                       0x0000000Fu,  // 24: srl by 0xffffffdc: by 28
                   });
}

TEST_CASE("rv32 core multiplies and divides with the M extension corner cases", "[rv32core]") {
  rv32_test_board b;
  b.load("muldiv");
  REQUIRE(b.run());
  check_results(b, {
                       0xFFFFFFFDu,  // 0: -7 / 2 = -3 (truncates toward zero)
                       0xFFFFFFFFu,  // 1: -7 % 2 = -1 (sign of the dividend)
                       0xFFFFFFFDu,  // 2: 7 / -2 = -3
                       1u,           // 3: 7 % -2 = 1
                       0xFFFFFFFFu,  // 4: div by zero: all ones
                       0xFFFFFFFFu,  // 5: divu by zero: 2^32 - 1
                       1234u,        // 6: rem by zero: the dividend
                       1234u,        // 7: remu by zero: the dividend
                       0xFFFFFFFBu,  // 8: rem -5 by zero: -5
                       0x80000000u,  // 9: INT_MIN / -1 overflows to INT_MIN
                       0u,           // 10: INT_MIN % -1 = 0
                       0u,           // 11: divu 0x80000000 / 0xffffffff
                       0x80000000u,  // 12: remu
                       0u,           // 13: mul INT_MIN * INT_MIN (low word)
                       0x40000000u,  // 14: mulh: (-2^31)^2 = 2^62
                       0x40000000u,  // 15: mulhu: (2^31)^2
                       0xC0000000u,  // 16: mulhsu: -2^31 * 2^31 = -2^62
                       1u,           // 17: mul -1 * -1
                       0u,           // 18: mulh -1 * -1 = 1: high word 0
                       0xFFFFFFFEu,  // 19: mulhu 0xffffffff^2 = 0xfffffffe_00000001
                       0xFFFFFFFFu,  // 20: mulhsu -1 * 0xffffffff = -(2^32 - 1): high word -1
                       2u,           // 21: mulhsu 3 * 0xffffffff = 0x2_fffffffd
                       0xFFFFFFFFu,  // 22: mulh 3 * -1 = -3
                       0x242D2080u,  // 23: mul 0x12345678 * 0x9abcdef0
                       0xF8CC93D6u,  // 24: mulh (0x9abcdef0 is negative)
                       0x0B00EA4Eu,  // 25: mulhu
                       0x0B00EA4Eu,  // 26: mulhsu (0x12345678 is positive: same as mulhu)
                       0x55555554u,  // 27: divu 0xfffffffe / 3
                       2u,           // 28: remu
                       0u,           // 29: -1 / INT_MIN
                       0xFFFFFFFFu,  // 30: -1 % INT_MIN
                   });
}
