// cpsdrive::fw::hal the processor's own controls: interrupts on and off, wait for interrupt.
// On rv32 these are the machine-mode CSRs (mstatus.MIE) and the wfi instruction. In the hosted
// build they are calls into the emulated board's processor model, which delivers a pending
// interrupt between two register accesses (where a real core could take it between two
// instructions), so a driver's critical sections are exercised for real. Freestanding.
#pragma once

#include <stdint.h>

#if defined(CPSDRIVE_FW_HOSTED)
extern "C" uint32_t cpsdrive_fw_irq_save_disable(void);
extern "C" void cpsdrive_fw_irq_restore(uint32_t state);
extern "C" void cpsdrive_fw_wait_for_interrupt(void);
#endif

namespace cpsdrive::fw::hal {

// Disables interrupts and returns the previous state for irq_restore (nesting-safe).
inline uint32_t irq_save_disable() {
#if defined(CPSDRIVE_FW_HOSTED)
  return cpsdrive_fw_irq_save_disable();
#elif defined(__riscv)
  uint32_t old;
  __asm__ volatile("csrrci %0, mstatus, 8" : "=r"(old) : : "memory");
  return old & 8u;
#else
#error "cpsdrive firmware: no processor support for this target"
#endif
}

inline void irq_restore(uint32_t state) {
#if defined(CPSDRIVE_FW_HOSTED)
  cpsdrive_fw_irq_restore(state);
#elif defined(__riscv)
  if (state & 8u) __asm__ volatile("csrsi mstatus, 8" : : : "memory");
#endif
}

// Enables interrupts (once, at the end of initialisation).
inline void irq_enable() {
  irq_restore(8u);
}

// Sleeps until an interrupt is pending (it may also return early: callers loop).
inline void wait_for_interrupt() {
#if defined(CPSDRIVE_FW_HOSTED)
  cpsdrive_fw_wait_for_interrupt();
#elif defined(__riscv)
  __asm__ volatile("wfi" : : : "memory");
#endif
}

// RAII-free critical section helper for C-style code: `uint32_t s = irq_save_disable(); ...;
// irq_restore(s);`. Kept as two calls so it reads the same in C and C++.

}  // namespace cpsdrive::fw::hal
