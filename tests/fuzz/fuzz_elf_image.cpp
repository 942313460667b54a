// Fuzz target: a file as an rv32 firmware image into the board's ELF loader (board::load_elf_bytes:
// headers, program headers, segments placed into the board's ROM and RAM). Properties: no crash or UB;
// a refused file is a std::runtime_error (never another exception) and leaves the memories as they
// were; a loaded one wrote only inside them.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/elf_loader.hpp"
#include "cpsdrive/board/memory_region.hpp"
#include "cpsdrive/fw/board_map.h"
#include "fuzz_check.hpp"

namespace fb = cpsdrive::fw::board;
using namespace cpsdrive::board;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  board_bus bus;
  memory_region rom("rom", fb::rom_size, true), ram("ram", fb::ram_size, false);
  bus.map(fb::rom_base, fb::rom_size, rom);
  bus.map(fb::ram_base, fb::ram_size, ram);
  try {
    const elf_image_info info = load_elf_bytes(bus, std::span<const std::uint8_t>(data, size), "fuzz.elf");
    FUZZ_CHECK(info.loaded_bytes <= std::uint64_t{fb::rom_size} + fb::ram_size);
  } catch (const std::runtime_error&) {
    for (std::uint8_t b : rom.contents()) FUZZ_CHECK(b == 0);
    for (std::uint8_t b : ram.contents()) FUZZ_CHECK(b == 0);
  }
  return 0;
}
