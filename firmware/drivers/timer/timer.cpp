// cpsdrive::fw the AXI Timer driver (timer.h): the periodic tick on counter 0, the free-running cycle
// counter on counter 1 and its 64-bit extension.
#include "cpsdrive/fw/drivers/timer.h"

#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {
namespace {

constexpr uint32_t tick_run = timer_tcsr_udt | timer_tcsr_arht | timer_tcsr_enit | timer_tcsr_ent;
constexpr uint32_t free_run = timer_tcsr_arht | timer_tcsr_ent;  // counting up, no interrupt

// Loads TLR into the counter (LOAD held for one write, as PG079's start sequence has it), then
// writes the running control word (LOAD clear). TINT in the first write drops a stale interrupt.
void load_and_start(uint32_t tcsr, uint32_t tlr_reg, uint32_t tlr, uint32_t ctrl) {
  hal::write32(tcsr, 0);
  hal::write32(tlr_reg, tlr);
  hal::write32(tcsr, timer_tcsr_load | timer_tcsr_tint);
  hal::write32(tcsr, ctrl);
}

}  // namespace

bool timer_init(timer* t, uint32_t base, uint32_t tick_cycles, timer_tick_fn on_tick, void* tick_ctx) {
  if (tick_cycles < 2) return false;
  t->base = base;
  t->tick_cycles = tick_cycles;
  t->tick_ctrl = tick_run;
  t->on_tick = on_tick;
  t->tick_ctx = tick_ctx;
  t->ticks = 0;
  t->isr_spurious = 0;
  t->ext_last_low = 0;
  t->ext_high = 0;
  hal::write32(base + timer_reg_tcsr0, timer_tcsr_tint);  // stop the tick, drop its interrupt
  load_and_start(base + timer_reg_tcsr1, base + timer_reg_tlr1, 0, free_run);
  load_and_start(base + timer_reg_tcsr0, base + timer_reg_tlr0, timer_tlr_for_down_period(tick_cycles),
                 tick_run);
  return true;
}

void timer_stop_tick(timer* t) {
  hal::write32(t->base + timer_reg_tcsr0, timer_tcsr_tint);  // ENT and ENIT clear, TINT dropped
}

void timer_start_tick(timer* t) {
  load_and_start(t->base + timer_reg_tcsr0, t->base + timer_reg_tlr0,
                 timer_tlr_for_down_period(t->tick_cycles), t->tick_ctrl);
}

uint32_t timer_now_cycles(timer* t) {
  return hal::read32(t->base + timer_reg_tcr1);
}

uint64_t timer_now64(timer* t) {
  const uint32_t s = hal::irq_save_disable();
  const uint32_t low = hal::read32(t->base + timer_reg_tcr1);
  if (low < t->ext_last_low) ++t->ext_high;
  t->ext_last_low = low;
  const uint64_t now = (static_cast<uint64_t>(t->ext_high) << 32) | low;
  hal::irq_restore(s);
  return now;
}

void timer_isr(timer* t) {
  const uint32_t tcsr = hal::read32(t->base + timer_reg_tcsr0);
  if ((tcsr & timer_tcsr_tint) == 0) {
    ++t->isr_spurious;
    return;
  }
  // The running control word with TINT: clears the interrupt and changes nothing else.
  hal::write32(t->base + timer_reg_tcsr0, t->tick_ctrl | timer_tcsr_tint);
  ++t->ticks;
  (void)timer_now64(t);
  if (t->on_tick != nullptr) t->on_tick(t->tick_ctx);
}

}  // namespace cpsdrive::fw
