// cpsdrive::board the rv32 ECU runner (rv32_ecu.hpp).
#include "cpsdrive/board/rv32_ecu.hpp"

#include "cpsdrive/board/elf_loader.hpp"

namespace cpsdrive::board {

rv32_ecu::rv32_ecu(ecu_board& board, const std::string& elf_path, rv32_timing timing)
    : board_(board), core_(board.bus(), timing) {
  entry_ = load_elf(board.bus(), elf_path);
  core_.connect_irq(&board.cpu_irq());
  core_.reset(entry_);
}

void rv32_ecu::run_until(cycles t) {
  while (board_.bus().now() < t && !core_.halted()) {
    if (board_.wdt().reset_requested()) {
      board_.wdt().clear_reset_request();
      board_.reset();
      core_.reset(entry_);
    }
    // In slices, so a watchdog reset is served within 10 us of board time.
    const cycles slice = board_.bus().now() + 1000;
    core_.run_until(slice < t ? slice : t);
  }
}

}  // namespace cpsdrive::board
