// The 16550 driver running on the 16550 model through the hosted processor: the model mapped where
// the ECU board has it, its interrupt output on the processor's external input, the driver's ISR as
// the trap handler. Transmit and receive are interrupt-driven for real: the processor only takes
// the interrupt between register accesses or while it sleeps in wait_for_interrupt. The same tests run
// on the Verilated RTL (label rtl, uart16550_target.hpp).
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/uart16550.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "uart16550_target.hpp"

namespace bd = cpsdrive::board;
namespace fw = cpsdrive::fw;
namespace hal = cpsdrive::fw::hal;

namespace {

constexpr std::uint32_t uart_regs = fw::board::uart_base + fw::board::uart_reg_offset;
constexpr std::uint32_t baud = 115200;
// 100 MHz / (16 * 115200) = 54.25: divisor 54, a bit of 864 cycles, an 8N1 character of 8640.
constexpr bd::cycles char_time = 10 * 16 * 54;
constexpr unsigned IER = 1, IIR = 2, LCR = 3, MCR = 4, LSR = 5, SCR = 7;
// A character is in the RX FIFO when its stop bit ends (the model), or a few cycles later, once the
// RTL's receiver has it through its synchronizer; a test that looks right then waits this much more.
constexpr bd::cycles receiver_latency = 100;
// Every wait loop in these tests has a bound, so a driver that stops making progress fails the
// test instead of hanging it.
constexpr int max_wakeups = 200000;

std::vector<std::uint8_t> pattern(std::size_t n, unsigned seed) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 7u + seed + (i >> 8));
  return v;
}

std::vector<std::uint8_t> bytes_of(const std::string& s) {
  return {s.begin(), s.end()};
}

struct board {
  bd::board_bus bus;
  uart_under_test model;
  bd::hosted_cpu cpu{bus};
  fw::uart16550 u{};
  fw::uart16550_config cfg;

  explicit board(std::uint32_t base = uart_regs, std::uint8_t shift = fw::board::uart_reg_shift,
                 std::uint8_t io_bytes = 4)
      : model(shift), cfg{{base, shift, io_bytes}, fw::board::uart_hz, baud} {
    bus.map(base, model.window_size(), model);
    cpu.connect_irq(&model.irq());
    cpu.set_interrupt_handler([this] { fw::uart16550_isr(&u); });
  }
  void init() {
    bool ok = false;
    cpu.run([&] { ok = fw::uart16550_init(&u, &cfg); });
    REQUIRE(ok);
  }
  // The test's own look at a register, straight through the bus (with the register's side effects).
  void set_reg(unsigned r, std::uint8_t v) {
    REQUIRE(bus.write(cfg.regs.base + (r << cfg.regs.shift), v, cfg.regs.io_bytes));
  }
  std::uint8_t reg(unsigned r) {
    std::uint32_t v = 0;
    REQUIRE(bus.read(cfg.regs.base + (r << cfg.regs.shift), cfg.regs.io_bytes, &v));
    return static_cast<std::uint8_t>(v);
  }
  // The bus recomputes its next event after an access; the host's side of the line is not an access,
  // so a side-effect-free one (the scratch register) lets the bus see characters the host scheduled.
  void sync() { (void)reg(SCR); }
  fw::uart16550_stats stats() {
    fw::uart16550_stats s{};
    cpu.run([&] { fw::uart16550_get_stats(&u, &s); });
    return s;
  }
  // Inside cpu.run: everything the receive ring holds.
  void take(std::vector<std::uint8_t>& out) {
    std::uint8_t buf[64];
    for (;;) {
      const std::size_t k = fw::uart16550_read(&u, buf, sizeof buf);
      if (k == 0) return;
      out.insert(out.end(), buf, buf + k);
    }
  }
  // Inside cpu.run: sleeps (taking interrupts) until board time t. hosted_cpu::spend would not do:
  // it moves time in one step and takes an interrupt only at its end.
  void sleep_until(bd::cycles t) {
    int n = 0;
    while (bus.now() < t && n++ < max_wakeups) hal::wait_for_interrupt();
    REQUIRE(bus.now() >= t);
  }
  // Inside cpu.run: sleeps until the transmit ring is empty and the line idle. The driver never
  // waits like this; the test does, to see the last characters on the line.
  void wait_line_idle() {
    int n = 0;
    while (n++ < max_wakeups &&
           (fw::uart16550_tx_pending(&u) != 0 || !(hal::read_reg8(cfg.regs, LSR) & 0x40))) {
      hal::wait_for_interrupt();
    }
    REQUIRE(n < max_wakeups);
  }
};

}  // namespace

