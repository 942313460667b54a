// tests/firmware/rv32core: the board the assembly test images run on: 64 KiB of RAM at
// 0x80000000 (progs/link.ld), the finisher at 0x100000, the test console at 0x10000000, the test
// interrupt source at 0x10001000 wired to the core's external interrupt input. Nothing else is
// mapped: any other address is an access fault.
#pragma once

#include <cstdint>
#include <string>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/elf_loader.hpp"
#include "cpsdrive/board/memory_region.hpp"
#include "cpsdrive/board/rv32_core.hpp"
#include "cpsdrive/board/test_finisher.hpp"
#include "irq_trigger.hpp"
#include "test_console.hpp"

namespace cpsdrive::board::testing {

inline constexpr std::uint32_t ram_base = 0x80000000u;
inline constexpr std::uint32_t ram_size = 0x10000u;
inline constexpr std::uint32_t results_base = 0x80008000u;  // progs/rv32test.h RESULTS

// The folder with the assembled test images (set by CMakeLists.txt).
inline std::string program_path(const std::string& name) {
  return std::string(RV32CORE_PROGS_DIR) + "/" + name + ".elf";
}

struct rv32_test_board {
  board_bus bus;
  memory_region ram{"ram", ram_size, false};
  test_finisher finisher;
  test_console console;
  irq_trigger trigger;
  rv32_core core;

  explicit rv32_test_board(rv32_timing timing = {}) : core(bus, timing) {
    bus.map(ram_base, ram_size, ram);
    bus.map(test_finisher::qemu_virt_base, test_finisher::window, finisher);
    bus.map(test_console::qemu_virt_base, test_console::window, console);
    bus.map(irq_trigger::base, irq_trigger::window, trigger);
    core.connect_irq(&trigger.line());
    core.stop_on_finish(finisher);
  }

  // Loads progs/<name>.elf and resets the core to its entry point.
  void load(const std::string& name) { core.reset(load_elf(bus, program_path(name))); }

  // Runs until the core halts (or the bound); true if it halted because the finisher passed.
  bool run(std::uint64_t max_instructions = 1000000) {
    core.run(max_instructions);
    return core.why_halted() == halt_reason::finisher && finisher.passed();
  }

  std::uint32_t word(std::uint32_t addr) const {
    const auto bytes = ram.contents();
    const std::uint32_t off = addr - ram_base;
    return std::uint32_t{bytes[off]} | (std::uint32_t{bytes[off + 1]} << 8) |
           (std::uint32_t{bytes[off + 2]} << 16) | (std::uint32_t{bytes[off + 3]} << 24);
  }
  std::uint32_t result(unsigned i) const { return word(results_base + 4 * i); }
};

}  // namespace cpsdrive::board::testing
