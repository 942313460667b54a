// The AXI INTC model alone, against PG099: register offsets and reset values, level inputs latched
// until acknowledged, HIE's software-interrupt mode and write-once rule, SIE/CIE, IVR priority, the
// output line, and sampling of inputs that change inside other models on the same bus.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "level_source.hpp"

using cpsdrive::board::board_bus;
using cpsdrive::board::intc_model;
using cpsdrive::board::irq_line;

namespace {

// PG099's offsets, spelled independently of intc_regs.h.
constexpr std::uint32_t ISR = 0x00, IPR = 0x04, IER = 0x08, IAR = 0x0C, SIE = 0x10, CIE = 0x14, IVR = 0x18,
                        MER = 0x1C;

std::uint32_t rd(intc_model& m, std::uint32_t off) {
  return m.read(off, 4);
}
void wr(intc_model& m, std::uint32_t off, std::uint32_t v) {
  m.write(off, v, 4);
}

}  // namespace

TEST_CASE("intc model reset values", "[intc][model]") {
  intc_model m;
  CHECK(rd(m, ISR) == 0);
  CHECK(rd(m, IPR) == 0);
  CHECK(rd(m, IER) == 0);
  CHECK(rd(m, IVR) == 0xFFFFFFFFu);
  CHECK(rd(m, MER) == 0);
  CHECK_FALSE(m.irq().level());
  // The write-only registers read 0.
  CHECK(rd(m, IAR) == 0);
  CHECK(rd(m, SIE) == 0);
  CHECK(rd(m, CIE) == 0);
}

TEST_CASE("intc model latches a level input only once HIE is set and shows software ISR before",
          "[intc][model]") {
  intc_model m;
  irq_line in3;
  m.connect(3, &in3);
  in3.set(true);
  m.update();
  CHECK(rd(m, ISR) == 0);  // HIE clear: ISR shows what software wrote (nothing)
  wr(m, ISR, 0x05);        // software interrupts for self-test: the write replaces ISR
  CHECK(rd(m, ISR) == 0x05);
  wr(m, ISR, 0x04);
  CHECK(rd(m, ISR) == 0x04);
  in3.set(false);
  wr(m, IAR, 0xFF);  // drops the software bits and what the detector latched meanwhile
  CHECK(rd(m, ISR) == 0);

  wr(m, MER, 0x3);  // ME | HIE
  CHECK(rd(m, MER) == 0x3);
  wr(m, ISR, 0xFF);  // ignored once HIE is set
  CHECK(rd(m, ISR) == 0);
  in3.set(true);
  m.update();
  CHECK(rd(m, ISR) == 0x08);
  // HIE is write-once: writing MER = 0 clears ME only.
  wr(m, MER, 0);
  CHECK(rd(m, MER) == 0x2);
}

TEST_CASE("intc model keeps a latch after the input drops and re-latches an input acknowledged while high",
          "[intc][model]") {
  intc_model m;
  irq_line in1;
  m.connect(1, &in1);
  wr(m, MER, 0x3);
  wr(m, IER, 0x02);
  in1.set(true);
  m.update();
  CHECK(rd(m, IPR) == 0x02);
  CHECK(m.irq().level());
  in1.set(false);
  m.update();
  CHECK(rd(m, ISR) == 0x02);  // latched until acknowledged
  CHECK(m.irq().level());
  wr(m, IAR, 0x02);
  CHECK(rd(m, ISR) == 0);
  CHECK_FALSE(m.irq().level());

  in1.set(true);
  m.update();
  wr(m, IAR, 0x02);  // acknowledged while still active: pending again at once
  CHECK(rd(m, ISR) == 0x02);
  CHECK(m.irq().level());
  in1.set(false);
  wr(m, IAR, 0x02);
  CHECK(rd(m, ISR) == 0);
  CHECK_FALSE(m.irq().level());
}

