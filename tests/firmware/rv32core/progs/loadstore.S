/* Loads and stores of every width: sign extension of lb / lh, zero extension of lbu / lhu, byte
   and halfword stores into a word, negative offsets, a load into x0. Stores go to results[16..]. */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  la a0, data
  lb a1, 0(a0)
  SAVE a1, 0
  lbu a1, 0(a0)
  SAVE a1, 1
  lb a1, 1(a0)
  SAVE a1, 2
  lh a1, 2(a0)
  SAVE a1, 3
  lh a1, 6(a0)
  SAVE a1, 4
  lhu a1, 6(a0)
  SAVE a1, 5
  lw a1, 4(a0)
  SAVE a1, 6
  lw a1, 0(a0)
  SAVE a1, 7
  addi a2, s11, 64 /* results[16] */
  li a3, 0xaabbccdd
  sw a3, 0(a2)
  li a4, 0x11223344
  sb a4, 1(a2)
  lw a1, 0(a2)
  SAVE a1, 8
  sh a4, 2(a2)
  lw a1, 0(a2)
  SAVE a1, 9
  addi a5, a2, 8
  lw a1, -8(a5)
  SAVE a1, 10
  sw a3, 4(a2)
  lbu a1, 7(a2)
  SAVE a1, 11
  li a1, 77
  lw zero, 0(a2)
  SAVE zero, 12
  lb a1, -1(a5) /* byte 7 of results[16..17]: 0xaa, sign-extended */
  SAVE a1, 13
  sb zero, 3(a2)
  sh a3, 8(a2) /* results[18] = 0x0000ccdd */
  TEST_PASS

  .data
data:
  .byte 0x80, 0x7f, 0xff, 0x01, 0x34, 0x12, 0x00, 0x80
