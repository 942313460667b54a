// tb_gpio: the Verilated gpio_axil (Xilinx PG144 AXI GPIO v2.0, dual channel, interrupt) against
// its specification, the project's model (firmware/board/gpio/src/gpio_model.cpp), driven through
// its AXI4-Lite slave and its pins cycle by cycle.
//
// Alongside runs a reference of the model's registers fed with the switches as the core sees them
// (sync_ff: 2 edges, then per bit a change passed once it has held DEBOUNCE_CYCLES edges; after
// reset each bit shown undebounced, and not reported, until its filter first agrees with its pin). Every edge
// the pins gpio_io_o, gpio_io_t, leds and irq are compared with it, and every AXI read. The directed tests
// check literal values (those of tests/firmware/gpio/test_gpio_model.cpp where they apply).
//
// Build with the core's DEBOUNCE_CYCLES (default 100000) also given to the bench:
//   -GDEBOUNCE_CYCLES=N -CFLAGS -DTB_DEBOUNCE=N
// Usage: tb_gpio [--vcd FILE] [--only TEST] [--seed N] [--bench CYCLES]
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
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "Vgpio_axil.h"
#include "verilated.h"
#if VM_TRACE
#include "verilated_vcd_c.h"
#else
struct VerilatedVcdC {  // built without --trace: --vcd is refused
  void dump(uint64_t) {}
  void close() {}
};
#endif

#ifndef TB_DEBOUNCE
#define TB_DEBOUNCE 100000
#endif

namespace {

constexpr uint32_t DEB = TB_DEBOUNCE;
constexpr uint32_t DATA = 0x000, TRI = 0x004, DATA2 = 0x008, TRI2 = 0x00C, GIER = 0x11C, IP_ISR = 0x120,
                   IP_IER = 0x128;
constexpr uint32_t MASK1 = 0xFF, MASK2 = 0xFF;  // WIDTH1 = WIDTH2 = 8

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

// ---------------------------------------------------------------- the reference
struct gpio_ref {
  // The model's registers (gpio_model.cpp).
  uint32_t data1 = 0, tri1 = MASK1, data2 = 0, tri2 = MASK2, gier = 0, ier = 0, isr = 0;
  // The pins as the core sees them: synchronizer, per-bit debounce, the value last reported.
  uint32_t s1 = 0, s2 = 0, q = 0, seen = 0, booted = 0;
  uint32_t same[8] = {};
  uint64_t n = 0;  // edges since reset
  uint64_t events = 0;

  uint32_t pins2() const { return (booted & q) | (~booted & s2); }
  uint32_t read(uint32_t addr) const {
    switch (addr & ~3u) {
      case DATA:
        return data1 & ~tri1 & MASK1;
      case TRI:
        return tri1;
      case DATA2:
        return ((pins2() & tri2) | (data2 & ~tri2)) & MASK2;
      case TRI2:
        return tri2;
      case GIER:
        return gier;
      case IP_ISR:
        return isr;
      case IP_IER:
        return ier;
      default:
        return 0;
    }
  }
  void edge(uint32_t pin, bool wr, uint32_t addr, uint32_t v, uint32_t strb) {
    // Pre-edge values decide; then everything updates at once.
    const uint32_t shown = pins2();
    const bool event = ((shown ^ seen) & tri2 & booted) != 0;
    seen = shown;
    if (n >= 2) booted |= ~(q ^ s2) & MASK2;  // the synchronizer holds the pins from edge 2
    uint32_t nq = q;
    for (int i = 0; i < 8; ++i) {
      const uint32_t bit = 1u << i;
      if ((s2 & bit) == (q & bit)) {
        same[i] = 0;
      } else if (same[i] == DEB - 1) {
        nq ^= bit;
        same[i] = 0;
      } else {
        ++same[i];
      }
    }
    q = nq;
    s2 = s1;
    s1 = pin & MASK2;
    uint32_t toggle = 0;
    if (wr && strb == 0xF && (addr & 3) == 0) {
      switch (addr) {
        case DATA:
          data1 = v & MASK1;
          break;
        case TRI:
          tri1 = v & MASK1;
          break;
        case DATA2:
          data2 = v & MASK2;
          break;
        case TRI2:
          tri2 = v & MASK2;
          break;
        case GIER:
          gier = v & 0x80000000u;
          break;
        case IP_ISR:
          toggle = v & 3;
          break;
        case IP_IER:
          ier = v & 3;
          break;
        default:
          break;
      }
    }
    // Design choice (documented): a change in the cycle of a toggling write still sets the bit.
    isr = (isr ^ toggle) | (event ? 2u : 0u);
    if (event) ++events;
    ++n;
  }
  bool irq() const { return gier && (isr & ier) != 0; }
  uint32_t leds() const { return data1 & ~tri1 & MASK1; }
};

// ---------------------------------------------------------------- the bench
struct bench {
  std::unique_ptr<VerilatedContext> ctx;
  std::unique_ptr<Vgpio_axil> top;
  std::unique_ptr<VerilatedVcdC> vcd;
  uint64_t time = 0;
  gpio_ref ref;
  bool op_wr = false;
  uint32_t op_addr = 0, op_data = 0, op_strb = 0;
  uint32_t pins = 0;   // the switches
  bool ref_on = true;  // off only to measure the core's own speed

