// The 16550 model alone against the PC16550D's rules: reset values, the divisor latch, FIFO full and
// empty, LSR error bits and their clearing, each IIR source and what clears it, THRE/TEMT timing
// against the divisor, the character timeout, loopback. Expected register values are written as
// the datasheet's numbers, not through the shared bit names, so a wrong name cannot hide here.
#include <catch2/catch.hpp>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "cpsdrive/board/uart16550_model.hpp"
#include "cpsdrive/fw/drivers/uart16550_regs.h"

using cpsdrive::board::cycles;
using cpsdrive::board::uart16550_model;
using cpsdrive::board::uart_rx_flags;

namespace {

// Register indices (PC16550D, A2..A0).
constexpr unsigned RBR = 0, THR = 0, DLL = 0, IER = 1, DLM = 1, IIR = 2, FCR = 2, LCR = 3, MCR = 4, LSR = 5,
                   MSR = 6, SCR = 7;

// A byte-wide 16550 (stride 1) driven directly, with the board clock in our hands.
struct uart {
  uart16550_model m{0};
  std::uint8_t rd(unsigned reg) { return static_cast<std::uint8_t>(m.read(reg, 1)); }
  void wr(unsigned reg, std::uint8_t v) { m.write(reg, v, 1); }
  void at(cycles t) { m.advance_to(t); }
  void divisor(std::uint16_t d, std::uint8_t line = 0x03) {
    wr(LCR, static_cast<std::uint8_t>(0x80 | line));  // the word format is in force while DLAB is set
    wr(DLL, static_cast<std::uint8_t>(d & 0xFF));
    wr(DLM, static_cast<std::uint8_t>(d >> 8));
    wr(LCR, line);
  }
  void send(std::vector<std::uint8_t> bytes, uart_rx_flags f = {}) { m.host_send(bytes, f); }
};

// Divisor 10, 8N1: a bit is 160 cycles, a character 1600.
constexpr std::uint16_t div10 = 10;
constexpr cycles char10 = 1600;

}  // namespace

TEST_CASE("uart16550 model comes out of reset with the datasheet's register values", "[uart16550][model]") {
  uart u;
  CHECK(u.rd(IER) == 0x00);
  CHECK(u.rd(IIR) == 0x01);
  CHECK(u.rd(LCR) == 0x00);
  CHECK(u.rd(MCR) == 0x00);
  CHECK(u.rd(LSR) == 0x60);
  CHECK(u.rd(MSR) == 0x00);
  CHECK_FALSE(u.m.irq().level());
  CHECK(u.m.next_event() == cpsdrive::board::never);

  // MSR's upper half is the modem inputs, its deltas start cleared after a reset.
  u.m.set_modem_inputs(true, false, false, true);
  u.wr(LCR, 0x1B);
  u.wr(IER, 0x0F);
  u.m.reset();
  CHECK(u.rd(MSR) == 0x90);
  CHECK(u.rd(LCR) == 0x00);
  CHECK(u.rd(IER) == 0x00);
}

TEST_CASE("uart16550 model DLAB turns registers 0 and 1 into the divisor latch", "[uart16550][model]") {
  uart u;
  u.wr(IER, 0x05);
  u.wr(LCR, 0x83);
  u.wr(DLL, 0x36);
  u.wr(DLM, 0x01);
  CHECK(u.rd(DLL) == 0x36);
  CHECK(u.rd(DLM) == 0x01);
  CHECK(u.m.divisor() == 0x0136);
  CHECK(u.m.tx_fifo_level() == 0);  // the DLL write did not go to the transmitter
  u.wr(LCR, 0x03);
  CHECK(u.rd(IER) == 0x05);  // IER kept its value under the latch
  CHECK(u.m.bit_cycles() == 16 * 0x136);
  // IER's upper nibble does not exist.
  u.wr(IER, 0xFF);
  CHECK(u.rd(IER) == 0x0F);
  // The scratch register keeps a byte.
  u.wr(SCR, 0xA5);
  CHECK(u.rd(SCR) == 0xA5);
}

TEST_CASE("uart16550 model on a 4-byte stride decodes only the register's own offset", "[uart16550][model]") {
  uart16550_model m(2);
  CHECK(m.window_size() == 32);
  CHECK(m.read(5 * 4, 4) == 0x60);   // LSR at 0x14
  CHECK(m.read(5 * 4 + 1, 1) == 0);  // a byte lane off the stride reads nothing
  m.write(7 * 4, 0x5A, 4);
  m.write(7 * 4 + 2, 0xFF, 1);  // ignored
  CHECK(m.read(7 * 4, 4) == 0x5A);
  m.write(7 * 4, 0xFFFFFF11u, 4);  // only the low byte carries data
  CHECK(m.read(7 * 4, 4) == 0x11);
}

