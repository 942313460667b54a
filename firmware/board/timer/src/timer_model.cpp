// cpsdrive::board the AXI Timer model (timer_model.hpp): each running counter is a segment (start
// time, start value) from which its value and its rollovers follow in closed form.
#include "cpsdrive/board/timer_model.hpp"

#include <algorithm>

#include "cpsdrive/fw/drivers/timer_regs.h"

namespace cpsdrive::board {
namespace {

constexpr cycles two_pow_32 = cycles{1} << 32;
constexpr std::uint32_t ctrl_bits0 = fw::timer_tcsr_mdt | fw::timer_tcsr_udt | fw::timer_tcsr_gent |
                                     fw::timer_tcsr_capt | fw::timer_tcsr_arht | fw::timer_tcsr_load |
                                     fw::timer_tcsr_enit | fw::timer_tcsr_ent | fw::timer_tcsr_pwma |
                                     fw::timer_tcsr_casc;
constexpr std::uint32_t ctrl_bits1 = ctrl_bits0 & ~fw::timer_tcsr_casc;  // TCSR1 has no CASC

}  // namespace

timer_model::timer_model() {
  reset();
}

bool timer_model::down(const counter& c) noexcept {
  return (c.ctrl & fw::timer_tcsr_udt) != 0;
}

bool timer_model::generate(const counter& c) noexcept {
  return (c.ctrl & fw::timer_tcsr_mdt) == 0;
}

cycles timer_model::first_rollover(const counter& c) noexcept {
  // Counting down from v: v cycles to 0, the rollover one later; up: 0xFFFFFFFF - v, then one.
  return c.seg_t + (down(c) ? cycles{c.seg_v} + 1 : two_pow_32 - c.seg_v);
}

cycles timer_model::period(const counter& c) noexcept {
  return down(c) ? cycles{c.tlr} + 2 : two_pow_32 - c.tlr + 1;
}

std::uint64_t timer_model::rollovers_until(const counter& c, cycles t) noexcept {
  const cycles r0 = first_rollover(c);
  if (t < r0) return 0;
  if ((c.ctrl & fw::timer_tcsr_arht) == 0) return 1;
  return (t - r0) / period(c) + 1;
}

std::uint32_t timer_model::value_at(const counter& c, cycles t) noexcept {
  if (!c.running) return c.held;
  const std::uint32_t wrap = down(c) ? 0xFFFFFFFFu : 0u;
  if (t < c.seg_t) return wrap;  // re-based inside its rollover cycle
  const auto step = [&](std::uint32_t from, cycles n) {
    const auto k = static_cast<std::uint32_t>(n);  // modulo 2^32, as the counter wraps
    return down(c) ? from - k : from + k;
  };
  if (!generate(c)) return step(c.seg_v, t - c.seg_t);  // capture mode: free count with wrap
  const cycles r0 = first_rollover(c);
  if (t < r0) return step(c.seg_v, t - c.seg_t);
  if ((c.ctrl & fw::timer_tcsr_arht) == 0) return down(c) ? 0u : 0xFFFFFFFFu;  // (halted by advance_to)
  const cycles q = (t - r0) % period(c);
  return q == 0 ? wrap : step(c.tlr, q - 1);
}

std::uint32_t timer_model::tcsr_view(const counter& c) const noexcept {
  return c.ctrl | (c.tint ? fw::timer_tcsr_tint : 0u) | (enall_ ? fw::timer_tcsr_enall : 0u);
}

void timer_model::rebase(counter& c) {
  // Moves the segment start to now (same future, current TLR and mode from here), so that a change
  // of TLR or of the mode bits applies from now on only.
  if (!c.running || now_ < c.seg_t) return;
  if (generate(c)) {
    const cycles r0 = first_rollover(c);
    if (now_ >= r0) {  // past a rollover (so ARHT: without it the counter halted there)
      const cycles q = (now_ - r0) % period(c);
      if (q == 0) {
        c.seg_t = now_ + 1;  // in the rollover cycle: TLR is loaded for the next one
        c.seg_v = c.tlr;
      } else {
        const auto k = static_cast<std::uint32_t>(q - 1);
        c.seg_v = down(c) ? c.tlr - k : c.tlr + k;
        c.seg_t = now_;
      }
      return;
    }
  }
  c.seg_v = value_at(c, now_);
  c.seg_t = now_;
}

void timer_model::set_control(counter& c, std::uint32_t ctrl) {
  rebase(c);
  const std::uint32_t current = value_at(c, now_);
  const bool was_running = c.running;
  c.ctrl = ctrl;
  if (ctrl & fw::timer_tcsr_load) {  // held at TLR (and follows TLR writes) while LOAD is set
    c.running = false;
    c.halted = false;
    c.held = c.tlr;
    return;
  }
  if ((ctrl & fw::timer_tcsr_ent) == 0) {
    c.running = false;
    c.halted = false;
    if (was_running) c.held = current;
    return;
  }
  if (c.halted || was_running) return;  // a halted counter needs LOAD or ENT 0 first
  c.running = true;
  c.seg_t = now_;
  c.seg_v = c.held;
}

void timer_model::write_tcsr(unsigned n, std::uint32_t value) {
  counter& c = c_[n];
  counter& other = c_[1 - n];
  if (value & fw::timer_tcsr_tint) c.tint = false;
  // ENALL is one bit seen in both registers; written 1 it starts both counters.
  enall_ = (value & fw::timer_tcsr_enall) != 0;
  std::uint32_t ctrl = value & (n == 0 ? ctrl_bits0 : ctrl_bits1);
  if (enall_) {
    ctrl |= fw::timer_tcsr_ent;
    set_control(other, other.ctrl | fw::timer_tcsr_ent);
  }
  set_control(c, ctrl);
}

std::uint32_t timer_model::read(std::uint32_t offset, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return 0;
  }
  const unsigned n = offset >= fw::timer_counter_stride ? 1u : 0u;
  const counter& c = c_[n];
  switch (offset - n * fw::timer_counter_stride) {
    case fw::timer_reg_tcsr0:
      return tcsr_view(c);
    case fw::timer_reg_tlr0:
      return c.tlr;
    case fw::timer_reg_tcr0:
      return value_at(c, now_);
    default:
      return 0;
  }
}

