// cpsdrive::board the AXI Interrupt Controller model (Xilinx PG099, AXI INTC v4.1, normal mode, all
// inputs level-sensitive active-high, as the ECU board configures it): ISR, IPR, IER, IAR, SIE, CIE,
// IVR, MER. Host-only.
//
// Inputs: connect(n, line) for n < fw::board::irq_count. As in the core, an input that is active is
// latched (whether or not it is enabled) and stays latched until acknowledged through IAR, even if
// the input drops meanwhile; ISR shows the latches once MER.HIE is set (before that, ISR holds what
// software wrote, for self-test, and writes to ISR are ignored after). A level input acknowledged
// while still active is latched again at once: it stays pending until its source is quieted.
// Output: irq() is high while MER.ME is set and ISR & IER is non-zero.
//
// Sampling: the inputs are other models' lines, which change inside those models' advance_to and
// register accesses. The model samples them on each of its own accesses, in its advance_to, and
// whenever update() is called. The board calls update() after every bus step, once all models are
// at the new time (board_bus::set_settle_hook([&] { intc.update(); }), as ecu_board does), so the
// output is right whenever a processor looks at it. A source model must drive its line from its
// advance_to / read / write (the peripheral contract). docs/firmware-axi-peripherals.md lists what
// is modelled and what is left out.
#pragma once

#include <cstdint>

#include "cpsdrive/board/peripheral.hpp"
#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board {

class intc_model final : public peripheral {
 public:
  static constexpr unsigned inputs = fw::board::irq_count;

  intc_model() = default;

  const char* name() const override { return "axi_intc"; }
  // 32-bit registers: a narrower access reads 0 / writes nothing and is counted (bad_accesses).
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  void reset() override;

  // Connects input n (nullptr disconnects). Throws std::out_of_range for n >= inputs.
  void connect(unsigned n, const irq_line* line);
  // Samples the inputs and recomputes the output now (the board's settle hook).
  void update() { sample(); }

  // The output to the processor.
  const irq_line& irq() const noexcept { return out_; }

  // ------------------------------------------------------------ observation without side effects
  std::uint32_t isr() const noexcept { return isr_view(); }
  std::uint32_t ier() const noexcept { return ier_; }
  std::uint32_t mer() const noexcept { return mer_; }
  std::uint64_t bad_accesses() const noexcept { return bad_accesses_; }

 private:
  static constexpr std::uint32_t input_mask = (1u << inputs) - 1u;

  void sample();
  std::uint32_t isr_view() const noexcept;
  std::uint32_t ivr() const noexcept;

  const irq_line* in_[inputs] = {};
  // The level detectors (hardware interrupts latched until IAR) and the software ISR (before HIE).
  std::uint32_t latched_ = 0;
  std::uint32_t sw_isr_ = 0;
  std::uint32_t ier_ = 0;
  std::uint32_t mer_ = 0;
  irq_line out_;
  std::uint64_t bad_accesses_ = 0;
};

}  // namespace cpsdrive::board
