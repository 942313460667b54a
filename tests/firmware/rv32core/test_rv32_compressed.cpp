// tests/firmware/rv32core: RV32C. The expansion of every compressed form against the 32-bit
// encoding the assembler emits for it (progs/rvc_pairs.S), the reserved encodings, and execution:
// each compressed instruction computes what its 32-bit form computes (progs/compressed.S).
#include <catch2/catch.hpp>

#include <cstdint>

#include "cpsdrive/board/rv32_rvc.hpp"
#include "rv32_test_board.hpp"

using namespace cpsdrive::board;
using cpsdrive::board::testing::ram_base;
using cpsdrive::board::testing::rv32_test_board;

TEST_CASE("rv32 compressed instructions expand to the assembler's 32-bit forms", "[rv32core][rvc]") {
  rv32_test_board b;
  b.load("rvc_pairs");
  unsigned pairs = 0;
  for (std::uint32_t at = ram_base + 4;; at += 6) {
    const auto parcel = static_cast<std::uint16_t>(b.word(at) & 0xFFFFu);
    const std::uint32_t full = b.word(at + 2);
    if (parcel == 0 && full == 0) break;
    INFO("pair " << pairs << ": parcel 0x" << std::hex << parcel << ", 32-bit 0x" << full);
    CHECK(rv32::expand_compressed(parcel) == full);
    ++pairs;
    REQUIRE(pairs < 100);
  }
  CHECK(pairs == 49);  // every compressed instruction RV32IMC has, most in two register/offset variants
}

TEST_CASE("rv32 reserved and non-RV32IMC compressed encodings are illegal", "[rv32core][rvc]") {
  const std::uint16_t illegal[] = {
      0x0000,  // all zeros (c.addi4spn with nzuimm 0)
      0x2000,  // c.fld (no D)
      0x6000,  // c.flw (no F)
      0x8000,  // quadrant 0 funct3 100: reserved
      0xA000,  // c.fsd
      0xE000,  // c.fsw
      0x6081,  // c.lui x1, 0 (nzimm 0 reserved)
      0x6101,  // c.addi16sp 0
      0x9001,  // c.srli with shamt[5] = 1 (RV64 only)
      0x9401,  // c.srai with shamt[5] = 1
      0x9C01,  // c.subw (RV64 only)
      0x9C21,  // c.addw (RV64 only)
      0x1082,  // c.slli with shamt[5] = 1
      0x2002,  // c.fldsp
      0x4002,  // c.lwsp with rd = 0
      0x6002,  // c.flwsp
      0x8002,  // c.jr x0
      0xA002,  // c.fsdsp
      0xE002,  // c.fswsp
  };
  for (const std::uint16_t parcel : illegal) {
    INFO("parcel 0x" << std::hex << parcel);
    CHECK(rv32::expand_compressed(parcel) == 0u);
  }
  CHECK(rv32::expand_compressed(0x0003) == 0u);  // not a compressed parcel at all
}

TEST_CASE("rv32 compressed instructions compute what their 32-bit forms compute", "[rv32core][rvc]") {
  rv32_test_board b;
  b.load("compressed");
  REQUIRE(b.run());
  const std::uint32_t expected[] = {
      0xFFFFFFE0u,                // c.li -32
      0xFFFFFFFFu,                // c.addi 31 on -32
      0xFFFE1000u,                // c.lui 0xfffe1
      1020u - 64u,                // c.addi16sp -64 then c.addi4spn 1020: relative to the old sp
      1u,                         // c.srli by 31
      0xFFFFFFFFu,                // c.srai by 31
      0x80000000u,                // c.slli by 31
      0x0F0F00F0u,                // c.andi -16 on 0x0f0f00f7
      0x80000001u - 0x0F0F00F7u,  // c.sub
      0x80000001u ^ 0x0F0F00F7u,  // c.xor
      0x80000001u | 0x0F0F00F7u,  // c.or
      0x80000001u & 0x0F0F00F7u,  // c.and
      0x0F0F00F7u,                // c.mv
      0x0F0F00F7u + 0x80000001u,  // c.add
      0x13579BDFu,                // c.sw / c.lw at offset 124
      0x2468ACE0u,                // c.swsp / c.lwsp at offset 252
  };
  for (unsigned k = 0; k < 16; ++k) {
    INFO("compressed result " << 2 * k << " against its 32-bit form");
    CHECK(b.result(2 * k) == expected[k]);
    CHECK(b.result(2 * k + 1) == expected[k]);
  }
  CHECK(b.result(32) == 6u);  // auipc, c.nop, auipc: 4 + 2 bytes
  CHECK(b.result(33) == 0u);
  CHECK(b.result(34) == 2u);                      // c.jal links its address + 2
  CHECK(b.result(36) == 2u);                      // c.jalr links its address + 2 (and c.jr came back)
  CHECK(b.result(37) == (1u | 4u) + 3 * 0x100u);  // beqz 0 taken, beqz 5 not, bnez 5 taken; 3 loops
  CHECK(b.result(38) == 7u);                      // c.j backwards then forwards
}