TEST_CASE("uart16550 model THRE and TEMT follow the FIFO and the shift register at 16 x divisor cycles a bit",
          "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x07);
  REQUIRE(u.m.char_cycles() == char10);  // 1 start + 8 data + 1 stop bits of 160 cycles

  u.wr(THR, 'A');  // straight into the shift register: THR empty again, transmitter busy
  CHECK(u.rd(LSR) == 0x20);
  CHECK(u.m.next_event() == char10);
  u.wr(THR, 'B');
  u.wr(THR, 'C');
  CHECK(u.rd(LSR) == 0x00);
  u.at(char10 - 1);
  CHECK(u.m.transmitted().empty());
  u.at(char10);  // 'A' done, 'B' into the shift register, 'C' still in the FIFO
  CHECK(u.rd(LSR) == 0x00);
  u.at(2 * char10);  // 'C' moves into the shift register: the FIFO is empty, the line is not
  CHECK(u.rd(LSR) == 0x20);
  u.at(3 * char10 - 1);
  CHECK(u.rd(LSR) == 0x20);
  u.at(3 * char10);
  CHECK(u.rd(LSR) == 0x60);
  REQUIRE(u.m.transmitted().size() == 3);
  CHECK(u.m.transmitted()[0].data == 'A');
  CHECK(u.m.transmitted()[0].stop_end == char10);
  CHECK(u.m.transmitted()[1].stop_end == 2 * char10);
  CHECK(u.m.transmitted()[2].data == 'C');
  CHECK(u.m.transmitted()[2].stop_end == 3 * char10);
  CHECK(u.m.next_event() == cpsdrive::board::never);
}

TEST_CASE("uart16550 model character length follows LCR word length and parity and stop bits",
          "[uart16550][model]") {
  uart u;
  u.divisor(4, 0x03);  // 8N1: 10 bits
  CHECK(u.m.char_cycles() == 10 * 64);
  u.wr(LCR, 0x1E);  // 7 data bits, even parity, 2 stop bits: 11 bits
  CHECK(u.m.char_cycles() == 11 * 64);
  u.wr(LCR, 0x04);  // 5 data bits, 1.5 stop bits: 7.5 bits
  CHECK(u.m.char_cycles() == 15 * 32);
  // The line carries only the word's bits.
  u.wr(LCR, 0x02);  // 7N1
  u.wr(THR, 0xFF);
  u.at(1'000'000);
  REQUIRE(u.m.transmitted().size() == 1);
  CHECK(u.m.transmitted()[0].data == 0x7F);
  CHECK(u.m.transmitted()[0].stop_end == 9 * 64);
}

TEST_CASE("uart16550 model transmitter waits while the divisor latch is 0", "[uart16550][model]") {
  uart u;
  u.wr(THR, 'x');
  u.at(1'000'000);
  CHECK(u.m.transmitted().empty());
  CHECK(u.rd(LSR) == 0x00);  // the byte waits in THR
  u.divisor(div10);          // programming the latch starts it
  u.at(1'000'000 + char10);
  REQUIRE(u.m.transmitted().size() == 1);
  CHECK(u.m.transmitted()[0].stop_end == 1'000'000 + char10);
}

TEST_CASE("uart16550 model TX FIFO holds 16 bytes and a write to a full FIFO is lost", "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  for (int i = 0; i < 18; ++i) u.wr(THR, static_cast<std::uint8_t>(i));
  CHECK(u.m.shift_register_busy());
  CHECK(u.m.tx_fifo_level() == 16);
  CHECK(u.m.tx_overflows() == 1);
  u.at(20 * char10);
  const auto line = u.m.transmitted_bytes();
  REQUIRE(line.size() == 17);
  for (int i = 0; i < 17; ++i) CHECK(line[i] == i);
}

TEST_CASE("uart16550 model RX FIFO holds 16 characters and the 17th is lost with OE", "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 17; ++i) bytes.push_back(static_cast<std::uint8_t>('a' + i));
  const cycles last = u.m.host_send(bytes);
  CHECK(last == 17 * char10);
  u.at(16 * char10);
  CHECK(u.rd(LSR) == 0x61);  // data ready, no overrun yet
  u.at(17 * char10);
  CHECK(u.m.rx_fifo_level() == 16);
  CHECK(u.m.rx_overruns() == 1);
  CHECK(u.rd(LSR) == 0x63);  // OE shows as soon as it happens
  CHECK(u.rd(LSR) == 0x61);  // and reading LSR cleared it
  for (int i = 0; i < 16; ++i) CHECK(u.rd(RBR) == 'a' + i);
  CHECK(u.rd(LSR) == 0x60);  // empty: DR clear
  CHECK(u.rd(RBR) == 'p');   // an empty RBR reads its last character again
}

