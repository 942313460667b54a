// tb_uart16550_diff: the Verilated uart16550_axil against the project's C++ model
// (cpsdrive::board::uart16550_model, the specification), in lockstep on random traffic: register
// writes and reads of every kind, characters from the host (good, parity and framing errors,
// breaks), modem input changes, loopback, idle gaps long enough for timeouts. Every register read
// must return the model's value bit for bit; before every access the interrupt output, the FIFO
// levels, the shift register, the overrun/overflow counts and the characters on the line (data
// and the cycle their stop bits end) must agree too.
//
// Board time = clock cycles. The RTL is a few cycles behind the model's instantaneous events (a
// THR write starts the shift register one cycle later, a character enters the FIFO three cycles
// after its stop bit behind the synchronizer, sout is registered), so accesses are only made where
// no model event happened in the last 10 cycles: there the two must be identical.
//
// Links firmware/board/uart16550/src/uart16550_model.cpp (library cpsdrive_board_uart16550).
// Usage: tb_uart16550_diff [--runs N] [--ops N] [--seed S] [--vcd FILE]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cpsdrive/board/uart16550_model.hpp"
#include "tb_uart16550_bench.hpp"

namespace {
using namespace tb;
namespace bd = cpsdrive::board;

struct splitmix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  unsigned below(unsigned n) { return static_cast<unsigned>(next() % n); }
  bool chance(unsigned percent) { return below(100) < percent; }
};

// What the random traffic covered (printed at the end, so a run that never reaches a case shows).
struct coverage {
  std::uint64_t reads = 0, writes = 0, host_chars = 0, line_chars = 0, iir[16] = {}, lsr_err = 0, bit7 = 0,
                loop_runs = 0, fifo_full = 0;
};
inline coverage cov;

struct lockstep {
  bench& b;
  bd::uart16550_model m{static_cast<std::uint8_t>(reg_shift)};
  splitmix rng;
  std::uint64_t last_op = 0;
  std::uint64_t host_end = 0;  // when the host's last queued character ends
  std::size_t line_seen = 0;
  bool stop2 = false;
  unsigned mismatches = 0;
  std::vector<std::string> log;  // the recent operations, printed with a mismatch

  lockstep(bench& bb, std::uint64_t seed) : b(bb), rng{seed} {}