TEST_CASE("uart16550 driver divisor is round(ref_hz / (16 baud)) within 1..65535", "[uart16550][driver]") {
  CHECK(fw::uart16550_divisor(100000000u, 115200) == 54);
  CHECK(fw::uart16550_divisor(1843200u, 115200) == 1);
  CHECK(fw::uart16550_divisor(1843200u, 9600) == 12);
  CHECK(fw::uart16550_divisor(100, 4) == 2);                 // 1.5625
  CHECK(fw::uart16550_divisor(88, 4) == 1);                  // 1.375
  CHECK(fw::uart16550_divisor(96, 4) == 2);                  // 1.5: halves round up
  CHECK(fw::uart16550_divisor(100000000u, 12500000u) == 1);  // 0.5
  CHECK(fw::uart16550_divisor(100000000u, 13000000u) == 0);  // 0.48
  CHECK(fw::uart16550_divisor(100000000u, 1526) == 4096);
  CHECK(fw::uart16550_divisor(100000000u, 96) == 65104);
  CHECK(fw::uart16550_divisor(100000000u, 95) == 0);  // 65789
  CHECK(fw::uart16550_divisor(100000000u, 0) == 0);
  CHECK(fw::uart16550_divisor(0xFFFFFFFFu, 0x10000000u) == 1);  // 0.99999...: no 32-bit overflow
  CHECK(fw::uart16550_divisor(0xFFFFFFFFu, 0x20000000u) == 0);  // 0.49999...
  CHECK(fw::uart16550_divisor(0xFFFFFFFFu, 0xFFFFFFFFu) == 0);
}

TEST_CASE(
    "uart16550 driver init programs 8N1 and the divisor and FIFOs with trigger 8 and the receive interrupts",
    "[uart16550][driver]") {
  board b;
  b.init();
  CHECK(b.model.divisor() == 54);
  CHECK(b.model.char_cycles() == char_time);
  CHECK(b.reg(LCR) == 0x03);
  CHECK(b.reg(IER) == 0x05);
  CHECK(b.reg(MCR) == 0x0B);
  CHECK(b.reg(IIR) == 0xC1);
  CHECK(b.reg(LSR) == 0x60);
  CHECK_FALSE(b.model.irq().level());
  // Trigger 8: seven characters raise nothing until the timeout, the eighth raises "data available".
  b.model.host_send(std::vector<std::uint8_t>(7, 'x'));
  b.model.advance_to(b.bus.now() + 7 * char_time);
  CHECK(b.reg(IIR) == 0xC1);
  b.model.host_send(std::vector<std::uint8_t>(1, 'y'));
  b.model.advance_to(b.bus.now() + 8 * char_time + receiver_latency);
  CHECK(b.reg(IIR) == 0xC4);
  // The baud rate the divisor gives is within 1 % of the one asked for.
  const double actual = 100e6 / (16.0 * 54);
  CHECK(actual / baud == Approx(1.0).epsilon(0.01));
}

TEST_CASE("uart16550 driver init refuses a divisor of 0 or above 65535 without touching a register",
          "[uart16550][driver]") {
  for (std::uint32_t bad : {0u, 13000000u, 50u}) {
    board b;
    b.cfg.baud = bad;
    bool ok = true;
    b.cpu.run([&] { ok = fw::uart16550_init(&b.u, &b.cfg); });
    CHECK_FALSE(ok);
    CHECK(b.cpu.accesses() == 0);
    CHECK(b.model.divisor() == 0);
  }
}

