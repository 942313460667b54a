// cpsdrive::board the processor model under which native firmware code runs on the emulated board
// (the hosted build, CPSDRIVE_FW_HOSTED). The firmware's register accesses and processor controls
// (cpsdrive/fw/hal/mmio.h, cpu.h) arrive here through a thread-local "current processor":
//
// - every register access costs `access_cycles` of board time (an AXI-lite round trip plus the
//   instructions around it), so a driver that polls a status bit sees time pass and a model's
//   latency (the accelerator's, a UART byte's) elapses for real;
// - after every access and whenever interrupts are re-enabled, a pending external interrupt (the
//   interrupt controller's output line) is taken if interrupts are enabled and no handler is
//   running: the handler runs with interrupts disabled, as on a RISC-V trap (mstatus.MIE -> MPIE);
// - wait_for_interrupt skips board time to the next model event (at most `max_sleep_cycles`).
//
// The rv32 instruction-set model (rv32_core) is the other processor: it runs the real rv32 image
// on the same bus and models.
#pragma once

#include <cstdint>
#include <functional>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

class hosted_cpu {
 public:
  explicit hosted_cpu(board_bus& bus, cycles access_cycles = 4);
  ~hosted_cpu();
  hosted_cpu(const hosted_cpu&) = delete;
  hosted_cpu& operator=(const hosted_cpu&) = delete;

  // The external interrupt input (the interrupt controller's output), and the firmware's handler
  // for it (its trap entry). Either may be left unset: then no interrupt is ever taken.
  void connect_irq(const irq_line* external) noexcept { external_ = external; }
  void set_interrupt_handler(std::function<void()> handler) { handler_ = std::move(handler); }

  // Runs fn with this processor as the firmware's processor on the calling thread (the hal hooks
  // route here), then restores the previous one. Nestable; interrupts start disabled, as at reset.
  void run(const std::function<void()>& fn);

  // The hal hooks' targets.
  std::uint32_t mmio_read(std::uint32_t addr, unsigned bytes);
  void mmio_write(std::uint32_t addr, std::uint32_t value, unsigned bytes);
  std::uint32_t irq_save_disable();
  void irq_restore(std::uint32_t state);
  void wait_for_interrupt();

  // Lets board time pass (as instructions between accesses would), taking due interrupts.
  void spend(cycles n);

  board_bus& bus() noexcept { return bus_; }
  bool interrupts_enabled() const noexcept { return enabled_; }
  std::uint64_t interrupts_taken() const noexcept { return interrupts_taken_; }
  std::uint64_t bus_errors() const noexcept { return bus_errors_; }
  std::uint64_t accesses() const noexcept { return accesses_; }
  void set_max_sleep(cycles c) noexcept { max_sleep_ = c; }

  // The processor the hal hooks use on this thread, or nullptr.
  static hosted_cpu* current() noexcept;

 private:
  void take_pending_interrupt();

  board_bus& bus_;
  cycles access_cycles_;
  cycles max_sleep_ = 100000;  // 1 ms at 100 MHz
  const irq_line* external_ = nullptr;
  std::function<void()> handler_;
  bool enabled_ = false;
  bool in_handler_ = false;
  std::uint64_t interrupts_taken_ = 0;
  std::uint64_t bus_errors_ = 0;
  std::uint64_t accesses_ = 0;
};

}  // namespace cpsdrive::board
