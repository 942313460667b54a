// cpsdrive::fw the AXI Timebase WDT driver (wdt.h): boot-time reset cause, the two-register start and
// stop, the kick and the first-stage interrupt.
#include "cpsdrive/fw/drivers/wdt.h"

#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {
namespace {

uint32_t status(const wdt* w) {
  return hal::read32(w->base + wdt_reg_twcsr0) & wdt_twcsr0_status_mask;
}

}  // namespace

void wdt_init(wdt* w, uint32_t base) {
  w->base = base;
  const uint32_t s = status(w);
  w->reset_was_watchdog = (s & wdt_twcsr0_wrs) != 0;
  w->running = (s & (wdt_twcsr0_ewdt1 | wdt_twcsr0_ewdt2)) != 0;
  w->first_stage_pending = false;
  w->first_stage_count = 0;
  w->first_stage_tb = 0;
  w->kicks = 0;
  // Write WRS back as 1 to clear it; EWDT1 is written as it reads, so this changes nothing else.
  if (w->reset_was_watchdog) hal::write32(base + wdt_reg_twcsr0, wdt_twcsr0_wrs | (s & wdt_twcsr0_ewdt1));
}

void wdt_start(wdt* w) {
  // Fully disabled first, so that the enable below zeroes the timebase and the window starts now.
  hal::write32(w->base + wdt_reg_twcsr0, wdt_twcsr0_wds);
  hal::write32(w->base + wdt_reg_twcsr1, 0);
  hal::write32(w->base + wdt_reg_twcsr1, wdt_twcsr1_ewdt2);
  hal::write32(w->base + wdt_reg_twcsr0, wdt_twcsr0_ewdt1 | wdt_twcsr0_wds);
  w->running = true;
  w->first_stage_pending = false;
}

void wdt_kick(wdt* w) {
  hal::write32(w->base + wdt_reg_twcsr0, (w->running ? wdt_twcsr0_ewdt1 : 0u) | wdt_twcsr0_wds);
  w->first_stage_pending = false;
  ++w->kicks;
}

bool wdt_stop(wdt* w) {
  hal::write32(w->base + wdt_reg_twcsr0, wdt_twcsr0_wds);  // EWDT1 clear, WDS dropped
  hal::write32(w->base + wdt_reg_twcsr1, 0);               // EWDT2 clear
  w->running = wdt_enabled(w);
  return !w->running;
}

bool wdt_enabled(wdt* w) {
  return (status(w) & (wdt_twcsr0_ewdt1 | wdt_twcsr0_ewdt2)) != 0;
}

uint32_t wdt_timebase(wdt* w) {
  return hal::read32(w->base + wdt_reg_tbr);
}

void wdt_isr(wdt* w) {
  if ((status(w) & wdt_twcsr0_wds) == 0) return;
  ++w->first_stage_count;
  w->first_stage_tb = wdt_timebase(w);
  w->first_stage_pending = true;
}

}  // namespace cpsdrive::fw
