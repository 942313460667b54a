// cpsdrive::board the ECU firmware running natively on the emulated board (the hosted build): the
// firmware's main loop, ecu_app_poll then wait-for-interrupt, on a hosted_cpu whose interrupt handler
// is the firmware's ecu_app_irq. A watchdog reset resets the board and boots the firmware again.
// stall() stops the main loop (time and interrupts go on), as a firmware stuck in a loop would.
// One hosted_ecu per thread: the firmware has one static instance (ecu_app_instance).
#pragma once

#include <cstdint>

#include "cpsdrive/board/ecu_board.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/fw/app/ecu_app.h"

namespace cpsdrive::board {

class hosted_ecu {
 public:
  explicit hosted_ecu(ecu_board& board);
  // Runs the firmware until board time t (boots it first if it has not run yet).
  void run_until(cycles t);
  void run_for(cycles c) { run_until(board_.bus().now() + c); }
  void stall(bool stalled) noexcept { stalled_ = stalled; }
  // The firmware's state (valid once it has booted).
  const fw::ecu_app& app() const noexcept { return *fw::ecu_app_instance(); }
  hosted_cpu& cpu() noexcept { return cpu_; }
  std::uint64_t boots() const noexcept { return boots_; }

 private:
  ecu_board& board_;
  hosted_cpu cpu_;
  bool booted_ = false;
  bool stalled_ = false;
  std::uint64_t boots_ = 0;
};

}  // namespace cpsdrive::board