TEST_CASE(
    "uart16550 model error bits belong to the character at the top of the FIFO and bit 7 lasts while one is "
    "left",
    "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.send({'a'});
  u.send({'b'}, {true, false, false});
  u.send({'c'}, {false, true, false});
  u.m.host_send_break();
  u.at(4 * char10);
  REQUIRE(u.m.rx_fifo_level() == 4);
  CHECK(u.rd(LSR) == 0xE1);  // 'a' on top: no PE yet, but an errored character is in the FIFO
  CHECK(u.rd(RBR) == 'a');
  CHECK(u.rd(LSR) == 0xE5);  // 'b' on top: PE
  CHECK(u.rd(LSR) == 0xE1);  // cleared by the read; bit 7 stays ('b' is still there)
  CHECK(u.rd(RBR) == 'b');
  CHECK(u.rd(LSR) == 0xE9);  // 'c': FE
  CHECK(u.rd(RBR) == 'c');
  CHECK(u.rd(LSR) == 0xF1);  // the break: BI, a zero character
  CHECK(u.rd(RBR) == 0x00);
  CHECK(u.rd(LSR) == 0xE0);  // no errored character left: this read clears bit 7
  CHECK(u.rd(LSR) == 0x60);
}

TEST_CASE("uart16550 model in 16450 mode a second character overwrites RBR and sets OE",
          "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(IER, 0x01);
  u.send({'1', '2'});
  u.at(char10);
  CHECK(u.rd(IIR) == 0x04);  // no FIFO bits in 16450 mode; data available at one character
  u.at(2 * char10);
  CHECK(u.rd(LSR) == 0x63);
  CHECK(u.rd(RBR) == '2');
  CHECK(u.rd(IIR) == 0x01);
  CHECK(u.m.rx_overruns() == 1);
}

TEST_CASE("uart16550 model receiver line status is the first IIR source and reading LSR clears it",
          "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.wr(IER, 0x04);
  u.send({'z'}, {false, true, false});
  u.at(char10 - 1);
  CHECK(u.rd(IIR) == 0xC1);
  CHECK_FALSE(u.m.irq().level());
  u.at(char10);
  CHECK(u.m.irq().level());
  CHECK(u.rd(IIR) == 0xC6);
  CHECK(u.rd(IIR) == 0xC6);  // reading IIR does not clear it
  CHECK(u.rd(LSR) == 0xE9);  // DR, FE, THRE, TEMT and bit 7 (the errored character is still there)
  CHECK(u.rd(IIR) == 0xC1);
  CHECK_FALSE(u.m.irq().level());
}

TEST_CASE("uart16550 model received data available follows the trigger level", "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(IER, 0x01);
  u.wr(FCR, 0x41);  // FIFOs on, trigger 4
  u.send({1, 2, 3, 4, 5});
  u.at(3 * char10);
  CHECK(u.rd(IIR) == 0xC1);
  u.at(4 * char10);
  CHECK(u.rd(IIR) == 0xC4);
  CHECK(u.m.irq().level());
  CHECK(u.rd(RBR) == 1);  // 3 left: below the trigger
  CHECK(u.rd(IIR) == 0xC1);
  u.at(5 * char10);
  CHECK(u.rd(IIR) == 0xC4);
  // Trigger levels 8 and 14.
  u.wr(FCR, 0x83);
  u.send({0, 0, 0, 0, 0, 0, 0, 0});
  u.at(13 * char10 - 1);
  CHECK(u.rd(IIR) == 0xC1);
  u.at(13 * char10);
  CHECK(u.rd(IIR) == 0xC4);
  u.wr(FCR, 0xC3);
  u.send(std::vector<std::uint8_t>(14, 0));
  u.at(26 * char10);
  CHECK(u.rd(IIR) == 0xC1);
  u.at(27 * char10);
  CHECK(u.rd(IIR) == 0xC4);
}

