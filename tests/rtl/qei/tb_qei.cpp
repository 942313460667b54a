// tb_qei: the Verilated qei_axil against its specification, the C++ model's behaviour
// (firmware/board/qei/src/qei_model.cpp, docs/firmware-qei-imu.md), driven through its AXI4-Lite
// slave and its pins cycle by cycle.
//
// A wheel turns on the pins (A/B/I of tick p: 00, 10, 11, 01 for p mod 4 = 0..3, I high at
// p mod 4L = 0). Alongside runs a reference: a port of the model's position-based decoder
// (legal_move, scaled, capture, restart) fed with the wheel position the decoder sees at each edge
// (the pins 2 + 3 + 0 edges earlier: sync, glitch filter), and applying each register access at the
// edge the DUT makes it. Every edge the irq pin and the public cap_left / cap_running are compared
// with it; every register read through AXI is compared with it. On top, the directed tests check
// literal values (those of tests/firmware/qei/test_qei_model.cpp where they apply).
//
// Usage: tb_qei [--vcd FILE] [--only TEST] [--seed N] [--bench CYCLES]
//   --bench: no checks, a wheel turning at 1 tick / 40 cycles with captures; prints cycles/s.
// Exit status 0 when every check passed.
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Vqei_axil.h"
#include "Vqei_axil___024root.h"
#include "verilated.h"
#if VM_TRACE
#include "verilated_vcd_c.h"
#else
// Built without --trace: --vcd is refused.
struct VerilatedVcdC {
  void dump(uint64_t) {}
  void close() {}
};
#endif

