// The SJA1000 driver running on the model through the hosted processor: initialisation, interrupt-
// driven send and receive, the TX queue, a burst larger than the RX FIFO, the software ring, the error
// states as the driver reports them, and the recovery from bus-off.
#include <catch2/catch.hpp>
#include <vector>

#include "cpsdrive/fw/drivers/sja1000.h"
#include "sja1000_bench.hpp"
#include "sja1000_board.hpp"

using namespace sja1000_test;
using cpsdrive::board::can_tx_fault;
namespace fw = cpsdrive::fw;

namespace {

constexpr cpsdrive::board::cycles max_frame = 135 * cycles_per_bit_500k;  // worst-case 8-byte frame

}  // namespace

TEST_CASE("sja1000 driver init configures the controller and leaves reset mode", "[sja1000][driver]") {
  can_board b;
  REQUIRE(b.init());
  CHECK_FALSE(b.can.in_reset_mode());
  CHECK(b.peek(MOD) == 0x08);  // single filter, operating mode
  CHECK(b.peek(CDR) == 0xC8);  // PeliCAN, comparator bypass, CLKOUT off
  CHECK(b.peek(BTR0) == 0x00);
  CHECK(b.peek(BTR1) == 0x1C);
  CHECK(b.peek(OCR) == 0x1A);
  CHECK(b.peek(IER) == 0xAF);  // RI TI EI DOI EPI BEI
  CHECK(b.peek(EWLR) == 96);
  CHECK(b.can.bit_oscillator_cycles() == 32);  // 500 kbit/s at 16 MHz
  CHECK(b.state() == fw::sja1000_error_active);
}

TEST_CASE("sja1000 driver init fails when no controller answers", "[sja1000][driver]") {
  cpsdrive::board::board_bus bus;
  cpsdrive::board::hosted_cpu cpu{bus};
  fw::sja1000 dev{};
  bool ok = true;
  cpu.run([&] {
    const fw::sja1000_config c = fw::sja1000_board_config();
    ok = fw::sja1000_init(&dev, &c);
  });
  CHECK_FALSE(ok);
  CHECK(cpu.bus_errors() > 0);
}

TEST_CASE("sja1000 driver sends queued frames in order through transmit interrupts", "[sja1000][driver]") {
  can_board b;
  recording_wire wire;
  b.can.attach_wire(&wire);
  REQUIRE(b.init());
  std::vector<fw::can_frame> sent;
  for (std::uint32_t i = 0; i < 5; ++i) {
    sent.push_back(
        make_frame(0x100 + i, {static_cast<std::uint8_t>(i), 0x55, static_cast<std::uint8_t>(0xF0 | i)}));
    REQUIRE(b.send(sent.back()));
  }
  CHECK(wire.frames.empty());  // the first is on the bus, the others in the queue
  b.idle(5 * max_frame);
  REQUIRE(wire.frames.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(same_frame(wire.frames[i].first, sent[i]));
    if (i > 0) CHECK(wire.frames[i].second - wire.frames[i - 1].second >= b.can.bit_cycles(47 + 24));
  }
  const auto s = b.stats();
  CHECK(s.tx_queued == 5);
  CHECK(s.tx_sent == 5);
  CHECK(s.tx_failed == 0);
  CHECK(s.interrupts >= 5);
}

TEST_CASE("sja1000 driver refuses frames beyond its queue and invalid frames", "[sja1000][driver]") {
  can_board b;
  recording_wire wire;
  b.can.attach_wire(&wire);
  REQUIRE(b.init());
  unsigned accepted = 0;
  for (std::uint32_t i = 0; i < 10; ++i) accepted += b.send(make_frame(i, {1, 2, 3, 4, 5, 6, 7, 8})) ? 1 : 0;
  CHECK(accepted == 1 + fw::sja1000_tx_queue_len);  // one in the controller, the queue full
  fw::can_frame bad = make_frame(0x800, {});
  CHECK_FALSE(b.send(bad));
  bad = make_frame(0x1, {});
  bad.dlc = 9;
  CHECK_FALSE(b.send(bad));
  b.idle(10 * max_frame);
  CHECK(wire.frames.size() == accepted);
  const auto s = b.stats();
  CHECK(s.tx_queue_full == 1);
  CHECK(s.tx_invalid == 2);
}

