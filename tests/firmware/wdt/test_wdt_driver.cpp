// The AXI Timebase WDT driver on its model through the hosted processor and the INTC, with the ECU
// board's width (2^22 cycles = 41.9 ms per interval): a watchdog nobody kicks interrupts after one
// interval (wdt_isr records it, the application masks the line and lets it go) and resets after two;
// the next boot sees the watchdog reset once. Kicked, it never resets; a single errant write cannot
// stop it, wdt_stop (both registers) does.
#include <catch2/catch.hpp>

#include "../intc/intc_rig.hpp"
#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "cpsdrive/board/wdt_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/intc.h"
#include "cpsdrive/fw/drivers/wdt.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace fw = cpsdrive::fw;
using cpsdrive::board::board_bus;
using cpsdrive::board::cycles;
using cpsdrive::board::hosted_cpu;
using cpsdrive::board::intc_model;
using cpsdrive::board::wdt_model;

namespace {

constexpr cycles interval = cycles{1} << wdt_model::default_width;
constexpr cycles ms = fw::board::cpu_hz / 1000;

struct board;

// The application's first-stage policy: kick if the main loop showed life since the last first
// stage, otherwise mask the line (its level stays high until the reset) and let the reset come.
struct app {
  board* b;
  bool alive = false;
  unsigned kicked_in_isr = 0;
  unsigned gave_up = 0;
};

struct board : cpsdrive::board::test::intc_rig<wdt_model> {
  wdt_model& wdt = model;  // the ECU's width (default_width = 22)
  fw::wdt w{};
  app a{this};
  cycles reset_at = 0;

  board() : intc_rig(fw::board::wdt_base, fw::board::irq_wdt) {
    wdt.on_reset([this] { reset_at = bus.now(); });
  }

  static void first_stage(void* p) {
    auto* ap = static_cast<app*>(p);
    fw::wdt_isr(&ap->b->w);
    if (ap->alive) {
      fw::wdt_kick(&ap->b->w);
      ap->alive = false;
      ++ap->kicked_in_isr;
    } else {
      fw::intc_disable(&ap->b->ic, fw::board::irq_wdt);
      ++ap->gave_up;
    }
  }

  void boot() {
    fw::intc_init(&ic, fw::board::intc_base);
    fw::wdt_init(&w, fw::board::wdt_base);
    fw::intc_attach(&ic, fw::board::irq_wdt, first_stage, &a);
    fw::intc_enable(&ic, fw::board::irq_wdt);
    fw::hal::irq_enable();
  }

  void sleep_until(cycles end) {
    while (bus.now() < end && !wdt.reset_requested()) {
      cpu.set_max_sleep(end - bus.now());
      cpu.wait_for_interrupt();
    }
  }
};

}  // namespace

TEST_CASE("wdt nobody kicks fires its first stage after one interval and resets after two", "[wdt][driver]") {
  board b;
  cycles started = 0;
  b.cpu.run([&] {
    b.boot();
    CHECK_FALSE(fw::wdt_reset_was_watchdog(&b.w));
    fw::wdt_start(&b.w);
    started = b.bus.now();
    CHECK(fw::wdt_enabled(&b.w));
    b.sleep_until(started + interval - 16);
    CHECK(b.w.first_stage_count == 0);
    b.sleep_until(started + interval + 100);
    CHECK(b.w.first_stage_count == 1);  // recorded once; the line masked, no storm
    CHECK(b.w.first_stage_pending);
    CHECK(b.ic.stats.served[fw::board::irq_wdt] == 1);
    b.sleep_until(started + 3 * interval);
  });
  REQUIRE(b.wdt.reset_requested());
  CHECK(b.a.gave_up == 1);
  // The window started at the write that enabled it, a few accesses before `started`.
  CHECK(b.reset_at <= started + 2 * interval);
  CHECK(b.reset_at + 16 >= started + 2 * interval);
  CHECK(b.w.first_stage_tb == interval + 3u * 4u);  // stamped by the ISR's third access (IVR, TWCSR0, TBR)

  // The board reset the watchdog asked for, then the next boot.
  b.bus.reset_all();
  b.wdt.clear_reset_request();
  b.cpu.run([&] {
    fw::wdt_init(&b.w, fw::board::wdt_base);
    CHECK(fw::wdt_reset_was_watchdog(&b.w));
    CHECK_FALSE(fw::wdt_enabled(&b.w));
    fw::wdt_init(&b.w, fw::board::wdt_base);  // WRS was cleared by the first init
    CHECK_FALSE(fw::wdt_reset_was_watchdog(&b.w));
  });
}