namespace {

// ---------------------------------------------------------------- register map (qei_regs.h)
constexpr uint32_t R_CTRL = 0x00, R_STATUS = 0x04, R_COUNT = 0x08, R_INDEX_COUNT = 0x0C, R_INDEX_LATCH = 0x10,
                   R_PERIOD = 0x14, R_VELOCITY = 0x18;
constexpr uint32_t C_EN = 1u << 0, C_X4 = 0u << 1, C_X2 = 1u << 1, C_X1 = 2u << 1, C_MODE3 = 3u << 1,
                   C_RST = 1u << 3, C_IDXRST = 1u << 4, C_IE_IDX = 1u << 8, C_IE_CAP = 1u << 9,
                   C_IE_PHE = 1u << 10, C_SDIV_SHIFT = 12, C_WRITABLE = 0xF717;
constexpr uint32_t S_IDX = 1u << 0, S_CAP = 1u << 1, S_PHE = 1u << 2, S_FLAGS = 7, S_DIR = 1u << 8;
constexpr int PIPE = 5;  // edges from a pin to the decoder's input: sync 2 + filter 3

int failures = 0;
int checks = 0;
std::string current_test;

void fail(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void fail(const char* fmt, ...) {
  ++failures;
  if (failures > 40) return;
  std::fprintf(stderr, "FAIL [%s] ", current_test.c_str());
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(stderr, fmt, ap);
  va_end(ap);
  std::fputc('\n', stderr);
}

#define CHECK_EQ(got, want)                                                                                  \
  do {                                                                                                       \
    ++checks;                                                                                                \
    const long long g_ = static_cast<long long>(got), w_ = static_cast<long long>(want);                     \
    if (g_ != w_)                                                                                            \
      fail("%s:%d %s = %lld (0x%llx), expected %s = %lld (0x%llx)", __FILE__, __LINE__, #got, g_, g_, #want, \
           w_, w_);                                                                                          \
  } while (0)
#define CHECK_TRUE(c)                                            \
  do {                                                           \
    ++checks;                                                    \
    if (!(c)) fail("%s:%d expected %s", __FILE__, __LINE__, #c); \
  } while (0)

int64_t floor_div(int64_t n, int64_t d) {
  int64_t q = n / d;
  if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
  return q;
}

// ---------------------------------------------------------------- the reference (the model's rules)
struct qei_ref {
  int64_t lines = 256;
  uint32_t ctrl = 0, flags = 0, count = 0, index_count = 0, index_latch = 0, period = 0, velocity = 0,
           base = 0;
  bool forward = false;
  int64_t seen = 0;
  uint64_t next_capture = UINT64_MAX;  // edge number of the next capture
  uint32_t set_now = 0;                // flags raised at the current edge

  bool en() const { return ctrl & C_EN; }
  int64_t scaled(int64_t t) const {
    switch (ctrl & (3u << 1)) {
      case C_X2:
        return floor_div(t + 1, 2);
      case C_X1:
        return floor_div(t + 3, 4);
      default:
        return t;
    }
  }
  void add_counts(int64_t from, int64_t to) { count += static_cast<uint32_t>(scaled(to) - scaled(from)); }
  void index_event(int dir) {
    index_count += static_cast<uint32_t>(dir);
    set_now |= S_IDX;
  }
  void legal_move(int64_t from, int64_t to) {  // qei_model::legal_move
    if (from == to) return;
    const int64_t rev = 4 * lines;
    const bool rst_on_index = ctrl & C_IDXRST;
    int64_t cur = from;
    if (to > from) {
      for (int64_t line = (floor_div(from, rev) + 1) * rev; line <= to; line += rev) {
        add_counts(cur, line);
        cur = line;
        index_latch = count;
        index_event(+1);
        if (rst_on_index) count = 0;
      }
      forward = true;
    } else {
      for (int64_t line = floor_div(from, rev) * rev; line - 1 >= to; line -= rev) {
        add_counts(cur, line);
        cur = line;
        index_latch = count;
        index_event(-1);
        if (rst_on_index) count = 0;
      }
      forward = false;
    }
    add_counts(cur, to);
    seen = to;
  }
  bool sample_edge(uint64_t n) const {  // the sampling grid: every 2^SDIV cycles from reset
    const uint32_t sdiv = (ctrl >> C_SDIV_SHIFT) & 15;
    return ((n - 1) & ((1u << sdiv) - 1)) == 0;
  }
  uint32_t read(uint32_t addr) const {
    if (addr >= 0x20) return 0;
    switch (addr & ~3u) {
      case R_CTRL:
        return ctrl;
      case R_STATUS:
        return flags | (forward ? S_DIR : 0);
      case R_COUNT:
        return count;
      case R_INDEX_COUNT:
        return index_count;
      case R_INDEX_LATCH:
        return index_latch;
      case R_PERIOD:
        return period;
      case R_VELOCITY:
        return velocity;
      default:
        return 0;
    }
  }
  void restart(uint64_t n) {
    base = count;
    next_capture = (en() && period != 0) ? n + period : UINT64_MAX;
  }
  // One clock edge n: the decoder (seeing wheel position `pos`), the capture, then the bus write.
  void edge(uint64_t n, int64_t pos, bool wr, uint32_t addr, uint32_t data, uint32_t strb) {
    set_now = 0;
    if (!en()) {
      seen = pos;
    } else if (sample_edge(n)) {
      const int64_t d = pos - seen;
      if (d == 1 || d == -1) {
        legal_move(seen, pos);
      } else if (d == 2 || d == -2) {
        set_now |= S_PHE;  // a glitch of A and B (the tests keep it off the index line)
        seen = pos;
      } else if (d != 0) {
        fail("reference: the wheel moved %lld ticks in one sample (the test is wrong)", (long long)d);
        seen = pos;
      }
    }
    if (next_capture == n) {
      velocity = count - base;
      base = count;
      set_now |= S_CAP;
      next_capture += period;
    }
    uint32_t w1c = 0;
    if (wr && strb == 0xF && (addr & 3) == 0 && addr < 0x20) {
      switch (addr) {
        case R_CTRL: {
          const bool was = en();
          ctrl = data & C_WRITABLE;
          if (data & C_RST) {
            count = index_count = index_latch = velocity = 0;
            restart(n);
          } else if (was != en()) {
            restart(n);
          }
          break;
        }
        case R_STATUS:
          w1c = data & S_FLAGS;
          break;
        case R_COUNT:
          base += data - count;
          count = data;
          break;
        case R_PERIOD:
          period = data;
          restart(n);
          break;
        default:
          break;
      }
    }
    // Design choice (documented): a flag raised at the edge of its clearing write stays set.
    flags = (flags & ~w1c) | set_now;
  }
  bool irq() const { return (flags & (ctrl >> 8) & S_FLAGS) != 0; }
};

// ---------------------------------------------------------------- the bench
struct bench {
  std::unique_ptr<VerilatedContext> ctx;
  std::unique_ptr<Vqei_axil> top;
  std::unique_ptr<VerilatedVcdC> vcd;
  uint64_t time = 0;  // VCD time (half cycles)
  uint64_t n = 0;     // edges since the last reset was released
  qei_ref ref;
  bool ref_on = true;  // off for tests whose pins the position reference cannot describe

  // The wheel.
  int64_t pos = 0;  // tick position
  int dir = 0;      // +1, -1, 0 (stopped)
  uint32_t cycles_per_tick = 4;
  uint32_t countdown = 0;
  int64_t steps_left = 0;  // < 0: runs until stopped
  bool glitch_ab = false;  // A and B inverted (a cable glitch)
  int override_mask = 0;   // bits 0..2 (A, B, I): driven from override_val instead of the wheel
  int override_val = 0;
  std::deque<int64_t> hist;  // positions applied at the last PIPE edges (front = oldest)
  int64_t glitch_pos = 0;

  // Bus access the DUT makes at the coming edge (set by the master before tick()).
  bool op_wr = false;
  uint32_t op_addr = 0, op_data = 0, op_strb = 0;

  explicit bench(const char* vcd_file) {
    ctx = std::make_unique<VerilatedContext>();
    ctx->traceEverOn(vcd_file != nullptr);
    top = std::make_unique<Vqei_axil>(ctx.get(), "top");
    if (vcd_file) {
#if VM_TRACE
      vcd = std::make_unique<VerilatedVcdC>();
      top->trace(vcd.get(), 99);
      vcd->open(vcd_file);
#else
      std::fprintf(stderr, "--vcd: this build has no tracing (verilator --trace)\n");
      std::exit(2);
#endif
    }
    top->s_axil_awvalid = top->s_axil_wvalid = top->s_axil_arvalid = 0;
    top->s_axil_bready = top->s_axil_rready = 0;
  }
  ~bench() {
    if (vcd) vcd->close();
    top->final();
  }

  static int pins_of(int64_t p, int64_t lines) {
    static const int ab[4] = {0b00, 0b01, 0b11, 0b10};  // bit0 A, bit1 B: 00, 10, 11, 01
    const int64_t m = ((p % 4) + 4) % 4;
    const int64_t t = 4 * lines;
    const bool idx = ((p % t) + t) % t == 0;
    return ab[m] | (idx ? 4 : 0);
  }
  void apply_pins() {
    int v = pins_of(pos, ref.lines);
    if (glitch_ab) v ^= 0b011;
    v = (v & ~override_mask) | (override_val & override_mask);
    top->qei_a = v & 1;
    top->qei_b = (v >> 1) & 1;
    top->qei_i = (v >> 2) & 1;
  }
  uint32_t cap_left() const {
    return top->rootp->qei_axil__DOT__core__DOT__cap_left;
  }
  bool cap_running() const {
    return top->rootp->qei_axil__DOT__core__DOT__cap_running;
  }
  uint32_t ctrl_pub() const {
    return top->rootp->qei_axil__DOT__core__DOT__ctrl;
  }

  void tick() {
    // The wheel moves between edges.
    if (dir != 0 && steps_left != 0) {
      if (countdown <= 1) {
        pos += dir;
        countdown = cycles_per_tick;
        if (steps_left > 0) --steps_left;
      } else {
        --countdown;
      }
    }
    apply_pins();
    top->clk = 0;
    top->eval();
    if (vcd) vcd->dump(time);
    ++time;
    ++n;
    // What the decoder sees at this edge: the wheel PIPE edges ago.
    if (ref_on) {
      hist.push_back(glitch_ab ? glitch_pos : pos);
      const int64_t dec_pos = hist.front();
      hist.pop_front();
      ref.edge(n, dec_pos, op_wr, op_addr, op_data, op_strb);
    }
    op_wr = false;
    top->clk = 1;
    top->eval();
    if (vcd) vcd->dump(time);
    ++time;
    if (ref_on) {
      if (top->irq != ref.irq()) {
        fail("edge %" PRIu64 ": irq %d, reference %d (flags %x ctrl %x)", n, top->irq, ref.irq(), ref.flags,
             ref.ctrl);
      }
      const bool running = ref.en() && ref.period != 0;
      if (cap_running() != running)
        fail("edge %" PRIu64 ": cap_running %d, reference %d", n, cap_running(), running);
      if (running && cap_left() != ref.next_capture - n)
        fail("edge %" PRIu64 ": cap_left %u, reference %" PRIu64, n, cap_left(), ref.next_capture - n);
      if (ctrl_pub() != ref.ctrl) fail("edge %" PRIu64 ": ctrl %x, reference %x", n, ctrl_pub(), ref.ctrl);
    }
  }
  void run(uint64_t cycles) {
    for (uint64_t i = 0; i < cycles; ++i) tick();
  }

  void reset(int64_t lines = 256, int64_t start = 0) {
    pos = start;
    top->rst_n = 0;
    for (int i = 0; i < 3; ++i) {
      apply_pins();
      top->clk = 0;
      top->eval();
      if (vcd) vcd->dump(time);
      ++time;
      top->clk = 1;
      top->eval();
      if (vcd) vcd->dump(time);
      ++time;
    }
    top->rst_n = 1;
    n = 0;
    ref = qei_ref{};
    ref.lines = lines;
    ref_on = true;
    dir = 0;
    steps_left = 0;
    glitch_ab = false;
    override_mask = 0;
    hist.assign(PIPE, pos);
    ref.seen = pos;
    run(8);  // the pipeline fills with the wheel's position
  }

  // ------------------------------------------------------------ AXI4-Lite master
  void write(uint32_t addr, uint32_t data, uint32_t strb = 0xF) {
    top->s_axil_awaddr = static_cast<SData>(addr);
    top->s_axil_awvalid = 1;
    top->s_axil_wdata = data;
    top->s_axil_wstrb = static_cast<CData>(strb);
    top->s_axil_wvalid = 1;
    top->s_axil_bready = 1;
    int guard = 0;
    while (top->s_axil_awvalid || top->s_axil_wvalid) {
      top->clk = 0;
      top->eval();
      const bool aw = top->s_axil_awvalid && top->s_axil_awready;
      const bool w = top->s_axil_wvalid && top->s_axil_wready;
      // axil_regbus makes the register access at the edge both halves are present.
      if ((aw || !top->s_axil_awvalid) && (w || !top->s_axil_wvalid)) {
        op_wr = true;
        op_addr = addr;
        op_data = data;
        op_strb = strb;
      }
      tick();
      if (aw) top->s_axil_awvalid = 0;
      if (w) top->s_axil_wvalid = 0;
      if (++guard > 100) {
        fail("write 0x%x: no AW/W handshake", addr);
        return;
      }
    }
    while (!top->s_axil_bvalid) {
      tick();
      if (++guard > 100) {
        fail("write 0x%x: no B response", addr);
        return;
      }
    }
    CHECK_EQ(top->s_axil_bresp, 0);
    tick();  // B handshake
    top->s_axil_bready = 0;
  }
  uint32_t read(uint32_t addr) {
    top->s_axil_araddr = static_cast<SData>(addr);
    top->s_axil_arvalid = 1;
    top->s_axil_rready = 1;
    uint32_t expect = 0;
    int guard = 0;
    for (;;) {
      top->clk = 0;
      top->eval();
      const bool ar = top->s_axil_arready;
      if (ar) expect = ref.read(addr);  // the value before this edge's updates
      tick();
      if (ar) break;
      if (++guard > 100) {
        fail("read 0x%x: no AR handshake", addr);
        return 0;
      }
    }
    top->s_axil_arvalid = 0;
    while (!top->s_axil_rvalid) {
      tick();
      if (++guard > 100) {
        fail("read 0x%x: no R response", addr);
        return 0;
      }
    }
    const uint32_t v = top->s_axil_rdata;
    CHECK_EQ(top->s_axil_rresp, 0);
    tick();  // R handshake
    top->s_axil_rready = 0;
    if (ref_on && v != expect)
      fail("edge %" PRIu64 ": read 0x%02x = 0x%08x, reference 0x%08x", n, addr, v, expect);
    return v;
  }
  int32_t count() {
    return static_cast<int32_t>(read(R_COUNT));
  }
  int32_t revs() {
    return static_cast<int32_t>(read(R_INDEX_COUNT));
  }
  uint32_t status() {
    return read(R_STATUS);
  }
  int32_t velocity() {
    return static_cast<int32_t>(read(R_VELOCITY));
  }
  uint32_t latch() {
    return read(R_INDEX_LATCH);
  }

  // Turn the wheel by `ticks` (signed) at `cpt` cycles per tick and wait for the decoder.
  void move(int64_t ticks, uint32_t cpt = 4) {
    if (ticks == 0) return;
    dir = ticks > 0 ? 1 : -1;
    steps_left = ticks > 0 ? ticks : -ticks;
    cycles_per_tick = cpt;
    countdown = 1;
    while (steps_left != 0) tick();
    dir = 0;
    run(cpt + PIPE + 2);
  }
  void move_to(int64_t p, uint32_t cpt = 4) {
    move(p - pos, cpt);
  }
  // Start a wheel turning in the background (stopped by stop()).
  void spin(int d, uint32_t cpt) {
    dir = d;
    steps_left = -1;
    cycles_per_tick = cpt;
    countdown = cpt;
  }
  void stop() {
    dir = 0;
    steps_left = 0;
  }
  void glitch(uint32_t cycles) {  // A and B both flip for `cycles`, then return
    glitch_ab = true;
    glitch_pos = pos + 2;
    run(cycles);
    glitch_ab = false;
  }
  void all_regs() {
    for (uint32_t a = 0; a < 0x20; a += 4) (void)read(a);
  }
};

// ---------------------------------------------------------------- directed tests
void test_reset_and_map(bench& b) {
  b.reset();
  for (uint32_t a = 0; a < 0x40; a += 4) CHECK_EQ(b.read(a), 0);
  CHECK_EQ(b.read(0xFFFC), 0);
  CHECK_EQ(b.top->irq, 0);
  b.write(R_CTRL, 0xFFFFFFFFu);
  CHECK_EQ(b.read(R_CTRL), C_WRITABLE);  // RST reads 0, reserved bits too
  CHECK_EQ(b.ctrl_pub(), C_WRITABLE);
  b.write(R_CTRL, 0);
  b.write(R_PERIOD, 1234);
  CHECK_EQ(b.read(R_PERIOD), 1234);
  b.write(R_INDEX_COUNT, 7);
  b.write(R_VELOCITY, 7);
  b.write(R_INDEX_LATCH, 7);
  CHECK_EQ(b.revs(), 0);
  CHECK_EQ(b.velocity(), 0);
  CHECK_EQ(b.latch(), 0);
  b.write(R_COUNT, 0x55, 0x1);  // narrow: ignored
  b.write(R_COUNT, 0x5555, 0x3);
  b.write(R_COUNT + 1, 0x55, 0xF);  // unaligned: ignored
  CHECK_EQ(b.count(), 0);
  b.write(R_COUNT, 0x12345678u);
  CHECK_EQ(b.read(R_COUNT), 0x12345678u);
  CHECK_EQ(b.read(R_COUNT + 1), 0x12345678u);  // reads return the word, the bus takes its lanes
  b.write(0x20 + R_COUNT, 0xDEAD);             // outside the registers: no alias
  b.write(0x100 + R_PERIOD, 0xDEAD);
  CHECK_EQ(b.read(R_COUNT), 0x12345678u);
  CHECK_EQ(b.read(R_PERIOD), 1234);
  CHECK_EQ(b.read(0x20 + R_COUNT), 0);
  b.reset();
  for (uint32_t a = 0; a < 0x20; a += 4) CHECK_EQ(b.read(a), 0);
}

void test_forward_backward(bench& b) {
  b.reset();
  b.write(R_CTRL, C_EN | C_X4);
  b.move(512);
  CHECK_EQ(b.count(), 512);
  CHECK_TRUE(b.status() & S_DIR);
  b.move(-1024, 3);  // the fastest the 3-cycle filter passes
  CHECK_EQ(b.count(), -512);
  CHECK_EQ(b.status() & S_DIR, 0);
  CHECK_EQ(b.revs(), -1);  // it left tick 0 (the index line) backward
  b.move(1000, 9);
  CHECK_EQ(b.count(), 488);
  CHECK_EQ(b.revs(), 0);
  b.move(1, 17);
  CHECK_EQ(b.count(), 489);
  CHECK_TRUE(b.status() & S_DIR);
  // 2 cycles per tick: A and B each hold 4 cycles, enough for the filter (the index, one tick
  // wide, would not be: 3 cycles per tick is the fastest wheel whose index is seen).
  b.move(-300, 2);
  CHECK_EQ(b.count(), 189);
  CHECK_EQ(b.revs(), 0);
}

void test_index_irq_and_latency(bench& b) {
  b.reset(4);  // 16 ticks per revolution
  b.write(R_CTRL, C_EN | C_IE_IDX);
  for (int k = 1; k <= 3; ++k) {
    b.move_to(16 * k - 1);
    CHECK_EQ(b.top->irq, 0);
    CHECK_EQ(b.status() & S_IDX, 0);
    // One tick onto the line: the pins change before edge e; the irq follows at edge e + 5.
    b.pos += 1;
    b.tick();
    const uint64_t e = b.n;
    int lat = -1;
    for (int i = 0; i < 20 && lat < 0; ++i) {
      if (b.top->irq)
        lat = static_cast<int>(b.n - e);
      else
        b.tick();
    }
    CHECK_EQ(lat, PIPE);  // 6 edges from the pin change to irq (the one seeing it + 5)
    CHECK_TRUE(b.status() & S_IDX);
    CHECK_EQ(b.revs(), k);
    CHECK_EQ(b.latch(), 16u * k);
    b.write(R_STATUS, S_IDX);
    CHECK_EQ(b.top->irq, 0);
  }
  // Backward: the line is crossed on leaving tick 48.
  b.move(-1);
  CHECK_EQ(b.revs(), 2);
  CHECK_EQ(b.latch(), 48);  // COUNT at the line, before the step's count
  CHECK_EQ(b.count(), 47);
  CHECK_TRUE(b.top->irq);
  b.write(R_STATUS, S_IDX);
  b.move(-15);  // 47 -> 32: onto the line, not across
  CHECK_EQ(b.revs(), 2);
  CHECK_EQ(b.top->irq, 0);
  b.move(-1);  // leaves 32
  CHECK_EQ(b.revs(), 1);
  // Rocking across the line counts +1, -1, ...
  for (int i = 0; i < 3; ++i) {
    b.move(1);
    CHECK_EQ(b.revs(), 2);
    b.move(-1);
    CHECK_EQ(b.revs(), 1);
  }
}

void test_index_latch_and_reset(bench& b) {
  // The numbers of test_qei_model.cpp "qei model index latch and reset on index" (256 lines).
  b.reset();
  b.write(R_CTRL, C_EN);
  b.move_to(2500, 3);
  CHECK_EQ(b.revs(), 2);
  CHECK_EQ(b.latch(), 2048);
  CHECK_EQ(b.count(), 2500);
  b.move_to(2000, 3);
  CHECK_EQ(b.revs(), 1);
  CHECK_EQ(b.latch(), 2048);
  CHECK_EQ(b.count(), 2000);

  b.reset();
  b.write(R_CTRL, C_EN | C_IDXRST);
  b.move_to(1024 + 100, 3);
  CHECK_EQ(b.count(), 100);
  CHECK_EQ(b.latch(), 1024);
  b.move_to(2048 + 5, 3);
  CHECK_EQ(b.count(), 5);
  CHECK_EQ(b.latch(), 1024);
  b.move_to(2047, 3);
  CHECK_EQ(b.count(), -1);
  CHECK_EQ(b.latch(), 0);
  CHECK_EQ(b.revs(), 1);
  // IDXRST in x2 and x1: forward 0 at the line, backward the line's step is not an A edge.
  for (uint32_t mode : {C_X2, C_X1}) {
    b.write(R_CTRL, C_EN | C_IDXRST | mode);
    b.move_to(3072 + 7, 3);
    CHECK_EQ(b.count(), mode == C_X2 ? 4 : 2);
    b.move_to(3071, 3);
    CHECK_EQ(b.count(), 0);
  }
}

void test_velocity(bench& b) {
  // test_qei_model.cpp's capture test scaled down: period 10000 cycles, 1 tick per 50 cycles.
  b.reset();
  b.write(R_PERIOD, 10000);
  b.write(R_CTRL, C_EN | C_IE_CAP);
  const uint64_t start = b.n;  // the write's edge was the last but one
  b.spin(+1, 50);
  while (!b.top->irq) b.tick();
  CHECK_EQ(b.n - start + 1, 10000);    // exactly one period after the enabling write's edge
  const int32_t first = b.velocity();  // the wheel started just after the write
  CHECK_TRUE(first == 199 || first == 200);
  b.write(R_STATUS, S_CAP);
  CHECK_EQ(b.top->irq, 0);
  b.run(5000);
  CHECK_EQ(b.velocity(), first);  // latched per period
  b.run(10000);
  CHECK_EQ(b.velocity(), 200);
  b.write(R_COUNT, 0x40000000u);  // a preset is not motion
  b.run(30000);
  CHECK_EQ(b.velocity(), 200);
  b.spin(-1, 25);
  b.run(30000);
  CHECK_EQ(b.velocity(), -400);
  b.write(R_CTRL, C_EN | C_X2);
  b.run(25000);
  CHECK_EQ(b.velocity(), -200);
  b.write(R_CTRL, C_EN | C_X1);
  b.run(25000);
  CHECK_EQ(b.velocity(), -100);
  b.write(R_PERIOD, 0);
  b.write(R_STATUS, S_CAP);
  b.run(30000);
  CHECK_EQ(b.status() & S_CAP, 0);
  CHECK_TRUE(!b.cap_running());
  // Disabled: the timer stops; enabling restarts a whole period.
  b.write(R_PERIOD, 777);
  b.write(R_CTRL, 0);
  b.write(R_STATUS, S_CAP);
  b.run(3000);
  CHECK_EQ(b.status() & S_CAP, 0);
  b.write(R_CTRL, C_EN);
  CHECK_EQ(b.cap_left(), 776u);  // 777 after the write's edge, one edge more for its response
  b.stop();
  b.run(2000);
  CHECK_TRUE(b.status() & S_CAP);
}

void test_phase_error_and_w1c(bench& b) {
  b.reset();
  b.glitch(5);  // decoder off: nothing seen
  b.run(10);
  CHECK_EQ(b.status() & S_PHE, 0);
  b.write(R_CTRL, C_EN | C_IE_PHE);
  b.move_to(10);
  b.glitch(4);
  b.run(10);
  CHECK_TRUE(b.status() & S_PHE);
  CHECK_TRUE(b.top->irq);
  CHECK_EQ(b.count(), 10);  // a glitch counts nothing
  b.write(R_STATUS, 0);
  b.write(R_STATUS, S_IDX | S_CAP);
  CHECK_TRUE(b.status() & S_PHE);
  b.write(R_STATUS, S_PHE);
  CHECK_EQ(b.status() & S_PHE, 0);
  CHECK_EQ(b.top->irq, 0);
  // The enable gates the irq, not the flag.
  b.write(R_CTRL, C_EN);
  b.glitch(3);
  b.run(10);
  CHECK_TRUE(b.status() & S_PHE);
  CHECK_EQ(b.top->irq, 0);
  b.write(R_CTRL, C_EN | C_IE_PHE);
  CHECK_TRUE(b.top->irq);
  b.write(R_CTRL, C_EN | C_IE_IDX | C_IE_CAP);
  CHECK_EQ(b.top->irq, 0);
}

void test_glitch_filter(bench& b) {
  b.reset();
  b.write(R_CTRL, C_EN | C_IE_PHE | C_IE_IDX);
  b.move_to(5);
  b.ref_on = false;  // pin spikes: not positions of the wheel
  const int base = bench::pins_of(5, 256);
  for (int bits : {1, 2, 3, 4, 5, 7}) {  // A, B, A+B, I, A+I, all
    for (int len : {1, 2}) {
      b.override_mask = bits;
      b.override_val = base ^ bits;
      b.run(len);
      b.override_mask = 0;
      b.run(12);
    }
  }
  // Repeated 2-cycle spikes with 1-cycle gaps never hold 3 cycles.
  for (int i = 0; i < 20; ++i) {
    b.override_mask = 3;
    b.override_val = base ^ 3;
    b.run(2);
    b.override_mask = 0;
    b.run(1);
  }
  b.run(12);
  CHECK_EQ(b.count(), 5);
  CHECK_EQ(b.status(), S_DIR);
  CHECK_EQ(b.top->irq, 0);
  // Held 3 cycles it passes: A+B both changing is then a phase error.
  b.override_mask = 3;
  b.override_val = base ^ 3;
  b.run(3);
  b.override_mask = 0;
  b.run(12);
  CHECK_EQ(b.status() & S_PHE, S_PHE);
  CHECK_EQ(b.count(), 5);
  // A wheel stepping every cycle: each phase holds 2 cycles, below the filter: nothing counts.
  const uint32_t before = b.read(R_COUNT);
  b.move(40, 1);
  CHECK_EQ(b.read(R_COUNT), before);
}

void test_sdiv(bench& b) {
  b.reset(4);
  b.write(R_CTRL, C_EN | C_IE_IDX | (4u << C_SDIV_SHIFT));  // a sample every 16 cycles
  for (int k = 0; k < 5; ++k) {
    b.move_to(16 * (k + 1) - 1, 20);
    b.run(static_cast<uint64_t>(k) * 3);  // vary the phase
    b.pos += 1;
    b.tick();
    const uint64_t e = b.n;
    while (!b.top->irq && b.n < e + 40) b.tick();
    // The decoder saw it at the first sample edge at least PIPE edges after the pins changed.
    CHECK_TRUE(b.n >= e + PIPE);
    CHECK_TRUE(b.n < e + PIPE + 16);
    CHECK_EQ((b.n - 1) % 16, 0);  // a sample edge: the grid is 2^SDIV cycles from reset
    b.write(R_STATUS, S_IDX);
  }
  CHECK_EQ(b.count(), 80);
  // test_qei_model.cpp "loses counts when the wheel outruns the input sampling": 0.9 and 2.5 ticks
  // per sample (SDIV 5: 32 cycles per sample; 0.9 -> 35.6 cycles per tick, 2.5 -> 12.8).
  b.reset();
  b.write(R_CTRL, C_EN | C_IE_PHE | (5u << C_SDIV_SHIFT));
  b.move(2700, 36);
  CHECK_EQ(b.count(), 2700);
  CHECK_EQ(b.status() & S_PHE, 0);
  b.ref_on = false;  // the reference follows legal speeds only
  const int32_t c0 = b.count();
  b.move(3200, 13);  // 2.46 ticks per sample
  CHECK_TRUE(b.status() & S_PHE);
  CHECK_TRUE(b.top->irq);
  CHECK_TRUE(b.count() - c0 < 3200 / 2);
  // SDIV back to 0: the same speed is legal again.
  b.write(R_CTRL, C_EN);
  b.write(R_STATUS, S_PHE);
  const int32_t c1 = b.count();
  b.move(-1000, 13);
  CHECK_EQ(b.count() - c1, -1000);
  CHECK_EQ(b.status() & S_PHE, 0);
}

void test_modes(bench& b) {
  // test_qei_model.cpp "x1 x2 x4 decoding".
  struct mode_case {
    uint32_t bits;
    int32_t at_401, at_minus_3;
  };
  const mode_case cases[] = {{C_X4, 401, -3}, {C_X2, 201, -1}, {C_X1, 101, 0}, {C_MODE3, 401, -3}};
  for (const mode_case& c : cases) {
    b.reset();
    b.write(R_CTRL, C_EN | c.bits);
    CHECK_EQ(b.read(R_CTRL), C_EN | c.bits);
    b.move_to(401, 3);
    CHECK_EQ(b.count(), c.at_401);
    b.move_to(-3, 3);
    CHECK_EQ(b.count(), c.at_minus_3);
  }
  b.reset();
  b.write(R_CTRL, C_EN | C_X2);
  const int32_t expected[] = {1, 1, 2, 2, 3, 3, 4, 4};
  for (int i = 0; i < 8; ++i) {
    b.move_to(i + 1);
    CHECK_EQ(b.count(), expected[i]);
  }
  b.reset();
  b.write(R_CTRL, C_EN | C_X1);
  for (int i = 0; i < 5; ++i) {
    b.move_to(1);
    CHECK_EQ(b.count(), 1);
    b.move_to(0);
    CHECK_EQ(b.count(), 0);
  }
  // x1 and x2 still track the direction on every step.
  b.move_to(2);
  CHECK_TRUE(b.status() & S_DIR);
  b.move_to(1);
  CHECK_EQ(b.status() & S_DIR, 0);
}

void test_wrap(bench& b) {
  b.reset();
  b.write(R_CTRL, C_EN);
  b.write(R_COUNT, 0x7FFFFFFEu);
  b.move(3);
  CHECK_EQ(b.read(R_COUNT), 0x80000001u);
  b.move(-4);
  CHECK_EQ(b.read(R_COUNT), 0x7FFFFFFDu);
}

void test_decoder_off(bench& b) {
  b.reset();
  b.move(5000, 3);  // off: 5000 ticks, 4 revolutions, none counted
  CHECK_EQ(b.count(), 0);
  CHECK_EQ(b.revs(), 0);
  b.write(R_CTRL, C_EN);
  b.run(20);
  CHECK_EQ(b.count(), 0);  // no phantom count from the present state
  b.move(50);
  CHECK_EQ(b.count(), 50);
  // Disabled mid-motion and enabled again while the wheel turns.
  b.spin(+1, 7);
  b.run(700);
  b.write(R_CTRL, 0);
  b.run(700);
  b.write(R_CTRL, C_EN);
  b.run(700);
  b.stop();
  b.run(20);
  const int32_t c = b.count();
  CHECK_TRUE(c > 50 + 180 && c < 50 + 220);
}

void test_ctrl_rst(bench& b) {
  b.reset();
  b.write(R_PERIOD, 1000);
  b.write(R_CTRL, C_EN);
  b.move_to(3000, 3);
  b.run(5000);
  CHECK_EQ(b.count(), 3000);
  CHECK_EQ(b.revs(), 2);
  CHECK_TRUE(b.velocity() == 0);  // the wheel stood still over the last period
  b.move(20, 10);
  b.run(700);
  b.write(R_CTRL, C_EN | C_RST);
  CHECK_EQ(b.cap_left(), 999u);  // restarted at the write's edge (then one edge for its response)
  CHECK_EQ(b.read(R_CTRL), C_EN);
  CHECK_EQ(b.count(), 0);
  CHECK_EQ(b.revs(), 0);
  CHECK_EQ(b.latch(), 0);
  CHECK_EQ(b.velocity(), 0);
  CHECK_EQ(b.read(R_PERIOD), 1000);  // configuration stays
  b.move_to(3030);
  CHECK_EQ(b.count(), 10);
}

// ---------------------------------------------------------------- random differential test
void test_random(bench& b, uint32_t seed) {
  std::mt19937 rng(seed);
  auto rnd = [&](uint32_t lo, uint32_t hi) { return std::uniform_int_distribution<uint32_t>(lo, hi)(rng); };
  b.reset(rnd(0, 1) ? 4 : 16, static_cast<int64_t>(rnd(0, 2000)) - 1000);
  uint32_t sdiv = 0;
  const uint32_t rev = 4 * static_cast<uint32_t>(b.ref.lines);
  for (int op = 0; op < 1500; ++op) {
    switch (rnd(0, 12)) {
      case 0:
      case 1: {  // the wheel: new speed and direction (legal for the sampling)
        const uint32_t min_cpt = std::max<uint32_t>(3, 1u << sdiv);
        const uint32_t cpt = rnd(min_cpt, min_cpt + 40);
        if (rnd(0, 4) == 0)
          b.stop();
        else
          b.spin(rnd(0, 1) ? 1 : -1, cpt);
        break;
      }
      case 2: {  // CTRL
        uint32_t v = rnd(0, 0xFFFF) & C_WRITABLE;
        const uint32_t cpt_sdiv = b.dir ? 31 - __builtin_clz(b.cycles_per_tick) : 3;
        sdiv = rnd(0, std::min<uint32_t>(3, cpt_sdiv));
        v = (v & ~(0xFu << C_SDIV_SHIFT)) | (sdiv << C_SDIV_SHIFT);
        if (rnd(0, 3)) v |= C_EN;
        if (rnd(0, 5) == 0) v |= C_RST;
        b.write(R_CTRL, v);
        break;
      }
      case 3:
        b.write(R_COUNT, rnd(0, 3) ? rnd(0, 0xFFFFFFFFu) : rnd(0, 100));
        break;
      case 4:
        b.write(R_PERIOD, rnd(0, 4) ? rnd(1, 3000) : 0);
        break;
      case 5:
        b.write(R_STATUS, rnd(0, 0xFFFFFFFFu));
        break;
      case 6:
        b.write(rnd(0, 7) * 4, rnd(0, 0xFFFFFFFFu), rnd(0, 14));
        break;  // narrow: ignored
      case 7:
        b.write(rnd(0, 7) * 4 + rnd(1, 3), rnd(0, 0xFFFFFFFFu));
        break;  // unaligned: ignored
      case 8:
        b.run(rnd(1, 3000));
        break;
      case 9: {  // a glitch of A and B, the wheel halted, off the index line
        if (b.dir != 0) break;
        const int64_t m = ((b.pos % rev) + rev) % rev;
        if (m < 1 || m > rev - 3) break;
        b.run(PIPE + 2);
        b.glitch(rnd(3, 10));
        b.run(PIPE + 2);
        break;
      }
      case 10:
        (void)b.read(rnd(0, 0x3F) & ~3u);
        break;
      default:
        b.all_regs();
        break;
    }
  }
  b.stop();
  b.run(50);
  b.all_regs();
}

// ---------------------------------------------------------------- speed
void bench_speed(uint64_t cycles) {
  bench b(nullptr);
  b.reset();
  b.ref_on = false;
  b.write(R_PERIOD, 1000000);
  b.write(R_CTRL, C_EN | C_IE_IDX | C_IE_CAP);
  b.spin(+1, 40);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  b.run(cycles);
  const auto t1 = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("qei_axil: %" PRIu64
              " cycles in %.3f s = %.3g cycles/s, %.3g per CPU second (wheel at 1 tick / 40 "
              "cycles, COUNT %d)\n",
              cycles, s, static_cast<double>(cycles) / s, static_cast<double>(cycles) / cpu, b.count());
}

}  // namespace

int main(int argc, char** argv) {
  const char* vcd_file = nullptr;
  const char* only = nullptr;
  uint32_t seed = 1;
  uint64_t bench_cycles = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vcd") && i + 1 < argc)
      vcd_file = argv[++i];
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      only = argv[++i];
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      seed = static_cast<uint32_t>(std::strtoul(argv[++i], nullptr, 0));
    else if (!std::strcmp(argv[i], "--bench") && i + 1 < argc)
      bench_cycles = std::strtoull(argv[++i], nullptr, 0);
    else {
      std::fprintf(stderr, "usage: %s [--vcd FILE] [--only TEST] [--seed N] [--bench CYCLES]\n", argv[0]);
      return 2;
    }
  }
  if (bench_cycles) {
    bench_speed(bench_cycles);
    return 0;
  }
  bench b(vcd_file);
  const std::vector<std::pair<const char*, std::function<void()>>> tests = {
      {"reset_and_map", [&] { test_reset_and_map(b); }},
      {"forward_backward", [&] { test_forward_backward(b); }},
      {"index_irq_latency", [&] { test_index_irq_and_latency(b); }},
      {"index_latch_reset", [&] { test_index_latch_and_reset(b); }},
      {"velocity", [&] { test_velocity(b); }},
      {"phase_error_w1c", [&] { test_phase_error_and_w1c(b); }},
      {"glitch_filter", [&] { test_glitch_filter(b); }},
      {"sdiv", [&] { test_sdiv(b); }},
      {"modes", [&] { test_modes(b); }},
      {"wrap", [&] { test_wrap(b); }},
      {"decoder_off", [&] { test_decoder_off(b); }},
      {"ctrl_rst", [&] { test_ctrl_rst(b); }},
      {"random",
       [&] {
         for (uint32_t s = seed; s < seed + 8; ++s) test_random(b, s);
       }},
  };
  for (const auto& t : tests) {
    if (only && std::strcmp(only, t.first) != 0) continue;
    current_test = t.first;
    const int before = failures;
    t.second();
    std::printf("%-20s %s\n", t.first, failures == before ? "ok" : "FAILED");
  }
  std::printf("%d checks, %d failures, %" PRIu64 " cycles in the last test\n", checks, failures, b.n);
  return failures == 0 ? 0 : 1;
}