  explicit bench(const char* vcd_file) {
    ctx = std::make_unique<VerilatedContext>();
    ctx->traceEverOn(vcd_file != nullptr);
    top = std::make_unique<Vgpio_axil>(ctx.get(), "top");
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

  uint64_t n() const {
    return ref.n;
  }
  void tick() {
    top->gpio2_io_i = static_cast<CData>(pins);
    top->clk = 0;
    top->eval();
    if (vcd) vcd->dump(time);
    ++time;
    if (!ref_on) {
      top->clk = 1;
      top->eval();
      return;
    }
    ref.edge(pins, op_wr, op_addr, op_data, op_strb);
    op_wr = false;
    top->clk = 1;
    top->eval();
    if (vcd) vcd->dump(time);
    ++time;
    if (top->irq != ref.irq()) fail("edge %" PRIu64 ": irq %d, reference %d", ref.n, top->irq, ref.irq());
    if (top->leds != ref.leds())
      fail("edge %" PRIu64 ": leds %02x, reference %02x", ref.n, top->leds, ref.leds());
    if (top->gpio_io_o != ref.data1)
      fail("edge %" PRIu64 ": gpio_io_o %02x, reference %02x", ref.n, top->gpio_io_o, ref.data1);
    if (top->gpio_io_t != ref.tri1)
      fail("edge %" PRIu64 ": gpio_io_t %02x, reference %02x", ref.n, top->gpio_io_t, ref.tri1);
  }
  void run(uint64_t cycles) {
    for (uint64_t i = 0; i < cycles; ++i) tick();
  }
  // Reset; the switches keep their levels (they are not part of the chip).
  void reset() {
    top->rst_n = 0;
    top->gpio2_io_i = static_cast<CData>(pins);
    for (int i = 0; i < 3; ++i) {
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
    ref = gpio_ref{};
  }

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
    tick();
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
      if (ar) expect = ref.read(addr);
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
    tick();
    top->s_axil_rready = 0;
    if (v != expect) fail("edge %" PRIu64 ": read 0x%03x = 0x%08x, reference 0x%08x", ref.n, addr, v, expect);
    return v;
  }
  // Set the switches and wait until the core has passed them through the debounce.
  void switches(uint32_t bits) {
    pins = bits;
    run(DEB + 4);
  }
  void boot_wait() {
    run(DEB + 4);
  }  // the filters know the pins
};

// ---------------------------------------------------------------- directed tests
void test_reset_values(bench& b) {
  b.pins = 0;
  b.reset();
  b.boot_wait();
  CHECK_EQ(b.read(DATA), 0);
  CHECK_EQ(b.read(TRI), 0xFF);  // all inputs (3-stated) after reset
  CHECK_EQ(b.read(DATA2), 0);
  CHECK_EQ(b.read(TRI2), 0xFF);
  CHECK_EQ(b.read(GIER), 0);
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.read(IP_IER), 0);
  CHECK_EQ(b.top->leds, 0);
  CHECK_EQ(b.top->gpio_io_t, 0xFF);
  CHECK_EQ(b.top->gpio_io_o, 0);
  CHECK_EQ(b.top->irq, 0);
  for (uint32_t a : {0x010u, 0x0FCu, 0x118u, 0x124u, 0x12Cu, 0x200u, 0x1000u, 0xFFFCu})
    CHECK_EQ(b.read(a), 0);
  // Writes outside the registers, narrow or unaligned change nothing.
  for (uint32_t a : {0x010u, 0x124u, 0x200u, 0x1004u, 0x4004u, 0xFFFCu}) b.write(a, 0xFFFFFFFFu);
  b.write(TRI, 0, 0x1);
  b.write(TRI, 0, 0x7);
  b.write(TRI + 2, 0);
  b.write(IP_ISR, 3, 0xE);
  CHECK_EQ(b.read(TRI), 0xFF);
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.read(TRI + 1), 0xFF);  // a read returns the word whatever the low address bits
}

