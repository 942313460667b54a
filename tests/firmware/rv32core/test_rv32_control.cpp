// tests/firmware/rv32core: jumps and branches (progs/control.S): link values, jalr's cleared bit 0,
// every branch condition, backward and far offsets.
#include <catch2/catch.hpp>

#include "rv32_test_board.hpp"

using cpsdrive::board::testing::rv32_test_board;

TEST_CASE("rv32 core links jal and jalr to the next instruction and clears bit 0 of jalr targets",
          "[rv32core]") {
  rv32_test_board b;
  b.load("control");
  REQUIRE(b.run());
  CHECK(b.result(0) == b.result(1) + 4);  // jal: ra = its address + 4
  CHECK(b.result(2) == b.result(3) + 4);  // jalr to an odd address landed on the even one
  CHECK(b.result(4) == b.result(5) + 4);  // jalr t1, 8(t1): the target used the old t1
}

TEST_CASE("rv32 core takes each branch condition on signed and unsigned operands", "[rv32core]") {
  rv32_test_board b;
  b.load("control");
  REQUIRE(b.run());
  // bit n set = branch n taken (progs/control.S): beq -1,1 no; beq a,a yes; bne -1,1 yes; bne 1,1 no;
  // blt -1,1 yes; blt 1,-1 no; bge -1,1 no; bge 1,1 yes; bltu ~0,1 no; bltu 1,~0 yes; bgeu ~0,1 yes;
  // bgeu a,a yes; blt 1,1 no; bgeu 0,1 no.
  constexpr std::uint32_t taken =
      (1u << 1) | (1u << 2) | (1u << 4) | (1u << 7) | (1u << 9) | (1u << 10) | (1u << 11);
  CHECK(b.result(6) == taken);
  CHECK(b.result(7) == 30u);  // ten iterations of a backward loop
  CHECK(b.result(8) == 2u);   // a taken branch over 3000 bytes landed exactly
  CHECK(b.result(9) == 5u);   // a jal with a negative offset
}
