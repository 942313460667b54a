// cpsdrive::board::cosim the quadrature encoder interface's RTL (rtl/qei, Verilated) as a board
// peripheral, with the C++ model's host side (qei_model): the same registers through real AXI4-Lite
// handshakes, and the wheel turned into pin levels. The wheel (wheel_motion, the model's) gives the
// tick p at each cycle; A, B and the index follow it (A/B = 00, 10, 11, 01 for p mod 4 = 0..3, the
// index high while p mod 4 lines == 0), so the RTL sees exactly the edges the model counts.
//
// Differences from the model that the pins make necessary:
// - move_to(p) turns the wheel through every tick to p at once, each tick held long enough to pass
//   the synchronizer, the glitch filter and a sample; the RTL is clocked through it right away, so
//   the block runs a little ahead of the bus for that many cycles (as a fast hand on the wheel would).
// - inject_glitch() toggles A and B together for as long as the filter needs to let it through (a
//   shorter spike is what the filter is there to drop), then lets them go back: two illegal steps.
// next_event: when the next capture is due (from the RTL's period counter), when the wheel next
// reaches an index line, and while a pin change is still passing the input pipeline: the moments the
// interrupt line can change. Host-only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "cpsdrive/board/cosim/verilated_block.hpp"
#include "cpsdrive/board/device_ports.hpp"
#include "cpsdrive/board/wheel_motion.hpp"
#include "cpsdrive/fw/drivers/qei_regs.h"

namespace cpsdrive::board::cosim {

class qei_rtl final : public encoder_device, private pin_owner {
 public:
  // The glitch filter's length (cycles a level must hold) the RTL is built with.
  static constexpr unsigned filter_cycles = 3;
  // Cycles from a pin change to the register and interrupt that show it, at SDIV 0: two synchronizer
  // stages, the filter, the decode (6 edges in all), and two to spare.
  static constexpr unsigned input_latency = 2 + filter_cycles + 1 + 2;

  // Throws std::invalid_argument for 0 lines or more than 2^28, as the model.
  explicit qei_rtl(std::uint32_t lines_per_rev = 256);
  ~qei_rtl() override;

  const char* name() const override { return "qei_rtl"; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  void reset() override;

  const irq_line& irq() const noexcept override { return irq_; }
  std::uint32_t window_size() const noexcept { return fw::qei_window; }

  // ------------------------------------------------------------ the wheel (as the model)
  std::uint32_t lines_per_rev() const noexcept { return lines_; }
  std::uint32_t ticks_per_rev() const noexcept { return 4u * lines_; }
  void set_velocity(double ticks_per_second) override;
  void move_to(std::int64_t position_ticks) override;
  void inject_glitch();
  std::int64_t position() const override;
  double velocity() const noexcept { return wheel_.velocity(); }

  // ------------------------------------------------------------ the RTL itself
  void start_trace(const std::string& vcd_path) { blk_.start_trace(vcd_path); }
  void stop_trace() { blk_.stop_trace(); }
  cycles rtl_now() const noexcept { return blk_.rtl_now(); }

  // The Verilated model's pins and watched signals (defined in the .cpp, with the Verilated class).
  struct signals;

 private:
  void drive_pins(cycles edge) override;
  void observe_pins(cycles edge) override;
  cycles sample_period() const noexcept;
  cycles pipeline() const noexcept { return input_latency + sample_period(); }
  cycles next_index_time(cycles from) const;
  cycles wheel_time() const noexcept;

  std::uint32_t lines_;
  std::unique_ptr<signals> sig_;
  verilated_block blk_;
  irq_line irq_;
  wheel_motion wheel_;
  cycles wheel_since_ = 0;  // the wheel's last change
  std::int64_t tick_ = 0;   // the wheel's tick over [tick_valid_from_, tick_valid_until_)
  cycles tick_valid_from_ = 0, tick_valid_until_ = 0;

  bool forced_ = false;  // move_to's sweep: the pins show forced_tick_, not the wheel
  std::int64_t forced_tick_ = 0;
  cycles glitch_until_ = 0;  // A and B inverted before this edge
  std::uint8_t last_pins_ = 0;
  cycles last_pin_change_ = 0;
};

}  // namespace cpsdrive::board::cosim
