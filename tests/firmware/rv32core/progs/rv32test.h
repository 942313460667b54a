/* tests/firmware/rv32core: what every assembly test image shares. A program stores the values
   under test into the results area (word i at RESULTS + 4 * i, read back by the Catch2 test) and
   ends by writing the SiFive test finisher, as on QEMU's virt board. s11 holds RESULTS throughout. */
#define RESULTS 0x80008000
#define FINISHER 0x100000
#define CONSOLE 0x10000000
#define TRIGGER 0x10001000 /* test-only interrupt source: +0 level now, +4 raise after N cycles */

/* results[idx] = reg */
.macro SAVE reg, idx
  sw \reg, (\idx * 4)(s11)
.endm

.macro TEST_BEGIN
  .section .text.start, "ax"
  .globl _start
_start:
  li s11, RESULTS
.endm

/* Ends the run: 0x5555 to the finisher passes (QEMU exits 0, rv32_core halts). */
.macro TEST_PASS
  li t6, FINISHER
  li t5, 0x5555
  sw t5, 0(t6)
99:
  j 99b
.endm
