// tb_uart16550: self-checking Verilator test bench for rtl/uart16550 (uart16550_axil). It drives the
// AXI4-Lite slave and the pins cycle by cycle: the serial input from waveforms it builds (good
// characters, parity and framing errors, breaks, false starts), the modem inputs; it decodes the
// serial output itself (every cycle of every bit, data, parity, stop bits, character spacing) and
// checks register values against the rules of the project's C++ model (firmware/board/uart16550,
// tests/firmware/uart16550/test_uart16550_model.cpp): reset values, DLAB, decoding and byte lanes,
// THRE/TEMT, FIFOs and their overflow/overrun, LSR errors and bit 7, IIR sources and priorities,
// trigger levels, the character timeout (to the cycle), MSR deltas, loopback, FCR resets; and that
// accesses landing in the very cycle of a line event lose nothing. tb_uart16550_diff.cpp compares
// the RTL with the model itself on random traffic.
//
// Built twice, for the board's 4-byte stride and for a byte-wide 16550:
//   verilator ... -GREG_SHIFT=2 -CFLAGS -DTB_REG_SHIFT=2   (and 0 / 0)
// Usage: tb_uart16550 [--vcd FILE] [--bench CYCLES] [--bench-divisor N]
//   --bench: after the checks, measure clock cycles per second while the UART transmits
//   continuously (TX FIFO kept filled over AXI, 8N1 at --bench-divisor), once through the bench's
//   harness (line decoder on) and once with only the two evals per cycle between refills.
// Exit status 0 when every check passed; each failed check prints what differed.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "tb_uart16550_bench.hpp"

namespace {
using namespace tb;

// ---------------------------------------------------------------- tests
void test_reset_values() {
  current_test = "reset values";
  bench& b = *S;
  b.reset();
  CHECK_EQ(b.rd(IER), 0x00);
  CHECK_EQ(b.rd(IIR), 0x01);
  CHECK_EQ(b.rd(LCR), 0x00);
  CHECK_EQ(b.rd(MCR), 0x00);
  CHECK_EQ(b.rd(LSR), 0x60);
  CHECK_EQ(b.rd(MSR), 0x00);
  CHECK_EQ(b.rd(SCR), 0x00);
  CHECK_EQ(b.rd(RBR), 0x00);
  CHECK(!b.top->irq);
  CHECK_EQ(b.top->sout, 1);
  CHECK_EQ(b.top->rts_n, 1);
  CHECK_EQ(b.top->dtr_n, 1);
  CHECK_EQ(b.top->out1_n, 1);
  CHECK_EQ(b.top->out2_n, 1);
  b.wr(LCR, 0x80);
  CHECK_EQ(b.rd(DLL), 0x00);
  CHECK_EQ(b.rd(DLM), 0x00);
  b.wr(LCR, 0x00);
  // MSR 7:4 are the inputs after a reset, with no deltas (the model's reset()).
  b.wr(LCR, 0x1B);
  b.wr(IER, 0x0F);
  b.reset(true, false, false, true);
  CHECK_EQ(b.rd(MSR), 0x90);
  CHECK_EQ(b.rd(LCR), 0x00);
  CHECK_EQ(b.rd(IER), 0x00);
  CHECK_EQ(b.rd(IIR), 0x01);
  CHECK(!b.top->irq);
}

void test_dlab() {
  current_test = "DLAB and divisor latch";
  bench& b = *S;
  b.reset();
  b.wr(IER, 0x05);
  b.wr(LCR, 0x83);
  b.wr(DLL, 0x36);
  b.wr(DLM, 0x01);
  CHECK_EQ(b.rd(DLL), 0x36);
  CHECK_EQ(b.rd(DLM), 0x01);
  CHECK_EQ(b.root().uart16550_axil__DOT__core__DOT__dll, 0x36);
  CHECK_EQ(b.root().uart16550_axil__DOT__core__DOT__dlm, 0x01);
  CHECK_EQ(b.root().uart16550_axil__DOT__core__DOT__lcr, 0x83);
  CHECK_EQ(b.tx_level(), 0);  // the DLL write did not go to the transmitter
  CHECK(!b.tsr_busy());
  b.wr(LCR, 0x03);
  CHECK_EQ(b.rd(IER), 0x05);  // IER kept its value under the latch
  b.wr(IER, 0xFF);
  CHECK_EQ(b.rd(IER), 0x0F);  // IER's upper nibble does not exist
  b.wr(SCR, 0xA5);
  CHECK_EQ(b.rd(SCR), 0xA5);
  b.wr(MCR, 0xFF);
  CHECK_EQ(b.rd(MCR), 0x1F);
  CHECK_EQ(b.root().uart16550_axil__DOT__core__DOT__mcr, 0x1F);
  b.wr(MCR, 0x00);  // loopback on and off again: MSR saw the outputs come and go
  b.wr(LSR, 0x00);  // read-only
  b.wr(MSR, 0xFF);
  CHECK_EQ(b.rd(LSR), 0x60);
  CHECK_EQ(b.rd(MSR), 0x0F);
  CHECK_EQ(b.rd(MSR), 0x00);
}

void test_decoding() {
  current_test = "address decoding and byte lanes";
  bench& b = *S;
  b.reset();
  const std::uint32_t scr = bench::addr_of(SCR), lsr = bench::addr_of(LSR);
  const unsigned sl = bench::lane_of(scr), ll = bench::lane_of(lsr);
  CHECK_EQ(b.axi_read(lsr), 0x60u << (8 * ll));
  b.axi_write(scr, 0x5Au << (8 * sl), static_cast<std::uint8_t>(1u << sl));
  CHECK_EQ(b.axi_read(scr), 0x5Au << (8 * sl));
  // A write without its lane's strobe does nothing, the other lanes carry nothing.
  b.axi_write(scr, 0xFFFFFFFFu, static_cast<std::uint8_t>(0xF & ~(1u << sl)));
  CHECK_EQ(b.axi_read(scr), 0x5Au << (8 * sl));
  b.axi_write(scr, 0xFFFFFF11u << (8 * sl), 0xF);
  CHECK_EQ(b.axi_read(scr), 0x11u << (8 * sl));
  if (reg_shift == 2) {
    CHECK_EQ(b.axi_read(lsr + 1), 0);  // a byte lane off the stride decodes to nothing
    CHECK_EQ(b.axi_read(lsr + 2), 0);
    b.axi_write(scr + 2, 0xFFFFFFFF, 0x4);
    b.axi_write(scr + 1, 0xFFFFFFFF, 0xF);
    CHECK_EQ(b.axi_read(scr), 0x11);
  }
  // Outside the eight registers: reads 0, writes nothing, no side effects (a read of IIR's alias
  // would clear THRE, a write of THR's alias would transmit).
  const std::uint32_t span = 8u << reg_shift;
  for (std::uint32_t a : {0x0000u, reg_base - 4u, reg_base - 1u, reg_base + span, reg_base + span + 7u,
                          reg_base + 0x0FF0u, 0xFFFCu}) {
    a &= 0xFFFFu;
    if (((a - reg_base) & 0xFFFFu) < span) continue;  // (a REG_OFFSET near 0 or the window's end)
    CHECK_EQ(b.axi_read(a), 0);
    b.axi_write(a, 0xFFFFFFFF, 0xF);
  }
  CHECK_EQ(b.axi_read(scr), 0x11u << (8 * sl));
  CHECK_EQ(b.rd(LCR), 0x00);
  CHECK_EQ(b.rd(IER), 0x00);
  CHECK_EQ(b.tx_level(), 0);
  CHECK_EQ(b.rd(LSR), 0x60);
}

// Waits for the line to go quiet (no character in progress on sout for a while).
void wait_tx_idle(bench& b, std::uint64_t max) {
  CHECK(b.run_until([&] { return !b.tsr_busy() && b.tx_level() == 0; }, max));
  b.idle(4);
}

void test_transmit_8n1() {
  current_test = "transmit 8N1: THRE/TEMT, line, spacing";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);  // bit 64 cycles, character 640
  b.wr(FCR, 0x07);
  const std::uint64_t c = b.char_cycles();
  CHECK_EQ(c, 640);
  b.wr(THR, 'A');
  const std::uint64_t wrote = b.last_access_edge;
  CHECK_EQ(b.rd(LSR), 0x20);  // straight into the shift register: THR empty, transmitter busy
  CHECK(b.tsr_busy());
  b.wr(THR, 'B');
  b.wr(THR, 'C');
  CHECK_EQ(b.rd(LSR), 0x00);
  CHECK_EQ(b.tx_level(), 2);
  CHECK(b.run_until([&] { return b.tx_level() == 1; }, 2 * c));
  CHECK_EQ(b.rd(LSR), 0x00);  // 'B' in the shift register, 'C' in the FIFO
  CHECK(b.run_until([&] { return b.tx_level() == 0; }, 2 * c));
  CHECK_EQ(b.rd(LSR), 0x20);  // 'C' in the shift register: the FIFO is empty, the line is not
  CHECK(b.run_until([&] { return !b.tsr_busy(); }, 2 * c));
  b.idle(2);
  CHECK_EQ(b.rd(LSR), 0x60);
  b.idle(c);
  const auto& l = b.mon.chars;
  CHECK_EQ(l.size(), 3);
  if (l.size() == 3) {
    CHECK_EQ(l[0].data, 'A');
    CHECK_EQ(l[1].data, 'B');
    CHECK_EQ(l[2].data, 'C');
    for (const auto& ch : l) {
      CHECK(ch.shape_ok);
      CHECK(ch.stop_ok);
      CHECK_EQ(ch.end - ch.start, c);
    }
    // Back to back: each start bit begins in the cycle the previous stop bit ended.
    CHECK_EQ(l[1].start - l[0].start, c);
    CHECK_EQ(l[2].start - l[1].start, c);
    CHECK_EQ(l[1].start, l[0].end);
    // A write to an idle transmitter starts the start bit within a few cycles.
    CHECK(l[0].start - wrote <= 4);
    std::printf("  [%s] THR write edge %llu -> start bit on sout at %llu (%llu cycles)\n", current_test,
                static_cast<unsigned long long>(wrote), static_cast<unsigned long long>(l[0].start),
                static_cast<unsigned long long>(l[0].start - wrote));
  }
}