TEST_CASE("uart16550 model character timeout comes four character times after the last character in or out",
          "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(IER, 0x01);
  u.wr(FCR, 0x81);  // trigger 8: two characters alone never reach it
  u.send({'p', 'q'});
  const cycles arrived = 2 * char10;
  u.at(arrived);
  CHECK(u.m.next_event() == arrived + 4 * char10);
  u.at(arrived + 4 * char10 - 1);
  CHECK(u.rd(IIR) == 0xC1);
  u.at(arrived + 4 * char10);
  CHECK(u.rd(IIR) == 0xCC);
  CHECK(u.m.irq().level());
  CHECK(u.rd(IIR) == 0xCC);  // IIR does not clear it
  // Once it has occurred, a new character does not clear it; reading one does.
  u.send({'r'});
  u.at(arrived + 5 * char10);
  CHECK(u.rd(IIR) == 0xCC);
  const cycles read_at = arrived + 5 * char10 + 100;
  u.at(read_at);
  CHECK(u.rd(RBR) == 'p');
  CHECK(u.rd(IIR) == 0xC1);
  CHECK_FALSE(u.m.irq().level());
  // The timer restarted at that read: two characters still wait.
  CHECK(u.m.next_event() == read_at + 4 * char10);
  u.at(read_at + 4 * char10);
  CHECK(u.rd(IIR) == 0xCC);
  CHECK(u.rd(RBR) == 'q');
  CHECK(u.rd(RBR) == 'r');
  u.at(read_at + 100 * char10);
  CHECK(u.rd(IIR) == 0xC1);  // an empty FIFO never times out
  CHECK(u.m.next_event() == cpsdrive::board::never);
}

TEST_CASE("uart16550 model new character before the timeout restarts its timer", "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(IER, 0x01);
  u.wr(FCR, 0x81);
  u.m.schedule_rx(char10, 'a');
  u.m.schedule_rx(4 * char10, 'b');  // 3 character times later
  u.at(5 * char10);
  CHECK(u.rd(IIR) == 0xC1);
  u.at(8 * char10 - 1);
  CHECK(u.rd(IIR) == 0xC1);
  u.at(8 * char10);
  CHECK(u.rd(IIR) == 0xCC);
}

TEST_CASE(
    "uart16550 model THR empty is raised when the FIFO empties or ETBEI turns on and cleared by an IIR read "
    "or a THR write",
    "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.wr(IER, 0x02);  // THR is empty: the interrupt comes at once
  CHECK(u.m.irq().level());
  CHECK(u.rd(IIR) == 0xC2);
  CHECK(u.rd(IIR) == 0xC1);  // the read that reported it cleared it
  CHECK_FALSE(u.m.irq().level());

  u.wr(THR, 'x');  // into the shift register: THR empty again at once
  u.wr(THR, 'y');  // this write cleared it and 'y' waits in the FIFO
  CHECK(u.rd(IIR) == 0xC1);
  u.at(char10);  // 'y' moves to the shift register: the FIFO is empty
  CHECK(u.rd(IIR) == 0xC2);
  u.wr(THR, 'z');  // a THR write clears it too
  CHECK(u.rd(IIR) == 0xC1);

  // Turning ETBEI off forgets it; on again with THR empty raises it again.
  u.at(10 * char10);
  CHECK(u.rd(LSR) == 0x60);
  u.wr(IER, 0x00);
  u.wr(IER, 0x02);
  CHECK(u.rd(IIR) == 0xC2);
}

TEST_CASE("uart16550 model IIR read that reports a higher source leaves THR empty pending",
          "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.send({'e'}, {true, false, false});
  u.at(char10);
  u.wr(IER, 0x07);  // RLS, RDA, THRE all pending now
  CHECK(u.rd(IIR) == 0xC6);
  CHECK(u.rd(LSR) == 0xE5);
  CHECK(u.rd(IIR) == 0xC4);  // trigger 1: one character is enough
  CHECK(u.rd(RBR) == 'e');
  CHECK(u.rd(IIR) == 0xC2);  // still pending: the earlier reads reported other sources
  CHECK(u.rd(IIR) == 0xC1);
}

TEST_CASE("uart16550 model modem status deltas raise the lowest source and reading MSR clears them",
          "[uart16550][model]") {
  uart u;
  u.wr(IER, 0x08);
  u.m.set_modem_inputs(true, false, false, false);
  CHECK(u.m.irq().level());
  CHECK(u.rd(IIR) == 0x00);  // modem status, 16450 mode
  CHECK(u.rd(MSR) == 0x11);  // CTS and DCTS
  CHECK(u.rd(IIR) == 0x01);
  CHECK(u.rd(MSR) == 0x10);
  // RI: only its trailing edge (ring over) sets TERI.
  u.m.set_modem_inputs(true, false, true, false);
  CHECK(u.rd(IIR) == 0x01);
  u.m.set_modem_inputs(true, false, false, false);
  CHECK(u.rd(MSR) == 0x14);
  u.m.set_modem_inputs(false, true, false, true);
  CHECK(u.rd(MSR) == 0xAB);  // DSR, DCD; DCTS, DDSR, DDCD
}

