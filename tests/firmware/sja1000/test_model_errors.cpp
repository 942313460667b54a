// The SJA1000 model's error states against the datasheet and the CAN fault confinement rules: TEC +8
// per transmit error and -1 per success, REC +1 / -1 / back to 119, ES at EWLR (EI on every change),
// error passive at 128 (EPI on every change), the error code capture, bus-off at TEC > 255 with RM
// set by the controller, the recovery of 128 x 11 recessive bits, the CPU-forced bus-off.
#include <catch2/catch.hpp>

#include "sja1000_bench.hpp"

using namespace sja1000_test;
using cpsdrive::board::can_rx_fault;
using cpsdrive::board::can_tx_fault;

namespace {

// Steps board time event by event until the predicate holds (bounded; stops when nothing is due).
template <class Pred>
void run_until(model_bench& b, Pred done) {
  for (int i = 0; i < 100000 && !done() && b.bus.next_event() != cpsdrive::board::never; ++i) {
    b.bus.advance_to(b.bus.next_event());
  }
}

}  // namespace

TEST_CASE("sja1000 model error warning and error passive follow the transmit error counter",
          "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.can.fail_transmissions(16, can_tx_fault::bit_error);
  const auto f = make_frame(0x123, {1, 2, 3});
  b.load(f);
  b.wr(CMR, 0x01);
  const cpsdrive::board::cycles attempt = (20 + 17) * cycles_per_bit_500k;  // error active
  for (unsigned k = 1; k <= 16; ++k) {
    b.after(attempt);
    INFO("after transmit error " << k);
    CHECK(b.rd(TXERR) == 8 * k);
    const std::uint8_t ir = b.rd(IR);
    CHECK((ir & 0x80) == 0x80);                    // BEI every time
    CHECK(((ir & 0x04) != 0) == (k == 12));        // EI when TEC reaches EWLR (96)
    CHECK(((ir & 0x20) != 0) == (k == 16));        // EPI when TEC reaches 128
    CHECK(((b.rd(SR) & 0x40) != 0) == (k >= 12));  // ES
    CHECK(b.rd(ECC) == 0x0A);                      // bit error, transmitting, data field
  }
  // The 17th attempt succeeds: TEC 127, back to error active, still above the warning limit.
  b.after(b.frame_cycles(f));
  CHECK(b.rd(TXERR) == 127);
  CHECK(b.rd(IR) == 0x22);  // EPI and TI, no EI
  CHECK((b.rd(SR) & 0x48) == 0x48);
  // Successes count down: ES clears (with EI) at 95.
  for (unsigned k = 0; k < 32; ++k) {
    b.load(f);
    b.wr(CMR, 0x01);
    b.after(b.frame_cycles(f));
    const std::uint8_t ir = b.rd(IR);
    CHECK(((ir & 0x04) != 0) == (k == 31));
  }
  CHECK(b.rd(TXERR) == 95);
  CHECK((b.rd(SR) & 0x40) == 0);
}

TEST_CASE("sja1000 model alone on the bus without acknowledge stops at error passive",
          "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.can.fail_transmissions(100, can_tx_fault::no_ack);
  b.load(make_frame(0x10, {1}));
  b.wr(CMR, 0x01);
  run_until(b, [&] { return b.can.stats().tx_errors == 16; });
  CHECK(b.rd(TXERR) == 128);
  CHECK(b.rd(ECC) == 0xD9);  // other error, transmitting, ACK slot
  run_until(b, [&] { return b.can.stats().tx_errors == 60; });
  CHECK(b.rd(TXERR) == 128);  // an error-passive transmitter keeps TEC on acknowledge errors
  CHECK((b.rd(SR) & 0x80) == 0);
  run_until(b, [&] { return !b.wire.frames.empty(); });
  CHECK(b.can.stats().tx_errors == 100);
  CHECK(b.rd(TXERR) == 127);
  CHECK(b.can.stats().bus_off == 0);
}

TEST_CASE("sja1000 model goes bus-off and recovers after 128 x 11 recessive bits",
          "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.can.fail_transmissions(32, can_tx_fault::bit_error);
  b.load(make_frame(0x10, {1}));
  b.wr(CMR, 0x01);
  run_until(b, [&] { return b.can.stats().bus_off == 1; });
  CHECK(b.can.stats().tx_errors == 32);  // 32 x 8 = 256 > 255
  CHECK(b.rd(MOD) == 0x09);              // RM set by the controller
  CHECK(b.rd(SR) == 0xF4);               // BS, ES, TS+RS (not on the bus), TBS; TCS clear
  CHECK(b.rd(TXERR) == 127);
  CHECK(b.rd(RXERR) == 0);
  CHECK((b.rd(IR) & 0x04) == 0x04);  // EI
  CHECK(b.can.stats().tx_dropped == 1);

  // It stays bus-off until the CPU clears RM.
  b.after(10'000'000);
  CHECK(b.rd(MOD) == 0x09);
  b.can.deliver(make_frame(0x1, {}));
  CHECK(b.can.stats().frames_missed == 1);

  const auto t1 = b.now();
  b.wr(MOD, 0x08);
  const auto sequence = 11 * cycles_per_bit_500k;
  b.bus.advance_to(t1 + 64 * sequence);
  CHECK(b.rd(TXERR) == 63);  // counting the bus-free sequences down
  CHECK((b.rd(SR) & 0xB0) == 0xB0);
  b.bus.advance_to(t1 + 128 * sequence - 1);
  CHECK((b.rd(SR) & 0x80) == 0x80);
  CHECK(b.rd(IR) == 0x00);
  b.bus.advance_to(t1 + 128 * sequence);
  CHECK(b.rd(SR) == 0x04);  // bus on, error active, idle
  CHECK(b.rd(TXERR) == 0);
  CHECK(b.rd(RXERR) == 0);
  CHECK(b.rd(IR) == 0x04);
  CHECK(b.can.stats().recoveries == 1);
  // And it transmits again.
  const auto f = make_frame(0x20, {2});
  b.load(f);
  b.wr(CMR, 0x01);
  b.after(b.frame_cycles(f));
  CHECK(b.wire.frames.size() == 1);
}

