/* RV32I integer computation, 32-bit encodings only (.option norvc): wrap-around, signed and
   unsigned compares, shifts by 31 and by register amounts above 31, sign-extended immediates,
   lui / auipc, writes to x0. tests/firmware/rv32core/test_rv32_alu.cpp holds the expected words. */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  li a0, 0x7fffffff
  li a1, 1
  add a2, a0, a1
  SAVE a2, 0
  sub a2, zero, a1
  SAVE a2, 1
  li a0, -1
  slt a2, a0, a1
  SAVE a2, 2
  sltu a2, a0, a1
  SAVE a2, 3
  slti a2, a0, 0
  SAVE a2, 4
  sltiu a2, a1, -1
  SAVE a2, 5
  sltiu a2, a0, -1
  SAVE a2, 6
  li a0, 0x80000001
  srai a2, a0, 31
  SAVE a2, 7
  srli a2, a0, 31
  SAVE a2, 8
  slli a2, a1, 31
  SAVE a2, 9
  li a3, 33
  sll a2, a1, a3
  SAVE a2, 10
  li a3, 31
  sra a2, a0, a3
  SAVE a2, 11
  srl a2, a0, a3
  SAVE a2, 12
  li a0, 0x0f0f0f0f
  xori a2, a0, -1
  SAVE a2, 13
  andi a2, a0, -16
  SAVE a2, 14
  ori a2, a0, 0x7f0
  SAVE a2, 15
  lui a2, 0xfffff
  SAVE a2, 16
1:
  auipc a2, 1
  la a3, 1b
  sub a2, a2, a3
  SAVE a2, 17
  addi a2, zero, -2048
  SAVE a2, 18
  li a0, 0xff00ff00
  li a1, 0x0ff00ff0
  xor a2, a0, a1
  SAVE a2, 19
  or a2, a0, a1
  SAVE a2, 20
  and a2, a0, a1
  SAVE a2, 21
  add zero, a0, a1
  SAVE zero, 22
  sra a2, a0, zero
  SAVE a2, 23
  li a3, 0xffffffdc /* shift amount 28 in the low five bits */
  srl a2, a0, a3
  SAVE a2, 24
  TEST_PASS
