// cpsdrive::board the AXI Timebase Watchdog Timer model, legacy mode (Xilinx PG128, AXI Timebase WDT
// v3.0, window mode off). Host-only.
//
// - Timebase: a 32-bit up counter at the AXI clock (one count per board cycle), zeroed by reset and
//   by the write that enables the watchdog from the fully disabled state. TBR reads it; TWCSR0's
//   bits 31:4 read its bits 31:4 too, as the core's read mux does.
// - Enable: the watchdog runs while EWDT1 (TWCSR0 bit 1) OR EWDT2 (TWCSR1 bit 0) is set; stopping
//   it takes clearing both. With enable_once (the core's C_WDT_ENABLE_ONCE) a set enable bit stays
//   set until reset. TWCSR0 bit 0 reads EWDT2; TWCSR1 reads 0.
// - Expiry: every 2^width timebase cycles while enabled (the windows are fixed by the enable: the
//   kick does not move them). An expiry with WDS clear sets WDS; with WDS set it is the second
//   expiry: WRS is set, the reset output asserts (reset_requested(), on_reset callback) and the
//   model resets itself as the board reset would (WRS kept: it has no reset term in the core).
// - Interrupt: the output is WDS (a level), so it stays high until the kick (write 1 to WDS).
// - WRS: write 1 clears; survives reset(); power_on() clears it.
//
// width is the core's C_WDT_INTERVAL (8..31): the ECU board uses default_width = 22, 2^22 cycles =
// 41.9 ms at 100 MHz per interval, so an unkicked watchdog interrupts after 41.9 ms and resets
// 41.9 ms later. Left out: window mode, the timebase rollover interrupt, Freeze.
#pragma once

#include <cstdint>
#include <functional>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

class wdt_model final : public peripheral {
 public:
  static constexpr unsigned default_width = 22;

  // Throws std::invalid_argument for a width outside 8..31.
  explicit wdt_model(unsigned width = default_width, bool enable_once = false);

  const char* name() const override { return "axi_timebase_wdt"; }
  // 32-bit registers: a narrower access reads 0 / writes nothing and is counted (bad_accesses).
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  // The board reset (what the watchdog's own reset output triggers): everything but WRS.
  void reset() override;
  // Power-on: reset() and WRS cleared, no reset request pending.
  void power_on();

  // The first-stage interrupt output (WDS).
  const irq_line& irq() const noexcept { return irq_; }

  // The reset output: set at a second expiry until the board clears it (after resetting itself).
  bool reset_requested() const noexcept { return reset_requested_; }
  void clear_reset_request() noexcept { reset_requested_ = false; }
  // Called at the second expiry, after the model has reset itself (may be empty).
  void on_reset(std::function<void()> callback) { on_reset_ = std::move(callback); }

  // ------------------------------------------------------------ observation without side effects
  cycles interval() const noexcept { return cycles{1} << width_; }
  bool enabled() const noexcept { return ewdt1_ || ewdt2_; }
  bool wds() const noexcept { return wds_; }
  bool wrs() const noexcept { return wrs_; }
  std::uint32_t timebase() const noexcept { return static_cast<std::uint32_t>(now_ - tb_zero_); }
  std::uint64_t first_stages() const noexcept { return first_stages_; }  // expiries that set WDS
  std::uint64_t resets() const noexcept { return resets_; }              // second expiries
  std::uint64_t bad_accesses() const noexcept { return bad_accesses_; }

 private:
  void set_enables(bool ewdt1, bool ewdt2);
  void expire();
  std::uint32_t twcsr0() const noexcept;

  unsigned width_;
  bool enable_once_;
  bool ewdt1_ = false, ewdt2_ = false, wds_ = false, wrs_ = false;
  cycles tb_zero_ = 0;          // when the timebase was last zeroed
  cycles next_expiry_ = never;  // while enabled
  bool reset_requested_ = false;
  std::function<void()> on_reset_;
  irq_line irq_;
  std::uint64_t first_stages_ = 0, resets_ = 0, bad_accesses_ = 0;
};

}  // namespace cpsdrive::board
