// cpsdrive::board the ECU firmware's rv32 image (firmware/rv32/ecu_main.cpp) running on the emulated
// board's instruction-set model: the image's segments loaded into the board's ROM and RAM, the core's
// external interrupt on the interrupt controller's output. A watchdog reset resets the board and the
// hart (from the image's entry point; RAM is not cleared: the startup code initialises it, as on the
// real part). Counts what the issue asks about: instructions retired, cycles asleep.
#pragma once

#include <cstdint>
#include <string>

#include "cpsdrive/board/ecu_board.hpp"
#include "cpsdrive/board/rv32_core.hpp"

namespace cpsdrive::board {

class rv32_ecu {
 public:
  // Loads the ELF (throws std::runtime_error naming the file and the problem).
  rv32_ecu(ecu_board& board, const std::string& elf_path, rv32_timing timing = {});
  void run_until(cycles t);
  void run_for(cycles c) { run_until(board_.bus().now() + c); }
  rv32_core& core() noexcept { return core_; }
  std::uint32_t entry() const noexcept { return entry_; }

 private:
  ecu_board& board_;
  rv32_core core_;
  std::uint32_t entry_ = 0;
};

}  // namespace cpsdrive::board
