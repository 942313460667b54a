// The AXI Timer model alone, against PG079: offsets and reset values, LOAD, counting up and down,
// the generate-mode period (TLR + 2 down, 0xFFFFFFFF - TLR + 2 up) with auto reload, hold at the
// terminal count without it, TINT write-1-to-clear and the interrupt output, ENALL, TLR changes
// while running, and next_event.
#include <catch2/catch.hpp>

#include "cpsdrive/board/timer_model.hpp"

using cpsdrive::board::cycles;
using cpsdrive::board::never;
using cpsdrive::board::timer_model;

namespace {

// PG079's offsets and TCSR bits, spelled independently of timer_regs.h.
constexpr std::uint32_t TCSR0 = 0x00, TLR0 = 0x04, TCR0 = 0x08, TCSR1 = 0x10, TLR1 = 0x14, TCR1 = 0x18;
constexpr std::uint32_t MDT = 1u << 0, UDT = 1u << 1, ARHT = 1u << 4, LOAD = 1u << 5, ENIT = 1u << 6,
                        ENT = 1u << 7, TINT = 1u << 8, ENALL = 1u << 10;

struct fixture {
  timer_model m;
  std::uint32_t rd(std::uint32_t off) { return m.read(off, 4); }
  void wr(std::uint32_t off, std::uint32_t v) { m.write(off, v, 4); }
  void at(cycles t) { m.advance_to(t); }
  // PG079's start sequence: TLR, LOAD, then the control word without LOAD.
  void start(unsigned n, std::uint32_t tlr, std::uint32_t ctrl) {
    wr(n * 0x10 + TLR0, tlr);
    wr(n * 0x10 + TCSR0, LOAD);
    wr(n * 0x10 + TCSR0, ctrl);
  }
};

}  // namespace

TEST_CASE("timer model reset values", "[timer][model]") {
  fixture f;
  for (std::uint32_t off : {TCSR0, TLR0, TCR0, TCSR1, TLR1, TCR1}) CHECK(f.rd(off) == 0);
  f.at(1000);
  CHECK(f.rd(TCR0) == 0);  // not enabled: does not count
  CHECK_FALSE(f.m.irq().level());
  CHECK(f.m.next_event() == never);
}

TEST_CASE("timer model LOAD holds the counter at TLR and ENT runs it up or down", "[timer][model]") {
  fixture f;
  f.wr(TLR0, 500);
  f.wr(TCSR0, LOAD | ENT);  // LOAD wins over ENT: held
  f.at(100);
  CHECK(f.rd(TCR0) == 500);
  f.wr(TLR0, 600);  // while LOAD is set the counter follows TLR
  CHECK(f.rd(TCR0) == 600);
  f.wr(TCSR0, UDT | ENT);
  f.at(110);
  CHECK(f.rd(TCR0) == 590);
  f.wr(TCSR0, UDT);  // ENT clear: stops and holds
  f.at(200);
  CHECK(f.rd(TCR0) == 590);
  f.wr(TCSR0, ENT);  // up from where it stopped
  f.at(205);
  CHECK(f.rd(TCR0) == 595);
  f.wr(TCR0, 7);  // read-only
  CHECK(f.rd(TCR0) == 595);
}

TEST_CASE("timer model generate mode counting down reloads every TLR plus 2 cycles", "[timer][model]") {
  fixture f;
  f.at(1000);
  f.start(0, 10, UDT | ARHT | ENIT | ENT);  // runs from t = 1000 at 10
  f.at(1010);
  CHECK(f.rd(TCR0) == 0);
  CHECK((f.rd(TCSR0) & TINT) == 0);
  CHECK(f.m.next_event() == 1011);
  f.at(1011);  // the rollover cycle
  CHECK(f.rd(TCR0) == 0xFFFFFFFFu);
  CHECK((f.rd(TCSR0) & TINT) != 0);
  CHECK(f.m.irq().level());
  CHECK(f.m.next_event() == never);  // already interrupting
  f.at(1012);
  CHECK(f.rd(TCR0) == 10);               // reloaded
  f.wr(TCSR0, UDT | ARHT | ENIT | ENT);  // writing TINT as 0 does not clear it
  CHECK((f.rd(TCSR0) & TINT) != 0);
  f.wr(TCSR0, UDT | ARHT | ENIT | ENT | TINT);
  CHECK((f.rd(TCSR0) & TINT) == 0);
  CHECK_FALSE(f.m.irq().level());
  CHECK(f.m.next_event() == 1011 + 12);
  f.at(1011 + 12 * 100);
  CHECK(f.m.rollovers(0) == 101);
  CHECK(f.rd(TCR0) == 0xFFFFFFFFu);
}

