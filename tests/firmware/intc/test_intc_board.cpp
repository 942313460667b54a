// The four AXI parts together as the ECU board wires them (addresses and IRQ lines of board_map.h):
// the timer's tick, the reset switch and the watchdog's first stage dispatched by the INTC driver in
// priority order, with the inputs changing inside the other models (the timer's rollover during a
// sleep, a switch flipped by the host) and the intc's output right after each bus step.
#include <catch2/catch.hpp>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/gpio_model.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "cpsdrive/board/timer_model.hpp"
#include "cpsdrive/board/wdt_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/gpio.h"
#include "cpsdrive/fw/drivers/intc.h"
#include "cpsdrive/fw/drivers/timer.h"
#include "cpsdrive/fw/drivers/wdt.h"
#include "cpsdrive/fw/hal/cpu.h"

namespace fw = cpsdrive::fw;
namespace bd = cpsdrive::board;

namespace {

struct ecu {
  bd::board_bus bus;
  bd::intc_model intc;
  bd::timer_model tmr;
  bd::gpio_model io;
  bd::wdt_model wdt;
  bd::hosted_cpu cpu{bus};

  fw::intc ic{};
  fw::timer t{};
  fw::gpio g{};
  fw::wdt w{};
  std::vector<unsigned> order;  // lines in the order their handlers ran
  unsigned presses = 0;

  ecu() {
    bus.map(fw::board::intc_base, fw::board::periph_window, intc);
    bus.map(fw::board::timer_base, fw::board::periph_window, tmr);
    bus.map(fw::board::gpio_base, fw::board::periph_window, io);
    bus.map(fw::board::wdt_base, fw::board::periph_window, wdt);
    intc.connect(fw::board::irq_timer, &tmr.irq());
    intc.connect(fw::board::irq_gpio, &io.irq());
    intc.connect(fw::board::irq_wdt, &wdt.irq());
    bus.set_settle_hook([this] { intc.update(); });
    cpu.connect_irq(&intc.irq());
    cpu.set_interrupt_handler([this] { fw::intc_dispatch(&ic); });
  }

  static void on_timer(void* p) {
    auto* e = static_cast<ecu*>(p);
    e->order.push_back(fw::board::irq_timer);
    fw::timer_isr(&e->t);
  }
  static void on_tick(void* p) {
    auto* e = static_cast<ecu*>(p);
    fw::wdt_kick(&e->w);  // the 1 ms control step is the sign of life
    fw::gpio_set_leds(&e->g, static_cast<uint8_t>(e->t.ticks));
  }
  static void on_gpio(void* p) {
    auto* e = static_cast<ecu*>(p);
    e->order.push_back(fw::board::irq_gpio);
    fw::gpio_isr(&e->g);
  }
  static void on_wdt(void* p) {
    auto* e = static_cast<ecu*>(p);
    e->order.push_back(fw::board::irq_wdt);
    fw::wdt_isr(&e->w);
    fw::wdt_kick(&e->w);
  }

  void boot() {
    fw::intc_init(&ic, fw::board::intc_base);
    fw::wdt_init(&w, fw::board::wdt_base);
    fw::gpio_init(&g, fw::board::gpio_base);
    REQUIRE(fw::timer_init(&t, fw::board::timer_base, fw::timer_cycles_per_ms, on_tick, this));
    fw::intc_attach(&ic, fw::board::irq_timer, on_timer, this);
    fw::intc_attach(&ic, fw::board::irq_gpio, on_gpio, this);
    fw::intc_attach(&ic, fw::board::irq_wdt, on_wdt, this);
    for (unsigned line : {fw::board::irq_timer, fw::board::irq_gpio, fw::board::irq_wdt}) {
      fw::intc_enable(&ic, line);
    }
    fw::wdt_start(&w);
  }

  void sleep_until(bd::cycles end) {
    while (bus.now() < end) {
      cpu.set_max_sleep(end - bus.now());
      cpu.wait_for_interrupt();
      while (fw::gpio_take_reset_press(&g)) ++presses;
    }
  }
};

}  // namespace

TEST_CASE("intc dispatches the ECU timer gpio and watchdog interrupts in priority order", "[intc][board]") {
  ecu e;
  e.cpu.run([&] {
    e.boot();
    // Interrupts still off: the next tick and a switch press both become pending.
    const bd::cycles t0 = e.bus.now();
    e.io.set_inputs(fw::gpio_reset_switch);
    e.cpu.spend(fw::timer_cycles_per_ms);
    CHECK(e.intc.irq().level());
    CHECK(e.cpu.interrupts_taken() == 0);
    fw::hal::irq_enable();
    REQUIRE(e.order.size() == 2);
    CHECK(e.order[0] == fw::board::irq_timer);  // line 2 before line 5
    CHECK(e.order[1] == fw::board::irq_gpio);
    CHECK(e.cpu.interrupts_taken() == 1);
    e.io.set_inputs(0);
    e.sleep_until(t0 + 200 * fw::timer_cycles_per_ms);
  });
  CHECK(e.t.ticks == 200);
  CHECK(e.presses == 1);
  CHECK(e.io.leds() == 200);
  // Kicked every millisecond, yet the windows are fixed: four expiries in 200 ms (41.9 ms each), each
  // a first stage the application answered with a kick.
  CHECK_FALSE(e.wdt.reset_requested());
  CHECK(e.w.first_stage_count == 4);
  CHECK(e.ic.stats.served[fw::board::irq_timer] == 200);
  CHECK(e.ic.stats.spurious == 0);
  CHECK(e.ic.stats.limit_hits == 0);
}
