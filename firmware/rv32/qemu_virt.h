// QEMU's riscv32 `virt` machine as the rv32 images' stand-in board: the addresses of the devices
// the QEMU self-tests use, the PLIC's machine-mode context of hart 0, and the SiFive test device
// that ends QEMU with an exit status. Verified against qemu-system-riscv32 7.2 by running the
// self-test (docs/firmware-rv32.md); QEMU's hw/riscv/virt.c is where they are defined.
// Freestanding: C headers only; registers through hal.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw::qemu_virt {

// NS16550A, registers 1 byte apart, byte accesses (hal::reg8_window{uart0_base, 0, 1}).
inline constexpr uint32_t uart0_base = 0x10000000u;
inline constexpr uint32_t uart0_irq = 10;  // its PLIC interrupt source

// PLIC (SiFive layout): a 32-bit priority per source, then per context an enable bitmap, a
// threshold and the claim/complete register. Context 0 is hart 0's machine mode.
inline constexpr uint32_t plic_base = 0x0c000000u;
inline constexpr uint32_t plic_priority(uint32_t source) {
  return plic_base + 4u * source;
}
inline constexpr uint32_t plic_m_enable = plic_base + 0x2000u;  // bit n of word n / 32: source n
inline constexpr uint32_t plic_m_threshold = plic_base + 0x200000u;
inline constexpr uint32_t plic_m_claim = plic_base + 0x200004u;  // read: claim; write: complete

// SiFive test device ("sifive,test0"): 0x5555 ends QEMU with status 0, (code << 16) | 0x3333 with
// status `code`.
inline constexpr uint32_t test_device = 0x100000u;

inline constexpr uint32_t mcause_machine_external = 0x8000000Bu;  // interrupt bit | cause 11
inline constexpr uint32_t mie_meie = 1u << 11;

// Routes `source` to hart 0's machine mode at priority 1 over threshold 0 (any nonzero priority
// beats threshold 0; 0 would mean "never").
inline void plic_enable_m(uint32_t source) {
  hal::write32(plic_priority(source), 1u);
  const uint32_t word = plic_m_enable + 4u * (source / 32u);
  hal::write32(word, hal::read32(word) | (1u << (source % 32u)));
  hal::write32(plic_m_threshold, 0u);
}

// Machine external interrupts on in mie (the PLIC's line); mstatus.MIE is hal::irq_enable's.
inline void enable_machine_external_interrupt() {
  __asm__ volatile("csrs mie, %0" : : "r"(mie_meie) : "memory");
}

[[noreturn]] inline void exit_qemu(uint16_t code) {
  hal::write32(test_device, code == 0 ? 0x5555u : (static_cast<uint32_t>(code) << 16) | 0x3333u);
  for (;;) __asm__ volatile("wfi");
}

}  // namespace cpsdrive::fw::qemu_virt
