// tb_uart16550_bench.hpp: the pieces both uart16550 benches share (tb_uart16550.cpp, the
// directed checks; tb_uart16550_diff.cpp, the comparison with the C++ model): the Verilated
// uart16550_axil with its clock, an AXI4-Lite master, the serial line driver and decoder, and the
// check macros (a failed check prints what differed and counts; main returns non-zero).
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "verilated.h"
#if VM_TRACE
#include "verilated_vcd_c.h"
#endif

#ifndef TB_REG_SHIFT
#define TB_REG_SHIFT 2  // must match the Verilated -GREG_SHIFT
#endif
#ifndef TB_REG_OFFSET
#define TB_REG_OFFSET 0x1000  // must match -GREG_OFFSET (the top's default)
#endif

// The build verilates the top once per stride (rtl/CMakeLists.txt): pick that verilation's classes.
#if TB_REG_SHIFT == 0
#include "Vuart16550_axil_s0.h"
#include "Vuart16550_axil_s0___024root.h"
using Vuart16550_axil = Vuart16550_axil_s0;
using Vuart16550_axil___024root = Vuart16550_axil_s0___024root;
#else
#include "Vuart16550_axil_s2.h"
#include "Vuart16550_axil_s2___024root.h"
using Vuart16550_axil = Vuart16550_axil_s2;
using Vuart16550_axil___024root = Vuart16550_axil_s2___024root;
#endif