TEST_CASE("wdt kicked by a live application never resets", "[wdt][driver]") {
  board b;
  b.cpu.run([&] {
    b.boot();
    fw::wdt_start(&b.w);
    const cycles end = b.bus.now() + fw::board::cpu_hz;  // one second, 23 intervals
    while (b.bus.now() < end && !b.wdt.reset_requested()) {
      b.a.alive = true;  // the control loop's 10 ms iteration
      b.sleep_until(b.bus.now() + 10 * ms);
    }
  });
  CHECK_FALSE(b.wdt.reset_requested());
  CHECK_FALSE(b.wdt.wrs());
  CHECK(b.a.gave_up == 0);
  // The windows are fixed by the enable: every expiry raises the first stage, the live app kicks.
  CHECK(b.a.kicked_in_isr == fw::board::cpu_hz / interval);
  CHECK(b.w.first_stage_count == b.a.kicked_in_isr);
}

TEST_CASE("wdt kicked from the main loop without its interrupt never resets", "[wdt][driver]") {
  board b;
  b.cpu.run([&] {
    fw::wdt_init(&b.w, fw::board::wdt_base);  // no intc: polled use
    fw::wdt_start(&b.w);
    const cycles end = b.bus.now() + fw::board::cpu_hz;
    while (b.bus.now() < end) {
      b.cpu.spend(10 * ms);
      fw::wdt_kick(&b.w);
    }
  });
  CHECK_FALSE(b.wdt.reset_requested());
  CHECK(b.w.kicks == 100);
}

TEST_CASE("wdt keeps running and resets after a stray write clears one enable", "[wdt][driver]") {
  for (const uint32_t reg : {fw::wdt_reg_twcsr0, fw::wdt_reg_twcsr1}) {
    INFO("stray write of 0 to offset " << reg);
    board b;
    b.cpu.run([&] {
      fw::wdt_init(&b.w, fw::board::wdt_base);
      fw::wdt_start(&b.w);
      fw::hal::write32(fw::board::wdt_base + reg, 0);  // clears EWDT1 (TWCSR0) or EWDT2 (TWCSR1)
      CHECK(fw::wdt_enabled(&b.w));
      b.sleep_until(b.bus.now() + 3 * interval);
    });
    CHECK(b.wdt.reset_requested());
    CHECK(b.wdt.wrs());
  }
}

TEST_CASE("wdt_stop clears both enables and the watchdog stays quiet", "[wdt][driver]") {
  board b;
  b.cpu.run([&] {
    fw::wdt_init(&b.w, fw::board::wdt_base);
    fw::wdt_start(&b.w);
    b.cpu.spend(interval / 2);
    CHECK(fw::wdt_stop(&b.w));
    CHECK_FALSE(fw::wdt_enabled(&b.w));
    CHECK_FALSE(b.w.running);
    b.cpu.spend(3 * interval);
  });
  CHECK_FALSE(b.wdt.enabled());
  CHECK_FALSE(b.wdt.reset_requested());
  CHECK(b.wdt.first_stages() == 0);
}

TEST_CASE("wdt_stop reports a watchdog that an enable-once core keeps running", "[wdt][driver]") {
  board_bus bus;
  wdt_model once(wdt_model::default_width, true);
  bus.map(fw::board::wdt_base, fw::board::periph_window, once);
  hosted_cpu cpu(bus);
  fw::wdt w{};
  cpu.run([&] {
    fw::wdt_init(&w, fw::board::wdt_base);
    fw::wdt_start(&w);
    CHECK_FALSE(fw::wdt_stop(&w));
    CHECK(w.running);
    fw::wdt_kick(&w);  // still kickable
  });
  CHECK(once.enabled());
  CHECK_FALSE(once.wds());
}

TEST_CASE("wdt_start restarts the window of a running watchdog", "[wdt][driver]") {
  board b;
  b.cpu.run([&] {
    fw::wdt_init(&b.w, fw::board::wdt_base);
    fw::wdt_start(&b.w);
    b.cpu.spend(interval - 1000);
    fw::wdt_start(&b.w);  // stop then enable: the timebase restarts, the first expiry moves
    CHECK(fw::wdt_timebase(&b.w) < 100);
    b.cpu.spend(2000);
  });
  CHECK(b.wdt.first_stages() == 0);
}
