// The SJA1000 model's transmission against the datasheet: TBS/TS/TCS and TI in bus time set by BTR0
// and BTR1, the bus-free wait after reset mode, self reception and self test, abort and single shot,
// lost arbitration, listen only.
#include <catch2/catch.hpp>

#include "sja1000_bench.hpp"

using namespace sja1000_test;
using cpsdrive::board::can_tx_fault;
using cpsdrive::board::sja1000_frame;

TEST_CASE("sja1000 model transmits in the bit time BTR0 and BTR1 set", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF);
  CHECK(b.can.bit_oscillator_cycles() == 32);  // 16 tq of 2 oscillator periods: 500 kbit/s at 16 MHz
  CHECK(b.can.bit_cycles(1) == cycles_per_bit_500k);
  const auto f = make_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF, 0x01, 0x02, 0x03, 0x04});
  b.load(f);
  const auto t0 = b.now();
  b.wr(CMR, 0x01);
  CHECK(b.rd(SR) == 0x20);  // TS; TBS (locked) and TCS (not completed) clear
  const auto end = t0 + b.frame_cycles(f);
  b.bus.advance_to(end - 1);
  CHECK((b.rd(IR) & 0x02) == 0);
  CHECK(b.wire.frames.empty());
  b.bus.advance_to(end);
  CHECK(b.rd(SR) == 0x0C);  // TBS, TCS
  CHECK(b.rd(IR) == 0x02);  // TI
  REQUIRE(b.wire.frames.size() == 1);
  CHECK(same_frame(b.wire.frames[0].first, f));
  CHECK(b.wire.frames[0].second == end);
  CHECK(b.can.next_event() == cpsdrive::board::never);

  // Half the rate: BRP 1 doubles the time quantum.
  b.wr(MOD, 0x09);
  b.wr(BTR0, 0x01);
  b.wr(MOD, 0x08);
  b.after(11 * 2 * cycles_per_bit_500k);
  b.load(f);
  const auto t1 = b.now();
  b.wr(CMR, 0x01);
  b.bus.advance_to(t1 + 2 * b.frame_cycles(f) - 1);
  CHECK(b.wire.frames.size() == 1);
  b.bus.advance_to(t1 + 2 * b.frame_cycles(f));
  CHECK(b.wire.frames.size() == 2);
}

TEST_CASE("sja1000 model waits for 11 recessive bits after leaving reset mode", "[sja1000][model][tx]") {
  model_bench b;
  b.wr(MOD, 0x01);
  b.wr(CDR, 0x80);
  b.wr(BTR1, 0x1C);
  b.wr(MOD, 0x08);
  const auto t0 = b.now();
  CHECK((b.rd(SR) & 0x30) == 0x30);  // TS and RS: waiting for bus idle
  const auto f = make_frame(0x42, {7});
  b.load(f);
  b.wr(CMR, 0x01);
  b.can.deliver(make_frame(0x99, {1}));  // not synchronised to the bus yet
  CHECK(b.can.stats().frames_missed == 1);
  const auto end = t0 + 11 * cycles_per_bit_500k + b.frame_cycles(f);
  b.bus.advance_to(end - 1);
  CHECK(b.wire.frames.empty());
  b.bus.advance_to(end);
  REQUIRE(b.wire.frames.size() == 1);
  CHECK((b.rd(SR) & 0x30) == 0);
}

TEST_CASE("sja1000 model receives its own frame on self reception", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF);
  const auto f = make_frame(0x321, {5, 6});
  b.load(f);
  b.wr(CMR, 0x10);
  b.after(b.frame_cycles(f));
  CHECK(b.wire.frames.size() == 1);  // on the bus as well
  CHECK(b.rd(RMC) == 1);
  CHECK(same_frame(b.window(), f));
  CHECK(b.rd(IR) == 0x03);
  // TR with SRR ignores SRR.
  b.wr(CMR, 0x04);
  b.load(f);
  b.wr(CMR, 0x11);
  b.after(b.frame_cycles(f));
  CHECK(b.wire.frames.size() == 2);
  CHECK(b.rd(RMC) == 0);
}

TEST_CASE("sja1000 model in self test mode needs no acknowledge", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF, 0x0C);  // AFM + STM
  b.can.fail_transmissions(3, can_tx_fault::no_ack);
  const auto f = make_frame(0x10, {1});
  b.load(f);
  b.wr(CMR, 0x10);
  b.after(b.frame_cycles(f));
  CHECK((b.rd(SR) & 0x0C) == 0x0C);
  CHECK(b.rd(TXERR) == 0);
  CHECK(b.rd(RMC) == 1);
}

TEST_CASE("sja1000 model abort stops the retransmission after the current attempt", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF);
  b.can.fail_transmissions(10, can_tx_fault::bit_error);
  const auto f = make_frame(0x77, {1, 2});
  b.load(f);
  const auto t0 = b.now();
  b.wr(CMR, 0x01);
  b.after(100);
  b.wr(CMR, 0x02);  // AT while the frame is on the bus
  CHECK((b.rd(SR) & 0x04) == 0);
  // The attempt fails at the first data bit; then the 17-bit error frame.
  b.bus.advance_to(t0 + (20 + 17) * cycles_per_bit_500k);
  CHECK((b.rd(SR) & 0x0C) == 0x04);  // TBS released, TCS clear: not transmitted
  CHECK((b.rd(IR) & 0x82) == 0x82);  // TI and BEI
  CHECK(b.rd(TXERR) == 8);
  CHECK(b.can.stats().tx_aborted == 1);
  CHECK(b.can.next_event() == cpsdrive::board::never);
  CHECK(b.wire.frames.empty());
}

