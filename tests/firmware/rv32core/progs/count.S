/* A program of exactly 208 instructions up to and including the store that ends it: 1 + 2 x 100
   (the loop) + 3 (a load from memory) + 4 (the finisher store to a peripheral). The test checks
   instret() and cycles() against that count, with and without wait cycles. */
  .option norvc
  .section .text.start, "ax"
  .globl _start
_start:
  li t0, 100
1:
  addi t0, t0, -1
  bnez t0, 1b
  la t4, _start
  lw t3, 0(t4)
  li t1, 0x100000
  li t2, 0x5555
  sw t2, 0(t1)
2:
  j 2b