TEST_CASE(
    "uart16550 driver transmits more than the FIFO and the ring hold by interrupts intact and back to "
    "back",
    "[uart16550][driver]") {
  board b;
  b.init();
  const std::vector<std::uint8_t> data = pattern(1000, 3);
  std::size_t refused = 0;
  bd::cycles first_write = 0;
  b.cpu.run([&] {
    hal::irq_enable();
    first_write = b.bus.now();
    std::size_t sent = 0;
    int n = 0;
    while (sent < data.size() && n++ < max_wakeups) {
      const std::size_t k = fw::uart16550_write(&b.u, data.data() + sent, data.size() - sent);
      refused += data.size() - sent - k;
      sent += k;
      if (sent < data.size()) hal::wait_for_interrupt();
    }
    REQUIRE(sent == data.size());
    b.wait_line_idle();
  });
  const auto& line = b.model.transmitted();
  CHECK(b.model.transmitted_bytes() == data);
  REQUIRE(line.size() == data.size());
  // Once going, the line never idles: the ISR refills the FIFO within the character time the last
  // byte spends in the shift register. 1000 characters take 999 character times after the first.
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i].stop_end - line[i - 1].stop_end != char_time) FAIL("gap before character " << i);
  }
  CHECK(line.back().stop_end - line.front().stop_end == 999 * char_time);
  CHECK(line.front().stop_end - first_write < char_time + 1000);  // the first byte left at once
  const fw::uart16550_stats s = b.stats();
  CHECK(s.tx_dropped == refused);
  CHECK(refused > 0);                       // the ring was full most of the time
  CHECK(s.interrupts == (1000 + 15) / 16);  // 16 bytes per THR-empty interrupt
  CHECK(b.model.tx_overflows() == 0);       // and never more than the FIFO holds
  CHECK(b.reg(IER) == 0x05);                // THR empty off again
  CHECK(b.reg(IIR) == 0xC1);
  CHECK_FALSE(b.model.irq().level());
}

TEST_CASE("uart16550 driver write larger than the free ring space queues what fits and counts the rest",
          "[uart16550][driver]") {
  board b;
  b.init();
  const std::vector<std::uint8_t> data = pattern(300, 11);
  std::size_t k = 0, pending = 0;
  b.cpu.run([&] {
    // Interrupts off: nothing drains the ring yet, though THR empty is already pending.
    k = fw::uart16550_write(&b.u, data.data(), data.size());
    pending = fw::uart16550_tx_pending(&b.u);
    CHECK(b.model.irq().level());
    CHECK(fw::uart16550_write(&b.u, data.data(), 1) == 0);
    hal::irq_enable();
    b.wait_line_idle();
  });
  CHECK(k == 256);
  CHECK(pending == 256);
  CHECK(b.stats().tx_dropped == 44 + 1);
  const std::vector<std::uint8_t> first(data.begin(), data.begin() + 256);
  CHECK(b.model.transmitted_bytes() == first);
}

TEST_CASE("uart16550 driver receives into the ring by data-available and character-timeout interrupts",
          "[uart16550][driver]") {
  board b;
  b.init();
  const std::vector<std::uint8_t> msg = bytes_of("hello, 16550 world!!!");  // 21: 8 + 8 + a timeout's 5
  REQUIRE(msg.size() == 21);
  const bd::cycles last = b.model.host_send(msg);
  b.sync();
  std::vector<std::uint8_t> got;
  bd::cycles done = 0;
  b.cpu.run([&] {
    hal::irq_enable();
    int n = 0;
    while (got.size() < msg.size() && n++ < max_wakeups) {
      b.take(got);
      if (got.size() < msg.size()) hal::wait_for_interrupt();
    }
    done = b.bus.now();
  });
  CHECK(got == msg);
  const fw::uart16550_stats s = b.stats();
  CHECK(s.interrupts == 3);
  CHECK(s.overrun + s.parity + s.framing + s.breaks + s.rx_dropped == 0);
  // The last five came with the timeout, four character times after the last stop bit.
  CHECK(done >= last + 4 * char_time);
  CHECK(done < last + 4 * char_time + 1000);
  CHECK(b.reg(IIR) == 0xC1);
}

