// The SJA1000 model's registers against the datasheet: power-on state, PeliCAN reset values, the
// registers only reset mode may write, IR's read-to-clear with RI following the FIFO, accesses
// between registers.
#include <catch2/catch.hpp>

#include "sja1000_bench.hpp"

using namespace sja1000_test;

TEST_CASE("sja1000 model powers on in reset mode and BasicCAN", "[sja1000][model]") {
  model_bench b;
  CHECK(b.rd(CDR) == 0x00);  // CAN mode bit 0: BasicCAN
  CHECK(b.rd(MOD) == 0x01);  // the control register's reset request
  CHECK_FALSE(b.can.pelican());
  const auto odd = b.can.stats().odd_accesses;
  b.wr(BTR0, 0x05);  // BasicCAN's other registers are not modelled: counted
  CHECK(b.can.stats().odd_accesses == odd + 1);
  b.wr(CDR, 0x80);
  CHECK(b.can.pelican());
  CHECK(b.rd(CDR) == 0x80);
}

TEST_CASE("sja1000 model has the PeliCAN reset values", "[sja1000][model]") {
  model_bench b;
  b.wr(CDR, 0x80);
  CHECK(b.rd(MOD) == 0x01);
  CHECK(b.rd(CMR) == 0x00);  // write only: reads 0
  CHECK(b.rd(SR) == 0x3C);   // TS, RS (waiting for bus idle), TCS, TBS
  CHECK(b.rd(IR) == 0x00);
  CHECK(b.rd(IER) == 0x00);
  CHECK(b.rd(ALC) == 0x00);
  CHECK(b.rd(ECC) == 0x00);
  CHECK(b.rd(EWLR) == 96);
  CHECK(b.rd(RXERR) == 0);
  CHECK(b.rd(TXERR) == 0);
  CHECK(b.rd(RMC) == 0);
  CHECK(b.rd(RBSA) == 0);
  CHECK_FALSE(b.can.irq().level());
}

TEST_CASE("sja1000 model writes reset-mode-only registers in reset mode only", "[sja1000][model]") {
  model_bench b;
  b.wr(CDR, 0x80);
  b.wr(BTR0, 0x01);
  b.wr(BTR1, 0x2F);
  b.wr(OCR, 0x1A);
  b.wr(EWLR, 50);
  b.wr(RBSA, 7);
  b.wr(TXERR, 3);
  b.wr(RXERR, 4);
  for (unsigned i = 0; i < 4; ++i) {
    b.wr(ACR0 + i, static_cast<std::uint8_t>(0x11 * (i + 1)));
    b.wr(AMR0 + i, static_cast<std::uint8_t>(0xF0 | i));
  }
  b.wr(MOD, 0x0B);  // AFM, LOM, still in reset mode
  CHECK(b.rd(BTR0) == 0x01);
  CHECK(b.rd(BTR1) == 0x2F);
  CHECK(b.rd(OCR) == 0x1A);
  CHECK(b.rd(EWLR) == 50);
  CHECK(b.rd(RBSA) == 7);
  CHECK(b.rd(TXERR) == 3);
  CHECK(b.rd(RXERR) == 4);
  CHECK(b.rd(ACR0 + 2) == 0x33);
  CHECK(b.rd(AMR0 + 3) == 0xF3);
  CHECK(b.rd(MOD) == 0x0B);

  b.wr(MOD, 0x08);  // operating mode: LOM cleared with RM in the same (reset-mode) write
  REQUIRE(b.rd(MOD) == 0x08);
  const auto refused = b.can.stats().refused_writes;
  b.wr(BTR0, 0x3F);
  b.wr(BTR1, 0x00);
  b.wr(OCR, 0x00);
  b.wr(EWLR, 10);
  b.wr(RBSA, 0);
  b.wr(TXERR, 100);
  b.wr(RXERR, 100);
  b.wr(MOD, 0x0A);  // LOM outside reset mode
  b.wr(CDR, 0x00);  // PeliCAN off outside reset mode
  CHECK(b.can.stats().refused_writes == refused + 9);
  CHECK(b.rd(BTR0) == 0x01);
  CHECK(b.rd(BTR1) == 0x2F);
  CHECK(b.rd(OCR) == 0x1A);
  CHECK(b.rd(EWLR) == 50);
  CHECK(b.rd(RBSA) == 7);
  CHECK(b.rd(TXERR) == 3);
  CHECK(b.rd(RXERR) == 4);
  CHECK(b.rd(MOD) == 0x08);
  CHECK(b.rd(CDR) == 0x80);

  // In operating mode addresses 16.. are the TX buffer (write) and the RX window (read): the
  // acceptance registers are out of reach.
  b.wr(ACR0, 0x55);
  CHECK(b.rd(96) == 0x55);    // the TX buffer's RAM mirror
  CHECK(b.rd(ACR0) == 0x00);  // RX window: RAM at RBSA 7, empty
  b.wr(MOD, 0x09);
  CHECK(b.rd(ACR0) == 0x11);
}

