// cpsdrive::fw the AXI Timebase WDT driver (portable, legacy mode): the ECU's watchdog.
//
// The core (PG128) counts a free-running timebase, zeroed when the watchdog is enabled from the
// fully disabled state, and expires every 2^width cycles of it (width is a build parameter of the
// core; the ECU board uses 22: 41.9 ms at 100 MHz). An expiry with WDS clear sets WDS and raises
// the interrupt (level: the interrupt output is WDS). An expiry with WDS still set is the second
// one: the core asserts its reset output and sets WRS, which survives that reset. Kicking clears
// WDS; it does not restart the interval (the windows stay where the enable put them), so a kick
// must land between every two expiries, i.e. at least once per 2^width cycles. A missed window is
// reported by the interrupt, and the reset follows one interval later.
//
// The watchdog runs while EWDT1 (TWCSR0) or EWDT2 (TWCSR1) is set; stopping it takes clearing both,
// two writes to two registers (one errant write cannot disable it). wdt_start writes both.
//
// wdt_isr is the first stage: it records the event and leaves the decision to the application,
// which either kicks (the system is alive: WDS drops and with it the interrupt) or lets the reset
// come; in that case it must also mask fw::board::irq_wdt at the INTC, since the level stays high
// until the reset. Freestanding: C headers only, static storage.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/drivers/wdt_regs.h"

namespace cpsdrive::fw {

struct wdt {
  uint32_t base;
  bool reset_was_watchdog;     // WRS as wdt_init found it (this boot follows a watchdog reset)
  bool running;                // started by wdt_start and not stopped
  bool first_stage_pending;    // wdt_isr saw WDS; cleared by wdt_kick
  uint32_t first_stage_count;  // wdt_isr calls that found WDS set
  uint32_t first_stage_tb;     // the timebase when the last of them ran
  uint32_t kicks;
};

// At boot: records WRS (wdt_reset_was_watchdog) and clears it, so the next boot's answer is about
// the next reset. Leaves the watchdog itself as it is (a reset leaves it disabled).
void wdt_init(wdt* w, uint32_t base);

// Starts a fresh watchdog: stops it (both enables clear), then sets EWDT2 and EWDT1; the first
// write that enables it zeroes the timebase, so the first expiry is 2^width cycles from here.
void wdt_start(wdt* w);

// Clears WDS (keeping EWDT1 as wdt_start set it, never writing WRS) and first_stage_pending.
void wdt_kick(wdt* w);

// Clears EWDT1 and EWDT2 (and WDS). true if the watchdog reads stopped afterwards; false when the
// core keeps it running (a core built "enable once" cannot be stopped but by a reset).
bool wdt_stop(wdt* w);

// Whether this boot follows a watchdog reset (WRS at wdt_init).
inline bool wdt_reset_was_watchdog(const wdt* w) {
  return w->reset_was_watchdog;
}

// Whether the core is counting (EWDT1 or EWDT2, as TWCSR0 shows them).
bool wdt_enabled(wdt* w);

// The timebase register (cycles since the enable that zeroed it, or since reset).
uint32_t wdt_timebase(wdt* w);

// The first-stage interrupt service (the intc handler of fw::board::irq_wdt): when WDS is set,
// counts the event, stamps it with the timebase and sets first_stage_pending. It does not kick.
void wdt_isr(wdt* w);

}  // namespace cpsdrive::fw
