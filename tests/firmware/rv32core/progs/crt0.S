/* Start-up of the C test images (the QEMU differential workload, the speed program): stack,
   trap vector, .bss, main; main's return value ends the run through the finisher (0 passes,
   n fails with code n; an unexpected trap fails with code 0x100 + mcause). */
#define FINISHER 0x100000
  .option norvc
  .section .text.start, "ax"
  .globl _start
_start:
  la sp, _stack_top
  la t0, unexpected_trap
  csrw mtvec, t0
  la t0, __bss_start
  la t1, __bss_end
1:
  bgeu t0, t1, 2f
  sw zero, 0(t0)
  addi t0, t0, 4
  j 1b
2:
  call main
finish:
  li t0, FINISHER
  bnez a0, 3f
  li t1, 0x5555
  sw t1, 0(t0)
  j .
3:
  slli a0, a0, 16
  li t1, 0x3333
  or a0, a0, t1
  sw a0, 0(t0)
  j .
  .balign 4
unexpected_trap:
  csrr a0, mcause
  addi a0, a0, 0x100
  j finish
