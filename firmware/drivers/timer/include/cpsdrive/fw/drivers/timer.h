// cpsdrive::fw the AXI Timer driver (portable): the ECU's time base.
//
// - Counter 0: the periodic tick. Generate mode, counting down, auto reload, interrupt on every
//   rollover: one tick every `tick_cycles` board cycles (fw::board::cpu_hz, one count per cycle).
//   timer_isr acknowledges it (TINT), counts it and calls the application's callback.
// - Counter 1: a free-running 32-bit cycle counter (generate mode, counting up from 0, auto reload,
//   no interrupt): timer_now_cycles reads it; 32-bit differences (timer_elapsed) are wrap-safe for
//   intervals below 2^32 cycles (42.9 s). timer_now64 extends it to 64 bits in software: the high
//   word advances when a read sees the low word smaller than the previous read, so some read must
//   happen at least once per 2^32 cycles; timer_isr reads it on every tick, which guarantees that
//   while the tick runs. (The hardware's reload cycle at the wrap makes the 64-bit count lose one
//   cycle per 2^32: 23 ppt, far below the board's clock tolerance.)
//
// Concurrency: timer_now64 updates the extension with interrupts off (hal::irq_save_disable), so the
// task side and timer_isr can both call it. Freestanding: C headers only, static storage.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/timer_regs.h"

namespace cpsdrive::fw {

inline constexpr uint32_t timer_cycles_per_ms = board::cpu_hz / 1000u;

using timer_tick_fn = void (*)(void* ctx);

struct timer {
  uint32_t base;
  uint32_t tick_cycles;   // the tick period in board cycles
  uint32_t tick_ctrl;     // TCSR0 as the tick runs (what timer_isr writes back with TINT)
  timer_tick_fn on_tick;  // may be null
  void* tick_ctx;
  uint32_t ticks;         // ticks acknowledged by timer_isr (wraps after 49.7 days at 1 ms)
  uint32_t isr_spurious;  // timer_isr calls without TINT0
  uint32_t ext_last_low;  // the 64-bit extension: the last low word read,
  uint32_t ext_high;      // and the high word
};

// Stops both counters, clears their interrupts, starts the free-running counter at 0 and the tick
// with period tick_cycles; on_tick(tick_ctx) runs in timer_isr on every tick (on_tick may be null).
// false (and the hardware untouched) for tick_cycles < 2, which the load register cannot express.
bool timer_init(timer* t, uint32_t base, uint32_t tick_cycles, timer_tick_fn on_tick, void* tick_ctx);

// Stops / restarts the tick (counter 0); the free-running counter is not affected.
void timer_stop_tick(timer* t);
void timer_start_tick(timer* t);

// The free-running 32-bit cycle counter (counter 1).
uint32_t timer_now_cycles(timer* t);

// Cycles from `from` to `to` (two timer_now_cycles values), correct across one 2^32 wrap.
inline uint32_t timer_elapsed(uint32_t from, uint32_t to) {
  return to - from;
}

// The free-running counter extended to 64 bits (see above).
uint64_t timer_now64(timer* t);

// The tick's interrupt service (the intc handler of fw::board::irq_timer): acknowledges TINT0,
// counts the tick, refreshes the 64-bit extension, then calls on_tick.
void timer_isr(timer* t);

}  // namespace cpsdrive::fw
