// The AXI Timer driver on its model through the hosted processor and the INTC: the registers after
// timer_init, the 1 ms tick over one simulated second (count and spacing), stopping the tick, the
// free-running counter's wrap-safe differences, and the 64-bit timestamp across a 32-bit wrap, read
// by the task side and kept up by the tick alone.
#include <catch2/catch.hpp>
#include <vector>

#include "../intc/intc_rig.hpp"
#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "cpsdrive/board/timer_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/intc.h"
#include "cpsdrive/fw/drivers/timer.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace fw = cpsdrive::fw;
using cpsdrive::board::board_bus;
using cpsdrive::board::cycles;
using cpsdrive::board::hosted_cpu;
using cpsdrive::board::intc_model;
using cpsdrive::board::timer_model;

namespace {

struct board : cpsdrive::board::test::intc_rig<timer_model> {
  timer_model& tmr = model;
  fw::timer t{};

  board() : intc_rig(fw::board::timer_base, fw::board::irq_timer) {}

  // The firmware's start-up: the intc, the timer with its tick on the intc, interrupts on.
  void boot(uint32_t tick_cycles, fw::timer_tick_fn on_tick, void* ctx) {
    fw::intc_init(&ic, fw::board::intc_base);
    REQUIRE(fw::timer_init(&t, fw::board::timer_base, tick_cycles, on_tick, ctx));
    fw::intc_attach(
        &ic, fw::board::irq_timer, [](void* p) { fw::timer_isr(static_cast<fw::timer*>(p)); }, &t);
    fw::intc_enable(&ic, fw::board::irq_timer);
    fw::hal::irq_enable();
  }

  // Sleeps until board time `end` without passing it (interrupts are taken on the way).
  void sleep_until(cycles end) {
    while (bus.now() < end) {
      cpu.set_max_sleep(end - bus.now());
      cpu.wait_for_interrupt();
    }
  }
};

struct tick_log {
  fw::timer* t;
  std::vector<uint32_t> stamps;  // timer_now_cycles at each tick
};

void log_tick(void* p) {
  auto* log = static_cast<tick_log*>(p);
  log->stamps.push_back(fw::timer_now_cycles(log->t));
}

}  // namespace

TEST_CASE("timer_init programs the tick and the free-running counter", "[timer][driver]") {
  board b;
  b.cpu.run([&] {
    fw::timer bad{};
    CHECK_FALSE(fw::timer_init(&bad, fw::board::timer_base, 1, nullptr, nullptr));
    CHECK(b.bus.now() == 0);  // refused before any access
    REQUIRE(fw::timer_init(&b.t, fw::board::timer_base, fw::timer_cycles_per_ms, nullptr, nullptr));
  });
  // Down, auto reload, interrupt, running; TLR = period - 2 (PG079's TLR + 2 cycles).
  CHECK(b.tmr.tcsr(0) ==
        (fw::timer_tcsr_udt | fw::timer_tcsr_arht | fw::timer_tcsr_enit | fw::timer_tcsr_ent));
  CHECK(b.tmr.read(fw::timer_reg_tlr0, 4) == 99998u);
  CHECK(b.tmr.tcsr(1) == (fw::timer_tcsr_arht | fw::timer_tcsr_ent));  // up, no interrupt
  CHECK(b.tmr.read(fw::timer_reg_tlr1, 4) == 0);
}

TEST_CASE("timer ticks 1000 times in one simulated second 100000 cycles apart", "[timer][driver]") {
  board b;
  tick_log log{&b.t, {}};
  cycles start = 0;
  b.cpu.run([&] {
    b.boot(fw::timer_cycles_per_ms, log_tick, &log);
    start = b.bus.now();
    b.sleep_until(start + fw::board::cpu_hz);
  });
  CHECK(b.t.ticks == 1000);
  REQUIRE(log.stamps.size() == 1000);
  for (size_t i = 1; i < log.stamps.size(); ++i) {
    INFO("tick " << i);
    CHECK(fw::timer_elapsed(log.stamps[i - 1], log.stamps[i]) == 100000u);
  }
  CHECK(b.ic.stats.served[fw::board::irq_timer] == 1000);
  CHECK(b.t.isr_spurious == 0);
  CHECK(b.tmr.rollovers(0) == 1000);
}