void transmit_format(std::uint8_t line, unsigned div, const std::vector<std::uint8_t>& data,
                     const char* name) {
  current_test = name;
  bench& b = *S;
  b.reset();
  b.program(div, line);
  b.wr(FCR, 0x01);
  for (std::uint8_t v : data) b.wr(THR, v);
  const std::uint64_t c = b.char_cycles();
  wait_tx_idle(b, (data.size() + 2) * c);
  b.idle(c);
  const fmt f = fmt::of_lcr(line);
  const std::uint8_t mask = static_cast<std::uint8_t>((1u << f.wlen) - 1);
  const auto& l = b.mon.chars;
  CHECK_EQ(l.size(), data.size());
  for (std::size_t i = 0; i < l.size() && i < data.size(); ++i) {
    CHECK_EQ(l[i].data, data[i] & mask);
    CHECK(l[i].shape_ok);
    CHECK(l[i].parity_ok);
    CHECK(l[i].stop_ok);
    CHECK_EQ(l[i].end - l[i].start, c);
    if (i > 0) CHECK_EQ(l[i].start - l[i - 1].start, c);
  }
}

void test_transmit_formats() {
  // The model's character lengths: 8N1 10 bits, 7E2 11, 5 bits with 1.5 stop 7.5.
  transmit_format(0x1E, 3, {0x00, 0x7F, 0x55, 0x2A, 0xFF}, "transmit 7E2");
  transmit_format(0x04, 2, {0x1F, 0x00, 0x15, 0xFF}, "transmit 5N1.5");
  transmit_format(0x09, 1, {0x3F, 0x01, 0x20, 0x00}, "transmit 6O1");
  transmit_format(0x2B, 2, {0x00, 0xFF, 0x81}, "transmit 8 mark parity");
  transmit_format(0x3B, 2, {0x00, 0xFF, 0x81}, "transmit 8 space parity");
  transmit_format(0x02, 4, {0xFF, 0x80}, "transmit 7N1 masks data");
  transmit_format(0x0F, 3, {0xA5, 0x5A, 0x00}, "transmit 8O2");
  transmit_format(0x0C, 1, {0x1A, 0x05}, "transmit 5O1.5");
  transmit_format(0x03, 300, {0x96}, "transmit 8N1 divisor 300");

  current_test = "transmit LCR change affects the next character only";
  bench& b = *S;
  b.reset();
  b.program(2, 0x03);
  b.wr(FCR, 0x01);
  b.wr(THR, 0xC3);
  b.wr(LCR, 0x1A);  // 7E1 for what follows; the character on the line stays 8N1
  b.idle(5);
  const std::uint64_t c8 = b.char_cycles();
  CHECK(b.run_until([&] { return !b.tsr_busy(); }, 2 * c8));
  b.idle(5);
  CHECK_EQ(b.mon.chars.size(), 1);
  if (!b.mon.chars.empty()) {
    CHECK_EQ(b.mon.chars[0].data, 0xC3);
    CHECK_EQ(b.mon.chars[0].end - b.mon.chars[0].start, c8);
  }
}

void test_break_control() {
  current_test = "LCR break forces sout low";
  bench& b = *S;
  b.reset();
  b.program(2, 0x03);
  b.wr(LCR, 0x43);
  b.idle(3);
  CHECK_EQ(b.top->sout, 0);
  b.idle(100);
  CHECK_EQ(b.top->sout, 0);
  b.wr(LCR, 0x03);
  b.idle(3);
  CHECK_EQ(b.top->sout, 1);
}

