/* Reset entry and trap entry of every rv32 image (machine mode, rv32imc, no FPU).
 *
 * Reset: gp and sp (top of the RAM budget, board.ld), .data copied from its load image in ROM,
 * .bss zeroed, mtvec set to the trap entry (direct mode), then main(). No static constructors run
 * (the link refuses images that have any). If main returns, the hart sleeps in a wfi loop with
 * interrupts off.
 *
 * Trap: every exception and interrupt enters cpsdrive_trap_entry, which saves the registers the
 * calling convention lets a C function clobber (ra, t0-t6, a0-a7) on the current stack, calls
 *     extern "C" void fw_trap(uint32_t mcause, uint32_t mepc, uint32_t mtval);
 * and returns with mret, to the address in the mepc CSR at that moment. For an interrupt that is
 * where the hart was interrupted. For an exception mepc is the faulting instruction itself, so
 * returning unchanged runs it again: fw_trap that wants to go on past it writes mepc itself
 * (csrw mepc, mepc + 2 or + 4 by the instruction's length). The callee-saved registers are saved
 * by fw_trap as by any function. The hardware clears mstatus.MIE on entry and mret restores it, so
 * fw_trap runs with interrupts off and traps do not nest. Every image defines fw_trap. */

  .section .text.start, "ax", @progbits
  .globl _start
  .type _start, @function
_start:
  /* gp must be set without the linker relaxing the setting itself into a gp-relative access. */
  .option push
  .option norelax
  la gp, __global_pointer$
  .option pop
  la sp, __stack_top

  /* Interrupts stay off until the application enables them. */
  csrci mstatus, 8
  csrw mie, zero

  la t0, __data_load
  la t1, __data_start
  la t2, __data_end
1:
  bgeu t1, t2, 2f
  lw t3, 0(t0)
  sw t3, 0(t1)
  addi t0, t0, 4
  addi t1, t1, 4
  j 1b
2:
  la t1, __bss_start
  la t2, __bss_end
3:
  bgeu t1, t2, 4f
  sw zero, 0(t1)
  addi t1, t1, 4
  j 3b
4:
  /* Direct mode: mtvec's low two bits are 0, which the trap entry's 4-byte alignment gives. */
  la t0, cpsdrive_trap_entry
  csrw mtvec, t0
  call main
  csrci mstatus, 8
5:
  wfi
  j 5b
  .size _start, . - _start

  .text
  .balign 4
  .globl cpsdrive_trap_entry
  .type cpsdrive_trap_entry, @function
cpsdrive_trap_entry:
  /* 16 registers, 64 bytes: the stack stays 16-byte aligned as the ilp32 ABI wants. */
  addi sp, sp, -64
  sw ra, 0(sp)
  sw t0, 4(sp)
  sw t1, 8(sp)
  sw t2, 12(sp)
  sw t3, 16(sp)
  sw t4, 20(sp)
  sw t5, 24(sp)
  sw t6, 28(sp)
  sw a0, 32(sp)
  sw a1, 36(sp)
  sw a2, 40(sp)
  sw a3, 44(sp)
  sw a4, 48(sp)
  sw a5, 52(sp)
  sw a6, 56(sp)
  sw a7, 60(sp)
  csrr a0, mcause
  csrr a1, mepc
  csrr a2, mtval
  call fw_trap
  lw ra, 0(sp)
  lw t0, 4(sp)
  lw t1, 8(sp)
  lw t2, 12(sp)
  lw t3, 16(sp)
  lw t4, 20(sp)
  lw t5, 24(sp)
  lw t6, 28(sp)
  lw a0, 32(sp)
  lw a1, 36(sp)
  lw a2, 40(sp)
  lw a3, 44(sp)
  lw a4, 48(sp)
  lw a5, 52(sp)
  lw a6, 56(sp)
  lw a7, 60(sp)
  addi sp, sp, 64
  mret
  .size cpsdrive_trap_entry, . - cpsdrive_trap_entry
