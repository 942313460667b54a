// cpsdrive::board::cosim the quadrature encoder interface's RTL as a board peripheral (qei_rtl.hpp).
#include "cpsdrive/board/cosim/qei_rtl.hpp"

#include <algorithm>
#include <stdexcept>

#include "Vqei_axil.h"
#include "Vqei_axil___024root.h"
#include "cpsdrive/board/cosim/verilated_bind.hpp"

namespace cpsdrive::board::cosim {

struct qei_rtl::signals {
  std::uint8_t *a = nullptr, *b = nullptr, *index = nullptr;
  const std::uint32_t *ctrl = nullptr, *cap_left = nullptr;
  const std::uint8_t* cap_running = nullptr;
};

namespace {

// A/B of tick p: 00, 10, 11, 01 for p mod 4 = 0..3 (bit 0 = A, bit 1 = B).
constexpr std::uint8_t quadrature[4] = {0b00, 0b01, 0b11, 0b10};

std::uint8_t pins_of(std::int64_t tick, std::int64_t ticks_per_rev) {
  const std::int64_t phase = floor_mod(tick, 4);
  const bool index = floor_mod(tick, ticks_per_rev) == 0;
  return static_cast<std::uint8_t>(quadrature[phase] | (index ? 4u : 0u));
}

bound_model bind_qei(qei_rtl::signals& s) {
  return bind_model<Vqei_axil>("qei_rtl", [&s](Vqei_axil& t) {
    s.a = &t.qei_a;
    s.b = &t.qei_b;
    s.index = &t.qei_i;
    auto* r = t.rootp;
    s.ctrl = &r->qei_axil__DOT__core__DOT__ctrl;
    s.cap_left = &r->qei_axil__DOT__core__DOT__cap_left;
    s.cap_running = &r->qei_axil__DOT__core__DOT__cap_running;
  });
}

}  // namespace

qei_rtl::qei_rtl(std::uint32_t lines_per_rev)
    : lines_(lines_per_rev), sig_(std::make_unique<signals>()), blk_("qei_rtl", bind_qei(*sig_), *this) {
  if (lines_per_rev == 0 || lines_per_rev > (1u << 28)) {
    throw std::invalid_argument("qei_rtl: lines per revolution must be 1 .. 2^28");
  }
  last_pins_ = pins_of(0, ticks_per_rev());
  blk_.power_on();
}

qei_rtl::~qei_rtl() = default;

cycles qei_rtl::sample_period() const noexcept {
  return cycles{1} << ((*sig_->ctrl & fw::qei_ctrl_sdiv_mask) >> fw::qei_ctrl_sdiv_shift);
}

std::uint32_t qei_rtl::read(std::uint32_t offset, unsigned bytes) {
  return blk_.read_at(now_, offset, bytes);
}

void qei_rtl::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  blk_.write_at(now_, offset, value, bytes);
}

void qei_rtl::advance_to(cycles now) {
  if (now < now_) return;
  now_ = now;
  blk_.run_until(now_);
}

cycles qei_rtl::next_index_time(cycles from) const {
  const double v = wheel_.velocity();
  if (v == 0.0) return never;
  const std::int64_t rev = ticks_per_rev();
  const std::int64_t p = wheel_.position_at(from);
  return v > 0.0 ? wheel_.first_time_at_or_above((floor_div(p, rev) + 1) * rev, from + 1)
                 : wheel_.first_time_at_or_below(floor_div(p, rev) * rev - 1, from + 1);
}

cycles qei_rtl::next_event() const {
  const std::uint32_t ctrl = *sig_->ctrl;
  if (!(ctrl & fw::qei_ctrl_en)) return never;
  const cycles from = std::max(now_, blk_.rtl_now());
  // A pin change still on its way through the synchronizer and the filter may be an index.
  if (from < last_pin_change_ + pipeline()) return last_pin_change_ + pipeline();
  cycles t = never;
  if ((ctrl & fw::qei_ctrl_ie_cap) && *sig_->cap_running) t = from + std::max<cycles>(1, *sig_->cap_left);
  if (ctrl & fw::qei_ctrl_ie_idx) {
    const cycles crossing = next_index_time(from);
    if (crossing != never) t = std::min(t, crossing + pipeline());
  }
  return t;
}

void qei_rtl::reset() {
  blk_.run_until(now_);
  blk_.pulse_reset();
}

void qei_rtl::drive_pins(cycles edge) {
  // The wheel's tick changes every few thousand cycles: it is recomputed only when it may have.
  if (edge >= tick_valid_until_ || edge < tick_valid_from_) {
    tick_ = wheel_.position_at(edge);
    tick_valid_from_ = edge;
    const double v = wheel_.velocity();
    tick_valid_until_ = v > 0.0   ? wheel_.first_time_at_or_above(tick_ + 1, edge)
                        : v < 0.0 ? wheel_.first_time_at_or_below(tick_ - 1, edge)
                                  : never;
  }
  std::uint8_t pins = pins_of(forced_ ? forced_tick_ : tick_, ticks_per_rev());
  if (edge < glitch_until_) pins ^= 0b011;  // A and B both inverted
  if (pins != last_pins_) {
    last_pins_ = pins;
    last_pin_change_ = edge;
  }
  *sig_->a = pins & 1u;
  *sig_->b = (pins >> 1) & 1u;
  *sig_->index = (pins >> 2) & 1u;
}

void qei_rtl::observe_pins(cycles /*edge*/) {
  irq_.set(blk_.irq());
}

// ---------------------------------------------------------------- the wheel

// The wheel's changes take effect at the bus's time, as the model's do (the RTL may be an access's
// handshake ahead of it), or after move_to's sweep, which the RTL has already been clocked through.
cycles qei_rtl::wheel_time() const noexcept {
  return std::max(now_, wheel_since_);
}

std::int64_t qei_rtl::position() const {
  return wheel_.position_at(wheel_time());
}

void qei_rtl::set_velocity(double ticks_per_second) {
  blk_.run_until(now_);
  wheel_since_ = wheel_time();
  wheel_.set_velocity(wheel_since_, ticks_per_second);
  tick_valid_until_ = 0;  // recompute
}

void qei_rtl::move_to(std::int64_t position_ticks) {
  blk_.run_until(now_);
  const std::int64_t from = position();
  const cycles dwell = pipeline() + 1;
  forced_ = true;
  for (std::int64_t p = from; p != position_ticks;) {
    p += position_ticks > p ? 1 : -1;
    forced_tick_ = p;
    blk_.run_until(blk_.rtl_now() + dwell);
  }
  forced_ = false;
  wheel_since_ = blk_.rtl_now();
  wheel_.jump_to(wheel_since_, position_ticks);
  tick_valid_until_ = 0;
  blk_.run_until(blk_.rtl_now() + pipeline());  // the last step reaches the registers
}

void qei_rtl::inject_glitch() {
  blk_.run_until(now_);
  // Held for the filter and a sample, then released: both edges pass the filter.
  glitch_until_ = blk_.rtl_now() + 1 + filter_cycles + sample_period() + 1;
  blk_.run_until(glitch_until_ + pipeline());
}

}  // namespace cpsdrive::board::cosim