void test_tx_waits_for_divisor() {
  current_test = "transmitter waits while the divisor is 0";
  bench& b = *S;
  b.reset();
  b.wr(THR, 'x');
  b.idle(5000);
  CHECK_EQ(b.mon.low_cycles, 0);
  CHECK_EQ(b.rd(LSR), 0x00);  // the byte waits in THR
  CHECK(!b.tsr_busy());
  b.program(2, 0x03);  // programming the latch starts it
  const std::uint64_t prog = b.last_access_edge;
  wait_tx_idle(b, 3 * b.char_cycles());
  b.idle(b.char_cycles());
  CHECK_EQ(b.mon.chars.size(), 1);
  if (!b.mon.chars.empty()) {
    CHECK_EQ(b.mon.chars[0].data, 'x');
    CHECK(b.mon.chars[0].start - prog < 20);
  }
}

void test_tx_fifo_full() {
  current_test = "TX FIFO holds 16, a write to a full FIFO is lost";
  bench& b = *S;
  b.reset();
  b.program(10, 0x03);
  b.wr(FCR, 0x01);
  for (int i = 0; i < 18; ++i) b.wr(THR, static_cast<std::uint8_t>(i));
  CHECK(b.tsr_busy());
  CHECK_EQ(b.tx_level(), 16);
  CHECK_EQ(b.overflow_pulses, 1);
  wait_tx_idle(b, 20 * b.char_cycles());
  b.idle(b.char_cycles());
  CHECK_EQ(b.mon.chars.size(), 17);
  for (std::size_t i = 0; i < b.mon.chars.size(); ++i) {
    CHECK_EQ(b.mon.chars[i].data, i);
    if (i > 0) CHECK_EQ(b.mon.chars[i].start - b.mon.chars[i - 1].start, b.char_cycles());
  }

  current_test = "16450 mode: THR holds one byte";
  b.reset();
  b.program(10, 0x03);
  b.wr(THR, 1);  // shift register
  b.wr(THR, 2);  // THR
  b.wr(THR, 3);  // lost
  CHECK_EQ(b.tx_level(), 1);
  CHECK_EQ(b.overflow_pulses, 1);
  wait_tx_idle(b, 4 * b.char_cycles());
  b.idle(b.char_cycles());
  CHECK_EQ(b.mon.chars.size(), 2);
}

void test_receive(std::uint8_t line, unsigned div, const char* name) {
  current_test = name;
  bench& b = *S;
  b.reset();
  b.program(div, line);
  b.wr(FCR, 0x01);
  const fmt f = fmt::of_lcr(line);
  const std::uint8_t mask = static_cast<std::uint8_t>((1u << f.wlen) - 1);
  std::vector<std::uint8_t> data;
  for (int i = 0; i < 12; ++i) data.push_back(static_cast<std::uint8_t>(i * 37 + 11));
  data.push_back(0x00);
  data.push_back(0xFF);
  // The first one alone, to time its arrival in the FIFO against the end of its stop bit.
  const bench::sent first = b.send(data[0]);
  CHECK(b.run_until([&] { return b.rx_level() == 1; }, 2 * b.char_cycles()));
  const std::uint64_t arrived = b.cyc;
  CHECK(arrived >= first.first_stop_end);
  CHECK(arrived <= first.first_stop_end + 4);
  std::printf("  [%s] first stop bit ends %llu, character in the FIFO (rx_level) at %llu (+%llu)\n", name,
              static_cast<unsigned long long>(first.first_stop_end), static_cast<unsigned long long>(arrived),
              static_cast<unsigned long long>(arrived - first.first_stop_end));
  b.drain_line();
  // The rest back to back.
  for (std::size_t i = 1; i < data.size(); ++i) b.send(data[i]);
  b.drain_line();
  CHECK_EQ(b.rx_level(), data.size());
  CHECK_EQ(b.rd(LSR), 0x61);
  for (std::uint8_t v : data) CHECK_EQ(b.rd(RBR), v & mask);
  CHECK_EQ(b.rd(LSR), 0x60);
  CHECK_EQ(b.overrun_pulses, 0);
}

void test_receive_stream() {
  current_test = "receive 200 back-to-back characters while reading";
  bench& b = *S;
  b.reset();
  b.program(2, 0x03);
  b.wr(FCR, 0x01);
  std::vector<std::uint8_t> data;
  for (int i = 0; i < 200; ++i) data.push_back(static_cast<std::uint8_t>(i * 7 + 3 + (i >> 3)));
  b.send_all(data);
  std::vector<std::uint8_t> got;
  for (int guard = 0; got.size() < data.size() && guard < 100000; ++guard) {
    if (b.rd(LSR) & 0x01) got.push_back(b.rd(RBR));
  }
  CHECK(got == data);
  CHECK_EQ(b.overrun_pulses, 0);
  CHECK_EQ(b.rd(LSR), 0x60);
}

void test_false_start() {
  current_test = "false start bit is ignored";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);
  b.wr(FCR, 0x01);
  b.drv.push(0, 16 * 4 / 2 - 8);  // shorter than half a bit: high again at mid-bit
  b.drv.push(1, 16 * 4 * 12);
  b.drain_line();
  CHECK_EQ(b.rx_level(), 0);
  b.send('Q');
  b.drain_line();
  CHECK_EQ(b.rx_level(), 1);
  CHECK_EQ(b.rd(LSR), 0x61);
  CHECK_EQ(b.rd(RBR), 'Q');
  // A glitch just before a character (the line back high for a few cycles) does not disturb it.
  b.drv.push(0, 10);
  b.drv.push(1, 3);
  b.send('R');
  b.drain_line();
  CHECK_EQ(b.rd(RBR), 'R');
  CHECK_EQ(b.rd(LSR), 0x60);
}