void test_leds(bench& b) {
  // test_gpio_model.cpp "drives only the pins configured as outputs".
  b.reset();
  b.write(DATA, 0xA5);
  CHECK_EQ(b.top->leds, 0);  // still 3-stated
  CHECK_EQ(b.top->gpio_io_o, 0xA5);
  CHECK_EQ(b.top->gpio_io_t, 0xFF);
  b.write(TRI, 0x0F);
  CHECK_EQ(b.top->leds, 0xA0);
  CHECK_EQ(b.top->gpio_io_t, 0x0F);
  CHECK_EQ(b.read(DATA), 0xA0);  // inputs read their (undriven) pins
  b.write(TRI, 0);
  CHECK_EQ(b.top->leds, 0xA5);
  CHECK_EQ(b.read(DATA), 0xA5);
  b.write(DATA, 0x1FF);  // 8 bits wide
  CHECK_EQ(b.top->leds, 0xFF);
  CHECK_EQ(b.read(DATA), 0xFF);
  // The LEDs follow at the write's edge.
  b.write(DATA, 0x3C);
  CHECK_EQ(b.top->leds, 0x3C);
  // Channel 1 inputs never change: no channel-1 event ever.
  b.write(TRI, 0xFF);
  b.run(100);
  CHECK_EQ(b.read(IP_ISR), 0);
}

void test_isr_toggle_and_gating(bench& b) {
  // test_gpio_model.cpp "input changes set IP ISR and interrupt only when enabled".
  b.pins = 0;
  b.reset();
  b.boot_wait();
  b.switches(0x01);
  CHECK_EQ(b.read(DATA2), 0x01);
  CHECK_EQ(b.read(IP_ISR), 0x2);  // latched although nothing is enabled
  CHECK_EQ(b.top->irq, 0);
  b.write(IP_IER, 0x2);
  CHECK_EQ(b.top->irq, 0);  // GIER still off
  b.write(GIER, 0x80000000u);
  CHECK_EQ(b.top->irq, 1);
  b.write(IP_ISR, 0x2);  // toggle on write: clears the set bit
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.top->irq, 0);
  b.switches(0x01);  // no change: no event
  CHECK_EQ(b.read(IP_ISR), 0);
  b.switches(0x00);  // a release is a change too
  CHECK_EQ(b.read(IP_ISR), 0x2);
  b.write(IP_ISR, 0x2);
  b.write(IP_ISR, 0x2);  // writing 1 to a clear bit sets it (toggle), raising the interrupt
  CHECK_EQ(b.read(IP_ISR), 0x2);
  CHECK_EQ(b.top->irq, 1);
  b.write(IP_ISR, 0x2);
  b.write(IP_IER, 0xFFFFFFFFu);
  CHECK_EQ(b.read(IP_IER), 0x3);
  b.write(GIER, 0xFFFFFFFFu);
  CHECK_EQ(b.read(GIER), 0x80000000u);
  // Channel 1's bit: only software toggles it; IER bit 0 gates it.
  b.write(IP_IER, 0x2);
  b.write(IP_ISR, 0x1);
  CHECK_EQ(b.read(IP_ISR), 0x1);
  CHECK_EQ(b.top->irq, 0);
  b.write(IP_IER, 0x1);
  CHECK_EQ(b.top->irq, 1);
  b.write(GIER, 0x7FFFFFFFu);  // bit 31 only
  CHECK_EQ(b.top->irq, 0);
  CHECK_EQ(b.read(GIER), 0);
  b.write(GIER, 0x80000000u);
  CHECK_EQ(b.top->irq, 1);
  b.write(IP_ISR, 0x3);  // toggles both: 01 -> 10
  CHECK_EQ(b.read(IP_ISR), 0x2);
  CHECK_EQ(b.top->irq, 0);
}