TEST_CASE("sja1000 model single shot transmits once", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF);
  b.can.fail_transmissions(10, can_tx_fault::bit_error);
  b.load(make_frame(0x77, {1}));
  b.wr(CMR, 0x03);  // TR + AT
  b.after(1'000'000);
  CHECK(b.rd(TXERR) == 8);
  CHECK(b.can.stats().tx_errors == 1);
  CHECK((b.rd(SR) & 0x0C) == 0x04);
}

TEST_CASE("sja1000 model abort before the frame is on the bus cancels it at once", "[sja1000][model][tx]") {
  model_bench b;
  b.wr(MOD, 0x01);
  b.wr(CDR, 0x80);
  b.wr(BTR1, 0x1C);
  b.wr(IER, 0xFF);
  b.wr(MOD, 0x08);
  b.load(make_frame(0x5, {}));
  b.wr(CMR, 0x01);  // waits for bus idle
  b.wr(CMR, 0x02);
  CHECK((b.rd(SR) & 0x0C) == 0x04);
  CHECK(b.rd(IR) == 0x02);
  b.after(1'000'000);
  CHECK(b.wire.frames.empty());
}

TEST_CASE("sja1000 model locks the TX buffer while a transmission is pending", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF);
  const auto f = make_frame(0x100, {0x11});
  b.load(f);
  b.wr(CMR, 0x01);
  const auto refused = b.can.stats().refused_writes;
  b.wr(BUF + 3, 0x99);  // would change the data byte on the bus
  CHECK(b.can.stats().refused_writes == refused + 1);
  b.after(b.frame_cycles(f));
  REQUIRE(b.wire.frames.size() == 1);
  CHECK(b.wire.frames[0].first.data[0] == 0x11);
}

TEST_CASE("sja1000 model loses arbitration receives the winner and retransmits", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF);
  sja1000_frame winner;
  winner.id = 0x080;
  winner.dlc = 1;
  winner.data[0] = 0x42;
  b.can.lose_arbitration(4, winner);
  const auto own = make_frame(0x200, {1, 2});
  b.load(own);
  const auto t0 = b.now();
  b.wr(CMR, 0x01);
  const auto winner_end = t0 + b.frame_cycles(make_frame(0x080, {0x42}));
  b.bus.advance_to(winner_end);
  CHECK(b.rd(IR) == 0x41);  // ALI, RI (the winner was received)
  CHECK(b.rd(ALC) == 4);
  CHECK(b.window().id == 0x080);
  CHECK(b.wire.frames.empty());
  b.bus.advance_to(winner_end + b.frame_cycles(own));
  REQUIRE(b.wire.frames.size() == 1);
  CHECK(same_frame(b.wire.frames[0].first, own));
}

TEST_CASE("sja1000 model in listen only mode neither transmits nor counts errors", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF, 0x0A);  // AFM + LOM
  b.load(make_frame(0x1, {}));
  b.wr(CMR, 0x01);
  CHECK((b.rd(SR) & 0x04) == 0x04);
  CHECK(b.can.stats().tx_refused == 1);
  b.can.corrupt_receptions(5);
  for (int i = 0; i < 5; ++i) b.can.deliver(make_frame(0x2, {}));
  CHECK(b.rd(RXERR) == 0);
  b.can.deliver(make_frame(0x3, {}));
  CHECK(b.rd(RMC) == 1);
}

TEST_CASE("sja1000 model keeps extended and remote frames off the emulated wire", "[sja1000][model][tx]") {
  model_bench b;
  b.start(0xFF);
  // Extended data frame, 2 bytes: info FF|DLC, ID.28..ID.0 in four bytes.
  const std::uint32_t id = 0x1234567;
  b.wr(BUF + 0, 0x82);
  b.wr(BUF + 1, static_cast<std::uint8_t>(id >> 21));
  b.wr(BUF + 2, static_cast<std::uint8_t>(id >> 13));
  b.wr(BUF + 3, static_cast<std::uint8_t>(id >> 5));
  b.wr(BUF + 4, static_cast<std::uint8_t>((id & 0x1F) << 3));
  b.wr(BUF + 5, 0xAA);
  b.wr(BUF + 6, 0xBB);
  b.wr(CMR, 0x10);
  b.after(1'000'000);
  CHECK(b.wire.frames.empty());
  CHECK(b.can.stats().not_on_wire == 1);
  // The self-received copy in the RX layout: FF, then ID.4..0 in bits 7..3 of the fourth id byte.
  CHECK(b.rd(BUF + 0) == 0x82);
  const std::uint32_t got = (std::uint32_t{b.rd(BUF + 1)} << 21) | (std::uint32_t{b.rd(BUF + 2)} << 13) |
                            (std::uint32_t{b.rd(BUF + 3)} << 5) | (std::uint32_t{b.rd(BUF + 4)} >> 3);
  CHECK(got == id);
  CHECK(b.rd(BUF + 5) == 0xAA);
  CHECK(b.rd(BUF + 6) == 0xBB);
}