void test_rx_errors() {
  current_test = "receive errors: PE, FE, break, bit 7 (model's rules)";
  bench& b = *S;
  b.reset();
  b.program(4, 0x1B);  // 8E1
  b.wr(FCR, 0x01);
  // All back to back: the next start bit begins right where the errored character's stop bit ends.
  b.send('a');
  b.send('b', fault::parity);
  b.send('c', fault::framing);
  b.send(0x55, fault::brk);
  b.send('d');
  b.drain_line();
  CHECK_EQ(b.rx_level(), 5);
  CHECK_EQ(b.rd(LSR), 0xE1);  // 'a' on top: no PE yet, but an errored character is in the FIFO
  CHECK_EQ(b.rd(RBR), 'a');
  CHECK_EQ(b.rd(LSR), 0xE5);  // 'b' on top: PE
  CHECK_EQ(b.rd(LSR), 0xE1);  // cleared by the read; bit 7 stays ('b' is still there)
  CHECK_EQ(b.rd(RBR), 'b');
  CHECK_EQ(b.rd(LSR), 0xE9);  // 'c': FE
  CHECK_EQ(b.rd(RBR), 'c');
  CHECK_EQ(b.rd(LSR), 0xF1);  // the break: BI only, a zero character
  CHECK_EQ(b.rd(RBR), 0x00);
  CHECK_EQ(b.rd(LSR), 0xE1);  // 'd': good; no errored character left: this read clears bit 7
  CHECK_EQ(b.rd(LSR), 0x61);
  CHECK_EQ(b.rd(RBR), 'd');
  CHECK_EQ(b.rd(LSR), 0x60);

  current_test = "receive errors: PE/FE of an RBR-read character move into LSR";
  b.send('e', fault::framing);
  b.send('f', fault::parity);
  b.drain_line();
  CHECK_EQ(b.rd(RBR), 'e');  // FE not read from LSR before: it stays, 'f' adds PE
  CHECK_EQ(b.rd(LSR), 0xED);
  CHECK_EQ(b.rd(RBR), 'f');
  CHECK_EQ(b.rd(LSR), 0xE0);
  CHECK_EQ(b.rd(LSR), 0x60);

  current_test = "receive errors: 16450 mode shows no bit 7";
  b.wr(FCR, 0x00);
  b.send('g', fault::framing);
  b.drain_line();
  CHECK_EQ(b.rd(LSR), 0x69);
  CHECK_EQ(b.rd(RBR), 'g');
  CHECK_EQ(b.rd(LSR), 0x60);

  current_test = "receive errors: break on a 7N2 line, then a character at once";
  b.reset();
  b.program(3, 0x06);  // 7N2
  b.wr(FCR, 0x01);
  b.send(0, fault::brk);
  b.send('z');
  b.drain_line();
  CHECK_EQ(b.rd(LSR), 0xF1);
  CHECK_EQ(b.rd(RBR), 0x00);
  CHECK_EQ(b.rd(RBR), 'z');
  CHECK_EQ(b.rd(LSR), 0xE0);  // bit 7 lasts until an LSR read finds no errored character
  CHECK_EQ(b.rd(LSR), 0x60);

  current_test = "receive errors: a long break is one character";
  b.reset();
  b.program(2, 0x03);
  b.wr(FCR, 0x01);
  b.drv.push(0, 16 * 2 * 40);  // four character times low
  b.drv.push(1, 16 * 2 * 3);
  b.send('k');
  b.drain_line();
  CHECK_EQ(b.rx_level(), 2);
  CHECK_EQ(b.rd(LSR), 0xF1);
  CHECK_EQ(b.rd(RBR), 0x00);
  CHECK_EQ(b.rd(RBR), 'k');
  CHECK_EQ(b.rd(LSR), 0xE0);
  CHECK_EQ(b.rd(LSR), 0x60);
}

void test_rx_overrun() {
  current_test = "RX FIFO overrun: 16 kept, the 17th lost with OE";
  bench& b = *S;
  b.reset();
  b.program(2, 0x03);
  b.wr(FCR, 0x01);
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < 17; ++i) bytes.push_back(static_cast<std::uint8_t>('a' + i));
  for (int i = 0; i < 16; ++i) b.send(bytes[i]);
  b.drain_line();
  CHECK_EQ(b.rd(LSR), 0x61);  // data ready, no overrun yet
  b.send(bytes[16]);
  b.drain_line();
  CHECK_EQ(b.rx_level(), 16);
  CHECK_EQ(b.overrun_pulses, 1);
  CHECK_EQ(b.rd(LSR), 0x63);  // OE shows as soon as it happens
  CHECK_EQ(b.rd(LSR), 0x61);  // and reading LSR cleared it
  for (int i = 0; i < 16; ++i) CHECK_EQ(b.rd(RBR), 'a' + i);
  CHECK_EQ(b.rd(LSR), 0x60);
  CHECK_EQ(b.rd(RBR), 'p');  // an empty RBR reads its last character again
  CHECK_EQ(b.rd(RBR), 'p');

  current_test = "RX FIFO overrun: 40 sent, 24 lost, one OE";
  b.reset();
  b.program(2, 0x03);
  b.wr(FCR, 0x87);
  b.wr(IER, 0x05);
  for (int i = 0; i < 40; ++i) b.send(static_cast<std::uint8_t>(i));
  b.drain_line();
  CHECK_EQ(b.rx_level(), 16);
  CHECK_EQ(b.overrun_pulses, 24);
  CHECK(b.top->irq);
  CHECK_EQ(b.rd(IIR), 0xC6);
  CHECK_EQ(b.rd(LSR), 0x63);
  CHECK_EQ(b.rd(IIR), 0xC4);
  for (int i = 0; i < 16; ++i) CHECK_EQ(b.rd(RBR), i);
  CHECK_EQ(b.rd(IIR), 0xC1);

  current_test = "16450 mode: a second character overwrites RBR and sets OE";
  b.reset();
  b.program(2, 0x03);
  b.wr(IER, 0x01);
  b.send('1');
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0x04);  // no FIFO bits in 16450 mode; data available at one character
  b.send('2', fault::framing);
  b.drain_line();
  CHECK_EQ(b.rd(LSR), 0x6B);  // OE and the new character's FE
  CHECK_EQ(b.rd(RBR), '2');
  CHECK_EQ(b.rd(IIR), 0x01);
  CHECK_EQ(b.overrun_pulses, 1);
  CHECK_EQ(b.rd(LSR), 0x60);
}

void test_trigger_levels() {
  current_test = "received data available follows the trigger level";
  bench& b = *S;
  b.reset();
  b.program(2, 0x03);
  b.wr(IER, 0x01);
  b.wr(FCR, 0x41);  // FIFOs on, trigger 4
  for (int i = 1; i <= 3; ++i) b.send(static_cast<std::uint8_t>(i));
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK(!b.top->irq);
  b.send(4);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC4);
  CHECK(b.top->irq);
  CHECK_EQ(b.rd(RBR), 1);  // 3 left: below the trigger
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK(!b.top->irq);
  b.send(5);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC4);
  // Trigger 8 (the RX reset empties the FIFO).
  b.wr(FCR, 0x83);
  for (int i = 0; i < 7; ++i) b.send(0);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC1);
  b.send(0);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC4);
  // Trigger 14.
  b.wr(FCR, 0xC3);
  for (int i = 0; i < 13; ++i) b.send(0);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC1);
  b.send(0);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC4);
  // Trigger 1.
  b.wr(FCR, 0x03);
  CHECK_EQ(b.rd(IIR), 0xC1);
  b.send(0);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC4);
  // IER masks it.
  b.wr(IER, 0x00);
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK(!b.top->irq);
}