void test_tri2(bench& b) {
  // test_gpio_model.cpp "watches only the channel-2 pins configured as inputs".
  b.pins = 0;
  b.reset();
  b.boot_wait();
  b.write(TRI2, 0xFE);   // bit 0 an output
  b.write(DATA2, 0x00);  // driving 0
  b.switches(0x01);
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.read(DATA2), 0x00);  // an output pin reads the output register
  b.switches(0x03);
  CHECK_EQ(b.read(IP_ISR), 0x2);
  CHECK_EQ(b.read(DATA2), 0x02);
  b.write(DATA2, 0xFF);
  CHECK_EQ(b.read(DATA2), 0x03);
  b.write(IP_ISR, 0x2);
  b.write(TRI2, 0xFF);  // a direction change is not a pin change
  b.run(10);
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.read(DATA2), 0x03);
}

void test_debounce(bench& b) {
  b.pins = 0;
  b.reset();
  b.boot_wait();
  b.write(IP_IER, 0x2);
  b.write(GIER, 0x80000000u);
  const uint64_t events0 = b.ref.events;
  // Bounces: every level held fewer than DEBOUNCE_CYCLES cycles, on one and on several bits.
  std::mt19937 rng(7);
  for (uint32_t bits : {0x01u, 0x80u, 0x3Cu}) {
    for (int i = 0; i < 12; ++i) {
      b.pins ^= bits;
      b.run(std::uniform_int_distribution<uint32_t>(1, DEB - 1)(rng));
    }
    if (b.pins & bits) b.pins ^= bits;  // back to where it was
    b.run(DEB + 4);
    CHECK_EQ(b.read(IP_ISR), 0);
    CHECK_EQ(b.top->irq, 0);
    CHECK_EQ(b.read(DATA2), 0);
  }
  // A pulse one cycle shorter than the debounce never shows.
  b.pins = 0x10;
  b.run(DEB - 1);
  b.pins = 0;
  b.run(DEB + 4);
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.ref.events, events0);
  // A bounce that settles on the new level: exactly one change, 2 + DEBOUNCE + 1 edges after the
  // last bounce.
  for (int i = 0; i < 10; ++i) {  // ends where it began, at 0
    b.pins ^= 0x01;
    b.run(std::uniform_int_distribution<uint32_t>(1, DEB - 1)(rng));
  }
  b.pins = 0x01;
  b.tick();
  const uint64_t e = b.n();
  while (!b.top->irq && b.n() < e + DEB + 10) b.tick();
  CHECK_EQ(b.n() - e, DEB + 2);  // the edge seeing it, then sync 2 + filter + 1: n counts edges after it
  CHECK_EQ(b.ref.events, events0 + 1);
  CHECK_EQ(b.read(DATA2), 0x01);
  b.run(3 * DEB);
  CHECK_EQ(b.ref.events, events0 + 1);
  // Two switches changing at once: one interrupt (one ISR bit), both in DATA2.
  b.write(IP_ISR, 0x2);
  b.switches(0x81 ^ 0x40);
  CHECK_EQ(b.ref.events, events0 + 2);
  CHECK_EQ(b.read(DATA2), 0xC1);
  CHECK_EQ(b.read(IP_ISR), 0x2);
}

