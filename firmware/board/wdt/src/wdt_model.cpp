// cpsdrive::board the AXI Timebase WDT model (wdt_model.hpp).
#include "cpsdrive/board/wdt_model.hpp"

#include <stdexcept>
#include <string>

#include "cpsdrive/fw/drivers/wdt_regs.h"

namespace cpsdrive::board {

wdt_model::wdt_model(unsigned width, bool enable_once) : width_(width), enable_once_(enable_once) {
  if (width < 8 || width > 31) {
    throw std::invalid_argument("wdt_model: width " + std::to_string(width) + " outside 8..31");
  }
  power_on();
}

std::uint32_t wdt_model::twcsr0() const noexcept {
  return (timebase() & ~fw::wdt_twcsr0_status_mask) | (wrs_ ? fw::wdt_twcsr0_wrs : 0u) |
         (wds_ ? fw::wdt_twcsr0_wds : 0u) | (ewdt1_ ? fw::wdt_twcsr0_ewdt1 : 0u) |
         (ewdt2_ ? fw::wdt_twcsr0_ewdt2 : 0u);
}

void wdt_model::set_enables(bool ewdt1, bool ewdt2) {
  const bool was = enabled();
  if (enable_once_) {  // a set enable stays set until reset
    ewdt1 = ewdt1 || ewdt1_;
    ewdt2 = ewdt2 || ewdt2_;
  }
  ewdt1_ = ewdt1;
  ewdt2_ = ewdt2;
  if (!was && enabled()) {  // enabling from fully disabled zeroes the timebase: the windows start now
    tb_zero_ = now_;
    next_expiry_ = now_ + interval();
  } else if (!enabled()) {
    next_expiry_ = never;
  }
}

std::uint32_t wdt_model::read(std::uint32_t offset, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return 0;
  }
  switch (offset) {
    case fw::wdt_reg_twcsr0:
      return twcsr0();
    case fw::wdt_reg_tbr:
      return timebase();
    default:  // TWCSR1 reads 0 in the core ("invalid read")
      return 0;
  }
}

void wdt_model::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return;
  }
  switch (offset) {
    case fw::wdt_reg_twcsr0:
      if (value & fw::wdt_twcsr0_wds) wds_ = false;  // the kick
      if (value & fw::wdt_twcsr0_wrs) wrs_ = false;
      set_enables((value & fw::wdt_twcsr0_ewdt1) != 0, ewdt2_);  // bit 0 is read-only here
      break;
    case fw::wdt_reg_twcsr1:
      set_enables(ewdt1_, (value & fw::wdt_twcsr1_ewdt2) != 0);
      break;
    default:  // TBR is read-only
      break;
  }
  irq_.set(wds_);
}

void wdt_model::expire() {
  if (!wds_) {
    wds_ = true;
    ++first_stages_;
    next_expiry_ += interval();
    return;
  }
  // Second expiry with WDS still set: the reset output. The core's reset resets the core too.
  wrs_ = true;
  ++resets_;
  reset();
  reset_requested_ = true;
  if (on_reset_) on_reset_();
}

void wdt_model::advance_to(cycles now) {
  // At most two expiries can happen before the reset ends the run, however far `now` is.
  const cycles target = now;
  while (next_expiry_ <= target) {
    now_ = next_expiry_;
    expire();
  }
  peripheral::advance_to(target);
  irq_.set(wds_);
}

cycles wdt_model::next_event() const {
  return next_expiry_;
}

void wdt_model::reset() {
  ewdt1_ = ewdt2_ = wds_ = false;
  tb_zero_ = now_;
  next_expiry_ = never;
  irq_.set(false);
}

void wdt_model::power_on() {
  reset();
  wrs_ = false;
  reset_requested_ = false;
}

}  // namespace cpsdrive::board