void test_timeout() {
  current_test = "character timeout at 4 character times";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);
  b.wr(IER, 0x01);
  b.wr(FCR, 0x81);  // trigger 8: two characters alone never reach it
  const std::uint64_t c = b.char_cycles();
  b.send('p');
  const bench::sent last = b.send('q');
  CHECK(b.run_until([&] { return b.rx_level() == 2; }, 3 * c));
  const std::uint64_t arrived = b.cyc;
  CHECK(b.run_until([&] { return b.top->irq != 0; }, 5 * c));
  const std::uint64_t fired = b.cyc;
  CHECK_EQ(fired - arrived, 4 * c);
  CHECK(fired >= last.first_stop_end + 4 * c);  // never early against the line (the driver test's rule)
  std::printf("  [%s] last stop bit ends %llu, in the FIFO %llu, irq at %llu (4 characters = %llu)\n",
              current_test, static_cast<unsigned long long>(last.first_stop_end),
              static_cast<unsigned long long>(arrived), static_cast<unsigned long long>(fired),
              static_cast<unsigned long long>(4 * c));
  CHECK_EQ(b.rd(IIR), 0xCC);
  CHECK_EQ(b.rd(IIR), 0xCC);  // IIR does not clear it
  // Once it has occurred, a new character does not clear it; reading one does.
  b.send('r');
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xCC);
  b.idle(100);
  CHECK_EQ(b.rd(RBR), 'p');
  const std::uint64_t read_at = b.last_access_edge;
  CHECK(!b.top->irq);
  CHECK_EQ(b.rd(IIR), 0xC1);
  // The timer restarted at that read: two characters still wait.
  CHECK(b.run_until([&] { return b.top->irq != 0; }, 5 * c));
  CHECK_EQ(b.cyc - read_at, 4 * c);
  CHECK_EQ(b.rd(IIR), 0xCC);
  CHECK_EQ(b.rd(RBR), 'q');
  CHECK_EQ(b.rd(RBR), 'r');
  b.idle(10 * c);
  CHECK_EQ(b.rd(IIR), 0xC1);  // an empty FIFO never times out
  CHECK(!b.top->irq);

  current_test = "character timeout restarted by a new character";
  b.reset();
  b.program(4, 0x03);
  b.wr(IER, 0x01);
  b.wr(FCR, 0x81);
  b.send('a');
  b.drv.push(1, 2 * c);
  b.send('b');  // 3 character times after 'a'
  CHECK(b.run_until([&] { return b.rx_level() == 2; }, 6 * c));
  const std::uint64_t second = b.cyc;
  CHECK(b.run_until([&] { return b.top->irq != 0; }, 6 * c));
  CHECK_EQ(b.cyc - second, 4 * c);
  CHECK_EQ(b.rd(IIR), 0xCC);

  current_test = "character timeout follows the format (7E2, 5N1.5)";
  for (std::uint8_t line : {std::uint8_t{0x1E}, std::uint8_t{0x04}}) {
    b.reset();
    b.program(3, line);
    b.wr(IER, 0x01);
    b.wr(FCR, 0x41);
    b.send(0x11);
    CHECK(b.run_until([&] { return b.rx_level() == 1; }, 3 * b.char_cycles()));
    const std::uint64_t t = b.cyc;
    CHECK(b.run_until([&] { return b.top->irq != 0; }, 6 * b.char_cycles()));
    CHECK_EQ(b.cyc - t, 4 * b.char_cycles());
    CHECK_EQ(b.rd(IIR), 0xCC);
  }

  current_test = "no character timeout in 16450 mode, RX reset clears it";
  b.reset();
  b.program(4, 0x03);
  b.wr(IER, 0x01);
  b.send('x');
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0x04);
  b.wr(IER, 0x00);
  b.idle(6 * c);
  b.wr(IER, 0x01);
  CHECK_EQ(b.rd(IIR), 0x04);  // data available, never a timeout
  b.wr(FCR, 0x81);            // FIFO mode: the FIFO is emptied
  b.send('y');
  b.drain_line();
  b.idle(5 * c);
  CHECK_EQ(b.rd(IIR), 0xCC);
  b.wr(FCR, 0x83);  // RX reset
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK_EQ(b.rd(LSR), 0x60);
}

void test_rls() {
  current_test = "receiver line status is the first source, reading LSR clears it";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);
  b.wr(FCR, 0x01);
  b.wr(IER, 0x04);
  const bench::sent s = b.send('z', fault::framing);
  CHECK(b.run_until([&] { return b.rx_level() == 1; }, 2 * b.char_cycles()));
  CHECK(b.cyc - s.first_stop_end < 5);
  CHECK(b.top->irq);
  CHECK_EQ(b.rd(IIR), 0xC6);
  CHECK_EQ(b.rd(IIR), 0xC6);  // reading IIR does not clear it
  CHECK_EQ(b.rd(LSR), 0xE9);  // DR, FE, THRE, TEMT and bit 7
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK(!b.top->irq);
}

void test_thre() {
  current_test = "THR empty: ETBEI on, IIR read, THR write";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);
  b.wr(FCR, 0x01);
  b.wr(IER, 0x02);  // THR is empty: the interrupt comes at once
  CHECK(b.top->irq);
  CHECK_EQ(b.rd(IIR), 0xC2);
  CHECK_EQ(b.rd(IIR), 0xC1);  // the read that reported it cleared it
  CHECK(!b.top->irq);
  b.wr(THR, 'x');  // into the shift register: THR empty again at once
  b.wr(THR, 'y');  // this write cleared it and 'y' waits in the FIFO
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK(b.run_until([&] { return b.tx_level() == 0; }, 2 * b.char_cycles()));
  b.idle(1);
  CHECK(b.top->irq);
  CHECK_EQ(b.rd(IIR), 0xC2);  // 'y' moved to the shift register: the FIFO is empty
  b.wr(THR, 'z');             // a THR write clears it too
  CHECK_EQ(b.rd(IIR), 0xC1);
  wait_tx_idle(b, 4 * b.char_cycles());
  CHECK_EQ(b.rd(LSR), 0x60);
  CHECK_EQ(b.rd(IIR), 0xC2);  // 'z' left the FIFO: pending again
  // Turning ETBEI off forgets it; on again with THR empty raises it again.
  b.wr(IER, 0x00);
  CHECK(!b.top->irq);
  b.wr(IER, 0x02);
  CHECK_EQ(b.rd(IIR), 0xC2);
  // Rewriting IER with ETBEI unchanged does not raise it again.
  b.wr(IER, 0x02);
  CHECK_EQ(b.rd(IIR), 0xC1);
  // Changing FCR0 makes it immediate; a TX reset of a non-empty FIFO raises it.
  b.wr(FCR, 0x00);
  CHECK_EQ(b.rd(IIR), 0x02);
  b.wr(FCR, 0x01);
  CHECK_EQ(b.rd(IIR), 0xC2);
  b.wr(THR, 1);
  b.wr(THR, 2);
  b.wr(THR, 3);
  CHECK_EQ(b.rd(IIR), 0xC1);
  b.wr(FCR, 0x05);
  CHECK_EQ(b.tx_level(), 0);
  CHECK_EQ(b.rd(IIR), 0xC2);
  CHECK(b.tsr_busy());  // the character in the shift register finishes
  wait_tx_idle(b, 3 * b.char_cycles());
  b.idle(b.char_cycles());
  CHECK_EQ(b.mon.chars.size(), 4);  // x, y, z, 1
}