TEST_CASE("timer tick period follows tick_cycles", "[timer][driver]") {
  board b;
  b.cpu.run([&] {
    b.boot(250000, nullptr, nullptr);  // 2.5 ms
    b.sleep_until(b.bus.now() + fw::board::cpu_hz / 10);
  });
  CHECK(b.t.ticks == 40);
}

TEST_CASE("timer_stop_tick stops the interrupts and timer_start_tick resumes them", "[timer][driver]") {
  board b;
  b.cpu.run([&] {
    b.boot(fw::timer_cycles_per_ms, nullptr, nullptr);
    b.sleep_until(b.bus.now() + 10 * fw::timer_cycles_per_ms + 10);
    CHECK(b.t.ticks == 10);
    fw::timer_stop_tick(&b.t);
    b.sleep_until(b.bus.now() + 20 * fw::timer_cycles_per_ms);
    CHECK(b.t.ticks == 10);
    fw::timer_start_tick(&b.t);
    b.sleep_until(b.bus.now() + 5 * fw::timer_cycles_per_ms + 10);
    CHECK(b.t.ticks == 15);
  });
}

TEST_CASE("timer free-running counter counts board cycles with wrap-safe differences", "[timer][driver]") {
  CHECK(fw::timer_elapsed(0xFFFFFF00u, 0x00000100u) == 0x200u);
  CHECK(fw::timer_elapsed(5, 5) == 0);
  board b;
  b.cpu.run([&] {
    REQUIRE(fw::timer_init(&b.t, fw::board::timer_base, fw::timer_cycles_per_ms, nullptr, nullptr));
    const uint32_t a = fw::timer_now_cycles(&b.t);
    b.cpu.spend(12345);
    const uint32_t c = fw::timer_now_cycles(&b.t);
    CHECK(fw::timer_elapsed(a, c) == 12345u + 4u);  // plus the second read's own access time
  });
}

TEST_CASE("timer 64-bit timestamp carries across the 32-bit wrap", "[timer][driver]") {
  board b;
  b.cpu.run([&] {
    REQUIRE(fw::timer_init(&b.t, fw::board::timer_base, fw::timer_cycles_per_ms, nullptr, nullptr));
    const uint64_t t0 = fw::timer_now64(&b.t);
    b.cpu.spend(3000000000u);
    const uint64_t t1 = fw::timer_now64(&b.t);
    b.cpu.spend(3000000000u);  // the low word wraps in here
    const uint64_t t2 = fw::timer_now64(&b.t);
    CHECK(t1 - t0 == 3000000004u);
    CHECK((t1 >> 32) == 0);
    CHECK((t2 >> 32) == 1);
    // One cycle fewer across the wrap: the counter's reload cycle (PG079's + 2) repeats 0.
    CHECK(t2 - t1 == 3000000004u - 1u);
    CHECK(static_cast<uint32_t>(t2) == fw::timer_now_cycles(&b.t) - 4u);
  });
}

TEST_CASE("timer 64-bit extension is kept up by the tick alone across a wrap", "[timer][driver]") {
  board b;
  cycles start = 0;
  uint64_t now64 = 0;
  b.cpu.run([&] {
    b.boot(fw::timer_cycles_per_ms, nullptr, nullptr);
    start = b.bus.now();
    b.sleep_until(start + 45ull * fw::board::cpu_hz);  // 45 s: one wrap at 42.9 s, no task-side read
    now64 = fw::timer_now64(&b.t);
  });
  CHECK(b.t.ticks == 45000);
  CHECK((now64 >> 32) == 1);
  // The counter started a few accesses before `start`; one cycle is lost at the wrap.
  const uint64_t since_start = b.bus.now() - start;
  CHECK(now64 >= since_start);
  CHECK(now64 <= since_start + 64);
}
