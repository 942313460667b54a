// The AXI INTC driver on its model through the hosted processor: initialisation, dispatch of two
// sources in priority order with acknowledge after the handler, a higher-priority source arriving
// during a handler, a level source its handler does not quiet at once, an enabled line without a
// handler, spurious dispatches.
#include <catch2/catch.hpp>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/intc.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"
#include "level_source.hpp"

namespace fw = cpsdrive::fw;
using cpsdrive::board::board_bus;
using cpsdrive::board::hosted_cpu;
using cpsdrive::board::intc_model;
using cpsdrive::test::level_source;

namespace {

constexpr std::uint32_t src_base = 0x44B00000u;  // test sources: one 0x100 window per line
constexpr std::uint32_t src_stride = 0x100u;

// An ECU-like board: the intc at its address, a test source on every line.
struct board {
  board_bus bus;
  intc_model intc;
  level_source src[intc_model::inputs];
  hosted_cpu cpu{bus};
  fw::intc ic{};

  board() {
    bus.map(fw::board::intc_base, fw::board::periph_window, intc);
    for (unsigned n = 0; n < intc_model::inputs; ++n) {
      bus.map(src_base + n * src_stride, src_stride, src[n]);
      intc.connect(n, &src[n].irq());
    }
    bus.set_settle_hook([this] { intc.update(); });
    cpu.connect_irq(&intc.irq());
    cpu.set_interrupt_handler([this] { fw::intc_dispatch(&ic); });
  }
};

// What the handlers saw, in order.
struct trace {
  std::vector<unsigned> order;
  board* b = nullptr;
};

struct line_ctx {
  line_ctx(trace* tr, unsigned n) : t(tr), line(n) {}
  trace* t;
  unsigned line;
  unsigned quiet_after = 1;  // calls until the handler quiets its source
  unsigned calls = 0;
  std::vector<unsigned> raise_in_handler;  // host-side raises of other lines, first call only
};

void quiet_handler(void* p) {
  auto* c = static_cast<line_ctx*>(p);
  c->t->order.push_back(c->line);
  if (++c->calls == 1) {
    for (unsigned other : c->raise_in_handler) c->t->b->src[other].raise();
  }
  if (c->calls >= c->quiet_after) fw::hal::write32(src_base + c->line * src_stride, 1);  // W1C at the source
}

}  // namespace

TEST_CASE("intc_init disables acknowledges and enables the controller", "[intc][driver]") {
  board b;
  b.src[3].raise();  // a stale request from before the boot
  b.cpu.run([&] {
    fw::hal::write32(fw::board::intc_base + fw::intc_reg_ier, 0xFF);
    b.src[3].write(0, 1, 4);  // the source is quiet now, its latch is not
    fw::intc_init(&b.ic, fw::board::intc_base);
    CHECK(fw::hal::read32(fw::board::intc_base + fw::intc_reg_mer) == (fw::intc_mer_me | fw::intc_mer_hie));
    CHECK(fw::intc_enabled_mask(&b.ic) == 0);
    CHECK(fw::hal::read32(fw::board::intc_base + fw::intc_reg_isr) == 0);
  });
  CHECK(b.ic.base == fw::board::intc_base);
}

TEST_CASE("intc dispatches two sources in priority order and acknowledges each after its handler",
          "[intc][driver]") {
  board b;
  trace t{{}, &b};
  line_ctx can{&t, fw::board::irq_can}, gpio{&t, fw::board::irq_gpio};
  b.cpu.run([&] {
    fw::intc_init(&b.ic, fw::board::intc_base);
    REQUIRE(fw::intc_attach(&b.ic, fw::board::irq_gpio, quiet_handler, &gpio));
    REQUIRE(fw::intc_attach(&b.ic, fw::board::irq_can, quiet_handler, &can));
    fw::intc_enable(&b.ic, fw::board::irq_gpio);
    fw::intc_enable(&b.ic, fw::board::irq_can);
    b.src[fw::board::irq_gpio].raise();  // both pending while the processor has interrupts off
    b.src[fw::board::irq_can].raise();
    fw::hal::read32(fw::board::intc_base + fw::intc_reg_isr);  // a bus step: the intc samples
    CHECK(b.cpu.interrupts_taken() == 0);
    fw::hal::irq_enable();
    CHECK(fw::hal::read32(fw::board::intc_base + fw::intc_reg_isr) == 0);
  });
  CHECK(t.order == std::vector<unsigned>{fw::board::irq_can, fw::board::irq_gpio});
  CHECK(b.cpu.interrupts_taken() == 1);  // one trap served both
  CHECK(b.ic.stats.served[fw::board::irq_can] == 1);
  CHECK(b.ic.stats.served[fw::board::irq_gpio] == 1);
  CHECK(b.ic.stats.spurious == 0);
  CHECK_FALSE(b.intc.irq().level());
}

