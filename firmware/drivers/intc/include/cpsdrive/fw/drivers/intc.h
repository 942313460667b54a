// cpsdrive::fw the AXI INTC driver (portable): the ECU's interrupt dispatch. One handler per input
// line (fw::board::irq, lower number = higher priority), called from the processor's external
// interrupt trap through intc_dispatch.
//
// All the board's sources are level-sensitive (PG099: a level input is latched into ISR while it is
// active), so intc_dispatch acknowledges a line after its handler has run: the handler quiets its
// source first, then the acknowledge clears the latch. A source still active when acknowledged is
// latched again at once (the line stays pending): the dispatch loop serves it again, up to
// intc_dispatch_limit services per call, and a source no handler quiets shows up in the counters.
//
// Concurrency: intc_dispatch runs in the trap (interrupts off). intc_attach, intc_enable and
// intc_disable may run anywhere: enables go through SIE/CIE (one write each, no read-modify-write),
// and a handler is attached while its line is disabled. Freestanding: C headers only, static storage
// (the application owns the intc object and its handler table).
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/intc_regs.h"

namespace cpsdrive::fw {

inline constexpr unsigned intc_lines = board::irq_count;
// Services one intc_dispatch call performs at most before it returns (a level source nobody quiets
// would otherwise keep the trap busy forever; the processor re-enters it while the output is high).
inline constexpr unsigned intc_dispatch_limit = 4u * intc_lines;

using intc_handler_fn = void (*)(void* ctx);

struct intc_vector {
  intc_handler_fn fn;
  void* ctx;
};

struct intc_stats {
  uint32_t served[intc_lines];  // handler calls per line
  uint32_t spurious;            // intc_dispatch calls that found nothing pending
  uint32_t unhandled;           // pending lines without a handler (disabled on sight)
  uint32_t limit_hits;          // intc_dispatch calls that stopped at intc_dispatch_limit
};

struct intc {
  uint32_t base;
  intc_vector vectors[intc_lines];
  intc_stats stats;
};

// Disables every input (IER = 0), acknowledges whatever is latched, clears the handler table and the
// counters, then sets MER = ME | HIE: hardware inputs are latched from here on and the output is live
// (the processor's own interrupt enable stays the application's business).
void intc_init(intc* c, uint32_t base);

// Registers fn(ctx) for `line` with the line disabled (enable it afterwards). false for a line out
// of range or a null fn.
bool intc_attach(intc* c, unsigned line, intc_handler_fn fn, void* ctx);

// Enables / disables one input at the controller (SIE / CIE). Lines out of range are ignored.
void intc_enable(intc* c, unsigned line);
void intc_disable(intc* c, unsigned line);

// The enabled inputs as IER holds them (bit n = line n).
uint32_t intc_enabled_mask(intc* c);

// The trap's body: while IVR names a pending enabled line, call its handler, then acknowledge it
// (IAR), and read IVR again, so a higher-priority line that became pending meanwhile goes next.
// A pending line without a handler is disabled and acknowledged (and counted).
void intc_dispatch(intc* c);

}  // namespace cpsdrive::fw
