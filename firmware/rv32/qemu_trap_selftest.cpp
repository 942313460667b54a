// The QEMU check of start.S's trap convention (docs/firmware-rv32.md): exceptions reach fw_trap
// with their cause and address, fw_trap moves mepc past the faulting instruction (2 or 4 bytes)
// and execution goes on after it, and the trap entry gives back every caller-saved register. Ends
// QEMU with status 0 when all of that held, else with the first failed check's code.
#include <stdint.h>

#include "qemu_virt.h"

namespace {

using namespace cpsdrive::fw;

constexpr uint32_t cause_illegal = 2;
constexpr uint32_t cause_breakpoint = 3;

enum fail_code : uint16_t {
  fail_ebreak = 1,     // a 4-byte ebreak did not arrive as one breakpoint at its address
  fail_c_ebreak = 2,   // the same for the 2-byte c.ebreak
  fail_illegal = 3,    // an illegal instruction did not arrive as cause 2
  fail_registers = 4,  // a caller-saved register changed across a trap
  fail_interrupt = 5,  // fw_trap saw an interrupt (none is enabled)
};

volatile uint32_t traps = 0;
volatile uint32_t last_cause = 0;
volatile uint32_t last_epc = 0;

// The instruction's address and a trap count before and after it.
struct probe {
  uint32_t pc;
  uint32_t traps_before;
};

void expect_trap(const probe& p, uint32_t cause, uint16_t code) {
  if (traps != p.traps_before + 1 || last_cause != cause || last_epc != p.pc) qemu_virt::exit_qemu(code);
}

}  // namespace

extern "C" void fw_trap(uint32_t mcause, uint32_t mepc, uint32_t mtval) {
  (void)mtval;
  if ((mcause & 0x80000000u) != 0) qemu_virt::exit_qemu(fail_interrupt);
  traps = traps + 1;
  last_cause = mcause;
  last_epc = mepc;
  // mepc is the faulting instruction: skip it by its length (low bits 11: 4 bytes, else 2).
  const uint16_t low_half = *reinterpret_cast<const volatile uint16_t*>(mepc);
  const uint32_t length = (low_half & 3u) == 3u ? 4u : 2u;
  __asm__ volatile("csrw mepc, %0" : : "r"(mepc + length));
}

int main() {
  probe p{0, traps};
  __asm__ volatile(
      ".option push\n.option norvc\n"
      "auipc %0, 0\n"
      "ebreak\n"
      ".option pop"
      : "=r"(p.pc)
      :
      : "memory");
  p.pc += 4;  // the auipc's own 4 bytes
  expect_trap(p, cause_breakpoint, fail_ebreak);

  p.traps_before = traps;
  __asm__ volatile(
      ".option push\n.option norvc\n"
      "auipc %0, 0\n"
      ".option pop\n"
      "c.ebreak"
      : "=r"(p.pc)
      :
      : "memory");
  p.pc += 4;
  expect_trap(p, cause_breakpoint, fail_c_ebreak);

  p.traps_before = traps;
  __asm__ volatile(
      ".option push\n.option norvc\n"
      "auipc %0, 0\n"
      "unimp\n"
      ".option pop"
      : "=r"(p.pc)
      :
      : "memory");
  p.pc += 4;
  expect_trap(p, cause_illegal, fail_illegal);

  // A distinct value in every register the trap entry saves, a trap (which runs C code that may
  // use any of them), then the xor of each with its value: all zero if all came back.
  register uint32_t differ __asm__("s1");
  __asm__ volatile(
      "li ra, 0x101\n li t0, 0x105\n li t1, 0x106\n li t2, 0x107\n li t3, 0x11c\n li t4, 0x11d\n"
      "li t5, 0x11e\n li t6, 0x11f\n li a0, 0x10a\n li a1, 0x10b\n li a2, 0x10c\n li a3, 0x10d\n"
      "li a4, 0x10e\n li a5, 0x10f\n li a6, 0x110\n li a7, 0x111\n"
      "ebreak\n"
      "xori ra, ra, 0x101\n xori t0, t0, 0x105\n xori t1, t1, 0x106\n xori t2, t2, 0x107\n"
      "xori t3, t3, 0x11c\n xori t4, t4, 0x11d\n xori t5, t5, 0x11e\n xori t6, t6, 0x11f\n"
      "xori a0, a0, 0x10a\n xori a1, a1, 0x10b\n xori a2, a2, 0x10c\n xori a3, a3, 0x10d\n"
      "xori a4, a4, 0x10e\n xori a5, a5, 0x10f\n xori a6, a6, 0x110\n xori a7, a7, 0x111\n"
      "or %0, ra, t0\n or %0, %0, t1\n or %0, %0, t2\n or %0, %0, t3\n or %0, %0, t4\n"
      "or %0, %0, t5\n or %0, %0, t6\n or %0, %0, a0\n or %0, %0, a1\n or %0, %0, a2\n"
      "or %0, %0, a3\n or %0, %0, a4\n or %0, %0, a5\n or %0, %0, a6\n or %0, %0, a7\n"
      : "=r"(differ)
      :
      : "ra", "t0", "t1", "t2", "t3", "t4", "t5", "t6", "a0", "a1", "a2", "a3", "a4", "a5", "a6", "a7",
        "memory");
  if (differ != 0) qemu_virt::exit_qemu(fail_registers);

  qemu_virt::exit_qemu(0);
}