TEST_CASE("sja1000 model goes bus-off only above 255", "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.wr(MOD, 0x09);
  b.wr(TXERR, 247);
  b.wr(MOD, 0x08);
  b.after(11 * cycles_per_bit_500k);
  b.can.fail_transmissions(2, can_tx_fault::bit_error);
  b.load(make_frame(0x10, {1}));
  b.wr(CMR, 0x01);
  run_until(b, [&] { return b.can.stats().tx_errors == 1; });
  CHECK(b.rd(TXERR) == 255);
  CHECK((b.rd(SR) & 0x80) == 0);
  run_until(b, [&] { return b.can.stats().tx_errors == 2; });
  CHECK((b.rd(SR) & 0x80) == 0x80);
  CHECK(b.rd(TXERR) == 127);
}

TEST_CASE("sja1000 model frames requested during bus-off recovery wait for the bus",
          "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.can.fail_transmissions(32, can_tx_fault::bit_error);
  b.load(make_frame(0x10, {1}));
  b.wr(CMR, 0x01);
  run_until(b, [&] { return b.can.stats().bus_off == 1; });
  const auto t1 = b.now();
  b.wr(MOD, 0x08);
  const auto f = make_frame(0x30, {3});
  b.load(f);
  b.wr(CMR, 0x01);
  const auto end = t1 + 128 * 11 * cycles_per_bit_500k + b.frame_cycles(f);
  b.bus.advance_to(end - 1);
  CHECK(b.wire.frames.empty());
  b.bus.advance_to(end);
  CHECK(b.wire.frames.size() == 1);
}

TEST_CASE("sja1000 model TXERR 255 written in reset mode forces bus-off", "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.wr(MOD, 0x09);
  b.wr(TXERR, 255);
  CHECK((b.rd(SR) & 0x80) == 0);  // takes effect when reset mode is left
  b.wr(MOD, 0x08);
  CHECK(b.rd(MOD) == 0x09);
  CHECK((b.rd(SR) & 0xC0) == 0xC0);
  CHECK(b.rd(TXERR) == 127);
  CHECK(b.rd(IR) == 0x04);
  // 0..254 written during bus-off clears it.
  b.wr(TXERR, 0);
  CHECK((b.rd(SR) & 0x80) == 0);
  b.wr(MOD, 0x08);
  b.after(11 * cycles_per_bit_500k);
  CHECK((b.rd(SR) & 0xF0) == 0);
  CHECK(b.rd(IR) == 0x04);  // ES cleared when reset mode was left
}

TEST_CASE("sja1000 model counters written in reset mode change the status only when it is left",
          "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.wr(MOD, 0x09);
  b.wr(RXERR, 130);
  CHECK((b.rd(SR) & 0x40) == 0);
  CHECK(b.rd(IR) == 0x00);
  b.wr(MOD, 0x08);
  CHECK((b.rd(SR) & 0x40) == 0x40);
  CHECK(b.rd(IR) == 0x24);  // EI and EPI
}

TEST_CASE("sja1000 model receive errors count by the fault confinement rules", "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.can.corrupt_receptions(130, can_rx_fault::crc);
  std::uint8_t seen = 0;
  for (int i = 0; i < 130; ++i) {
    b.can.deliver(make_frame(0x40, {1}));
    seen = static_cast<std::uint8_t>(seen | b.rd(IR));
    if (i == 94) CHECK((b.rd(SR) & 0x40) == 0);
    if (i == 95) CHECK((b.rd(SR) & 0x40) == 0x40);
  }
  CHECK(seen == 0xA4);  // BEI, EPI, EI; nothing received
  CHECK(b.rd(RXERR) == 130);
  CHECK(b.rd(ECC) == 0xE8);  // other error, receiving, CRC sequence
  CHECK(b.rd(RMC) == 0);
  CHECK(b.can.stats().rx_errors == 130);
  b.can.deliver(make_frame(0x40, {1}));
  CHECK(b.rd(RXERR) == 119);  // from above 127 back to 119
  CHECK(b.rd(IR) == 0x21);    // EPI (error active again), RI
  b.can.deliver(make_frame(0x40, {2}));
  CHECK(b.rd(RXERR) == 118);
  CHECK((b.rd(SR) & 0x80) == 0);  // receive errors never make a node bus-off
}

TEST_CASE("sja1000 model error code capture holds until read", "[sja1000][model][errors]") {
  model_bench b;
  b.start(0xFF);
  b.can.corrupt_receptions(1, can_rx_fault::stuff);
  b.can.deliver(make_frame(0x40, {}));
  b.can.corrupt_receptions(1, can_rx_fault::form);
  b.can.deliver(make_frame(0x40, {}));
  CHECK(b.rd(ECC) == 0xAA);  // the first: stuff error, receiving, data field
  b.can.corrupt_receptions(1, can_rx_fault::form);
  b.can.deliver(make_frame(0x40, {}));
  CHECK(b.rd(ECC) == 0x78);  // form error, receiving, CRC delimiter
}