TEST_CASE("sja1000 driver receives frames through the receive interrupt", "[sja1000][driver]") {
  can_board b;
  REQUIRE(b.init());
  b.idle(11 * cycles_per_bit_500k);  // the bus-free time after leaving reset mode
  const auto f1 = make_frame(0x321, {1, 2, 3, 4, 5, 6, 7, 8});
  const auto f2 = make_frame(0x000, {});
  const auto f3 = make_frame(0x7FF, {0xEE});
  for (const auto& f : {f1, f2, f3}) {
    b.can.deliver(f);
    b.idle(max_frame);
  }
  CHECK(b.can.irq().level() == false);  // the handler emptied the FIFO
  fw::can_frame got{};
  REQUIRE(b.receive(&got));
  CHECK(same_frame(got, f1));
  REQUIRE(b.receive(&got));
  CHECK(same_frame(got, f2));
  REQUIRE(b.receive(&got));
  CHECK(same_frame(got, f3));
  CHECK_FALSE(b.receive(&got));
  CHECK(b.stats().rx_frames == 3);
}

TEST_CASE("sja1000 driver counts the loss of a burst larger than the RX FIFO", "[sja1000][driver]") {
  can_board b;
  REQUIRE(b.init());
  b.idle(11 * cycles_per_bit_500k);
  b.run([&] {
    // The processor busy with interrupts off while ten 8-byte frames (11 FIFO bytes each) arrive.
    const std::uint32_t s = fw::hal::irq_save_disable();
    for (std::uint32_t i = 0; i < 10; ++i) b.can.deliver(make_frame(i, {1, 2, 3, 4, 5, 6, 7, 8}));
    fw::hal::irq_restore(s);
  });
  b.idle(1000);
  const auto s = b.stats();
  CHECK(s.rx_frames == 5);  // 5 x 11 = 55 of 64 bytes
  CHECK(s.rx_overruns == 1);
  CHECK(b.can.stats().frames_overrun == 5);
  CHECK((b.peek(SR) & 0x02) == 0);  // the handler cleared the overrun
  fw::can_frame got{};
  for (std::uint32_t i = 0; i < 5; ++i) {
    REQUIRE(b.receive(&got));
    CHECK(got.id == i);
  }
  b.can.deliver(make_frame(0x55, {9}));
  b.idle(1000);
  REQUIRE(b.receive(&got));
  CHECK(got.id == 0x55);
}

TEST_CASE("sja1000 driver drops frames beyond its ring and frames it cannot hold", "[sja1000][driver]") {
  can_board b;
  REQUIRE(b.init());
  b.idle(11 * cycles_per_bit_500k);
  for (std::uint32_t i = 0; i < fw::sja1000_rx_ring_len + 8; ++i) {
    b.can.deliver(make_frame(i, {static_cast<std::uint8_t>(i)}));
    b.idle(2000);
  }
  cpsdrive::board::sja1000_frame ext;
  ext.id = 0x1FFFFFFF;
  ext.extended = true;
  b.can.deliver(ext);
  cpsdrive::board::sja1000_frame remote;
  remote.id = 0x10;
  remote.rtr = true;
  remote.dlc = 4;
  b.can.deliver(remote);
  b.idle(2000);
  const auto s = b.stats();
  CHECK(s.rx_frames == fw::sja1000_rx_ring_len);
  CHECK(s.rx_ring_full == 8);
  CHECK(s.rx_not_standard == 2);
  fw::can_frame got{};
  for (std::uint32_t i = 0; i < fw::sja1000_rx_ring_len; ++i) {
    REQUIRE(b.receive(&got));
    CHECK(got.id == i);
  }
  CHECK_FALSE(b.receive(&got));
}

