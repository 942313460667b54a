/* Jumps and branches: jal / jalr link values, jalr clearing bit 0 of the target and reading rs1
   before writing rd = rs1, every branch taken and not taken on signed / unsigned operand pairs,
   backward loops and a far forward branch. results[0..] are addresses and bit masks. */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  /* jal: ra = address of the jal + 4 */
j1:
  jal ra, 1f
  nop
1:
  SAVE ra, 0
  la t0, j1
  SAVE t0, 1
  /* jalr with an odd target: bit 0 is cleared; link = jalr + 4 */
  la t1, 2f
  addi t1, t1, 1
j2:
  jalr ra, 0(t1)
  nop
2:
  SAVE ra, 2
  la t0, j2
  SAVE t0, 3
  /* jalr with rd = rs1 and an offset */
  la t1, 3f
  addi t1, t1, -8
j3:
  jalr t1, 8(t1)
  nop
3:
  SAVE t1, 4
  la t0, j3
  SAVE t0, 5

  /* branch matrix: bit n of a2 set when branch n is taken */
  li a2, 0
  li a0, -1
  li a1, 1
  .macro TAKEN insn, x, y, bitno
    \insn \x, \y, 10f
    j 11f
10:
    li t4, 1 << \bitno
    or a2, a2, t4
11:
  .endm
  TAKEN beq, a0, a1, 0
  TAKEN beq, a0, a0, 1
  TAKEN bne, a0, a1, 2
  TAKEN bne, a1, a1, 3
  TAKEN blt, a0, a1, 4   /* -1 < 1 signed: taken */
  TAKEN blt, a1, a0, 5
  TAKEN bge, a0, a1, 6
  TAKEN bge, a1, a1, 7   /* equal: taken */
  TAKEN bltu, a0, a1, 8  /* 0xffffffff < 1 unsigned: not taken */
  TAKEN bltu, a1, a0, 9
  TAKEN bgeu, a0, a1, 10
  TAKEN bgeu, a0, a0, 11
  TAKEN blt, a1, a1, 12
  TAKEN bgeu, zero, a1, 13
  SAVE a2, 6

  /* backward branch: 10 iterations */
  li t0, 10
  li t1, 0
4:
  addi t1, t1, 3
  addi t0, t0, -1
  bnez t0, 4b
  SAVE t1, 7

  /* far forward branch over 3000 bytes (B offset beyond +-2 KiB of the 12-bit I range) */
  li t2, 1
  beqz zero, 5f
  .skip 3000
5:
  li t2, 2
  SAVE t2, 8
  /* and back again: a jal with a negative offset */
  li t3, 0
  j 7f
6:
  addi t3, t3, 5
  j 8f
7:
  jal zero, 6b
8:
  SAVE t3, 9
  TEST_PASS
