// cpsdrive::board what the assembled board and the host need of a UART, an encoder interface and
// the GPIO beyond their registers: the host's side of the serial line, the wheel, the pins. Each has
// two implementations with the same registers, the C++ model (uart16550_model, qei_model,
// gpio_model) and the Verilated RTL under co-simulation (board/cosim), so the ECU board can hold
// either without knowing which.
#pragma once

#include <cstdint>
#include <vector>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

class uart_device : public peripheral {
 public:
  virtual const irq_line& irq() const noexcept = 0;
  virtual std::uint32_t window_size() const noexcept = 0;
  // What the transmitter put on the line since the last clear, in order.
  virtual std::vector<std::uint8_t> transmitted_bytes() const = 0;
  virtual void clear_transmitted() = 0;
};

class encoder_device : public peripheral {
 public:
  virtual const irq_line& irq() const noexcept = 0;
  // The simulated wheel, in quadrature edges ("ticks"); each change takes effect at the device's
  // current time.
  virtual void set_velocity(double ticks_per_second) = 0;
  virtual void move_to(std::int64_t position_ticks) = 0;
  virtual std::int64_t position() const = 0;
};

class gpio_device : public peripheral {
 public:
  virtual const irq_line& irq() const noexcept = 0;
  // What channel 1 drives (the LEDs) and the channel-2 pins (the switches) the host drives.
  virtual std::uint32_t leds() const noexcept = 0;
  virtual void set_inputs(std::uint32_t bits) = 0;
  virtual std::uint32_t inputs() const noexcept = 0;
};

}  // namespace cpsdrive::board
