// cpsdrive::board the AXI Timer model (Xilinx PG079, AXI Timer v2.0): two 32-bit timer/counters in
// generate mode, counting at the AXI clock (fw::board::cpu_hz, one count per board cycle). Host-only.
//
// Per counter: LOAD holds the counter at TLR; ENT runs it, up or down (UDT). It rolls over after the
// terminal count (0xFFFFFFFF up, 0 down): TINT is set (whether or not ENIT is), and with ARHT the
// counter reloads TLR, so one period is TLR + 2 cycles counting down and 0xFFFFFFFF - TLR + 2 counting
// up (PG079's formulas; the extra cycle is the rollover cycle, in which TCR reads 0xFFFFFFFF counting
// down and 0 counting up). Without ARHT the counter holds at the terminal count. TINT is cleared by
// writing 1. ENALL written 1 to either TCSR sets ENT of both counters (written 0 it changes no ENT);
// the ENALL bit itself reads back in both. The interrupt output is (TINT0 & ENIT0) | (TINT1 & ENIT1).
//
// Left out (docs/firmware-axi-peripherals.md): capture mode (MDT = 1 counts freely with wrap and never
// sets TINT: there is no capture input), PWM, GenerateOut, the 64-bit cascade (CASC is stored, no
// effect), Freeze. Time-dependent state is computed in closed form from the last (re)start, so
// skipping board time costs nothing; next_event announces the next rollover that would raise the
// interrupt.
#pragma once

#include <cstdint>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

class timer_model final : public peripheral {
 public:
  timer_model();

  const char* name() const override { return "axi_timer"; }
  // 32-bit registers: a narrower access reads 0 / writes nothing and is counted (bad_accesses).
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  void reset() override;

  const irq_line& irq() const noexcept { return irq_; }

  // ------------------------------------------------------------ observation without side effects
  std::uint32_t count(unsigned n) const { return value_at(c_[n & 1u], now_); }
  std::uint32_t tcsr(unsigned n) const { return tcsr_view(c_[n & 1u]); }
  // Rollovers of counter n since reset (generate mode), for tests and the board's statistics.
  std::uint64_t rollovers(unsigned n) const { return c_[n & 1u].rollovers; }
  std::uint64_t bad_accesses() const noexcept { return bad_accesses_; }

 private:
  struct counter {
    std::uint32_t ctrl = 0;  // TCSR as written, without TINT and ENALL
    bool tint = false;
    std::uint32_t tlr = 0;
    // Running: at board time seg_t the counter held seg_v (seg_t may be now + 1 when the counter
    // was re-based in its rollover cycle). Stopped: it holds `held`.
    bool running = false;
    bool halted = false;  // stopped at the terminal count (no ARHT) until LOAD or ENT 0
    cycles seg_t = 0;
    std::uint32_t seg_v = 0;
    std::uint32_t held = 0;
    std::uint64_t rollovers = 0;
  };

  static bool down(const counter& c) noexcept;
  static bool generate(const counter& c) noexcept;
  static cycles first_rollover(const counter& c) noexcept;
  static cycles period(const counter& c) noexcept;
  static std::uint64_t rollovers_until(const counter& c, cycles t) noexcept;
  static std::uint32_t value_at(const counter& c, cycles t) noexcept;
  std::uint32_t tcsr_view(const counter& c) const noexcept;

  void rebase(counter& c);
  void set_control(counter& c, std::uint32_t ctrl);
  void write_tcsr(unsigned n, std::uint32_t value);
  void update_irq();

  counter c_[2];
  bool enall_ = false;
  irq_line irq_;
  std::uint64_t bad_accesses_ = 0;
};

}  // namespace cpsdrive::board