TEST_CASE(
    "uart16550 driver keeps 16 bytes and counts the overrun of an RX FIFO left alone with interrupts off",
    "[uart16550][driver]") {
  board b;
  b.init();
  const std::vector<std::uint8_t> burst = pattern(40, 5);
  const bd::cycles last = b.model.host_send(burst);
  b.sync();
  std::vector<std::uint8_t> got;
  b.cpu.run([&] {
    b.cpu.spend(last - b.bus.now() + receiver_latency);  // interrupts are off (as at reset): nobody reads
    CHECK(b.model.rx_fifo_level() == 16);
    CHECK(b.model.rx_overruns() == 24);
    CHECK(b.model.irq().level());
    hal::irq_enable();
    b.take(got);
  });
  const std::vector<std::uint8_t> first(burst.begin(), burst.begin() + 16);
  CHECK(got == first);
  const fw::uart16550_stats s = b.stats();
  CHECK(s.overrun == 1);  // one OE (it stays set until LSR is read), 24 characters lost
  CHECK(s.rx_dropped == 0);
  CHECK(s.interrupts == 1);
  CHECK(b.reg(IIR) == 0xC1);
}

TEST_CASE("uart16550 driver drops and counts what a full receive ring has no room for",
          "[uart16550][driver]") {
  board b;
  b.init();
  const std::vector<std::uint8_t> burst = pattern(200, 9);
  const bd::cycles last = b.model.host_send(burst);
  b.sync();
  std::vector<std::uint8_t> got;
  b.cpu.run([&] {
    hal::irq_enable();
    b.sleep_until(last + 5 * char_time);  // the ISR runs, the application does not read
    b.take(got);
  });
  const std::vector<std::uint8_t> first(burst.begin(), burst.begin() + 128);
  CHECK(got == first);
  const fw::uart16550_stats s = b.stats();
  CHECK(s.rx_dropped == 72);
  CHECK(s.overrun == 0);  // the FIFO itself never overflowed
  CHECK(b.model.rx_overruns() == 0);
}

TEST_CASE("uart16550 driver counts parity and framing errors and breaks and drops their bytes",
          "[uart16550][driver]") {
  board b;
  b.init();
  b.set_reg(LCR, 0x1B);  // 8E1: a parity error needs a parity bit on the line
  b.model.host_send(bytes_of("ab"));
  b.model.host_send(bytes_of("X"), {true, false, false});
  b.model.host_send(bytes_of("c"));
  b.model.host_send(bytes_of("Y"), {false, true, false});
  b.model.host_send_break();
  const bd::cycles last = b.model.host_send(bytes_of("d"));
  b.sync();
  std::vector<std::uint8_t> got;
  b.cpu.run([&] {
    hal::irq_enable();
    b.sleep_until(last + 10 * char_time);
    b.take(got);
  });
  CHECK(got == bytes_of("abcd"));
  const fw::uart16550_stats s = b.stats();
  CHECK(s.parity == 1);
  CHECK(s.framing == 1);
  CHECK(s.breaks == 1);
  CHECK(s.overrun == 0);
  CHECK(s.rx_dropped == 0);
  CHECK(b.reg(IIR) == 0xC1);
  CHECK(b.reg(LSR) == 0x60);  // nothing left, bit 7 cleared by the driver's last LSR read
}

TEST_CASE("uart16550 driver counts errors as they reach the top of the FIFO while the ISR keeps up",
          "[uart16550][driver]") {
  board b;
  b.init();
  // Ten spaced characters, every other one with a framing error: each errored one raises "line
  // status" when it reaches the top of the FIFO.
  bd::cycles t = b.bus.now();
  for (int i = 0; i < 10; ++i) {
    t += 20 * char_time;
    b.model.schedule_rx(t, static_cast<std::uint8_t>('0' + i), {false, i % 2 == 1, false});
  }
  b.sync();
  std::vector<std::uint8_t> got;
  b.cpu.run([&] {
    hal::irq_enable();
    b.sleep_until(t + 5 * char_time);
    b.take(got);
  });
  CHECK(got == bytes_of("02468"));
  const fw::uart16550_stats s = b.stats();
  CHECK(s.framing == 5);
  CHECK(s.interrupts == 10);  // five line-status, five timeouts (trigger 8 is never reached)
}

