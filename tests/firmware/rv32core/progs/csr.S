/* The CSR file through the Zicsr instructions: identification registers, what the WARL fields
   read back, the read / set / clear forms with registers and immediates. Any trap here ends the
   run without the finisher (mtvec = 0 has nothing behind it), which fails the test. */
#include "rv32test.h"
  .option norvc
  TEST_BEGIN
  csrr a0, misa
  SAVE a0, 0
  csrr a0, mhartid
  csrr a1, mvendorid
  or a0, a0, a1
  csrr a1, marchid
  or a0, a0, a1
  csrr a1, mimpid
  or a0, a0, a1
  SAVE a0, 1
  csrr a0, mstatus
  SAVE a0, 2
  li a1, 0x12345678
  csrrw a0, mscratch, a1
  SAVE a0, 3
  csrr a0, mscratch
  SAVE a0, 4
  li a1, 0x0f
  csrrs a0, mscratch, a1
  SAVE a0, 5
  csrr a0, mscratch
  SAVE a0, 6
  li a1, 0xf0
  csrrc a0, mscratch, a1
  csrr a0, mscratch
  SAVE a0, 7
  csrrwi a0, mscratch, 31
  SAVE a0, 8
  csrrsi a0, mscratch, 0 /* no write */
  csrrci a0, mscratch, 1
  csrr a0, mscratch
  SAVE a0, 9
  li a1, 0x80000003
  csrw mepc, a1
  csrr a0, mepc
  SAVE a0, 10
  li a1, 0x80000102
  csrw mtvec, a1
  csrr a0, mtvec
  SAVE a0, 11
  li a1, 0x80000103
  csrw mtvec, a1
  csrr a0, mtvec
  SAVE a0, 12
  csrw mtvec, zero
  li a1, -1
  csrw mie, a1
  csrr a0, mie
  SAVE a0, 13
  csrw mie, zero
  csrw mip, a1
  csrr a0, mip
  SAVE a0, 14
  csrw misa, zero
  csrr a0, misa
  SAVE a0, 15
  csrw mstatus, a1
  csrr a0, mstatus
  SAVE a0, 16
  csrw mstatus, zero
  csrr a0, mhpmcounter3
  csrr a1, mconfigptr
  or a0, a0, a1
  csrr a1, mstatush
  or a0, a0, a1
  SAVE a0, 17
  csrrs a0, mvendorid, zero /* a read-only CSR may be read with the set / clear forms */
  SAVE a0, 18
  li a1, 0x8000000b
  csrw mcause, a1
  csrr a0, mcause
  SAVE a0, 19
  TEST_PASS
