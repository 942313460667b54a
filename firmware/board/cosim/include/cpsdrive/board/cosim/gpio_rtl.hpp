// cpsdrive::board::cosim the AXI GPIO's RTL (rtl/gpio, Verilated) as a board peripheral, with the C++
// model's host side (gpio_model): the LEDs are the RTL's channel-1 pins, the switches drive its
// channel-2 inputs. The RTL debounces those inputs (a change must hold debounce_cycles, 1 ms), so a
// switch the host flips reaches GPIO_DATA2 and the interrupt that much later than in the model, which
// has no contacts to bounce. next_event: when a change the host made comes out of the debouncer;
// otherwise never (the GPIO changes nothing by itself). Host-only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "cpsdrive/board/cosim/verilated_block.hpp"
#include "cpsdrive/board/device_ports.hpp"

namespace cpsdrive::board::cosim {

class gpio_rtl final : public gpio_device, private pin_owner {
 public:
  static constexpr cycles debounce_cycles = 100000;  // the RTL's DEBOUNCE_CYCLES at 100 MHz
  // Cycles from a switch's change to GPIO_DATA2 and IP ISR: synchronizer, debouncer, edge detect.
  static constexpr cycles input_latency = 2 + debounce_cycles + 2;

  gpio_rtl();
  ~gpio_rtl() override;

  const char* name() const override { return "axi_gpio_rtl"; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  void reset() override;

  const irq_line& irq() const noexcept override { return irq_; }
  std::uint32_t leds() const noexcept override;
  void set_inputs(std::uint32_t bits) override;
  std::uint32_t inputs() const noexcept override { return inputs_; }

  void start_trace(const std::string& vcd_path) { blk_.start_trace(vcd_path); }
  void stop_trace() { blk_.stop_trace(); }
  cycles rtl_now() const noexcept { return blk_.rtl_now(); }

  // The Verilated model's pins and watched signals (defined in the .cpp, with the Verilated class).
  struct signals;

 private:
  void drive_pins(cycles edge) override;
  void observe_pins(cycles edge) override;

  std::unique_ptr<signals> sig_;
  verilated_block blk_;
  irq_line irq_;
  std::uint32_t inputs_ = 0;
  cycles settled_ = 0;  // the last host change is through the debouncer by then
};

}  // namespace cpsdrive::board::cosim
