/* RV32C executed: each compressed instruction (explicit c. mnemonics) and its 32-bit form
   (.option norvc) compute the same value into consecutive result words: results[2k] from the
   compressed form, results[2k + 1] from the 32-bit one. Control transfers record link values and
   pc steps of 2. */
#include "rv32test.h"
  TEST_BEGIN
  .option norvc
  li s0, 0x80000001
  li s1, 0x0f0f00f7
  li a0, 0
  .option rvc
  /* 0, 1: c.li / addi x0-based */
  c.li a0, -32
  SAVE a0, 0
  .option norvc
  addi a0, zero, -32
  SAVE a0, 1
  /* 2, 3: c.addi */
  .option rvc
  c.addi a0, 31
  SAVE a0, 2
  .option norvc
  addi a0, zero, -32
  addi a0, a0, 31
  SAVE a0, 3
  /* 4, 5: c.lui with a negative immediate */
  .option rvc
  c.lui a1, 0xfffe1
  SAVE a1, 4
  .option norvc
  lui a1, 0xfffe1
  SAVE a1, 5
  /* 6, 7: c.addi16sp / c.addi4spn against addi */
  mv t0, sp
  .option rvc
  c.addi16sp sp, -64
  c.addi4spn a2, sp, 1020
  .option norvc
  sub a2, a2, t0
  SAVE a2, 6
  mv sp, t0
  addi sp, sp, -64
  addi a2, sp, 1020
  sub a2, a2, t0
  SAVE a2, 7
  mv sp, t0
  /* 8..13: shifts by 31 on x8 / x9 (the c.srli / c.srai registers) */
  mv a3, s0
  .option rvc
  c.srli s0, 31
  .option norvc
  SAVE s0, 8
  srli s0, a3, 31
  SAVE s0, 9
  mv s0, a3
  .option rvc
  c.srai s0, 31
  .option norvc
  SAVE s0, 10
  srai s0, a3, 31
  SAVE s0, 11
  mv s0, a3
  .option rvc
  c.slli a3, 31
  .option norvc
  SAVE a3, 12
  li a3, 0x80000001
  slli a3, a3, 31
  SAVE a3, 13
  /* 14, 15: c.andi with a negative immediate */
  mv s0, s1
  .option rvc
  c.andi s0, -16
  .option norvc
  SAVE s0, 14
  andi s0, s1, -16
  SAVE s0, 15
  /* 16..23: c.sub, c.xor, c.or, c.and (s0 = 0x80000001, s1 = 0x0f0f00f7) */
  li s0, 0x80000001
  mv a4, s0
  .option rvc
  c.sub a4, s1
  .option norvc
  SAVE a4, 16
  sub a4, s0, s1
  SAVE a4, 17
  mv a4, s0
  .option rvc
  c.xor a4, s1
  .option norvc
  SAVE a4, 18
  xor a4, s0, s1
  SAVE a4, 19
  mv a4, s0
  .option rvc
  c.or a4, s1
  .option norvc
  SAVE a4, 20
  or a4, s0, s1
  SAVE a4, 21
  mv a4, s0
  .option rvc
  c.and a4, s1
  .option norvc
  SAVE a4, 22
  and a4, s0, s1
  SAVE a4, 23
  /* 24..27: c.mv, c.add */
  .option rvc
  c.mv a5, s1
  .option norvc
  SAVE a5, 24
  add a5, zero, s1
  SAVE a5, 25
  .option rvc
  c.add a5, s0
  .option norvc
  SAVE a5, 26
  add a5, s1, s0
  SAVE a5, 27
  /* 28..31: c.sw / c.lw at the largest offset (124), c.swsp / c.lwsp at 252 */
  li s0, 0x13579bdf
  addi a4, s11, 256
  .option rvc
  c.sw s0, 124(a4)
  c.lw a5, 124(a4)
  .option norvc
  SAVE a5, 28
  lw a5, 380(s11)
  SAVE a5, 29
  mv t0, sp
  addi sp, s11, 512
  li a5, 0x2468ace0
  .option rvc
  c.swsp a5, 252(sp)
  c.lwsp a0, 252(sp)
  .option norvc
  SAVE a0, 30
  lw a0, 764(s11)
  SAVE a0, 31
  mv sp, t0
  /* 32, 33: pc steps: auipc, c.nop, auipc = 4 + 2 */
1:
  auipc t0, 0
  .option rvc
  c.nop
  .option norvc
  auipc t1, 0
  sub t1, t1, t0
  SAVE t1, 32
  la t2, 1b
  sub t0, t0, t2
  SAVE t0, 33
  /* 34, 35: c.jal links pc + 2 */
2:
  .option rvc
  c.jal 3f
  .option norvc
  nop
3:
  la t0, 2b
  sub t0, ra, t0
  SAVE t0, 34
  /* 36: c.jalr links pc + 2 and jumps; c.jr returns */
  la t1, 5f
4:
  .option rvc
  c.jalr t1
  .option norvc
  j 6f
5:
  la t0, 4b
  sub t0, ra, t0
  SAVE t0, 36
  .option rvc
  c.jr ra
  .option norvc
6:
  /* 37: c.beqz / c.bnez taken and not taken, forwards and backwards; bit n = branch n taken */
  li a2, 0
  li s0, 0
  li s1, 5
  .option rvc
  c.beqz s0, 7f
  .option norvc
  j 8f
7:
  ori a2, a2, 1
8:
  .option rvc
  c.beqz s1, 9f
  .option norvc
  j 10f
9:
  ori a2, a2, 2
10:
  .option rvc
  c.bnez s1, 11f
  .option norvc
  j 12f
11:
  ori a2, a2, 4
12:
  li s0, 3
13:
  addi a2, a2, 0x100
  addi s0, s0, -1
  .option rvc
  c.bnez s0, 13b
  .option norvc
  SAVE a2, 37
  /* 38: c.j backwards and forwards */
  li a3, 0
  j 15f
14:
  addi a3, a3, 7
  .option rvc
  c.j 16f
  .option norvc
15:
  .option rvc
  c.j 14b
  .option norvc
16:
  SAVE a3, 38
  TEST_PASS
