// The ECU firmware image: the control application (firmware/app/ecu_app) on the board's drivers, for the
// soft core. Runs on the emulated ECU board's rv32 instruction-set model (board/rv32, rv32_ecu) and would
// run on the FPGA's soft core: the same sources as the hosted build, with registers as volatile accesses.
#include <stdint.h>

#include "cpsdrive/fw/app/ecu_app.h"

namespace fw = cpsdrive::fw;

namespace {
constexpr uint32_t mcause_external_interrupt = 0x8000000Bu;
}

// Interrupts: the interrupt controller's dispatch. Exceptions: the firmware has no way to go on from
// an illegal instruction or a bus error, so it stops here with interrupts off; the watchdog, no longer
// kicked, resets the board and the next boot reports WATCHDOG_RESET.
extern "C" void fw_trap(uint32_t mcause, uint32_t mepc, uint32_t mtval) {
  (void)mepc;
  (void)mtval;
  if (mcause == mcause_external_interrupt) {
    fw::ecu_app_irq(fw::ecu_app_instance());
    return;
  }
  for (;;) {
  }
}

int main() {
  // Machine external interrupts (the interrupt controller's output) on; mstatus.MIE follows at the
  // end of ecu_app_init.
  __asm__ volatile("csrs mie, %0" : : "r"(1u << 11));
  fw::ecu_app* a = fw::ecu_app_instance();
  fw::ecu_app_init(a);
  for (;;) {
    fw::ecu_app_poll(a);
    fw::ecu_app_idle(a);
  }
}
