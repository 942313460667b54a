// cpsdrive::board the quadrature encoder interface model (qei_model.hpp).
#include "cpsdrive/board/qei_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board {
qei_model::qei_model(std::uint32_t lines_per_rev) : lines_(lines_per_rev) {
  if (lines_per_rev == 0 || lines_per_rev > (1u << 28)) {
    throw std::invalid_argument("qei_model: lines per revolution must be 1 .. 2^28");
  }
}

cycles qei_model::sample_period() const noexcept {
  return cycles{1} << ((ctrl_ & fw::qei_ctrl_sdiv_mask) >> fw::qei_ctrl_sdiv_shift);
}

double qei_model::max_ticks_per_second() const noexcept {
  return static_cast<double>(fw::board::cpu_hz) / static_cast<double>(sample_period());
}

bool qei_model::too_fast() const noexcept {
  return std::fabs(wheel_.velocity()) > max_ticks_per_second();
}

std::int64_t qei_model::scaled(std::int64_t ticks) const noexcept {
  // Counts of the mode at a tick position: x2 changes at the A edges (between ticks 4k|4k+1 and
  // 4k+2|4k+3), x1 at the first of them only, so the differences count exactly those edges.
  switch (ctrl_ & fw::qei_ctrl_mode_mask) {
    case fw::qei_ctrl_mode_x2:
      return floor_div(ticks + 1, 2);
    case fw::qei_ctrl_mode_x1:
      return floor_div(ticks + 3, 4);
    default:
      return ticks;
  }
}

void qei_model::add_counts(std::int64_t from, std::int64_t to) {
  count_ += static_cast<std::uint32_t>(scaled(to) - scaled(from));  // wraps, as the register
}

void qei_model::index_event(int direction) {
  index_count_ += static_cast<std::uint32_t>(direction);
  flags_ |= fw::qei_status_idx;
}

// Every edge between `from` and `to` seen, in order, with the index lines on the way.
void qei_model::legal_move(std::int64_t from, std::int64_t to) {
  if (from == to) return;
  const std::int64_t rev = ticks_per_rev();
  const bool reset_on_index = (ctrl_ & fw::qei_ctrl_idxrst) != 0;
  std::int64_t cur = from;
  if (to > from) {
    // Forward: the index line k T is crossed on reaching tick k T.
    for (std::int64_t line = (floor_div(from, rev) + 1) * rev; line <= to; line += rev) {
      add_counts(cur, line);
      cur = line;
      index_latch_ = count_;
      index_event(+1);
      if (reset_on_index) count_ = 0;
    }
    forward_ = true;
  } else {
    // Backward: crossed on leaving tick k T for k T - 1; the latch still takes COUNT at k T.
    for (std::int64_t line = floor_div(from, rev) * rev; line - 1 >= to; line -= rev) {
      add_counts(cur, line);
      cur = line;
      index_latch_ = count_;
      index_event(-1);
      if (reset_on_index) count_ = 0;
    }
    forward_ = false;
  }
  add_counts(cur, to);
  seen_ = to;
}

// One sample of a wheel faster than the sampling: the decoder sees only the A/B state change.
void qei_model::sampled_move(std::int64_t to) {
  const std::int64_t d = to - seen_;
  if (d == 0) return;
  if (d == 1 || d == -1) {
    legal_move(seen_, to);
    return;
  }
  const std::int64_t rev = ticks_per_rev();
  const std::int64_t crossings = floor_div(to, rev) - floor_div(seen_, rev);
  const std::uint32_t before = count_;
  switch (floor_mod(d, 4)) {
    case 1:  // indistinguishable from one tick forward
      add_counts(seen_, seen_ + 1);
      forward_ = true;
      break;
    case 3:  // ... or backward
      add_counts(seen_, seen_ - 1);
      forward_ = false;
      break;
    case 2:  // A and B both changed: no direction, no count
      flags_ |= fw::qei_status_phe;
      break;
    default:  // a whole cycle: nothing visible
      break;
  }
  // The index is a separate input: its line still marks the revolutions. With IDXRST the count
  // is made relative to the last line crossed (re-zeroing it is what the reset is for).
  for (std::int64_t i = 0; i < std::abs(crossings); ++i) {
    index_latch_ = before;
    index_event(crossings > 0 ? +1 : -1);
  }
  if (crossings != 0 && (ctrl_ & fw::qei_ctrl_idxrst)) {
    const std::int64_t line = crossings > 0 ? floor_div(to, rev) * rev : (floor_div(to, rev) + 1) * rev;
    count_ = static_cast<std::uint32_t>(scaled(to) - scaled(line));
  }
  seen_ = to;
}

void qei_model::decode_until(cycles t) {
  const cycles ts = sample_floor(t);
  if (!enabled()) {
    // Off: the inputs are not decoded; the decoder resumes from wherever the wheel is.
    seen_ = wheel_.position_at(ts);
    last_sample_ = ts;
    return;
  }
  if (ts <= last_sample_) return;
  if (!too_fast()) {
    // At most one tick per sample: every edge is seen, so the samples need not be visited.
    legal_move(seen_, wheel_.position_at(ts));
  } else {
    const cycles step = sample_period();
    for (cycles s = sample_floor(last_sample_) + step; s <= ts; s += step)
      sampled_move(wheel_.position_at(s));
  }
  last_sample_ = ts;
}

