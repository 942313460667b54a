// cpsdrive::board the AXI GPIO model (Xilinx PG144, AXI GPIO v2.0, dual channel, interrupt present),
// wired as the ECU board has it: channel 1 drives the LEDs, channel 2 reads the switches (bit 0 the
// reset switch, bits 1-7 DIP switches). Host-only.
//
// Per channel: GPIO_TRI bit = 1 makes the pin an input (reset: all inputs), 0 an output driven from
// GPIO_DATA (reset: 0). Reading GPIO_DATA gives the pin for inputs and the output register for
// outputs. The host side drives channel-2 pins (set_inputs) and sees what channel 1 drives (leds():
// pins configured as outputs; a 3-stated pin drives nothing and reads as off). Any change of a
// channel's input pin sets that channel's bit in IP ISR (whether or not IP IER enables it); IP ISR is
// toggle-on-write (writing 1 flips a bit: the driver writes back the bits it read to clear them). The
// interrupt output is GIER bit 31 and (IP ISR & IP IER). Channel-1 pins have no host driver (the
// LEDs drive nothing back), so they read 0 as inputs and never change.
#pragma once

#include <cstdint>

#include "cpsdrive/board/device_ports.hpp"

namespace cpsdrive::board {

class gpio_model final : public gpio_device {
 public:
  // Channel widths in bits (1..32): the ECU board's 8 LEDs and 8 switches by default.
  explicit gpio_model(unsigned width1 = 8, unsigned width2 = 8);

  const char* name() const override { return "axi_gpio"; }
  // 32-bit registers: a narrower access reads 0 / writes nothing and is counted (bad_accesses).
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  // Registers to their reset values; the pins the host drives stay as they are.
  void reset() override;

  const irq_line& irq() const noexcept override { return irq_; }

  // ------------------------------------------------------------ the host's side of the pins
  // What channel 1 drives (its output pins; 3-stated pins read 0).
  std::uint32_t leds() const noexcept override { return data1_ & ~tri1_ & mask1_; }
  // Drives the channel-2 pins (bits above the width are ignored).
  void set_inputs(std::uint32_t bits) override;
  std::uint32_t inputs() const noexcept override { return pins2_; }

  // ------------------------------------------------------------ observation without side effects
  std::uint32_t ip_isr() const noexcept { return isr_; }
  std::uint64_t bad_accesses() const noexcept { return bad_accesses_; }

 private:
  void update_irq();

  std::uint32_t mask1_, mask2_;
  std::uint32_t data1_ = 0, tri1_ = 0, data2_ = 0, tri2_ = 0;
  std::uint32_t pins2_ = 0;
  std::uint32_t gier_ = 0, ier_ = 0, isr_ = 0;
  irq_line irq_;
  std::uint64_t bad_accesses_ = 0;
};

}  // namespace cpsdrive::board
