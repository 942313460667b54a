/* Synchronous traps. The handler records (mcause, mepc, mtval, mstatus) as four words from
   results[64] per trap and resumes after the trapping instruction (2 or 4 bytes, read back from
   mepc), or at ra after an instruction access fault. results[k] holds the address of the k-th
   trapping instruction, for the test to compare with mepc. */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  la t0, handler
  csrw mtvec, t0
  li s10, RESULTS + 256

  la t3, t0_ill32
  SAVE t3, 0
t0_ill32:
  .word 0x00000053 /* fadd.s: no F extension */
  la t3, t1_ill16
  SAVE t3, 1
t1_ill16:
  .half 0x0000 /* the defined-illegal all-zero parcel */
  .half 0x0001 /* c.nop, to stay 4-byte aligned */
  la t3, t2_rocsr
  SAVE t3, 2
t2_rocsr:
  csrw cycle, zero /* csrrw always writes: cycle is read-only */
  la t3, t3_nocsr
  SAVE t3, 3
t3_nocsr:
  csrr a0, 0x7c0 /* no such CSR */
  la t3, t4_sret
  SAVE t3, 4
t4_sret:
  .word 0x10200073 /* sret: no supervisor mode */
  la t3, t5_ecall
  SAVE t3, 5
t5_ecall:
  ecall
  la t3, t6_ebreak
  SAVE t3, 6
t6_ebreak:
  ebreak
  la t3, t7_cebreak
  SAVE t3, 7
t7_cebreak:
  .option rvc
  c.ebreak
  c.nop
  .option norvc
  li a1, 0x30000000 /* nothing is mapped there */
  li a0, 0x55
  la t3, t8_load
  SAVE t3, 8
t8_load:
  lw a0, 0(a1)
  SAVE a0, 16 /* the faulting load did not write a0: 0x55 */
  la t3, t9_store
  SAVE t3, 9
t9_store:
  sw a0, 4(a1)
  la t3, t10_misload
  SAVE t3, 10
t10_misload:
  lw a0, 1(s11)
  li a2, 0xffff
  la t3, t11_misstore
  SAVE t3, 11
t11_misstore:
  sh a2, 3(s11)
  la t3, t12_fetch
  SAVE t3, 12
t12_fetch:
  jalr ra, 0(a1) /* the fetch at 0x30000000 faults; the handler returns to ra */
  csrsi mstatus, 8 /* MIE = 1 (mie = 0: no interrupt can be taken) */
  la t3, t13_ecall
  SAVE t3, 13
t13_ecall:
  ecall /* the handler sees MPIE = 1, MIE = 0 */
  csrr a0, mstatus
  SAVE a0, 17 /* mret restored MIE */
  csrci mstatus, 8
  SAVE s10, 18 /* 14 traps recorded */
  TEST_PASS

handler:
  csrr t0, mcause
  sw t0, 0(s10)
  csrr t0, mepc
  sw t0, 4(s10)
  csrr t0, mtval
  sw t0, 8(s10)
  csrr t0, mstatus
  sw t0, 12(s10)
  addi s10, s10, 16
  csrr t0, mcause
  li t1, 1
  bne t0, t1, 1f
  csrw mepc, ra
  mret
1:
  csrr t0, mepc
  lhu t1, 0(t0)
  andi t1, t1, 3
  li t2, 3
  addi t0, t0, 2
  bne t1, t2, 2f
  addi t0, t0, 2
2:
  csrw mepc, t0
  mret