  void note(const std::string& s) {
    log.push_back(std::to_string(b.cyc) + ": " + s);
    if (log.size() > 24) log.erase(log.begin());
  }
  void mismatch(const char* what, unsigned long long rtl, unsigned long long model) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s: RTL 0x%llx, model 0x%llx", what, rtl, model);
    report(__FILE__, __LINE__, buf);
    if (mismatches++ == 0) {
      std::fprintf(stderr, "  recent operations:\n");
      for (const auto& l : log) std::fprintf(stderr, "    %s\n", l.c_str());
    }
  }

  // Moves to a cycle T (the next access edge) with no model event in (T - 10, T], compares the
  // observable state, and returns T with the model at T.
  std::uint64_t quiet() {
    for (;;) {
      const std::uint64_t t = std::max(b.cyc + 1, last_op + 12);
      m.advance_to(t - 10);
      const bd::cycles ne = m.next_event();
      if (ne != bd::never && ne <= t) {
        b.idle(ne + 10 - b.cyc);
        continue;
      }
      if (t - 1 > b.cyc) b.idle(t - 1 - b.cyc);
      m.advance_to(t - 1);
      compare_state();
      m.advance_to(t);
      return t;
    }
  }

  void compare_state() {
    if (b.top->irq != m.irq().level()) mismatch("irq", b.top->irq, m.irq().level());
    if (b.rx_level() != m.rx_fifo_level()) mismatch("rx_level", b.rx_level(), m.rx_fifo_level());
    if (b.tx_level() != m.tx_fifo_level()) mismatch("tx_level", b.tx_level(), m.tx_fifo_level());
    if (b.tsr_busy() != m.shift_register_busy()) mismatch("tsr_busy", b.tsr_busy(), m.shift_register_busy());
    if (b.overrun_pulses != m.rx_overruns()) mismatch("rx overruns", b.overrun_pulses, m.rx_overruns());
    if (b.overflow_pulses != m.tx_overflows()) mismatch("tx overflows", b.overflow_pulses, m.tx_overflows());
    const auto& ml = m.transmitted();
    if (b.mon.chars.size() != ml.size()) {
      mismatch("characters on the line", b.mon.chars.size(), ml.size());
      line_seen = std::min(b.mon.chars.size(), ml.size());
    }
    for (; line_seen < ml.size() && line_seen < b.mon.chars.size(); ++line_seen) {
      const line_char& c = b.mon.chars[line_seen];
      if (c.data != ml[line_seen].data) mismatch("line character", c.data, ml[line_seen].data);
      // sout is two cycles behind the model's instant start (shift register load, output register).
      if (c.end != ml[line_seen].stop_end + 2)
        mismatch("line character stop end - 2", c.end - 2, ml[line_seen].stop_end);
      if (!c.shape_ok || !c.stop_ok || !c.parity_ok) mismatch("line character shape/stop/parity", 0, 1);
      ++cov.line_chars;
    }
  }

  void write(unsigned reg, std::uint8_t v) {
    const std::uint64_t t = quiet();
    b.wr(reg, v);
    if (b.last_access_edge != t) mismatch("access edge", b.last_access_edge, t);
    m.write(reg << reg_shift, v, 1);
    ++cov.writes;
    if (reg == MCR && (v & 0x10)) ++cov.loop_runs;
    if (m.rx_fifo_level() == 16) ++cov.fifo_full;
    last_op = t;
    char buf[64];
    std::snprintf(buf, sizeof buf, "write reg %u = 0x%02x", reg, v);
    note(buf);
  }
  std::uint8_t read(unsigned reg) {
    const std::uint64_t t = quiet();
    const std::uint8_t r = b.rd(reg);
    if (b.last_access_edge != t) mismatch("access edge", b.last_access_edge, t);
    const std::uint8_t e = static_cast<std::uint8_t>(m.read(reg << reg_shift, 1));
    last_op = t;
    char buf[64];
    std::snprintf(buf, sizeof buf, "read reg %u = 0x%02x (model 0x%02x)", reg, r, e);
    note(buf);
    ++cov.reads;
    if (reg == IIR && !(b.lcr & 0x80)) ++cov.iir[e & 0x0F];
    if (reg == LSR && (e & 0x1E)) ++cov.lsr_err;
    if (reg == LSR && (e & 0x80)) ++cov.bit7;
    if (r != e) {
      static const char* names[8] = {"RBR/DLL", "IER/DLM", "IIR", "LCR", "MCR", "LSR", "MSR", "SCR"};
      mismatch(names[reg], r, e);
    }
    return r;
  }

  void host_send() {
    const fmt f = fmt::of_lcr(b.lcr);
    const unsigned n = 1 + rng.below(rng.chance(20) ? 20 : 4);
    quiet();
    b.idle(1);  // the first start bit is driven before edge t + 1
    m.advance_to(b.cyc);
    std::string s = "host sends";
    for (unsigned i = 0; i < n; ++i) {
      std::uint8_t d = static_cast<std::uint8_t>(rng.next());
      fault flt = fault::none;
      const unsigned k = rng.below(100);
      if (k < 8 && f.pen)
        flt = fault::parity;
      else if (k < 14)
        flt = fault::framing;
      else if (k < 18)
        flt = fault::brk;
      const std::uint8_t mask = static_cast<std::uint8_t>((1u << f.wlen) - 1);
      // A framing error with every bit low would look like a break on the wire.
      if (flt == fault::framing && (d & mask) == 0 && (!f.pen || f.parity(d) == 0)) d |= 1;
      const bench::sent st = b.send(d, flt);
      bd::uart_rx_flags fl;
      fl.parity_error = flt == fault::parity;
      fl.framing_error = flt == fault::framing;
      fl.break_condition = flt == fault::brk;
      m.schedule_rx(st.first_stop_end, d, fl);
      host_end = st.end;
      ++cov.host_chars;
      char buf[32];
      std::snprintf(buf, sizeof buf, " %02x%s", d,
                    flt == fault::none      ? ""
                    : flt == fault::parity  ? "/PE"
                    : flt == fault::framing ? "/FE"
                                            : "/BI");
      s += buf;
    }
    last_op = b.cyc;
    note(s);
  }

  void modem() {
    const std::uint64_t t = quiet();
    const unsigned v = rng.below(16);
    b.set_modem(v & 1, v & 2, v & 4, v & 8);
    b.idle(1);  // the pins change before edge t
    m.set_modem_inputs(v & 1, v & 2, v & 4, v & 8);
    last_op = t;
    note("modem inputs " + std::to_string(v));
  }

  bool line_idle() {
    // No character anywhere between the two ends (a loopback switch would cut one in half).
    return !m.shift_register_busy() && m.tx_fifo_level() == 0 && b.drv.queued == 0 &&
           b.cyc > host_end + b.char_cycles() && !b.tsr_busy();
  }

  void run(unsigned ops) {
    // One format and divisor per run (the RTL fixes them per character, the model reads them
    // when a character arrives: changing them under traffic is where the two may differ).
    std::uint8_t line = static_cast<std::uint8_t>(rng.below(64));
    const unsigned div = rng.chance(80) ? 1 + rng.below(3) : 1 + rng.below(40);
    b.reset();
    m.advance_to(b.cyc);
    m.reset();
    last_op = b.cyc;
    host_end = 0;
    line_seen = 0;
    log.clear();
    stop2 = line & 0x04;
    b.program(div, line);
    m.write(LCR << reg_shift, 0x80 | line, 1);
    m.write(DLL << reg_shift, div & 0xFF, 1);
    m.write(DLM << reg_shift, div >> 8, 1);
    m.write(LCR << reg_shift, line, 1);
    last_op = b.cyc;
    // A third of the runs start in loopback (and mostly stay there).
    if (!stop2 && rng.chance(33)) write(MCR, 0x10);
    char buf[64];
    std::snprintf(buf, sizeof buf, "run: LCR 0x%02x divisor %u", line, div);
    note(buf);
    for (unsigned i = 0; i < ops && mismatches == 0; ++i) {
      const unsigned k = rng.below(100);
      if (k < 20) {
        write(THR, static_cast<std::uint8_t>(rng.next()));
      } else if (k < 32) {
        read(RBR);
      } else if (k < 42) {
        read(LSR);
      } else if (k < 52) {
        read(IIR);
      } else if (k < 55) {
        read(MSR);
      } else if (k < 58) {
        write(IER, static_cast<std::uint8_t>(rng.next()));
      } else if (k < 61) {
        // Mostly FIFO mode, resets and triggers at random, now and then 16450 mode.
        std::uint8_t v = static_cast<std::uint8_t>(rng.next());
        v = static_cast<std::uint8_t>(rng.chance(85) ? (v | 1) : (v & ~1));
        if (rng.chance(60)) v &= static_cast<std::uint8_t>(~0x06);
        write(FCR, v);
      } else if (k < 63) {
        std::uint8_t v = static_cast<std::uint8_t>(rng.next());
        // Loopback only switches with the line idle, and not with 2 (1.5) stop bits: the RTL's
        // receiver takes a character at the end of its first stop bit, the model at the last.
        const bool loop_now = b.root().uart16550_axil__DOT__core__DOT__mcr & 0x10;
        bool loop = loop_now;
        if (line_idle() && !stop2 && rng.chance(loop_now ? 10 : 30)) loop = !loop_now;
        if (!line_idle()) loop = loop_now;
        v = static_cast<std::uint8_t>((v & ~0x10) | (loop ? 0x10 : 0));
        write(MCR, v);
      } else if (k < 65) {
        write(SCR, static_cast<std::uint8_t>(rng.next()));
      } else if (k < 67) {
        read(static_cast<unsigned>(rng.below(8)));
      } else if (k < 68) {
        write(rng.chance(50) ? LSR : MSR, static_cast<std::uint8_t>(rng.next()));
      } else if (k < 69) {
        write(LCR, static_cast<std::uint8_t>(0x80 | line));
        read(DLL);
        read(DLM);
        read(IER);
        write(LCR, line);
      } else if (k < 77) {
        if (b.drv.queued == 0) host_send();
      } else if (k < 80) {
        modem();
      } else if (k < 83) {
        b.idle(rng.below(static_cast<unsigned>(6 * b.char_cycles())));
      } else {
        b.idle(rng.below(static_cast<unsigned>(b.char_cycles() / 2 + 1)));
      }
    }
    // Drain: everything sent arrives, the line empties, and one last comparison.
    b.idle(b.drv.queued + 20 * b.char_cycles());
    for (unsigned r = 0; r < 20; ++r) read(static_cast<unsigned>(r & 1 ? LSR : RBR));
    read(IIR);
    quiet();
  }
};

}  // namespace

