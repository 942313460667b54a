// cpsdrive::board the quadrature encoder interface model (the project's own IP; register map in
// cpsdrive/fw/drivers/qei_regs.h, docs/firmware-qei-imu.md), driven by a simulated wheel.
//
// The wheel (host side) has a position in ticks (quadrature edges) that moves at a velocity
// constant between host changes, or jumps (move_to). Its encoder has `lines` lines per revolution:
// A and B in quadrature (A leads forward; tick p has A/B = 00, 10, 11, 01 for p mod 4 = 0..3) and
// an index pulse while p mod (4 lines) == 0. The decoder samples A, B and the index every 2^SDIV
// cycles, as a timer's encoder mode or TI's eQEP does:
// - a sample that moved one tick counts (x4: every edge; x2: edges of A; x1: A rising forward,
//   falling backward, so back-and-forth does not drift); moved two (A and B changed at once): a
//   phase error, no count; moved three: looks like one tick the other way (counted so). A wheel
//   no faster than one tick per sample never loses a count.
// - an index event is the wheel crossing the index line, between ticks k T - 1 and k T (T = 4
//   lines): forward on reaching k T, backward on leaving it, one physical transition both ways
//   (as eQEP keeps the same relative quadrature edge for its index marker in either direction),
//   so INDEX_COUNT is the number of revolutions. INDEX_LATCH takes COUNT at the index line (k T);
//   with CTRL.IDXRST COUNT is then 0 at the line: 0 going forward, -1 just behind it in x4
//   (eQEP: 0 / QPOSMAX).
// - every CAPTURE_PERIOD cycles VELOCITY latches the COUNT change of the period (eQEP's unit time).
// - move_to(p) passes every edge between the old and the new position within one sample (as if
//   at a legal speed), so all of them count; inject_glitch() makes A and B both pulse.
// Board time is CPU cycles (fw::board::cpu_hz); the interrupt output is high while a STATUS flag
// is set whose CTRL enable is set. Host-only.
#pragma once

#include <cstdint>

#include "cpsdrive/board/device_ports.hpp"
#include "cpsdrive/board/wheel_motion.hpp"
#include "cpsdrive/fw/drivers/qei_regs.h"

namespace cpsdrive::board {

class qei_model final : public encoder_device {
 public:
  // Throws std::invalid_argument for 0 lines or more than 2^28 (a revolution must fit in COUNT).
  explicit qei_model(std::uint32_t lines_per_rev = 256);

  const char* name() const override { return "qei"; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  // Registers to their reset values; the wheel keeps turning (it is not part of the chip).
  void reset() override;

  const irq_line& irq() const noexcept override { return irq_; }
  std::uint32_t window_size() const noexcept { return fw::qei_window; }

  // ------------------------------------------------------------ the simulated wheel (host side)
  // Each takes effect at the model's current time (the last advance_to: advance the bus first).
  std::uint32_t lines_per_rev() const noexcept { return lines_; }
  std::uint32_t ticks_per_rev() const noexcept { return 4u * lines_; }
  void set_velocity(double ticks_per_second) override;
  void move_to(std::int64_t position_ticks) override;
  // A and B both toggle and return within one sample (a glitch on the cable): two illegal
  // transitions, so STATUS.PHE, and no count. Ignored while the decoder is off.
  void inject_glitch();
  std::int64_t position() const override { return wheel_.position_at(now_); }
  double velocity() const noexcept { return wheel_.velocity(); }
  // The fastest wheel the decoder follows without losing counts: one tick per sample.
  double max_ticks_per_second() const noexcept;

  // Narrow or unaligned writes (ignored: the block decodes 32-bit words only).
  std::uint64_t ignored_writes() const noexcept { return ignored_writes_; }

 private:
  bool enabled() const noexcept { return (ctrl_ & fw::qei_ctrl_en) != 0; }
  cycles sample_period() const noexcept;
  cycles sample_floor(cycles t) const noexcept { return t - t % sample_period(); }
  bool too_fast() const noexcept;
  std::int64_t scaled(std::int64_t ticks) const noexcept;  // the mode's count at tick position
  void add_counts(std::int64_t from, std::int64_t to);
  void decode_until(cycles t);
  void legal_move(std::int64_t from, std::int64_t to);
  void sampled_move(std::int64_t to);
  void index_event(int direction);
  void capture();
  void restart_capture();
  void clear_counts();
  cycles next_index_time() const;
  void update_irq();
  std::uint32_t register_value(std::uint32_t word) const;

  std::uint32_t lines_;
  wheel_motion wheel_;
  irq_line irq_;

  std::uint32_t ctrl_ = 0;
  std::uint32_t flags_ = 0;  // STATUS flags
  bool forward_ = false;     // STATUS.DIR
  std::uint32_t count_ = 0;
  std::uint32_t index_count_ = 0;
  std::uint32_t index_latch_ = 0;
  std::uint32_t period_ = 0;
  std::uint32_t velocity_ = 0;
  std::uint32_t capture_base_ = 0;  // COUNT at the start of the running capture period
  cycles next_capture_ = never;

  std::int64_t seen_ = 0;   // the wheel's tick at the decoder's last sample
  cycles last_sample_ = 0;  // when that sample was taken
  std::uint64_t ignored_writes_ = 0;
};

}  // namespace cpsdrive::board