void test_iir_priorities() {
  current_test = "IIR: a higher source leaves THR empty pending";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);
  b.wr(FCR, 0x01);
  b.program(4, 0x1B);
  b.send('e', fault::parity);
  b.drain_line();
  b.wr(IER, 0x07);  // RLS, RDA, THRE all pending now
  CHECK_EQ(b.rd(IIR), 0xC6);
  CHECK_EQ(b.rd(LSR), 0xE5);
  CHECK_EQ(b.rd(IIR), 0xC4);  // trigger 1: one character is enough
  CHECK_EQ(b.rd(RBR), 'e');
  CHECK_EQ(b.rd(IIR), 0xC2);  // still pending: the earlier reads reported other sources
  CHECK_EQ(b.rd(IIR), 0xC1);

  current_test = "IIR: every source pending, reported in priority order, IER masks the output";
  b.reset();
  b.program(4, 0x03);
  b.wr(FCR, 0x01);
  b.send('1', fault::framing);
  b.drain_line();
  b.set_modem(false, true, false, false);
  b.idle(4);
  CHECK(!b.top->irq);  // everything pending, nothing enabled
  CHECK_EQ(b.rd(IIR), 0xC1);
  b.wr(IER, 0x0F);
  CHECK(b.top->irq);
  CHECK_EQ(b.rd(IIR), 0xC6);
  (void)b.rd(LSR);
  CHECK_EQ(b.rd(IIR), 0xC4);
  (void)b.rd(RBR);
  CHECK_EQ(b.rd(IIR), 0xC2);
  CHECK_EQ(b.rd(IIR), 0xC0);  // modem status
  (void)b.rd(MSR);
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK(!b.top->irq);
  b.set_modem(false, false, false, false);

  current_test = "IIR: timeout below RDA, above THRE";
  b.reset();
  b.program(2, 0x03);
  b.wr(FCR, 0x41);
  b.send('t');
  b.drain_line();
  b.idle(5 * b.char_cycles());
  b.wr(IER, 0x03);
  CHECK_EQ(b.rd(IIR), 0xCC);
  CHECK_EQ(b.rd(IIR), 0xCC);  // THRE is not reported, so not cleared
  (void)b.rd(RBR);
  CHECK_EQ(b.rd(IIR), 0xC2);
  CHECK_EQ(b.rd(IIR), 0xC1);
}

void test_msr() {
  current_test = "modem status deltas, TERI on RI's trailing edge";
  bench& b = *S;
  b.reset();
  b.wr(IER, 0x08);
  b.set_modem(true, false, false, false);
  b.idle(4);
  CHECK(b.top->irq);
  CHECK_EQ(b.rd(IIR), 0x00);  // modem status, 16450 mode
  CHECK_EQ(b.rd(MSR), 0x11);  // CTS and DCTS
  CHECK_EQ(b.rd(IIR), 0x01);
  CHECK_EQ(b.rd(MSR), 0x10);
  b.set_modem(true, false, true, false);
  b.idle(4);
  CHECK_EQ(b.rd(IIR), 0x01);  // RI's leading edge: nothing
  b.set_modem(true, false, false, false);
  b.idle(4);
  CHECK_EQ(b.rd(MSR), 0x14);
  b.set_modem(false, true, false, true);
  b.idle(4);
  CHECK_EQ(b.rd(MSR), 0xAB);  // DSR, DCD; DCTS, DDSR, DDCD
  CHECK_EQ(b.rd(MSR), 0xA0);
  // A change during the MSR read's cycle is not lost.
  b.set_modem(false, false, false, false);
  CHECK_EQ(b.rd(MSR) & 0x0F, 0);  // the pins reach MSR behind the synchronizer
  b.idle(4);
  CHECK_EQ(b.rd(MSR), 0x0A);

  current_test = "modem outputs follow MCR";
  b.reset();
  b.wr(MCR, 0x0F);
  b.idle(1);
  CHECK_EQ(b.top->dtr_n, 0);
  CHECK_EQ(b.top->rts_n, 0);
  CHECK_EQ(b.top->out1_n, 0);
  CHECK_EQ(b.top->out2_n, 0);
  b.wr(MCR, 0x0A);
  CHECK_EQ(b.top->dtr_n, 1);
  CHECK_EQ(b.top->rts_n, 0);
  CHECK_EQ(b.top->out1_n, 1);
  CHECK_EQ(b.top->out2_n, 0);
}

void test_fcr() {
  current_test = "FCR resets and mode changes";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);
  b.wr(FCR, 0x01);
  b.send_all({1, 2, 3});
  b.drain_line();
  for (int i = 0; i < 5; ++i) b.wr(THR, 'a');
  CHECK_EQ(b.rx_level(), 3);
  CHECK_EQ(b.tx_level(), 4);
  b.wr(FCR, 0x03);  // RX reset
  CHECK_EQ(b.rx_level(), 0);
  CHECK_EQ(b.tx_level(), 4);
  b.wr(FCR, 0x05);  // TX reset: the character in the shift register still finishes
  CHECK_EQ(b.tx_level(), 0);
  CHECK_EQ(b.rd(LSR), 0x20);
  wait_tx_idle(b, 2 * b.char_cycles());
  b.idle(b.char_cycles());
  CHECK_EQ(b.mon.chars.size(), 1);
  CHECK_EQ(b.rd(LSR), 0x60);
  // Trigger bits written with FCR0 = 0 are not programmed (and leave FIFO mode).
  b.wr(FCR, 0xC0);
  CHECK_EQ(b.rd(IIR), 0x01);
  b.wr(IER, 0x01);
  b.wr(FCR, 0x01);  // trigger 1
  b.send(9);
  b.drain_line();
  CHECK_EQ(b.rd(IIR), 0xC4);
  b.wr(FCR, 0x00);  // back to 16450 mode: the FIFO is emptied
  CHECK_EQ(b.rx_level(), 0);
  CHECK_EQ(b.rd(IIR), 0x01);
  // RX reset keeps OE, drops the errors of the characters it empties.
  b.wr(FCR, 0x01);
  b.wr(IER, 0x00);
  for (int i = 0; i < 17; ++i) b.send(static_cast<std::uint8_t>(i), i == 3 ? fault::framing : fault::none);
  b.drain_line();
  b.wr(FCR, 0x03);
  CHECK_EQ(b.rd(LSR), 0x62);
  CHECK_EQ(b.rd(LSR), 0x60);
}

