// The AXI GPIO model alone, against PG144: offsets and reset values, direction (TRI) and data, the
// LEDs the host sees, the switches it sets, the input-change interrupt with GIER and IP IER, IP ISR's
// toggle-on-write, channel widths.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "cpsdrive/board/gpio_model.hpp"

using cpsdrive::board::gpio_model;

namespace {

// PG144's offsets, spelled independently of gpio_regs.h.
constexpr std::uint32_t DATA = 0x000, TRI = 0x004, DATA2 = 0x008, TRI2 = 0x00C, GIER = 0x11C, IP_ISR = 0x120,
                        IP_IER = 0x128;

struct fixture {
  gpio_model m;
  std::uint32_t rd(std::uint32_t off) { return m.read(off, 4); }
  void wr(std::uint32_t off, std::uint32_t v) { m.write(off, v, 4); }
};

}  // namespace

TEST_CASE("gpio model reset values", "[gpio][model]") {
  fixture f;
  CHECK(f.rd(DATA) == 0);
  CHECK(f.rd(TRI) == 0xFF);  // all inputs (3-stated) after reset
  CHECK(f.rd(DATA2) == 0);
  CHECK(f.rd(TRI2) == 0xFF);
  CHECK(f.rd(GIER) == 0);
  CHECK(f.rd(IP_ISR) == 0);
  CHECK(f.rd(IP_IER) == 0);
  CHECK(f.m.leds() == 0);
  CHECK_FALSE(f.m.irq().level());
}

TEST_CASE("gpio model drives only the pins configured as outputs", "[gpio][model]") {
  fixture f;
  f.wr(DATA, 0xA5);
  CHECK(f.m.leds() == 0);  // still 3-stated
  f.wr(TRI, 0x0F);         // low nibble inputs, high nibble outputs
  CHECK(f.m.leds() == 0xA0);
  CHECK(f.rd(DATA) == 0xA0);  // inputs read their (undriven) pins
  f.wr(TRI, 0);
  CHECK(f.m.leds() == 0xA5);
  CHECK(f.rd(DATA) == 0xA5);
  f.wr(DATA, 0x1FF);  // 8 bits wide
  CHECK(f.m.leds() == 0xFF);
}

TEST_CASE("gpio model input changes set IP ISR and interrupt only when enabled", "[gpio][model]") {
  fixture f;
  f.m.set_inputs(0x01);
  CHECK(f.rd(DATA2) == 0x01);
  CHECK(f.rd(IP_ISR) == 0x2);  // latched although nothing is enabled
  CHECK_FALSE(f.m.irq().level());
  f.wr(IP_IER, 0x2);
  CHECK_FALSE(f.m.irq().level());  // GIER still off
  f.wr(GIER, 0x80000000u);
  CHECK(f.m.irq().level());
  f.wr(IP_ISR, 0x2);  // toggle on write: clears the set bit
  CHECK(f.rd(IP_ISR) == 0);
  CHECK_FALSE(f.m.irq().level());
  f.m.set_inputs(0x01);  // no change: no event
  CHECK(f.rd(IP_ISR) == 0);
  f.m.set_inputs(0x00);  // a release is a change too
  CHECK(f.rd(IP_ISR) == 0x2);
  f.wr(IP_ISR, 0x2);
  f.wr(IP_ISR, 0x2);  // writing 1 to a clear bit sets it (toggle), raising the interrupt
  CHECK(f.rd(IP_ISR) == 0x2);
  CHECK(f.m.irq().level());
  f.wr(IP_ISR, 0x2);
  f.wr(IP_IER, 0xFFFFFFFFu);
  CHECK(f.rd(IP_IER) == 0x3);
  f.wr(GIER, 0xFFFFFFFFu);
  CHECK(f.rd(GIER) == 0x80000000u);
}

TEST_CASE("gpio model watches only the channel-2 pins configured as inputs", "[gpio][model]") {
  fixture f;
  f.wr(TRI2, 0xFE);   // bit 0 an output
  f.wr(DATA2, 0x00);  // driving 0
  f.m.set_inputs(0x01);
  CHECK(f.rd(IP_ISR) == 0);
  CHECK(f.rd(DATA2) == 0x00);  // an output pin reads the output register
  f.m.set_inputs(0x03);
  CHECK(f.rd(IP_ISR) == 0x2);
  CHECK(f.rd(DATA2) == 0x02);
  f.m.set_inputs(0x1FF);  // bits above the width are not pins
  CHECK(f.m.inputs() == 0xFF);
}

TEST_CASE("gpio model reset keeps the host's pins and clears the registers", "[gpio][model]") {
  fixture f;
  f.wr(TRI, 0);
  f.wr(DATA, 0x3C);
  f.m.set_inputs(0x81);
  f.m.reset();
  CHECK(f.m.leds() == 0);
  CHECK(f.rd(IP_ISR) == 0);
  CHECK(f.rd(DATA2) == 0x81);
}

TEST_CASE("gpio model widths and narrow accesses", "[gpio][model]") {
  gpio_model wide(32, 3);
  wide.write(TRI, 0, 4);
  wide.write(DATA, 0xFFFFFFFFu, 4);
  CHECK(wide.leds() == 0xFFFFFFFFu);
  CHECK(wide.read(TRI2, 4) == 0x7);
  CHECK(wide.read(DATA, 1) == 0);
  wide.write(DATA, 0, 2);
  CHECK(wide.leds() == 0xFFFFFFFFu);
  CHECK(wide.bad_accesses() == 2);
  CHECK_THROWS_AS(gpio_model(0, 8), std::invalid_argument);
  CHECK_THROWS_AS(gpio_model(8, 33), std::invalid_argument);
}
