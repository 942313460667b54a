/* minstret / mcycle semantics: a read returns the count before the reading instruction retires;
   a write replaces that instruction's increment; the user aliases read the same counters; time
   is board time (CPI 1, so it advances one per instruction here). */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  csrr a0, minstret
  csrr a1, minstret
  sub a2, a1, a0
  SAVE a2, 0
  csrr a0, minstret
  nop
  nop
  nop
  csrr a1, minstret
  sub a2, a1, a0
  SAVE a2, 1
  csrr a0, mcycle
  csrr a1, mcycle
  sub a2, a1, a0
  SAVE a2, 2
  csrr a0, minstret
  csrr a1, instret
  sub a2, a1, a0
  SAVE a2, 3
  csrr a0, mcycle
  csrr a1, cycle
  sub a2, a1, a0
  SAVE a2, 4
  li t0, 1000
  csrw minstret, t0
  csrr a0, minstret
  SAVE a0, 5
  csrr a1, minstret
  SAVE a1, 6
  csrw mcycle, t0
  csrr a0, mcycle
  SAVE a0, 7
  li t1, 5
  csrw minstreth, t1
  csrr a0, minstreth
  SAVE a0, 8
  csrr a0, minstret
  SAVE a0, 9
  csrw minstreth, zero
  csrr a0, time
  nop
  csrr a1, time
  sub a2, a1, a0
  SAVE a2, 10
  csrr a0, mhpmcounter3
  SAVE a0, 11
  csrr a0, cycleh
  SAVE a0, 12
  TEST_PASS
