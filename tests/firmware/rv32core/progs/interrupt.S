/* The machine external interrupt: pending but masked (mstatus.MIE = 0), taken as soon as MIE is
   set, taken in a loop when the line rises later, in vectored mode, and waking wfi with and
   without MIE. The handler records (mcause, mepc, mstatus, mip) as four words from results[64],
   lowers the line and counts in s1. */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  li s10, RESULTS + 256
  li s9, TRIGGER
  li s1, 0
  la t0, handler
  csrw mtvec, t0
  li t0, 0x800
  csrs mie, t0 /* MEIE */
  li t1, 1
  sw t1, 0(s9) /* line high now, with MIE = 0 */
  csrr a0, mip
  SAVE a0, 0
  nop
  SAVE s1, 1 /* not taken */
  la t0, i_after
  SAVE t0, 2
  csrsi mstatus, 8 /* MIE = 1: taken before i_after */
i_after:
  addi s2, s2, 1
  SAVE s1, 3
  csrr a0, mstatus
  SAVE a0, 4
  csrr a0, mip
  SAVE a0, 5

  /* the line rises 200 cycles after this store; the loop is two instructions */
  li s4, 2
  li s3, 0
  li t1, 200
  sw t1, 4(s9)
loop:
  addi s3, s3, 1
  bne s1, s4, loop
  SAVE s3, 6
  la t0, loop
  SAVE t0, 7

  /* vectored: the interrupt enters at base + 4 * 11, an exception at base */
  la t0, vtable
  ori t0, t0, 1
  csrw mtvec, t0
  li t1, 1
  sw t1, 0(s9)
  nop
  SAVE s1, 8
  ecall
  SAVE s5, 9

  /* wfi with MIE = 0: sleeps until the line rises 5000 cycles later, no trap */
  csrci mstatus, 8
  la t0, handler
  csrw mtvec, t0
  li t1, 5000
  sw t1, 4(s9)
  csrr a0, mcycle
  csrr a1, minstret
  wfi
  csrr a2, mcycle
  csrr a3, minstret
  sub a2, a2, a0
  SAVE a2, 10
  sub a3, a3, a1
  SAVE a3, 11
  SAVE s1, 12
  sw zero, 0(s9)

  /* wfi with MIE = 1: the interrupt is taken after wfi retires: mepc = the next instruction */
  li t1, 3000
  sw t1, 4(s9)
  csrsi mstatus, 8
  wfi
w_next:
  nop
  SAVE s1, 13
  la t0, w_next
  SAVE t0, 14
  csrci mstatus, 8
  TEST_PASS

handler:
  csrr t0, mcause
  sw t0, 0(s10)
  csrr t0, mepc
  sw t0, 4(s10)
  csrr t0, mstatus
  sw t0, 8(s10)
  csrr t0, mip
  sw t0, 12(s10)
  addi s10, s10, 16
  sw zero, 0(s9) /* lower the line: the source is served */
  addi s1, s1, 1
  mret

  .balign 64
vtable:
  j vexception /* 0: every exception */
  .rept 10
  j vbad
  .endr
  j handler /* 11: machine external interrupt */
vexception:
  csrr s5, mcause
  csrr t0, mepc
  addi t0, t0, 4
  csrw mepc, t0
  mret
vbad:
  li t6, FINISHER
  li t5, 0x13333 /* fail with code 1: a wrong vector */
  sw t5, 0(t6)
  j vbad