int main(int argc, char** argv) {
  unsigned runs = 200, ops = 1500;
  std::uint64_t seed = 1;
  const char* vcd_file = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) {
      runs = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 0));
    } else if (!std::strcmp(argv[i], "--ops") && i + 1 < argc) {
      ops = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 0));
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 0);
    } else if (!std::strcmp(argv[i], "--vcd") && i + 1 < argc) {
      vcd_file = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--runs N] [--ops N] [--seed S] [--vcd FILE]\n", argv[0]);
      return 2;
    }
  }
  bench b;
  S = &b;
  if (vcd_file && !b.open_vcd(vcd_file)) return 2;
  current_test = "lockstep with the C++ model";
  unsigned done = 0;
  for (unsigned r = 0; r < runs && failures == 0; ++r, ++done) {
    lockstep ls(b, seed * 1000003u + r);
    ls.run(ops);
    if (failures) std::fprintf(stderr, "  (run %u, seed %llu)\n", r, static_cast<unsigned long long>(seed));
  }
  std::printf(
      "coverage: %llu reads, %llu writes, %llu host characters, %llu line characters, %llu LSR "
      "error reads, %llu bit-7 reads, %llu loopback MCR writes, %llu writes with a full RX FIFO\n",
      (unsigned long long)cov.reads, (unsigned long long)cov.writes, (unsigned long long)cov.host_chars,
      (unsigned long long)cov.line_chars, (unsigned long long)cov.lsr_err, (unsigned long long)cov.bit7,
      (unsigned long long)cov.loop_runs, (unsigned long long)cov.fifo_full);
  std::printf("IIR reads by id:");
  for (unsigned i = 0; i < 16; ++i)
    if (cov.iir[i]) std::printf(" %x:%llu", i, (unsigned long long)cov.iir[i]);
  std::printf("\n");
  std::printf("tb_uart16550_diff: REG_SHIFT %u, %u runs of %u operations, %llu cycles, %d failure(s)\n",
              reg_shift, done, ops, static_cast<unsigned long long>(b.cyc), failures);
  return failures == 0 ? 0 : 1;
}
