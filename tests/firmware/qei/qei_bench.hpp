// The QEI driver's test bench: the encoder model on the board's bus, the hosted processor with the
// model's interrupt line and the driver's ISR, and an idle loop that lands on a given board time.
#pragma once

#include <algorithm>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/qei.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "qei_target.hpp"

namespace qei_test {

using cpsdrive::board::cycles;
namespace fw = cpsdrive::fw;

inline constexpr cycles second = 100000000;  // fw::board::cpu_hz
inline constexpr cycles ms = second / 1000;
inline constexpr std::uint32_t wheel_um = 1947787;  // 2 pi 0.31 m, the vehicle's wheel

struct bench {
  cpsdrive::board::board_bus bus;
  qei_under_test model{256};  // 1024 ticks per revolution (the model, or the RTL: qei_target.hpp)
  cpsdrive::board::hosted_cpu cpu{bus};
  fw::qei q{};

  bench() {
    bus.map(fw::board::qei_base, fw::board::periph_window, model);
    cpu.connect_irq(&model.irq());
    cpu.set_interrupt_handler([this] { fw::qei_isr(&q); });
  }

  static fw::qei_config config(fw::qei_mode mode = fw::qei_mode_x4,
                               std::uint32_t circumference_um = wheel_um) {
    return {fw::board::qei_base,
            mode,
            1024,
            circumference_um,
            static_cast<std::uint32_t>(10 * ms),
            nullptr,
            nullptr};
  }

  // The firmware's idle loop (inside cpu.run): sleeps until board time t, interrupts taken on the way.
  void idle_until(cycles t) {
    while (bus.now() < t) {
      cpu.set_max_sleep(std::min<cycles>(ms, t - bus.now()));
      fw::hal::wait_for_interrupt();
    }
  }

  // A pin change reaches the decoder's registers through the input synchronizer and glitch filter: a
  // few cycles in the RTL (qei_rtl::input_latency), none in the model. A reading taken as the wheel
  // stops waits that long first.
  void settle() { bus.advance_to(bus.now() + 100); }

  // After a host-side change of the wheel: an advance makes the bus ask the models for their next
  // event again (it caches it between accesses).
  void host_sync() { bus.advance_to(bus.now() + 1); }
};

}  // namespace qei_test