TEST_CASE("intc serves a higher-priority source raised during a handler before a lower one",
          "[intc][driver]") {
  board b;
  trace t{{}, &b};
  line_ctx l1{&t, 1}, l3{&t, 3}, l5{&t, 5};
  l5.raise_in_handler = {3, 1};
  b.cpu.run([&] {
    fw::intc_init(&b.ic, fw::board::intc_base);
    for (line_ctx* c : {&l1, &l3, &l5}) {
      fw::intc_attach(&b.ic, c->line, quiet_handler, c);
      fw::intc_enable(&b.ic, c->line);
    }
    fw::hal::irq_enable();
    b.src[5].raise();
    b.cpu.spend(10);
  });
  CHECK(t.order == std::vector<unsigned>{5, 1, 3});
  CHECK(b.cpu.interrupts_taken() == 1);
}

TEST_CASE("intc serves a level source again while its handler has not quieted it", "[intc][driver]") {
  board b;
  trace t{{}, &b};
  line_ctx slow{&t, fw::board::irq_uart};
  slow.quiet_after = 3;  // the source stays active through two acknowledges
  b.cpu.run([&] {
    fw::intc_init(&b.ic, fw::board::intc_base);
    fw::intc_attach(&b.ic, slow.line, quiet_handler, &slow);
    fw::intc_enable(&b.ic, slow.line);
    fw::hal::irq_enable();
    b.src[slow.line].raise();
    b.cpu.spend(10);
  });
  CHECK(slow.calls == 3);
  CHECK(b.ic.stats.served[slow.line] == 3);
  CHECK(b.ic.stats.limit_hits == 0);
  CHECK(b.intc.isr() == 0);
}

TEST_CASE("intc stops a dispatch at its limit when a source is never quieted", "[intc][driver]") {
  board b;
  trace t{{}, &b};
  line_ctx stuck{&t, fw::board::irq_imu};
  stuck.quiet_after = 1000000;
  b.cpu.run([&] {
    fw::intc_init(&b.ic, fw::board::intc_base);
    fw::intc_attach(&b.ic, stuck.line, quiet_handler, &stuck);
    fw::intc_enable(&b.ic, stuck.line);
    b.src[stuck.line].raise();
    b.cpu.spend(1);
    fw::intc_dispatch(&b.ic);  // called directly, with interrupts off
  });
  CHECK(stuck.calls == fw::intc_dispatch_limit);
  CHECK(b.ic.stats.limit_hits == 1);
}

TEST_CASE("intc disables a pending line that has no handler", "[intc][driver]") {
  board b;
  b.cpu.run([&] {
    fw::intc_init(&b.ic, fw::board::intc_base);
    fw::intc_enable(&b.ic, fw::board::irq_qei);  // enabled by mistake, nobody attached
    fw::hal::irq_enable();
    b.src[fw::board::irq_qei].raise();
    b.cpu.spend(10);
    CHECK(fw::intc_enabled_mask(&b.ic) == 0);
  });
  CHECK(b.ic.stats.unhandled == 1);
  CHECK(b.cpu.interrupts_taken() == 1);
  CHECK_FALSE(b.intc.irq().level());
}

TEST_CASE("intc counts a dispatch with nothing pending as spurious", "[intc][driver]") {
  board b;
  b.cpu.run([&] {
    fw::intc_init(&b.ic, fw::board::intc_base);
    fw::intc_dispatch(&b.ic);
  });
  CHECK(b.ic.stats.spurious == 1);
  for (unsigned n = 0; n < fw::intc_lines; ++n) CHECK(b.ic.stats.served[n] == 0);
}

TEST_CASE("intc_attach refuses a line out of range or a null handler", "[intc][driver]") {
  board b;
  int ctx = 0;
  b.cpu.run([&] {
    fw::intc_init(&b.ic, fw::board::intc_base);
    CHECK_FALSE(fw::intc_attach(&b.ic, fw::intc_lines, quiet_handler, &ctx));
    CHECK_FALSE(fw::intc_attach(&b.ic, 0, nullptr, &ctx));
    CHECK(fw::intc_attach(&b.ic, 0, quiet_handler, &ctx));
  });
}