namespace tb {

#if VM_TRACE
using vcd_file = VerilatedVcdC;
#else
// Verilated without --trace: --vcd is refused.
struct vcd_file {
  void dump(std::uint64_t) {}
  void close() {}
};
#endif

constexpr unsigned reg_shift = TB_REG_SHIFT;
constexpr std::uint32_t reg_base = TB_REG_OFFSET;

// Register indices (PC16550D A2..A0).
constexpr unsigned RBR = 0, THR = 0, DLL = 0, IER = 1, DLM = 1, IIR = 2, FCR = 2, LCR = 3, MCR = 4, LSR = 5,
                   MSR = 6, SCR = 7;

inline int failures = 0;
inline const char* current_test = "";
inline std::uint64_t now_cycle = 0;

inline void report(const char* file, int line, const std::string& what) {
  ++failures;
  std::fprintf(stderr, "%s:%d: [%s] cycle %llu: %s\n", file, line, current_test,
               static_cast<unsigned long long>(now_cycle), what.c_str());
}

#define CHECK(cond)                                              \
  do {                                                           \
    if (!(cond)) report(__FILE__, __LINE__, "CHECK(" #cond ")"); \
  } while (0)

#define CHECK_EQ(a, b)                                                                                     \
  do {                                                                                                     \
    const unsigned long long va_ = static_cast<unsigned long long>(a);                                     \
    const unsigned long long vb_ = static_cast<unsigned long long>(b);                                     \
    if (va_ != vb_) {                                                                                      \
      char buf_[256];                                                                                      \
      std::snprintf(buf_, sizeof buf_, "%s == %s: got 0x%llx (%llu), expected 0x%llx (%llu)", #a, #b, va_, \
                    va_, vb_, vb_);                                                                        \
      report(__FILE__, __LINE__, buf_);                                                                    \
    }                                                                                                      \
  } while (0)

// ---------------------------------------------------------------- line format
struct fmt {
  unsigned wlen = 8;  // 5..8
  bool pen = false, eps = false, stick = false, stb = false;

  static fmt of_lcr(std::uint8_t lcr) {
    fmt f;
    f.wlen = 5u + (lcr & 3u);
    f.stb = lcr & 0x04;
    f.pen = lcr & 0x08;
    f.eps = lcr & 0x10;
    f.stick = lcr & 0x20;
    return f;
  }
  // The model's char_cycles() / divisor: start + data + parity + 1, 1.5 (5-bit) or 2 stop bits.
  unsigned sixteenths() const {
    return 16u * (1u + wlen + (pen ? 1u : 0u)) + (!stb ? 16u : (wlen == 5 ? 24u : 32u));
  }
  // The parity bit the format sends for `data`.
  int parity(std::uint8_t data) const {
    if (stick) return eps ? 0 : 1;
    int ones = 0;
    for (unsigned i = 0; i < wlen; ++i) ones += (data >> i) & 1;
    return eps ? (ones & 1) : !(ones & 1);
  }
};

// ---------------------------------------------------------------- the bench's serial transmitter
// A queue of (level, cycles) segments: sin takes each level for that many clock cycles.
struct line_driver {
  std::deque<std::pair<int, std::uint64_t>> segs;
  std::uint64_t queued = 0;  // cycles still queued
  int level() const { return segs.empty() ? 1 : segs.front().first; }
  void advance() {
    if (segs.empty()) return;
    --queued;
    if (--segs.front().second == 0) segs.pop_front();
  }
  void push(int lvl, std::uint64_t n) {
    if (n == 0) return;
    if (!segs.empty() && segs.back().first == lvl) {
      segs.back().second += n;
    } else {
      segs.emplace_back(lvl, n);
    }
    queued += n;
  }
  void clear() {
    segs.clear();
    queued = 0;
  }
};

enum class fault { none, parity, framing, brk };

// ---------------------------------------------------------------- the bench's serial receiver
struct line_char {
  std::uint8_t data;
  std::uint64_t start;  // first cycle of the start bit (as sout shows it)
  std::uint64_t end;    // first cycle after the last stop bit
  bool parity_ok, stop_ok, shape_ok;
};

// Decodes sout at the format and divisor it is told, checking every cycle of every bit: a level
// change is allowed only on a bit boundary counted from the start bit's first cycle.
struct line_monitor {
  fmt f;
  unsigned div = 1;
  bool busy = false;
  std::uint64_t t0 = 0;
  std::vector<int> bits;
  bool shape_ok = true;
  std::vector<line_char> chars;
  std::uint64_t low_cycles = 0;  // cycles sout was low (loopback and break checks)

  void reset(fmt nf, unsigned nd) {
    f = nf;
    div = nd;
    busy = false;
    chars.clear();
    low_cycles = 0;
  }
  void sample(std::uint64_t t, int v) {
    if (!v) ++low_cycles;
    if (div == 0) return;
    if (busy) {
      const std::uint64_t total = std::uint64_t{f.sixteenths()} * div;
      const std::uint64_t k = t - t0;
      if (k == total) {
        finish(t);
      } else {
        const std::uint64_t bit_len = 16u * div;
        if (k % bit_len == 0) {
          bits.push_back(v);
        } else if (v != bits.back()) {
          shape_ok = false;
        }
        return;
      }
    }
    if (!v) {
      busy = true;
      t0 = t;
      bits.assign(1, 0);
      shape_ok = true;
    }
  }
  void finish(std::uint64_t t) {
    busy = false;
    line_char c{};
    c.start = t0;
    c.end = t;
    c.shape_ok = shape_ok && bits[0] == 0;
    std::uint8_t d = 0;
    for (unsigned i = 0; i < f.wlen; ++i) d |= static_cast<std::uint8_t>(bits[1 + i] << i);
    c.data = d;
    unsigned at = 1 + f.wlen;
    c.parity_ok = true;
    if (f.pen) c.parity_ok = bits[at++] == f.parity(d);
    c.stop_ok = true;
    for (; at < bits.size(); ++at) c.stop_ok = c.stop_ok && bits[at] == 1;
    chars.push_back(c);
  }
};

// ---------------------------------------------------------------- the DUT and its clock
struct bench {
  std::unique_ptr<VerilatedContext> ctx;
  std::unique_ptr<Vuart16550_axil> top;
  vcd_file* vcd = nullptr;
  std::uint64_t cyc = 0;
  line_driver drv;
  line_monitor mon;
  std::uint64_t overrun_pulses = 0, overflow_pulses = 0;
  std::uint64_t last_access_edge = 0;  // the cycle whose edge made the last register access
  // Values just before the last edge (the AXI handshakes happen at it).
  bool pre_awready = false, pre_wready = false, pre_arready = false, pre_bvalid = false, pre_rvalid = false;
  std::uint32_t pre_rdata = 0;
  unsigned divisor = 0;  // what the bench last programmed (for the monitor and timing checks)
  std::uint8_t lcr = 0;

  bench() : ctx(new VerilatedContext), top(new Vuart16550_axil(ctx.get())) {}
  ~bench() {
    if (vcd) {
      vcd->close();
      delete vcd;
    }
    top->final();
  }

  // --vcd FILE: a trace of every signal, two samples a clock cycle.
  bool open_vcd(const char* file) {
#if VM_TRACE
    ctx->traceEverOn(true);
    vcd = new VerilatedVcdC;
    top->trace(vcd, 99);
    vcd->open(file);
    return true;
#else
    std::fprintf(stderr, "--vcd %s: this bench was Verilated without --trace\n", file);
    return false;
#endif
  }

  Vuart16550_axil___024root& root() {
    return *top->rootp;
  }
  unsigned rx_level() {
    return root().uart16550_axil__DOT__core__DOT__rx_level;
  }
  unsigned tx_level() {
    return root().uart16550_axil__DOT__core__DOT__tx_level;
  }
  bool tsr_busy() {
    return root().uart16550_axil__DOT__core__DOT__tsr_busy;
  }

  void step() {
    top->sin = static_cast<std::uint8_t>(drv.level());
    top->clk = 0;
    top->eval();
    pre_awready = top->s_axil_awready;
    pre_wready = top->s_axil_wready;
    pre_arready = top->s_axil_arready;
    pre_bvalid = top->s_axil_bvalid;
    pre_rvalid = top->s_axil_rvalid;
    pre_rdata = top->s_axil_rdata;
    if (vcd) vcd->dump(10 * cyc);
    top->clk = 1;
    top->eval();
    if (vcd) vcd->dump(10 * cyc + 5);
    ++cyc;
    now_cycle = cyc;
    drv.advance();
    mon.sample(cyc, top->sout);
    if (root().uart16550_axil__DOT__core__DOT__rx_overrun_pulse) ++overrun_pulses;
    if (root().uart16550_axil__DOT__core__DOT__tx_overflow_pulse) ++overflow_pulses;
  }
  void idle(std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i) step();
  }
  // Steps until pred() holds (checked after each edge); false after `max` cycles.
  template <class P>
  bool run_until(P pred, std::uint64_t max) {
    for (std::uint64_t i = 0; i < max; ++i) {
      if (pred()) return true;
      step();
    }
    return pred();
  }

  void reset(bool cts = false, bool dsr = false, bool ri = false, bool dcd = false) {
    top->rst_n = 0;
    top->s_axil_awvalid = 0;
    top->s_axil_wvalid = 0;
    top->s_axil_arvalid = 0;
    top->s_axil_bready = 0;
    top->s_axil_rready = 0;
    top->s_axil_wstrb = 0;
    set_modem(cts, dsr, ri, dcd);
    drv.clear();
    idle(5);
    top->rst_n = 1;
    step();
    mon.reset(fmt{}, 0);
    overrun_pulses = overflow_pulses = 0;
    divisor = 0;
    lcr = 0;
  }
  void set_modem(bool cts, bool dsr, bool ri, bool dcd) {
    top->cts_n = !cts;
    top->dsr_n = !dsr;
    top->ri_n = !ri;
    top->dcd_n = !dcd;
  }

  // ------------------------------------------------------------ AXI4-Lite master
  void axi_write(std::uint32_t addr, std::uint32_t data, std::uint8_t strb) {
    top->s_axil_awaddr = static_cast<std::uint16_t>(addr);
    top->s_axil_wdata = data;
    top->s_axil_wstrb = strb;
    top->s_axil_bready = 1;
    bool aw = false, w = false;
    for (int guard = 0; !(aw && w); ++guard) {
      if (guard > 20) {
        report(__FILE__, __LINE__, "AXI write handshake timeout");
        break;
      }
      top->s_axil_awvalid = !aw;
      top->s_axil_wvalid = !w;
      const bool av = top->s_axil_awvalid, wv = top->s_axil_wvalid;
      step();
      aw = aw || (av && pre_awready);
      w = w || (wv && pre_wready);
    }
    last_access_edge = cyc;
    top->s_axil_awvalid = 0;
    top->s_axil_wvalid = 0;
    for (int guard = 0;; ++guard) {
      step();
      if (pre_bvalid) break;
      if (guard > 20) {
        report(__FILE__, __LINE__, "AXI write response timeout");
        break;
      }
    }
    top->s_axil_bready = 0;
  }
  std::uint32_t axi_read(std::uint32_t addr) {
    top->s_axil_araddr = static_cast<std::uint16_t>(addr);
    top->s_axil_arvalid = 1;
    top->s_axil_rready = 1;
    for (int guard = 0;; ++guard) {
      step();
      if (pre_arready) break;
      if (guard > 20) {
        report(__FILE__, __LINE__, "AXI read address timeout");
        break;
      }
    }
    last_access_edge = cyc;
    top->s_axil_arvalid = 0;
    std::uint32_t v = 0;
    for (int guard = 0;; ++guard) {
      step();
      if (pre_rvalid) {
        v = pre_rdata;
        break;
      }
      if (guard > 20) {
        report(__FILE__, __LINE__, "AXI read data timeout");
        break;
      }
    }
    top->s_axil_rready = 0;
    return v;
  }

  // ------------------------------------------------------------ the registers at the stride
  static std::uint32_t addr_of(unsigned reg) {
    return reg_base + (reg << reg_shift);
  }
  static unsigned lane_of(std::uint32_t addr) {
    return reg_shift >= 2 ? 0u : (addr & 3u);
  }
  std::uint8_t rd(unsigned reg) {
    const std::uint32_t a = addr_of(reg);
    const std::uint32_t v = axi_read(a);
    const unsigned sh = 8 * lane_of(a);
    if ((v & ~(0xFFu << sh)) != 0) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "register %u read 0x%08x: data outside byte lane %u", reg, v,
                    lane_of(a));
      report(__FILE__, __LINE__, buf);
    }
    return static_cast<std::uint8_t>(v >> sh);
  }
  void wr(unsigned reg, std::uint8_t v) {
    const std::uint32_t a = addr_of(reg);
    const unsigned lane = lane_of(a);
    // The other lanes carry garbage: only the register's own may count.
    axi_write(a, (0xA5A5A5A5u & ~(0xFFu << (8 * lane))) | (std::uint32_t{v} << (8 * lane)),
              static_cast<std::uint8_t>(1u << lane));
  }
  void program(unsigned div, std::uint8_t line) {
    wr(LCR, static_cast<std::uint8_t>(0x80 | line));
    wr(DLL, static_cast<std::uint8_t>(div & 0xFF));
    wr(DLM, static_cast<std::uint8_t>(div >> 8));
    wr(LCR, line);
    divisor = div;
    lcr = line;
    mon.reset(fmt::of_lcr(line), div);
  }
  std::uint64_t char_cycles() const {
    return std::uint64_t{fmt::of_lcr(lcr).sixteenths()} * divisor;
  }

  // ------------------------------------------------------------ the host's side of sin
  struct sent {
    std::uint64_t first_stop_end;  // the end of the first stop bit: when the receiver takes it
    std::uint64_t end;             // the end of the whole character
  };
  // Queues one character at format f and divisor d behind what is queued; returns its times.
  sent send(std::uint8_t data, fault flt = fault::none, const fmt* fo = nullptr, unsigned d = 0) {
    const fmt f = fo ? *fo : fmt::of_lcr(lcr);
    if (d == 0) d = divisor;
    const std::uint64_t bit = 16u * d;
    const std::uint64_t stops = f.sixteenths() * std::uint64_t{d} - bit * (1 + f.wlen + (f.pen ? 1 : 0));
    const std::uint64_t begin = cyc + drv.queued;
    if (flt == fault::brk) {
      // Low from the start bit through 3/4 of the first stop bit, high for its last quarter.
      drv.push(0, bit * (1 + f.wlen + (f.pen ? 1 : 0)) + 12 * d);
      drv.push(1, stops - 12 * d);
    } else {
      drv.push(0, bit);
      for (unsigned i = 0; i < f.wlen; ++i) drv.push((data >> i) & 1, bit);
      if (f.pen) drv.push(flt == fault::parity ? !f.parity(data) : f.parity(data), bit);
      if (flt == fault::framing) {
        drv.push(0, 12 * d);
        drv.push(1, stops - 12 * d);
      } else {
        drv.push(1, stops);
      }
    }
    const std::uint64_t first = begin + bit * (2 + f.wlen + (f.pen ? 1 : 0));
    return {first, cyc + drv.queued};
  }
  sent send_all(const std::vector<std::uint8_t>& v, fault flt = fault::none) {
    sent s{};
    for (std::uint8_t b : v) s = send(b, flt);
    return s;
  }
  // Waits until the bench's queued characters are all on the wire and a few cycles more (the
  // receiver takes a character a few cycles after its stop bit, behind the synchronizer).
  void drain_line(unsigned extra = 8) {
    idle(drv.queued + extra);
  }
};

inline bench* S = nullptr;

}  // namespace tb