void qei_model::capture() {
  velocity_ = count_ - capture_base_;
  capture_base_ = count_;
  flags_ |= fw::qei_status_cap;
}

void qei_model::restart_capture() {
  capture_base_ = count_;
  next_capture_ = (enabled() && period_ != 0) ? now_ + period_ : never;
}

void qei_model::clear_counts() {
  count_ = 0;
  index_count_ = 0;
  index_latch_ = 0;
  velocity_ = 0;
  restart_capture();
}

void qei_model::advance_to(cycles now) {
  if (now < now_) return;
  // Capture instants in order, so VELOCITY holds the count at each one exactly.
  while (next_capture_ <= now) {
    decode_until(next_capture_);
    capture();
    next_capture_ += period_;
  }
  decode_until(now);
  now_ = now;
  update_irq();
}

cycles qei_model::next_index_time() const {
  const double v = wheel_.velocity();
  if (v == 0.0) return never;
  const std::int64_t rev = ticks_per_rev();
  const cycles from = now_ + 1;
  const cycles crossing = v > 0.0 ? wheel_.first_time_at_or_above((floor_div(seen_, rev) + 1) * rev, from)
                                  : wheel_.first_time_at_or_below(floor_div(seen_, rev) * rev - 1, from);
  if (crossing == never) return never;
  // Seen at the first sample at or after the crossing.
  const cycles step = sample_period();
  if (crossing > never - step) return never;
  return std::max(from, (crossing + step - 1) / step * step);
}

cycles qei_model::next_event() const {
  if (!enabled()) return never;
  // Only what would raise the interrupt line: an enabled flag not yet set. Everything else is
  // computed in order by advance_to whenever the bus brings the model forward.
  const std::uint32_t waiting = (ctrl_ >> fw::qei_ctrl_ie_shift) & fw::qei_status_flags & ~flags_;
  cycles t = never;
  if (waiting & fw::qei_status_cap) t = next_capture_;
  if (waiting & fw::qei_status_idx) t = std::min(t, next_index_time());
  if ((waiting & fw::qei_status_phe) && too_fast()) t = std::min(t, sample_floor(now_) + sample_period());
  return t;
}

void qei_model::update_irq() {
  irq_.set((flags_ & (ctrl_ >> fw::qei_ctrl_ie_shift) & fw::qei_status_flags) != 0);
}

std::uint32_t qei_model::register_value(std::uint32_t word) const {
  switch (word) {
    case fw::qei_reg_ctrl:
      return ctrl_;
    case fw::qei_reg_status:
      return flags_ | (forward_ ? fw::qei_status_dir : 0u);
    case fw::qei_reg_count:
      return count_;
    case fw::qei_reg_index_count:
      return index_count_;
    case fw::qei_reg_index_latch:
      return index_latch_;
    case fw::qei_reg_capture_period:
      return period_;
    case fw::qei_reg_velocity:
      return velocity_;
    default:
      return 0;  // reserved
  }
}

std::uint32_t qei_model::read(std::uint32_t offset, unsigned bytes) {
  const std::uint32_t v = register_value(offset & ~3u);
  if (bytes >= 4) return v;
  const std::uint32_t mask = bytes == 1 ? 0xFFu : 0xFFFFu;
  return (v >> (8u * (offset & 3u))) & mask;
}

void qei_model::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++ignored_writes_;
    return;
  }
  switch (offset) {
    case fw::qei_reg_ctrl: {
      const bool was_enabled = enabled();
      ctrl_ = value & fw::qei_ctrl_writable;
      if (!was_enabled && enabled()) {
        // Resume from the wheel's present position on the new sampling grid: no phantom counts.
        seen_ = wheel_.position_at(now_);
        last_sample_ = sample_floor(now_);
      }
      if (value & fw::qei_ctrl_rst) {
        clear_counts();
      } else if (was_enabled != enabled()) {
        restart_capture();
      }
      break;
    }
    case fw::qei_reg_status:
      flags_ &= ~(value & fw::qei_status_flags);
      break;
    case fw::qei_reg_count:
      // VELOCITY measures motion, not the software's preset.
      capture_base_ += value - count_;
      count_ = value;
      break;
    case fw::qei_reg_capture_period:
      period_ = value;
      restart_capture();
      break;
    default:
      break;  // read-only or reserved
  }
  update_irq();
}

void qei_model::reset() {
  ctrl_ = 0;
  flags_ = 0;
  forward_ = false;
  count_ = index_count_ = index_latch_ = 0;
  period_ = velocity_ = capture_base_ = 0;
  next_capture_ = never;
  seen_ = wheel_.position_at(now_);
  last_sample_ = now_;
  ignored_writes_ = 0;
  update_irq();
}

void qei_model::set_velocity(double ticks_per_second) {
  wheel_.set_velocity(now_, ticks_per_second);
}

void qei_model::move_to(std::int64_t position_ticks) {
  if (enabled()) {
    legal_move(seen_, position_ticks);
  } else {
    seen_ = position_ticks;
  }
  wheel_.jump_to(now_, position_ticks);
  update_irq();
}

void qei_model::inject_glitch() {
  if (enabled()) flags_ |= fw::qei_status_phe;
  update_irq();
}

}  // namespace cpsdrive::board