void test_loopback() {
  current_test = "loopback: transmitter to receiver, sout marking, MCR to MSR";
  bench& b = *S;
  b.reset();
  b.program(4, 0x03);
  b.wr(FCR, 0x01);
  b.wr(MCR, 0x10);
  const std::uint64_t low_before = b.mon.low_cycles;
  b.wr(THR, 'L');
  const std::uint64_t wrote = b.last_access_edge;
  b.send('h');  // the receiver's input is disconnected: lost
  CHECK(b.run_until([&] { return b.rx_level() == 1; }, 3 * b.char_cycles()));
  CHECK(b.cyc - wrote <= b.char_cycles() + 6);
  b.drain_line();
  CHECK_EQ(b.mon.low_cycles, low_before);  // the line stayed marking
  CHECK_EQ(b.rd(LSR), 0x61);
  CHECK_EQ(b.rd(RBR), 'L');
  CHECK_EQ(b.rd(LSR), 0x60);
  // A burst through the loop.
  for (int i = 0; i < 16; ++i) b.wr(THR, static_cast<std::uint8_t>(0xF0 ^ i));
  CHECK(b.run_until([&] { return b.rx_level() == 16; }, 20 * b.char_cycles()));
  for (int i = 0; i < 16; ++i) CHECK_EQ(b.rd(RBR), 0xF0 ^ i);
  CHECK_EQ(b.mon.low_cycles, low_before);
  // Modem outputs are inactive on the pins and loop to the inputs.
  b.set_modem(true, true, true, true);  // the pins are disconnected in loopback
  b.wr(MCR, 0x12);                      // RTS -> CTS
  CHECK_EQ(b.rd(MSR), 0x11);
  CHECK_EQ(b.top->rts_n, 1);
  b.wr(MCR, 0x1D);  // DTR -> DSR, OUT1 -> RI, OUT2 -> DCD; CTS drops
  CHECK_EQ(b.rd(MSR), 0xEB);
  CHECK_EQ(b.top->dtr_n, 1);
  CHECK_EQ(b.top->out1_n, 1);
  CHECK_EQ(b.top->out2_n, 1);
  b.set_modem(false, false, false, false);
  b.idle(4);
  b.wr(MCR, 0x00);  // out of loopback: the (idle) inputs again
  CHECK_EQ(b.rd(MSR), 0x0E);
  CHECK_EQ(b.rx_level(), 0);
}

// The board's driver sequence (firmware/drivers/uart16550 init) and its 1000-byte transmit check,
// shortened: divisor 54, 8N1, FIFO with trigger 8, and the line back to back.
void test_driver_like() {
  current_test = "driver-like init and interrupt-driven transmit at divisor 54";
  bench& b = *S;
  b.reset();
  b.wr(IER, 0x00);
  b.program(54, 0x03);
  b.wr(FCR, 0x87);
  b.wr(MCR, 0x0B);
  (void)b.rd(LSR);
  (void)b.rd(MSR);
  b.wr(IER, 0x05);
  CHECK_EQ(b.rd(IIR), 0xC1);
  CHECK_EQ(b.char_cycles(), 8640u);
  std::vector<std::uint8_t> data;
  for (int i = 0; i < 40; ++i) data.push_back(static_cast<std::uint8_t>(i * 7 + 3));
  std::size_t sent = 0;
  int interrupts = 0;
  b.wr(IER, 0x07);  // ETBEI on: THR empty at once
  for (int guard = 0; guard < 2000000 && sent < data.size(); ++guard) {
    if (!b.top->irq) {
      b.step();
      continue;
    }
    ++interrupts;
    const std::uint8_t iir = b.rd(IIR);
    CHECK_EQ(iir, 0xC2);
    for (int k = 0; k < 16 && sent < data.size(); ++k) b.wr(THR, data[sent++]);
    if (sent == data.size()) b.wr(IER, 0x05);
  }
  wait_tx_idle(b, 18 * b.char_cycles());
  b.idle(b.char_cycles());
  CHECK_EQ(interrupts, 3);
  const auto& l = b.mon.chars;
  CHECK_EQ(l.size(), data.size());
  for (std::size_t i = 0; i < l.size() && i < data.size(); ++i) {
    CHECK_EQ(l[i].data, data[i]);
    CHECK(l[i].shape_ok && l[i].stop_ok);
    if (i > 0) CHECK_EQ(l[i].start - l[i - 1].start, 8640u);
  }
  CHECK_EQ(b.overflow_pulses, 0);
  CHECK_EQ(b.rd(IIR), 0xC1);
}

// Random timing against a fast line: register accesses land on every phase of the receiver's and
// transmitter's events, also in their very cycle. Whatever coincides, no character may be lost or
// duplicated: each one sent is either read or counted as an overrun, each one written is either on
// the line or counted as an overflow, and both keep their order.
bool subsequence(const std::vector<std::uint8_t>& part, const std::vector<std::uint8_t>& whole) {
  std::size_t j = 0;
  for (std::uint8_t v : part) {
    while (j < whole.size() && whole[j] != v) ++j;
    if (j == whole.size()) return false;
    ++j;
  }
  return true;
}

void test_coincidences() {
  bench& b = *S;
  std::uint64_t seed = 12345;
  auto rnd = [&seed](unsigned n) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<unsigned>((seed >> 33) % n);
  };
  for (std::uint8_t fcr : {std::uint8_t{0x01}, std::uint8_t{0x00}}) {
    current_test = fcr ? "coincidences, FIFO mode: nothing lost or duplicated"
                       : "coincidences, 16450 mode: nothing lost or duplicated";
    b.reset();
    b.program(1, 0x03);  // a character every 160 cycles
    b.wr(FCR, fcr);
    b.wr(IER, 0x0F);
    std::vector<std::uint8_t> sent, got, written;
    // All distinct within any window the order check could confuse.
    for (int i = 0; i < 400; ++i) sent.push_back(static_cast<std::uint8_t>(i));
    b.send_all(sent);
    std::uint8_t wv = 0;
    while (b.drv.queued > 0) {
      b.idle(rnd(8) == 0 ? rnd(400) : rnd(fcr ? 40 : 24));
      const unsigned op = rnd(8);
      if (op < 4) {
        if (b.rd(LSR) & 0x01) got.push_back(b.rd(RBR));
      } else if (op < 5) {
        (void)b.rd(IIR);
      } else if (op < 6) {
        (void)b.rd(MSR);
      } else if (written.size() < 250) {
        b.wr(THR, wv);
        written.push_back(wv++);
      }
    }
    b.drain_line();
    while (b.rd(LSR) & 0x01) got.push_back(b.rd(RBR));
    wait_tx_idle(b, 40 * b.char_cycles());
    b.idle(b.char_cycles());
    CHECK_EQ(got.size() + b.overrun_pulses, sent.size());
    CHECK(subsequence(got, sent));
    std::vector<std::uint8_t> line;
    for (const auto& c : b.mon.chars) {
      line.push_back(c.data);
      CHECK(c.shape_ok && c.stop_ok);
    }
    CHECK_EQ(line.size() + b.overflow_pulses, written.size());
    CHECK(subsequence(line, written));
    std::printf("  [%s] %zu received, %llu overruns; %zu sent, %llu overflows\n", current_test, got.size(),
                static_cast<unsigned long long>(b.overrun_pulses), line.size(),
                static_cast<unsigned long long>(b.overflow_pulses));
    (void)b.rd(LSR);
    CHECK_EQ(b.rd(LSR), 0x60);
  }
}