TEST_CASE("uart16550 driver rings wrap also across the 2^32 wrap of their indices in full duplex",
          "[uart16550][driver]") {
  board b;
  b.init();
  // White box: start the free-running indices just below 2^32.
  b.u.tx_head = b.u.tx_tail = 0xFFFFFF80u;
  b.u.rx_head = b.u.rx_tail = 0xFFFFFFC0u;
  const std::vector<std::uint8_t> out = pattern(700, 1);
  const std::vector<std::uint8_t> in = pattern(300, 77);
  const bd::cycles last_in = b.model.host_send(in);
  b.sync();
  std::vector<std::uint8_t> got;
  b.cpu.run([&] {
    hal::irq_enable();
    std::size_t sent = 0;
    int n = 0;
    while ((sent < out.size() || got.size() < in.size()) && n++ < max_wakeups) {
      sent += fw::uart16550_write(&b.u, out.data() + sent, out.size() - sent);
      b.take(got);
      hal::wait_for_interrupt();
    }
    b.wait_line_idle();
  });
  CHECK(b.bus.now() > last_in);
  CHECK(b.model.transmitted_bytes() == out);
  CHECK(got == in);
  CHECK(b.u.tx_head < 0x1000u);  // the indices did wrap
  CHECK(b.u.rx_head < 0x1000u);
  const fw::uart16550_stats s = b.stats();
  CHECK(s.rx_dropped == 0);
  CHECK(s.overrun == 0);
  CHECK(b.reg(IIR) == 0xC1);
  CHECK_FALSE(b.model.irq().level());
}

TEST_CASE("uart16550 driver polled flush for panics empties the ring with interrupts off and waits for TEMT",
          "[uart16550][driver]") {
  board b;
  b.init();
  const std::vector<std::uint8_t> data = pattern(40, 21);
  bool short_flush = true, flushed = false;
  std::uint8_t lsr = 0;
  b.cpu.run([&] {
    REQUIRE(fw::uart16550_write(&b.u, data.data(), data.size()) == 40);
    short_flush = fw::uart16550_flush_polled(&b.u, 3);  // gives up: a bounded wait
    flushed = fw::uart16550_flush_polled(&b.u, 1000000);
    lsr = hal::read_reg8(b.cfg.regs, LSR);
    CHECK(b.cpu.interrupts_taken() == 0);
  });
  CHECK_FALSE(short_flush);
  CHECK(flushed);
  CHECK(lsr == 0x60);
  CHECK(b.model.transmitted_bytes() == data);
  CHECK(fw::uart16550_tx_pending(&b.u) == 0);
}

TEST_CASE("uart16550 driver runs a byte-wide 16550 at stride 1 (QEMU virt's layout)", "[uart16550][driver]") {
  board b(0x10000000u, 0, 1);
  b.init();
  CHECK(b.model.divisor() == 54);
  const std::vector<std::uint8_t> hi = bytes_of("hi from a byte-wide 16550\r\n");
  const bd::cycles last = b.model.host_send(bytes_of("ok"));
  b.sync();
  std::vector<std::uint8_t> got;
  b.cpu.run([&] {
    hal::irq_enable();
    REQUIRE(fw::uart16550_write(&b.u, hi.data(), hi.size()) == hi.size());
    b.wait_line_idle();
    b.sleep_until(last + 5 * char_time);
    b.take(got);
  });
  CHECK(b.model.transmitted_bytes() == hi);
  CHECK(got == bytes_of("ok"));
  CHECK(b.reg(IIR) == 0xC1);
}