TEST_CASE("timer model generate mode counting up reloads every 0xFFFFFFFF minus TLR plus 2 cycles",
          "[timer][model]") {
  fixture f;
  f.start(1, 0xFFFFFF00u, ARHT | ENT);  // up, no interrupt enable
  f.at(0xFF);
  CHECK(f.rd(TCR1) == 0xFFFFFFFFu);
  f.at(0x100);  // rollover: 0, TINT set, but ENIT is clear
  CHECK(f.rd(TCR1) == 0);
  CHECK((f.rd(TCSR1) & TINT) != 0);
  CHECK_FALSE(f.m.irq().level());
  f.at(0x101);
  CHECK(f.rd(TCR1) == 0xFFFFFF00u);
  f.at(0x100 + 0x101 * 3);
  CHECK(f.m.rollovers(1) == 4);
}

TEST_CASE("timer model without auto reload holds at the terminal count", "[timer][model]") {
  fixture f;
  f.start(0, 5, UDT | ENIT | ENT);
  f.at(5);
  CHECK(f.rd(TCR0) == 0);
  f.at(6);
  CHECK((f.rd(TCSR0) & TINT) != 0);
  f.at(500);
  CHECK(f.rd(TCR0) == 0);  // held
  CHECK(f.m.rollovers(0) == 1);
  CHECK(f.m.next_event() == never);
  f.wr(TCSR0, UDT | ENIT | ENT | TINT);  // clearing TINT does not restart it
  f.at(600);
  CHECK(f.rd(TCR0) == 0);
  CHECK(f.m.next_event() == never);
  f.start(0, 5, UDT | ENIT | ENT);  // LOAD restarts it
  CHECK(f.m.next_event() == 606);
}

TEST_CASE("timer model interrupt output is the OR of TINT and ENIT of both counters", "[timer][model]") {
  fixture f;
  f.start(0, 3, UDT | ARHT | ENT);  // no ENIT
  f.start(1, 7, UDT | ARHT | ENIT | ENT);
  f.at(4);
  CHECK((f.rd(TCSR0) & TINT) != 0);
  CHECK_FALSE(f.m.irq().level());
  f.at(8);
  CHECK(f.m.irq().level());
  f.wr(TCSR1, UDT | ARHT | ENIT | ENT | TINT);
  CHECK_FALSE(f.m.irq().level());
  f.wr(TCSR0, UDT | ARHT | ENIT | ENT);  // enabling the interrupt with TINT pending raises it
  CHECK(f.m.irq().level());
}

TEST_CASE("timer model ENALL starts both counters and reads back in both", "[timer][model]") {
  fixture f;
  f.wr(TLR0, 100);
  f.wr(TLR1, 200);
  f.wr(TCSR0, LOAD);
  f.wr(TCSR1, LOAD);
  f.wr(TCSR0, UDT);
  f.wr(TCSR1, UDT);
  f.wr(TCSR1, UDT | ENALL);
  CHECK((f.rd(TCSR0) & (ENT | ENALL)) == (ENT | ENALL));
  CHECK((f.rd(TCSR1) & (ENT | ENALL)) == (ENT | ENALL));
  f.at(10);
  CHECK(f.rd(TCR0) == 90);
  CHECK(f.rd(TCR1) == 190);
  f.wr(TCSR0, UDT | ENT);  // ENALL written 0: cleared in both, no counter stops
  CHECK((f.rd(TCSR1) & (ENT | ENALL)) == ENT);
  f.at(20);
  CHECK(f.rd(TCR1) == 180);
}

TEST_CASE("timer model applies a new TLR at the next reload only", "[timer][model]") {
  fixture f;
  f.start(0, 98, UDT | ARHT | ENIT | ENT);  // period 100, first rollover at 99
  f.at(50);
  f.wr(TLR0, 48);  // period 50 from the next reload
  f.at(98);
  CHECK(f.rd(TCR0) == 0);
  CHECK(f.m.next_event() == 99);
  f.at(100);
  CHECK(f.rd(TCR0) == 48);
  f.wr(TCSR0, UDT | ARHT | ENIT | ENT | TINT);
  CHECK(f.m.next_event() == 149);
}

TEST_CASE("timer model capture mode counts without TINT and narrow accesses are refused", "[timer][model]") {
  fixture f;
  f.start(0, 0xFFFFFFF0u, MDT | ENIT | ENT);  // capture mode, up: no capture input modelled
  f.at(0x20);
  CHECK(f.rd(TCR0) == 0x10);  // wrapped freely
  CHECK((f.rd(TCSR0) & TINT) == 0);
  CHECK(f.m.next_event() == never);
  CHECK(f.m.read(TCR0, 2) == 0);
  f.m.write(TLR0, 1, 1);
  CHECK(f.rd(TLR0) == 0xFFFFFFF0u);
  CHECK(f.m.bad_accesses() == 2);
}
