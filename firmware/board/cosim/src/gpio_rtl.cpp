// cpsdrive::board::cosim the AXI GPIO's RTL as a board peripheral (gpio_rtl.hpp).
#include "cpsdrive/board/cosim/gpio_rtl.hpp"

#include <algorithm>

#include "Vgpio_axil.h"
#include "cpsdrive/board/cosim/verilated_bind.hpp"

namespace cpsdrive::board::cosim {

struct gpio_rtl::signals {
  std::uint8_t* switches = nullptr;
  const std::uint8_t* leds = nullptr;
};

namespace {

bound_model bind_gpio(gpio_rtl::signals& s) {
  return bind_model<Vgpio_axil>("gpio_rtl", [&s](Vgpio_axil& t) {
    s.switches = &t.gpio2_io_i;
    s.leds = &t.leds;
  });
}

}  // namespace

gpio_rtl::gpio_rtl() : sig_(std::make_unique<signals>()), blk_("gpio_rtl", bind_gpio(*sig_), *this) {
  blk_.power_on();
}

gpio_rtl::~gpio_rtl() = default;

std::uint32_t gpio_rtl::read(std::uint32_t offset, unsigned bytes) {
  return blk_.read_at(now_, offset, bytes);
}

void gpio_rtl::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  blk_.write_at(now_, offset, value, bytes);
}

void gpio_rtl::advance_to(cycles now) {
  if (now < now_) return;
  now_ = now;
  blk_.run_until(now_);
}

cycles gpio_rtl::next_event() const {
  const cycles from = std::max(now_, blk_.rtl_now());
  return from < settled_ ? settled_ : never;
}

void gpio_rtl::reset() {
  blk_.run_until(now_);
  blk_.pulse_reset();
  // The debouncer restarts from its reset value: the pins as they are pass through it again.
  settled_ = blk_.rtl_now() + input_latency;
}

std::uint32_t gpio_rtl::leds() const noexcept {
  return *sig_->leds;
}

void gpio_rtl::set_inputs(std::uint32_t bits) {
  blk_.run_until(now_);
  inputs_ = bits & 0xFFu;
  settled_ = blk_.rtl_now() + input_latency;
}

void gpio_rtl::drive_pins(cycles /*edge*/) {
  *sig_->switches = static_cast<std::uint8_t>(inputs_);
}

void gpio_rtl::observe_pins(cycles /*edge*/) {
  irq_.set(blk_.irq());
}

}  // namespace cpsdrive::board::cosim
