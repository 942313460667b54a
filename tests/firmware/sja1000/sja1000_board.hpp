// A board with the SJA1000 model and the driver running on it through the hosted processor: the model
// mapped at the board's CAN address, its interrupt line on the processor, sja1000_isr as the handler.
#pragma once

#include <functional>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/sja1000_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/sja1000.h"
#include "cpsdrive/fw/hal/cpu.h"

namespace sja1000_test {

struct can_board {
  cpsdrive::board::board_bus bus;
  cpsdrive::board::sja1000_model can;
  cpsdrive::board::hosted_cpu cpu{bus};
  cpsdrive::fw::sja1000 dev{};

  can_board() {
    bus.map(cpsdrive::fw::board::can_base, cpsdrive::fw::board::can_window, can);
    cpu.connect_irq(&can.irq());
    cpu.set_interrupt_handler([this] { cpsdrive::fw::sja1000_isr(&dev); });
  }
  // Initialises the driver and enables the processor's interrupts.
  bool init(const cpsdrive::fw::sja1000_config& config = cpsdrive::fw::sja1000_board_config()) {
    bool ok = false;
    cpu.run([&] {
      ok = cpsdrive::fw::sja1000_init(&dev, &config);
      cpsdrive::fw::hal::irq_enable();
    });
    return ok;
  }
  void run(const std::function<void()>& fn) { cpu.run(fn); }
  // Lets board time pass with the firmware idle in wait-for-interrupt, as an application's main loop
  // would: each model event wakes the processor, so interrupts are taken when they happen.
  void idle(cpsdrive::board::cycles n) {
    cpu.run([&] {
      const cpsdrive::board::cycles end = bus.now() + n;
      while (bus.now() < end) {
        if (bus.next_event() < end && cpu.interrupts_enabled()) {
          cpu.wait_for_interrupt();
        } else {
          cpu.spend(end - bus.now());
        }
      }
    });
  }
  bool send(const cpsdrive::fw::can_frame& f) {
    bool ok = false;
    cpu.run([&] { ok = cpsdrive::fw::sja1000_send(&dev, &f); });
    return ok;
  }
  bool receive(cpsdrive::fw::can_frame* f) {
    bool ok = false;
    cpu.run([&] { ok = cpsdrive::fw::sja1000_receive(&dev, f); });
    return ok;
  }
  cpsdrive::fw::sja1000_stats stats() {
    cpsdrive::fw::sja1000_stats s{};
    cpu.run([&] { cpsdrive::fw::sja1000_get_stats(&dev, &s); });
    return s;
  }
  cpsdrive::fw::sja1000_bus_state state() { return cpsdrive::fw::sja1000_state(&dev); }
  // A register read that goes round the processor (no board time, no interrupt taken).
  std::uint8_t peek(unsigned reg) {
    std::uint32_t v = 0;
    bus.read(cpsdrive::fw::board::can_base + (reg << 2), 4, &v);
    return static_cast<std::uint8_t>(v);
  }
};

}  // namespace sja1000_test
