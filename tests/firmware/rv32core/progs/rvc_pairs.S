/* Not executed: pairs of (16-bit compressed instruction, the 32-bit instruction it stands for),
 6 bytes each from 0x80000004, ended by a zero pair. test_rv32_compressed.cpp checks that
 rv32::expand_compressed gives the assembler's 32-bit encoding for every one. Displacements are
 written as .+N so that both forms encode the same one. */
  .option norelax
  .section .text.start, "ax"
  .globl _start
_start:
  .option norvc
  j end
  .option rvc
  c.addi4spn a0, sp, 4
  .option norvc
  addi a0, sp, 4
  .option rvc
  c.addi4spn s1, sp, 1020
  .option norvc
  addi s1, sp, 1020
  .option rvc
  c.lw a5, 124(s0)
  .option norvc
  lw a5, 124(s0)
  .option rvc
  c.lw s1, 4(a5)
  .option norvc
  lw s1, 4(a5)
  .option rvc
  c.sw a0, 64(a1)
  .option norvc
  sw a0, 64(a1)
  .option rvc
  c.sw s0, 0(a5)
  .option norvc
  sw s0, 0(a5)
  .option rvc
  c.nop
  .option norvc
  addi zero, zero, 0
  .option rvc
  c.addi a0, -1
  .option norvc
  addi a0, a0, -1
  .option rvc
  c.addi t6, 31
  .option norvc
  addi t6, t6, 31
  .option rvc
  c.jal .+2046
  .option norvc
  jal ra, .+2046
  .option rvc
  c.jal .-2048
  .option norvc
  jal ra, .-2048
  .option rvc
  c.li a0, -32
  .option norvc
  addi a0, zero, -32
  .option rvc
  c.li t0, 31
  .option norvc
  addi t0, zero, 31
  .option rvc
  c.addi16sp sp, -512
  .option norvc
  addi sp, sp, -512
  .option rvc
  c.addi16sp sp, 496
  .option norvc
  addi sp, sp, 496
  .option rvc
  c.lui a0, 1
  .option norvc
  lui a0, 1
  .option rvc
  c.lui t0, 0xfffe0
  .option norvc
  lui t0, 0xfffe0
  .option rvc
  c.lui s1, 0x1f
  .option norvc
  lui s1, 0x1f
  .option rvc
  c.srli a0, 1
  .option norvc
  srli a0, a0, 1
  .option rvc
  c.srli s1, 31
  .option norvc
  srli s1, s1, 31
  .option rvc
  c.srai a5, 31
  .option norvc
  srai a5, a5, 31
  .option rvc
  c.srai s0, 7
  .option norvc
  srai s0, s0, 7
  .option rvc
  c.andi a0, -32
  .option norvc
  andi a0, a0, -32
  .option rvc
  c.andi s1, 31
  .option norvc
  andi s1, s1, 31
  .option rvc
  c.sub a0, a1
  .option norvc
  sub a0, a0, a1
  .option rvc
  c.xor s0, a5
  .option norvc
  xor s0, s0, a5
  .option rvc
  c.or a2, a3
  .option norvc
  or a2, a2, a3
  .option rvc
  c.and a4, s1
  .option norvc
  and a4, a4, s1
  .option rvc
  c.j .-2048
  .option norvc
  jal zero, .-2048
  .option rvc
  c.j .+100
  .option norvc
  jal zero, .+100
  .option rvc
  c.beqz a0, .+254
  .option norvc
  beq a0, zero, .+254
  .option rvc
  c.beqz s1, .-256
  .option norvc
  beq s1, zero, .-256
  .option rvc
  c.bnez a5, .+8
  .option norvc
  bne a5, zero, .+8
  .option rvc
  c.bnez s0, .-2
  .option norvc
  bne s0, zero, .-2
  .option rvc
  c.slli a0, 1
  .option norvc
  slli a0, a0, 1
  .option rvc
  c.slli t6, 31
  .option norvc
  slli t6, t6, 31
  .option rvc
  c.lwsp ra, 0(sp)
  .option norvc
  lw ra, 0(sp)
  .option rvc
  c.lwsp a0, 252(sp)
  .option norvc
  lw a0, 252(sp)
  .option rvc
  c.jr ra
  .option norvc
  jalr zero, 0(ra)
  .option rvc
  c.jr t6
  .option norvc
  jalr zero, 0(t6)
  .option rvc
  c.mv a0, a1
  .option norvc
  add a0, zero, a1
  .option rvc
  c.mv t6, s0
  .option norvc
  add t6, zero, s0
  .option rvc
  c.ebreak
  .option norvc
  ebreak
  .option rvc
  c.jalr a0
  .option norvc
  jalr ra, 0(a0)
  .option rvc
  c.jalr t6
  .option norvc
  jalr ra, 0(t6)
  .option rvc
  c.add a0, a1
  .option norvc
  add a0, a0, a1
  .option rvc
  c.add s1, t6
  .option norvc
  add s1, s1, t6
  .option rvc
  c.swsp ra, 0(sp)
  .option norvc
  sw ra, 0(sp)
  .option rvc
  c.swsp t6, 252(sp)
  .option norvc
  sw t6, 252(sp)
  .half 0
  .word 0
end:
  li t6, 0x100000
  li t5, 0x5555
  sw t5, 0(t6)
1:
  j 1b