TEST_CASE("intc model latches disabled inputs and IER SIE CIE gate IPR IVR and the output", "[intc][model]") {
  intc_model m;
  irq_line in2, in5, in6;
  m.connect(2, &in2);
  m.connect(5, &in5);
  m.connect(6, &in6);
  wr(m, MER, 0x3);
  in5.set(true);
  in6.set(true);
  m.update();
  in5.set(false);
  in6.set(false);
  m.update();
  CHECK(rd(m, ISR) == 0x60);  // latched although disabled
  CHECK(rd(m, IPR) == 0);
  CHECK(rd(m, IVR) == 0xFFFFFFFFu);
  CHECK_FALSE(m.irq().level());

  wr(m, SIE, 0x40);
  CHECK(rd(m, IER) == 0x40);
  CHECK(rd(m, IVR) == 6);
  CHECK(m.irq().level());
  wr(m, SIE, 0x20);  // SIE sets without touching other enables
  CHECK(rd(m, IER) == 0x60);
  CHECK(rd(m, IPR) == 0x60);
  CHECK(rd(m, IVR) == 5);  // the lowest-numbered pending enabled input
  in2.set(true);
  m.update();
  CHECK(rd(m, IVR) == 5);  // 2 is latched but not enabled
  wr(m, SIE, 0x04);
  CHECK(rd(m, IVR) == 2);
  wr(m, CIE, 0x24);  // CIE clears exactly the written bits
  CHECK(rd(m, IER) == 0x40);
  CHECK(rd(m, IVR) == 6);

  wr(m, MER, 0x2);  // ME clear: the output drops, the registers stay
  CHECK_FALSE(m.irq().level());
  CHECK(rd(m, IPR) == 0x40);
  wr(m, MER, 0x3);
  CHECK(m.irq().level());
  wr(m, IER, 0xFFFFFFFFu);  // only the 8 inputs exist
  CHECK(rd(m, IER) == 0xFF);
}

TEST_CASE("intc model samples inputs that change inside other models through the bus settle hook",
          "[intc][model]") {
  board_bus bus;
  intc_model m;
  cpsdrive::test::level_source src;
  bus.map(0x41200000u, 0x10000u, m);
  bus.map(0x44000000u, 0x1000u, src);  // mapped above the intc: advanced after it in each step
  m.connect(4, &src.irq());
  std::uint32_t v = 0;
  src.raise_at(1000);
  bus.write(0x41200000u + MER, 0x3, 4);
  bus.write(0x41200000u + SIE, 0x10, 4);
  CHECK(bus.next_event() == 1000);
  // Without the hook the intc sees the source's rise only at its next own access or advance.
  bus.advance_to(1000);
  CHECK_FALSE(m.irq().level());
  bus.read(0x41200000u + IVR, 4, &v);
  CHECK(v == 4);
  CHECK(m.irq().level());
  bus.write(0x44000000u, 1, 4);  // quiet the source (another model's register)
  bus.write(0x41200000u + IAR, 0x10, 4);
  CHECK_FALSE(m.irq().level());

  bus.set_settle_hook([&] { m.update(); });  // as the ECU board wires it
  src.raise_at(2000);
  bus.advance_to(1999);
  CHECK_FALSE(m.irq().level());
  bus.advance_to(2000);    // the source rises inside its advance_to, after the intc's
  CHECK(m.irq().level());  // and the intc has latched it by the end of the step
  CHECK(m.isr() == 0x10);
}

TEST_CASE("intc model refuses narrow accesses and unknown inputs", "[intc][model]") {
  intc_model m;
  CHECK(m.read(IER, 1) == 0);
  m.write(IER, 0xFF, 2);
  CHECK(rd(m, IER) == 0);
  CHECK(m.bad_accesses() == 2);
  irq_line line;
  CHECK_THROWS_AS(m.connect(intc_model::inputs, &line), std::out_of_range);
}

TEST_CASE("intc model reset clears registers but re-latches an active input", "[intc][model]") {
  intc_model m;
  irq_line in0;
  m.connect(0, &in0);
  wr(m, MER, 0x3);
  wr(m, IER, 0x1);
  in0.set(true);
  m.update();
  CHECK(m.irq().level());
  m.reset();
  CHECK(rd(m, MER) == 0);  // HIE cleared by reset only
  CHECK(rd(m, IER) == 0);
  CHECK_FALSE(m.irq().level());
  wr(m, MER, 0x3);
  CHECK(rd(m, ISR) == 0x1);  // the input is still active: latched again
}

TEST_CASE("intc model shows an input latched before HIE once HIE is set", "[intc][model]") {
  intc_model m;
  irq_line in7;
  m.connect(7, &in7);
  in7.set(true);
  m.update();
  in7.set(false);
  m.update();
  CHECK(rd(m, ISR) == 0);  // the detector latched it, but ISR still shows software's value
  wr(m, MER, 0x2);
  CHECK(rd(m, ISR) == 0x80);
}
