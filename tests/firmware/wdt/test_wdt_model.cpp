// The AXI Timebase WDT model alone (legacy mode), against PG128 and the core's behaviour: offsets and
// bits, the timebase, enable by either bit and disable by both, fixed expiry windows, the first stage
// (WDS, interrupt) and the second (reset output, WRS surviving the reset), enable-once.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "cpsdrive/board/wdt_model.hpp"

using cpsdrive::board::cycles;
using cpsdrive::board::never;
using cpsdrive::board::wdt_model;

namespace {

// PG128's offsets and bits, spelled independently of wdt_regs.h.
constexpr std::uint32_t TWCSR0 = 0x0, TWCSR1 = 0x4, TBR = 0x8;
constexpr std::uint32_t EWDT2 = 1u << 0, EWDT1 = 1u << 1, WDS = 1u << 2, WRS = 1u << 3;
constexpr unsigned width = 10;  // 1024-cycle intervals keep the arithmetic readable
constexpr cycles I = cycles{1} << width;

struct fixture {
  wdt_model m{width};
  std::uint32_t rd(std::uint32_t off) { return m.read(off, 4); }
  std::uint32_t status() { return rd(TWCSR0) & 0xFu; }
  void wr(std::uint32_t off, std::uint32_t v) { m.write(off, v, 4); }
  void at(cycles t) { m.advance_to(t); }
};

}  // namespace

TEST_CASE("wdt model power-on state and the free-running timebase", "[wdt][model]") {
  fixture f;
  CHECK(f.status() == 0);
  CHECK(f.rd(TWCSR1) == 0);
  CHECK_FALSE(f.m.irq().level());
  CHECK(f.m.next_event() == never);
  f.at(0x12345);
  CHECK(f.rd(TBR) == 0x12345u);     // counts while the watchdog is disabled
  CHECK(f.rd(TWCSR0) == 0x12340u);  // bits 31:4 of TWCSR0 read the timebase
  f.wr(TBR, 0);                     // read-only
  CHECK(f.rd(TBR) == 0x12345u);
  CHECK_THROWS_AS(wdt_model(7), std::invalid_argument);
  CHECK_THROWS_AS(wdt_model(32), std::invalid_argument);
}

TEST_CASE("wdt model runs while either enable is set and stops only with both clear", "[wdt][model]") {
  fixture f;
  f.at(500);
  f.wr(TWCSR1, EWDT2);  // one enable is enough: the watchdog runs, the timebase restarts
  CHECK(f.status() == EWDT2);
  CHECK(f.m.enabled());
  CHECK(f.rd(TBR) == 0);
  CHECK(f.m.next_event() == 500 + I);
  f.at(600);
  f.wr(TWCSR0, EWDT1);  // already running: no restart of the timebase or the window
  CHECK(f.status() == (EWDT1 | EWDT2));
  CHECK(f.rd(TBR) == 100);
  CHECK(f.m.next_event() == 500 + I);
  f.wr(TWCSR0, 0);  // clearing one enable does not stop it
  CHECK(f.m.enabled());
  CHECK(f.m.next_event() == 500 + I);
  f.wr(TWCSR0, EWDT1);
  f.wr(TWCSR1, 0);
  CHECK(f.m.enabled());
  f.wr(TWCSR0, 0);  // both clear: stopped
  CHECK_FALSE(f.m.enabled());
  CHECK(f.m.next_event() == never);
  f.at(500 + 3 * I);
  CHECK(f.status() == 0);
  CHECK(f.m.first_stages() == 0);
  f.wr(TWCSR0, EWDT2);  // bit 0 of TWCSR0 is read-only: this does not enable
  CHECK_FALSE(f.m.enabled());
}

TEST_CASE("wdt model first expiry sets WDS and the interrupt and the kick clears them", "[wdt][model]") {
  fixture f;
  f.at(100);
  f.wr(TWCSR1, EWDT2);
  f.wr(TWCSR0, EWDT1);
  f.at(100 + I - 1);
  CHECK_FALSE(f.m.wds());
  f.at(100 + I);
  CHECK(f.status() == (WDS | EWDT1 | EWDT2));
  CHECK(f.m.irq().level());
  CHECK(f.m.next_event() == 100 + 2 * I);
  f.at(100 + I + 10);
  f.wr(TWCSR0, EWDT1 | WDS);  // the kick
  CHECK(f.status() == (EWDT1 | EWDT2));
  CHECK_FALSE(f.m.irq().level());
  // The kick does not move the windows: the next expiry is still at 2 I from the enable.
  CHECK(f.m.next_event() == 100 + 2 * I);
  f.at(100 + 2 * I);
  CHECK(f.m.wds());
  CHECK(f.m.first_stages() == 2);
  CHECK_FALSE(f.m.reset_requested());
}

TEST_CASE("wdt model second expiry with WDS set asserts the reset and sets WRS", "[wdt][model]") {
  fixture f;
  int callbacks = 0;
  f.m.on_reset([&] { ++callbacks; });
  f.wr(TWCSR1, EWDT2);
  f.wr(TWCSR0, EWDT1);
  f.at(10 * I);  // far beyond: the first expiry at I, the reset at 2 I, then nothing
  CHECK(f.m.reset_requested());
  CHECK(callbacks == 1);
  CHECK(f.m.resets() == 1);
  CHECK(f.m.first_stages() == 1);
  // The reset output resets the core too: disabled, WDS clear, timebase restarted at 2 I, WRS set.
  CHECK(f.status() == WRS);
  CHECK(f.rd(TBR) == 8 * I);
  CHECK_FALSE(f.m.irq().level());
  CHECK(f.m.next_event() == never);

  f.m.clear_reset_request();
  f.m.reset();  // the board reset the reset output caused: WRS survives it
  CHECK(f.status() == WRS);
  f.wr(TWCSR0, WRS);  // write 1 clears
  CHECK(f.status() == 0);
  f.wr(TWCSR1, EWDT2);
  f.at(11 * I);
  f.m.power_on();
  CHECK(f.status() == 0);
  CHECK_FALSE(f.m.reset_requested());
}

TEST_CASE("wdt model WRS set before a power-on is cleared by it only", "[wdt][model]") {
  fixture f;
  f.wr(TWCSR1, EWDT2);
  f.at(2 * I);
  REQUIRE(f.m.wrs());
  f.wr(TWCSR0, EWDT1 | WDS);  // writing 0 to WRS keeps it
  CHECK(f.m.wrs());
  f.m.power_on();
  CHECK_FALSE(f.m.wrs());
}

TEST_CASE("wdt model built enable-once cannot be stopped", "[wdt][model]") {
  wdt_model m(width, true);
  m.write(TWCSR1, EWDT2, 4);
  m.write(TWCSR1, 0, 4);
  m.write(TWCSR0, 0, 4);
  CHECK(m.enabled());
  CHECK((m.read(TWCSR0, 4) & 0xFu) == EWDT2);
  m.reset();
  CHECK_FALSE(m.enabled());
}

TEST_CASE("wdt model refuses narrow accesses", "[wdt][model]") {
  fixture f;
  f.m.write(TWCSR1, EWDT2, 1);
  CHECK_FALSE(f.m.enabled());
  CHECK(f.m.read(TBR, 2) == 0);
  CHECK(f.m.bad_accesses() == 2);
}