void test_boot(bench& b) {
  // A switch held through reset and boot is not a change; DATA2 shows it at once.
  b.pins = 0x81;
  b.reset();
  b.run(4);
  CHECK_EQ(b.read(DATA2), 0x81);
  b.run(2 * DEB + 10);
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.read(DATA2), 0x81);
  // The driver's init: drop a stale change, take the switches, enable channel 2.
  b.write(GIER, 0);
  b.write(DATA, 0);
  b.write(TRI, 0);
  b.write(TRI2, 0xFFFFFFFFu);
  b.write(IP_ISR, b.read(IP_ISR) & 3);
  CHECK_EQ(b.read(DATA2), 0x81);
  b.write(IP_IER, 0x2);
  b.write(GIER, 0x80000000u);
  b.switches(0x80);  // reset switch released: an interrupt
  CHECK_EQ(b.top->irq, 1);
  CHECK_EQ(b.read(DATA2), 0x80);
  // The model's reset(): registers to their reset values, the switches stay.
  b.reset();
  b.run(4);
  CHECK_EQ(b.read(DATA2), 0x80);
  CHECK_EQ(b.read(IP_ISR), 0);
  CHECK_EQ(b.read(TRI), 0xFF);
  // A switch changing during the boot window: reported once the filters know the pins.
  b.pins = 0x00;
  b.reset();
  b.run(DEB / 2);
  b.pins = 0x02;
  b.run(2 * DEB + 10);
  CHECK_EQ(b.read(DATA2), 0x02);
  CHECK_EQ(b.read(IP_ISR), 0x2);
}

// ---------------------------------------------------------------- random differential test
void test_random(bench& b, uint32_t seed) {
  std::mt19937 rng(seed);
  auto rnd = [&](uint32_t lo, uint32_t hi) { return std::uniform_int_distribution<uint32_t>(lo, hi)(rng); };
  static const uint32_t regs[] = {DATA, TRI, DATA2, TRI2, GIER, IP_ISR, IP_IER, 0x010, 0x124};
  b.pins = rnd(0, 255);
  b.reset();
  const int ops = DEB <= 1000 ? 400 : 60;  // keeps the default build's run short
  for (int op = 0; op < ops; ++op) {
    switch (rnd(0, 9)) {
      case 0:
      case 1:
        b.pins ^= 1u << rnd(0, 7);
        b.run(rnd(1, 2 * DEB));
        break;  // a change or a bounce
      case 2:
        b.pins = rnd(0, 255);
        b.run(rnd(DEB, 2 * DEB));
        break;  // held
      case 3:
        b.write(regs[rnd(0, 8)], rnd(0, 0xFFFFFFFFu));
        break;
      case 4:
        b.write(IP_ISR, rnd(0, 3));
        break;
      case 5:
        b.write(regs[rnd(0, 8)], rnd(0, 0xFFFFFFFFu), rnd(0, 14));
        break;  // narrow: ignored
      case 6:
        b.run(rnd(1, DEB / 4 + 1));
        break;
      default:
        (void)b.read(regs[rnd(0, 8)]);
        break;
    }
  }
  for (uint32_t a : regs) (void)b.read(a);
}

void bench_speed(uint64_t cycles) {
  bench b(nullptr);
  b.reset();
  b.write(IP_IER, 2);
  b.write(GIER, 0x80000000u);
  b.write(TRI, 0);
  b.ref_on = false;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  for (uint64_t i = 0; i < cycles; ++i) {
    if ((i & 0x3FFFF) == 0) b.pins ^= 0x01;  // a switch now and then
    b.tick();
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(t1 - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("gpio_axil: %" PRIu64
              " cycles in %.3f s = %.3g cycles/s, %.3g per CPU second (a switch toggling every "
              "262144 cycles)\n",
              cycles, s, static_cast<double>(cycles) / s, static_cast<double>(cycles) / cpu);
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
      {"reset_values", [&] { test_reset_values(b); }},
      {"leds", [&] { test_leds(b); }},
      {"isr_toggle_gating", [&] { test_isr_toggle_and_gating(b); }},
      {"tri2", [&] { test_tri2(b); }},
      {"debounce", [&] { test_debounce(b); }},
      {"boot", [&] { test_boot(b); }},
      {"random",
       [&] {
         for (uint32_t s = seed; s < seed + 4; ++s) test_random(b, s);
       }},
  };
  for (const auto& t : tests) {
    if (only && std::strcmp(only, t.first) != 0) continue;
    current_test = t.first;
    const int before = failures;
    t.second();
    std::printf("%-20s %s\n", t.first, failures == before ? "ok" : "FAILED");
  }
  std::printf("%d checks, %d failures (DEBOUNCE_CYCLES %u)\n", checks, failures, DEB);
  return failures == 0 ? 0 : 1;
}