TEST_CASE("sja1000 driver applies the configured acceptance filter", "[sja1000][driver]") {
  can_board b;
  const fw::sja1000_filter filter = fw::sja1000_filter_standard(0x120, 0x7F0);
  fw::sja1000_config c = fw::sja1000_board_config();
  c.filter = &filter;
  REQUIRE(b.init(c));
  b.idle(11 * cycles_per_bit_500k);
  b.can.deliver(make_frame(0x125, {1}));
  b.can.deliver(make_frame(0x130, {1}));
  b.can.deliver(make_frame(0x12F, {1}));
  b.idle(2000);
  fw::can_frame got{};
  REQUIRE(b.receive(&got));
  CHECK(got.id == 0x125);
  REQUIRE(b.receive(&got));
  CHECK(got.id == 0x12F);
  CHECK_FALSE(b.receive(&got));
  CHECK(b.can.stats().frames_filtered == 1);
}

TEST_CASE("sja1000 driver reports warning passive and bus-off and recovers", "[sja1000][driver][errors]") {
  can_board b;
  recording_wire wire;
  b.can.attach_wire(&wire);
  REQUIRE(b.init());
  b.can.fail_transmissions(32, can_tx_fault::bit_error);  // 32 x 8 = 256: bus-off
  REQUIRE(b.send(make_frame(0x10, {1})));
  std::vector<fw::sja1000_bus_state> seen{b.state()};
  for (int i = 0; i < 2000 && b.state() != fw::sja1000_bus_off; ++i) {
    b.idle(1000);
    if (b.state() != seen.back()) seen.push_back(b.state());
  }
  CHECK(seen == std::vector<fw::sja1000_bus_state>{fw::sja1000_error_active, fw::sja1000_error_warning,
                                                   fw::sja1000_error_passive, fw::sja1000_bus_off});
  auto s = b.stats();
  CHECK(s.warnings == 1);
  CHECK(s.passives == 1);
  CHECK(s.bus_offs == 1);
  CHECK(s.tx_lost == 1);
  CHECK(s.bus_errors == 32);
  CHECK(s.last_ecc == 0x0A);
  CHECK(s.tx_errors == 127);  // TXERR set to 127 at bus-off
  CHECK(b.can.in_reset_mode());

  // Frames sent while bus-off wait for the recovery.
  const auto later = make_frame(0x20, {2, 2});
  REQUIRE(b.send(later));
  b.idle(100'000);
  CHECK(wire.frames.empty());
  bool started = false;
  bool again = true;
  b.run([&] {
    started = fw::sja1000_recover(&b.dev);
    again = fw::sja1000_recover(&b.dev);
  });
  CHECK(started);
  CHECK_FALSE(again);
  b.idle(128 * 11 * cycles_per_bit_500k - 1000);
  CHECK(b.state() == fw::sja1000_bus_off);  // still counting the bus-free sequences
  b.idle(2000);
  CHECK(b.state() == fw::sja1000_error_active);
  b.idle(max_frame);
  REQUIRE(wire.frames.size() == 1);
  CHECK(same_frame(wire.frames[0].first, later));
  s = b.stats();
  CHECK(s.recoveries == 1);
  CHECK(s.tx_sent == 1);
}

TEST_CASE("sja1000 driver follows error passive back to warning when transmissions succeed",
          "[sja1000][driver][errors]") {
  can_board b;
  recording_wire wire;
  b.can.attach_wire(&wire);
  REQUIRE(b.init());
  b.can.fail_transmissions(20, can_tx_fault::no_ack);  // alone on the bus: TEC stops at 128
  REQUIRE(b.send(make_frame(0x10, {1})));
  for (int i = 0; i < 2000 && b.can.stats().tx_errors < 20; ++i) b.idle(1000);
  CHECK(b.state() == fw::sja1000_error_passive);
  CHECK(b.stats().tx_errors == 128);
  b.idle(max_frame);  // the 21st attempt is acknowledged
  CHECK(wire.frames.size() == 1);
  CHECK(b.state() == fw::sja1000_error_warning);  // TEC 127: active again, still above EWLR
  CHECK(b.stats().tx_errors == 127);
  CHECK(b.stats().last_ecc == 0xD9);
}