void timer_model::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return;
  }
  const unsigned n = offset >= fw::timer_counter_stride ? 1u : 0u;
  counter& c = c_[n];
  switch (offset - n * fw::timer_counter_stride) {
    case fw::timer_reg_tcsr0:
      write_tcsr(n, value);
      break;
    case fw::timer_reg_tlr0:
      rebase(c);  // the old TLR stays in the reloads already done
      c.tlr = value;
      if (c.ctrl & fw::timer_tcsr_load) c.held = value;
      break;
    default:  // TCR is read-only
      break;
  }
  update_irq();
}

void timer_model::advance_to(cycles now) {
  if (now > now_) {
    for (counter& c : c_) {
      if (!c.running || !generate(c)) continue;
      const std::uint64_t k = rollovers_until(c, now) - rollovers_until(c, now_);
      if (k == 0) continue;
      c.tint = true;
      c.rollovers += k;
      if ((c.ctrl & fw::timer_tcsr_arht) == 0) {  // hold at the terminal count
        c.running = false;
        c.halted = true;
        c.held = down(c) ? 0u : 0xFFFFFFFFu;
      }
    }
  }
  peripheral::advance_to(now);
  update_irq();
}

cycles timer_model::next_event() const {
  cycles next = never;
  for (const counter& c : c_) {
    if (!c.running || !generate(c) || c.tint || (c.ctrl & fw::timer_tcsr_enit) == 0) continue;
    const std::uint64_t k = rollovers_until(c, now_);
    const cycles at = first_rollover(c) + (k == 0 ? 0 : k * period(c));
    next = std::min(next, at);
  }
  return next;
}

void timer_model::reset() {
  c_[0] = counter{};
  c_[1] = counter{};
  enall_ = false;
  update_irq();
}

void timer_model::update_irq() {
  bool level = false;
  for (const counter& c : c_) level = level || (c.tint && (c.ctrl & fw::timer_tcsr_enit) != 0);
  irq_.set(level);
}

}  // namespace cpsdrive::board