TEST_CASE(
    "uart16550 model with every source pending IIR reports them in priority order and IER masks the output",
    "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.send({'1'}, {false, true, false});
  u.at(char10);
  u.m.set_modem_inputs(false, true, false, false);
  CHECK_FALSE(u.m.irq().level());  // everything pending, nothing enabled
  CHECK(u.rd(IIR) == 0xC1);
  u.wr(IER, 0x0F);
  CHECK(u.m.irq().level());
  CHECK(u.rd(IIR) == 0xC6);
  (void)u.rd(LSR);
  CHECK(u.rd(IIR) == 0xC4);
  (void)u.rd(RBR);
  CHECK(u.rd(IIR) == 0xC2);
  CHECK(u.rd(IIR) == 0xC0);  // modem status
  (void)u.rd(MSR);
  CHECK(u.rd(IIR) == 0xC1);
  CHECK_FALSE(u.m.irq().level());
}

TEST_CASE(
    "uart16550 model FCR resets empty one FIFO each and mode changes empty both and other bits need FCR0",
    "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.send({1, 2, 3});
  u.at(3 * char10);
  for (int i = 0; i < 5; ++i) u.wr(THR, 'a');
  REQUIRE(u.m.rx_fifo_level() == 3);
  REQUIRE(u.m.tx_fifo_level() == 4);
  u.wr(FCR, 0x03);  // RX reset
  CHECK(u.m.rx_fifo_level() == 0);
  CHECK(u.m.tx_fifo_level() == 4);
  u.wr(FCR, 0x05);  // TX reset: the character in the shift register still finishes
  CHECK(u.m.tx_fifo_level() == 0);
  CHECK(u.rd(LSR) == 0x20);
  u.at(4 * char10);
  CHECK(u.m.transmitted().size() == 1);
  CHECK(u.rd(LSR) == 0x60);

  // Trigger bits written with FCR0 = 0 are not programmed (and leave FIFO mode).
  u.wr(FCR, 0xC0);
  CHECK(u.rd(IIR) == 0x01);
  u.wr(IER, 0x01);
  u.wr(FCR, 0x01);  // trigger 1
  u.send({9});
  u.at(10 * char10);
  CHECK(u.rd(IIR) == 0xC4);
  u.wr(FCR, 0x00);  // back to 16450 mode: the FIFO is emptied
  CHECK(u.m.rx_fifo_level() == 0);
  CHECK(u.rd(IIR) == 0x01);
}

TEST_CASE("uart16550 model loopback returns the transmitter's characters to the receiver and MCR to MSR",
          "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.wr(MCR, 0x10);
  u.wr(THR, 'L');
  u.send({'h'});  // the receiver's input is disconnected: lost
  u.at(char10);
  CHECK(u.m.transmitted().empty());  // the line stays marking
  CHECK(u.rd(LSR) == 0x61);
  CHECK(u.rd(RBR) == 'L');
  CHECK(u.m.rx_lost_in_loopback() == 1);
  u.wr(MCR, 0x12);  // RTS -> CTS
  CHECK(u.rd(MSR) == 0x11);
  u.wr(MCR, 0x1D);  // DTR -> DSR, OUT1 -> RI, OUT2 -> DCD; CTS drops
  CHECK(u.rd(MSR) == 0xEB);
  u.wr(MCR, 0x00);  // out of loopback: the (idle) inputs again
  CHECK(u.rd(MSR) == 0x0E);
}

TEST_CASE("uart16550 model next_event announces the next transmitted character and arrival and timeout",
          "[uart16550][model]") {
  uart u;
  u.divisor(div10);
  u.wr(FCR, 0x01);
  u.m.schedule_rx(5000, 'k');
  CHECK(u.m.next_event() == 5000);
  u.wr(THR, 'o');
  CHECK(u.m.next_event() == char10);
  u.at(char10);
  CHECK(u.m.next_event() == 5000);
  u.at(5000);
  CHECK(u.m.next_event() == 5000 + 4 * char10);
  CHECK_THROWS_AS(u.m.schedule_rx(10, 'x'), std::invalid_argument);
  uart16550_model fresh(0);
  const std::vector<std::uint8_t> one{1};
  CHECK_THROWS_AS(fresh.host_send(one), std::logic_error);
}
