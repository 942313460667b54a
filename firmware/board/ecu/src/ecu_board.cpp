// cpsdrive::board the assembled ECU board (ecu_board.hpp).
#include "cpsdrive/board/ecu_board.hpp"

#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board {
namespace fb = fw::board;
namespace {

template <class Device, class Model, class... Args>
std::unique_ptr<Device> make_device(const std::function<std::unique_ptr<Device>()>& factory,
                                    Args... model_args) {
  if (factory) return factory();
  return std::make_unique<Model>(model_args...);
}

}  // namespace

ecu_board::ecu_board(const ecu_board_options& options)
    : rom_("rom", fb::rom_size, true),
      ram_("ram", fb::ram_size, false),
      flash_("weights_flash", fb::weights_flash_size, true),
      wdt_(options.wdt_width),
      gpio_(make_device<gpio_device, gpio_model>(options.make_gpio)),
      uart_(make_device<uart_device, uart16550_model>(options.make_uart)),
      // 256 lines: 1024 quadrature edges per revolution, the vehicle's encoder
      qei_(make_device<encoder_device, qei_model>(options.make_encoder, 256u)),
      accel_(bus_) {
  bus_.map(fb::rom_base, fb::rom_size, rom_);
  bus_.map(fb::ram_base, fb::ram_size, ram_);
  bus_.map(fb::weights_flash_base, fb::weights_flash_size, flash_);
  bus_.map(fb::intc_base, fb::periph_window, intc_);
  bus_.map(fb::timer_base, fb::periph_window, timer_);
  bus_.map(fb::wdt_base, fb::periph_window, wdt_);
  bus_.map(fb::gpio_base, fb::periph_window, *gpio_);
  bus_.map(fb::uart_base + fb::uart_reg_offset, uart_->window_size(), *uart_);
  bus_.map(fb::can_base, fb::can_window, can_);
  bus_.map(fb::qei_base, fb::periph_window, *qei_);
  bus_.map(fb::imu_base, fb::periph_window, imu_);
  accel_.map_on(bus_);
  intc_.connect(fb::irq_can, &can_.irq());
  intc_.connect(fb::irq_accel, &accel_.irq());
  intc_.connect(fb::irq_timer, &timer_.irq());
  intc_.connect(fb::irq_uart, &uart_->irq());
  intc_.connect(fb::irq_qei, &qei_->irq());
  intc_.connect(fb::irq_gpio, &gpio_->irq());
  intc_.connect(fb::irq_wdt, &wdt_.irq());
  intc_.connect(fb::irq_imu, &imu_.irq());
  // The interrupt controller samples its level inputs whenever any model may have changed one.
  bus_.set_settle_hook([this] { intc_.update(); });
  if (!options.weights.empty()) flash_.load(0, options.weights);
}

void ecu_board::reset() {
  ++resets_;
  bus_.reset_all();
  gpio_->set_inputs(switches_);  // the pins stay as they are
  bus_.refresh();
}

void ecu_board::set_reset_switch(bool pressed) {
  switches_ = pressed ? (switches_ | 1u) : (switches_ & ~1u);
  gpio_->set_inputs(switches_);
  bus_.refresh();
}

}  // namespace cpsdrive::board
