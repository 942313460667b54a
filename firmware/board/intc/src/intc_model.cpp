// cpsdrive::board the AXI INTC model (intc_model.hpp).
#include "cpsdrive/board/intc_model.hpp"

#include <stdexcept>
#include <string>

#include "cpsdrive/fw/drivers/intc_regs.h"

namespace cpsdrive::board {

void intc_model::connect(unsigned n, const irq_line* line) {
  if (n >= inputs) throw std::out_of_range("intc_model: no input " + std::to_string(n));
  in_[n] = line;
  sample();
}

void intc_model::sample() {
  for (unsigned n = 0; n < inputs; ++n) {
    if (in_[n] != nullptr && in_[n]->level()) latched_ |= 1u << n;
  }
  out_.set((mer_ & fw::intc_mer_me) != 0 && (isr_view() & ier_) != 0);
}

std::uint32_t intc_model::isr_view() const noexcept {
  return (mer_ & fw::intc_mer_hie) != 0 ? latched_ : sw_isr_;
}

std::uint32_t intc_model::ivr() const noexcept {
  const std::uint32_t pending = isr_view() & ier_;
  for (unsigned n = 0; n < inputs; ++n) {
    if (pending & (1u << n)) return n;
  }
  return fw::intc_ivr_none;
}

std::uint32_t intc_model::read(std::uint32_t offset, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return 0;
  }
  sample();
  switch (offset) {
    case fw::intc_reg_isr:
      return isr_view();
    case fw::intc_reg_ipr:
      return isr_view() & ier_;
    case fw::intc_reg_ier:
      return ier_;
    case fw::intc_reg_ivr:
      return ivr();
    case fw::intc_reg_mer:
      return mer_;
    default:  // IAR, SIE, CIE are write-only; ILR, IMR, IVAR are not modelled
      return 0;
  }
}

void intc_model::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return;
  }
  sample();
  switch (offset) {
    case fw::intc_reg_isr:
      // Software interrupts (self-test) until HIE: the write replaces the ISR bits.
      if ((mer_ & fw::intc_mer_hie) == 0) sw_isr_ = value & input_mask;
      break;
    case fw::intc_reg_ier:
      ier_ = value & input_mask;
      break;
    case fw::intc_reg_iar:
      latched_ &= ~value;
      sw_isr_ &= ~value;
      break;
    case fw::intc_reg_sie:
      ier_ |= value & input_mask;
      break;
    case fw::intc_reg_cie:
      ier_ &= ~value;
      break;
    case fw::intc_reg_mer:
      // ME follows the write; HIE can be set once and is cleared only by reset.
      mer_ = (value & fw::intc_mer_me) | (mer_ & fw::intc_mer_hie) | (value & fw::intc_mer_hie);
      break;
    default:
      break;
  }
  // An acknowledged level input that is still active latches again (the next clock in the core).
  sample();
}

void intc_model::advance_to(cycles now) {
  peripheral::advance_to(now);
  sample();
}

void intc_model::reset() {
  latched_ = 0;
  sw_isr_ = 0;
  ier_ = 0;
  mer_ = 0;
  sample();
}

}  // namespace cpsdrive::board
