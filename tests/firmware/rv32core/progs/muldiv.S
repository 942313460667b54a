/* The M extension, with every corner the specification defines: truncating division of negative
   operands, division by zero, INT_MIN / -1, and the signs of mulh / mulhsu / mulhu. */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  li a0, -7
  li a1, 2
  div a2, a0, a1
  SAVE a2, 0
  rem a2, a0, a1
  SAVE a2, 1
  li a0, 7
  li a1, -2
  div a2, a0, a1
  SAVE a2, 2
  rem a2, a0, a1
  SAVE a2, 3
  li a0, 1234
  li a1, 0
  div a2, a0, a1
  SAVE a2, 4
  divu a2, a0, a1
  SAVE a2, 5
  rem a2, a0, a1
  SAVE a2, 6
  remu a2, a0, a1
  SAVE a2, 7
  li a0, -5
  rem a2, a0, zero
  SAVE a2, 8
  li a0, 0x80000000
  li a1, -1
  div a2, a0, a1
  SAVE a2, 9
  rem a2, a0, a1
  SAVE a2, 10
  divu a2, a0, a1
  SAVE a2, 11
  remu a2, a0, a1
  SAVE a2, 12
  li a1, 0x80000000
  mul a2, a0, a1
  SAVE a2, 13
  mulh a2, a0, a1
  SAVE a2, 14
  mulhu a2, a0, a1
  SAVE a2, 15
  mulhsu a2, a0, a1
  SAVE a2, 16
  li a0, -1
  li a1, -1
  mul a2, a0, a1
  SAVE a2, 17
  mulh a2, a0, a1
  SAVE a2, 18
  mulhu a2, a0, a1
  SAVE a2, 19
  mulhsu a2, a0, a1
  SAVE a2, 20
  li a0, 3
  mulhsu a2, a0, a1
  SAVE a2, 21
  mulh a2, a0, a1
  SAVE a2, 22
  li a0, 0x12345678
  li a1, 0x9abcdef0
  mul a2, a0, a1
  SAVE a2, 23
  mulh a2, a0, a1
  SAVE a2, 24
  mulhu a2, a0, a1
  SAVE a2, 25
  mulhsu a2, a0, a1
  SAVE a2, 26
  li a0, 0xfffffffe
  li a1, 3
  divu a2, a0, a1
  SAVE a2, 27
  remu a2, a0, a1
  SAVE a2, 28
  li a0, -1
  li a1, 0x80000000
  div a2, a0, a1 /* -1 / INT_MIN = 0, remainder -1 */
  SAVE a2, 29
  rem a2, a0, a1
  SAVE a2, 30
  TEST_PASS
