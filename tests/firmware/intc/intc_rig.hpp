// Test helper of the driver tests: one peripheral model behind the interrupt controller on a board bus,
// wired as the ECU board wires it (the model's line on an intc input, the intc sampled after every
// access, its output the hosted processor's interrupt, the driver's intc_dispatch as the handler).
#pragma once

#include <utility>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/intc.h"

namespace cpsdrive::board::test {

template <class Model>
struct intc_rig {
  board_bus bus;
  intc_model intc;
  Model model;
  hosted_cpu cpu{bus};
  fw::intc ic{};

  template <class... Args>
  intc_rig(std::uint32_t base, unsigned line, Args&&... model_args)
      : model(std::forward<Args>(model_args)...) {
    bus.map(fw::board::intc_base, fw::board::periph_window, intc);
    bus.map(base, fw::board::periph_window, model);
    intc.connect(line, &model.irq());
    bus.set_settle_hook([this] { intc.update(); });
    cpu.connect_irq(&intc.irq());
    cpu.set_interrupt_handler([this] { fw::intc_dispatch(&ic); });
  }
};

}  // namespace cpsdrive::board::test
