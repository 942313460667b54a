// cpsdrive::board the AXI GPIO model (gpio_model.hpp).
#include "cpsdrive/board/gpio_model.hpp"

#include <stdexcept>

#include "cpsdrive/fw/drivers/gpio_regs.h"

namespace cpsdrive::board {
namespace {

constexpr std::uint32_t int_bits = fw::gpio_int_ch1 | fw::gpio_int_ch2;

std::uint32_t width_mask(unsigned width) {
  if (width < 1 || width > 32) throw std::invalid_argument("gpio_model: channel width outside 1..32");
  return width == 32 ? 0xFFFFFFFFu : (1u << width) - 1u;
}

}  // namespace

gpio_model::gpio_model(unsigned width1, unsigned width2)
    : mask1_(width_mask(width1)), mask2_(width_mask(width2)) {
  reset();
}

std::uint32_t gpio_model::read(std::uint32_t offset, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return 0;
  }
  switch (offset) {
    case fw::gpio_reg_data:  // channel-1 input pins read 0: nothing drives them
      return data1_ & ~tri1_ & mask1_;
    case fw::gpio_reg_tri:
      return tri1_;
    case fw::gpio_reg_data2:
      return ((pins2_ & tri2_) | (data2_ & ~tri2_)) & mask2_;
    case fw::gpio_reg_tri2:
      return tri2_;
    case fw::gpio_reg_gier:
      return gier_;
    case fw::gpio_reg_ip_isr:
      return isr_;
    case fw::gpio_reg_ip_ier:
      return ier_;
    default:
      return 0;
  }
}

void gpio_model::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++bad_accesses_;
    return;
  }
  switch (offset) {
    case fw::gpio_reg_data:
      data1_ = value & mask1_;
      break;
    case fw::gpio_reg_tri:
      tri1_ = value & mask1_;
      break;
    case fw::gpio_reg_data2:
      data2_ = value & mask2_;
      break;
    case fw::gpio_reg_tri2:
      tri2_ = value & mask2_;
      break;
    case fw::gpio_reg_gier:
      gier_ = value & fw::gpio_gier_enable;
      break;
    case fw::gpio_reg_ip_isr:
      isr_ ^= value & int_bits;  // toggle on write
      break;
    case fw::gpio_reg_ip_ier:
      ier_ = value & int_bits;
      break;
    default:
      break;
  }
  update_irq();
}

void gpio_model::set_inputs(std::uint32_t bits) {
  bits &= mask2_;
  // Only pins configured as inputs are watched for changes.
  if ((bits ^ pins2_) & tri2_) isr_ |= fw::gpio_int_ch2;
  pins2_ = bits;
  update_irq();
}

void gpio_model::reset() {
  data1_ = 0;
  data2_ = 0;
  tri1_ = mask1_;
  tri2_ = mask2_;
  gier_ = 0;
  ier_ = 0;
  isr_ = 0;
  update_irq();
}

void gpio_model::update_irq() {
  irq_.set((gier_ & fw::gpio_gier_enable) != 0 && (isr_ & ier_) != 0);
}

}  // namespace cpsdrive::board
