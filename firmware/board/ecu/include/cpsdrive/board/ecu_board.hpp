// cpsdrive::board the assembled ECU board: every peripheral model mapped at its fw::board address,
// their interrupt outputs on the interrupt controller's inputs, code and data memories for the rv32
// image, the flash holding the accelerator's weight image. The processor is separate: hosted_ecu runs
// the firmware natively (the hosted build), rv32_ecu runs the rv32 image on the instruction-set model.
// Both see exactly this board.
//
// The UART, the encoder interface and the GPIO are each either the C++ model (the default) or another
// implementation of the same registers that the options' factories make: the Verilated RTL under
// co-simulation (board/cosim, `cpsdrive-ecu --rtl`).
//
// Board reset (the watchdog's second stage, or reset()) resets every model; the watchdog's reset
// status bit (WRS) survives it, as on the real part, so the next boot can report the watchdog reset.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/ddqn_accel_model.hpp"
#include "cpsdrive/board/gpio_model.hpp"
#include "cpsdrive/board/imu_model.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "cpsdrive/board/memory_region.hpp"
#include "cpsdrive/board/qei_model.hpp"
#include "cpsdrive/board/sja1000_model.hpp"
#include "cpsdrive/board/timer_model.hpp"
#include "cpsdrive/board/uart16550_model.hpp"
#include "cpsdrive/board/wdt_model.hpp"

namespace cpsdrive::board {

struct ecu_board_options {
  ecu_board_options() = default;
  explicit ecu_board_options(std::vector<std::uint8_t> image) : weights(std::move(image)) {}

  std::vector<std::uint8_t> weights;              // the weight image file's bytes, put in the flash
  unsigned wdt_width = wdt_model::default_width;  // first expiry after 2^width cycles (42 ms at 22)
  // Empty: the C++ model. The UART must have the board's 4-byte register stride, the encoder the
  // vehicle's 256 lines.
  std::function<std::unique_ptr<uart_device>()> make_uart;
  std::function<std::unique_ptr<encoder_device>()> make_encoder;
  std::function<std::unique_ptr<gpio_device>()> make_gpio;
};

class ecu_board {
 public:
  explicit ecu_board(const ecu_board_options& options);
  ecu_board(const ecu_board&) = delete;
  ecu_board& operator=(const ecu_board&) = delete;

  board_bus& bus() noexcept { return bus_; }
  // The processor's external interrupt input.
  const irq_line& cpu_irq() const noexcept { return intc_.irq(); }

  intc_model& intc() noexcept { return intc_; }
  timer_model& timer() noexcept { return timer_; }
  wdt_model& wdt() noexcept { return wdt_; }
  gpio_device& gpio() noexcept { return *gpio_; }
  uart_device& uart() noexcept { return *uart_; }
  sja1000_model& can() noexcept { return can_; }
  encoder_device& qei() noexcept { return *qei_; }
  imu_model& imu() noexcept { return imu_; }
  ddqn_accel_model& accel() noexcept { return accel_; }
  memory_region& rom() noexcept { return rom_; }
  memory_region& ram() noexcept { return ram_; }
  memory_region& flash() noexcept { return flash_; }

  // Resets every model (and counts it); memories keep their contents.
  void reset();
  std::uint64_t resets() const noexcept { return resets_; }
  // The reset switch (GPIO channel 2, bit 0): pressed or released; the caller lets board time pass
  // between a press and its release, as a person would.
  void set_reset_switch(bool pressed);

 private:
  board_bus bus_;
  memory_region rom_, ram_, flash_;
  intc_model intc_;
  timer_model timer_;
  wdt_model wdt_;
  std::unique_ptr<gpio_device> gpio_;
  std::unique_ptr<uart_device> uart_;
  sja1000_model can_;
  std::unique_ptr<encoder_device> qei_;
  imu_model imu_;
  ddqn_accel_model accel_;
  std::uint32_t switches_ = 0;
  std::uint64_t resets_ = 0;
};

}  // namespace cpsdrive::board