TEST_CASE("sja1000 model clears IR on read except RI while frames are in the FIFO", "[sja1000][model]") {
  model_bench b;
  b.start(0xFF);
  const auto f = make_frame(0x123, {1, 2, 3});
  b.load(f);
  b.wr(CMR, 0x10);  // self reception request
  b.after(b.frame_cycles(f));
  REQUIRE(b.can.irq().level());
  CHECK(b.rd(IR) == 0x03);  // RI and TI
  CHECK(b.rd(IR) == 0x01);  // TI gone, RI stays
  CHECK(b.can.irq().level());
  b.wr(IER, 0xFE);  // RI also needs its enable bit
  CHECK(b.rd(IR) == 0x00);
  CHECK_FALSE(b.can.irq().level());
  b.wr(IER, 0xFF);
  CHECK(b.rd(IR) == 0x01);
  b.wr(CMR, 0x04);  // release: the FIFO is empty
  CHECK(b.rd(IR) == 0x00);
  CHECK_FALSE(b.can.irq().level());
}

TEST_CASE("sja1000 model sets interrupt bits only when enabled", "[sja1000][model]") {
  model_bench b;
  b.start(0x00);
  const auto f = make_frame(0x10, {});
  b.load(f);
  b.wr(CMR, 0x10);
  b.after(b.frame_cycles(f));
  CHECK(b.rd(RMC) == 1);
  CHECK(b.rd(IR) == 0x00);
  CHECK_FALSE(b.can.irq().level());
}

TEST_CASE("sja1000 model ignores accesses between registers", "[sja1000][model]") {
  model_bench b;
  std::uint32_t v = 0xDEAD;
  b.bus.read(cpsdrive::fw::board::can_base + 1, 1, &v);
  CHECK(v == 0);
  b.bus.write(cpsdrive::fw::board::can_base + (128u << 2), 0x80, 4);  // beyond CAN address 127
  CHECK(b.can.stats().odd_accesses == 2);
  CHECK(b.rd(CDR) == 0x00);
}

TEST_CASE("sja1000 model sleeps until bus activity wakes it", "[sja1000][model]") {
  model_bench b;
  b.start(0xFF);
  b.wr(MOD, 0x18);  // AFM + sleep
  CHECK(b.rd(MOD) == 0x18);
  b.can.deliver(make_frame(0x55, {9}));
  CHECK(b.rd(MOD) == 0x08);
  CHECK(b.rd(IR) == 0x10);  // WUI
  CHECK(b.rd(RMC) == 0);    // the waking frame is not received
  CHECK(b.can.stats().frames_missed == 1);
  // Refused while an interrupt is pending: a wake-up interrupt at once.
  const auto f = make_frame(0x56, {});
  b.load(f);
  b.wr(CMR, 0x01);
  b.after(b.frame_cycles(f));
  b.wr(MOD, 0x18);
  CHECK(b.rd(MOD) == 0x08);
  CHECK(b.rd(IR) == 0x12);  // TI still pending, WUI
}