// The very cycle: a THR write in the cycle the shift register takes the only (16450 mode) THR
// byte finds room (the model handles the transmitter first, then the access); an RBR read in the
// cycle a new character arrives in 16450 mode returns the old one and the new one stays, no
// overrun (the read made room). One cycle earlier/later the plain cases.
void test_same_cycle() {
  bench& b = *S;
  current_test = "same cycle: THR write as the shift register takes THR";
  auto tx_setup = [&] {
    b.reset();
    b.program(1, 0x03);
    b.wr(THR, 1);  // shift register
    b.wr(THR, 2);  // THR: full
  };
  // The setup is deterministic: times are counted from its end.
  tx_setup();
  std::uint64_t base = b.cyc;
  CHECK(b.run_until([&] { return b.tx_level() == 0; }, 400));
  const std::uint64_t pop = b.cyc - base;  // the edge at which the shift register took byte 2
  for (int off = -2; off <= 2; ++off) {
    tx_setup();
    base = b.cyc;
    b.idle(pop + off - 1);
    b.wr(THR, 3);
    CHECK_EQ(b.last_access_edge - base, pop + off);
    wait_tx_idle(b, 4 * b.char_cycles());
    b.idle(b.char_cycles());
    CHECK_EQ(b.overflow_pulses, off < 0 ? 1 : 0);
    CHECK_EQ(b.mon.chars.size(), off < 0 ? 2 : 3);
  }

  current_test = "same cycle: RBR read as a character arrives in 16450 mode";
  auto rx_setup = [&] {
    b.reset();
    b.program(1, 0x03);
    b.send('a');
    b.send('b');
  };
  rx_setup();
  base = b.cyc;
  CHECK(b.run_until([&] { return b.overrun_pulses != 0; }, 1000));
  const std::uint64_t arrive = b.cyc - base;  // the pulse is high right after the edge of the loss
  for (int off = -2; off <= 2; ++off) {
    rx_setup();
    base = b.cyc;
    b.idle(arrive + off - 1);
    const std::uint8_t first = b.rd(RBR);
    CHECK_EQ(b.last_access_edge - base, arrive + off);
    b.drain_line();
    CHECK_EQ(first, off <= 0 ? 'a' : 'b');
    CHECK_EQ(b.overrun_pulses, off <= 0 ? 0 : 1);
    CHECK_EQ(b.rd(LSR), off <= 0 ? 0x61 : 0x62);
    CHECK_EQ(b.rd(RBR), 'b');
  }
}

// ---------------------------------------------------------------- speed
void bench_speed(std::uint64_t cycles, unsigned div) {
  current_test = "speed";
  bench& b = *S;
  b.reset();
  b.program(div, 0x03);
  b.wr(FCR, 0x07);
  std::uint8_t v = 0;
  const std::uint64_t start_cyc = b.cyc;
  const auto t0 = std::chrono::steady_clock::now();
  while (b.cyc - start_cyc < cycles) {
    // Keep the FIFO filled as a driver's ISR would: 8 bytes whenever it falls below 8.
    if (b.tx_level() < 8) {
      for (int k = 0; k < 8; ++k) b.wr(THR, v++);
    } else {
      b.idle(64);
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  const std::uint64_t n = b.cyc - start_cyc;
  const std::size_t chars = b.mon.chars.size();
  std::printf(
      "speed (bench harness: line decoder, AXI master): %llu cycles in %.3f s = %.2f Mcycles/s "
      "(divisor %u, 8N1, %zu characters sent%s)\n",
      static_cast<unsigned long long>(n), s, static_cast<double>(n) / s / 1e6, div, chars,
      b.vcd ? ", VCD on" : "");
  // Every character went out back to back.
  bool gaps = false;
  for (std::size_t i = 1; i < chars; ++i)
    if (b.mon.chars[i].start - b.mon.chars[i - 1].start != b.char_cycles()) gaps = true;
  CHECK(!gaps);
  CHECK(chars > 0);
  b.mon.reset(fmt{}, 0);  // the decoder cannot follow the bare loop below
  // The Verilated model alone: between the AXI refills only the two evals of a clock cycle.
  Vuart16550_axil& top = *b.top;
  std::uint64_t bare = 0;
  const auto t2 = std::chrono::steady_clock::now();
  while (bare < cycles) {
    if (b.tx_level() < 8) {
      const std::uint64_t c0 = b.cyc;
      for (int k = 0; k < 8; ++k) b.wr(THR, v++);
      bare += b.cyc - c0;
    } else {
      for (int k = 0; k < 64; ++k) {
        top.clk = 0;
        top.eval();
        top.clk = 1;
        top.eval();
      }
      bare += 64;
    }
  }
  const auto t3 = std::chrono::steady_clock::now();
  const double s2 = std::chrono::duration<double>(t3 - t2).count();
  std::printf("speed (model alone, clock and AXI refills only): %llu cycles in %.3f s = %.2f Mcycles/s\n",
              static_cast<unsigned long long>(bare), s2, static_cast<double>(bare) / s2 / 1e6);
}

}  // namespace

int main(int argc, char** argv) {
  const char* vcd_file = nullptr;
  std::uint64_t bench_cycles = 0;
  unsigned bench_div = 1;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vcd") && i + 1 < argc) {
      vcd_file = argv[++i];
    } else if (!std::strcmp(argv[i], "--bench") && i + 1 < argc) {
      bench_cycles = std::strtoull(argv[++i], nullptr, 0);
    } else if (!std::strcmp(argv[i], "--bench-divisor") && i + 1 < argc) {
      bench_div = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 0));
    } else {
      std::fprintf(stderr, "usage: %s [--vcd FILE] [--bench CYCLES] [--bench-divisor N]\n", argv[0]);
      return 2;
    }
  }
  bench b;
  S = &b;
  if (vcd_file && !b.open_vcd(vcd_file)) return 2;
  std::printf("tb_uart16550: REG_SHIFT %u, registers at 0x%04x\n", reg_shift, reg_base);

  test_reset_values();
  test_dlab();
  test_decoding();
  test_transmit_8n1();
  test_transmit_formats();
  test_break_control();
  test_tx_waits_for_divisor();
  test_tx_fifo_full();
  test_receive(0x03, 4, "receive 8N1");
  test_receive(0x1E, 3, "receive 7E2");
  test_receive(0x04, 2, "receive 5N1.5");
  test_receive(0x3B, 1, "receive 8 space parity, divisor 1");
  test_receive_stream();
  test_false_start();
  test_rx_errors();
  test_rx_overrun();
  test_trigger_levels();
  test_timeout();
  test_rls();
  test_thre();
  test_iir_priorities();
  test_msr();
  test_fcr();
  test_loopback();
  test_driver_like();
  test_coincidences();
  test_same_cycle();
  if (bench_cycles) bench_speed(bench_cycles, bench_div);

  std::printf("tb_uart16550: %llu cycles simulated, %d failure(s)\n", static_cast<unsigned long long>(b.cyc),
              failures);
  return failures == 0 ? 0 : 1;
}
