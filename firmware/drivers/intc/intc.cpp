// cpsdrive::fw the AXI INTC driver (intc.h): initialisation, per-line handlers and the ordered,
// acknowledge-after-handler dispatch loop.
#include "cpsdrive/fw/drivers/intc.h"

#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {
namespace {

uint32_t line_bit(unsigned line) {
  return 1u << line;
}

}  // namespace

void intc_init(intc* c, uint32_t base) {
  *c = intc{};
  c->base = base;
  hal::write32(base + intc_reg_ier, 0);
  // Everything latched so far (before this boot, or before HIE) is stale: drop it.
  hal::write32(base + intc_reg_iar, 0xFFFFFFFFu);
  hal::write32(base + intc_reg_mer, intc_mer_me | intc_mer_hie);
}

bool intc_attach(intc* c, unsigned line, intc_handler_fn fn, void* ctx) {
  if (line >= intc_lines || fn == nullptr) return false;
  intc_disable(c, line);
  c->vectors[line].fn = fn;
  c->vectors[line].ctx = ctx;
  return true;
}

void intc_enable(intc* c, unsigned line) {
  if (line < intc_lines) hal::write32(c->base + intc_reg_sie, line_bit(line));
}

void intc_disable(intc* c, unsigned line) {
  if (line < intc_lines) hal::write32(c->base + intc_reg_cie, line_bit(line));
}

uint32_t intc_enabled_mask(intc* c) {
  return hal::read32(c->base + intc_reg_ier);
}

void intc_dispatch(intc* c) {
  unsigned services = 0;
  for (;;) {
    const uint32_t vector = hal::read32(c->base + intc_reg_ivr);
    if (vector >= intc_lines) break;  // intc_ivr_none: nothing enabled is pending
    const intc_vector& v = c->vectors[vector];
    if (v.fn != nullptr) {
      v.fn(v.ctx);
      ++c->stats.served[vector];
    } else {
      // Nobody will quiet this source: keep it from holding the processor in the trap.
      intc_disable(c, vector);
      ++c->stats.unhandled;
    }
    // After the handler: a level source it quieted stays acknowledged, one still active re-latches.
    hal::write32(c->base + intc_reg_iar, line_bit(vector));
    if (++services >= intc_dispatch_limit) {
      ++c->stats.limit_hits;
      break;
    }
  }
  if (services == 0) ++c->stats.spurious;
}

}  // namespace cpsdrive::fw
