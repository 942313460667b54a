// cpsdrive::board loads an rv32 executable onto the board: the PT_LOAD segments of an ELF32
// little-endian RISC-V executable are copied into the memory_region models mapped at their
// physical addresses (p_paddr), the bytes between p_filesz and p_memsz zero-filled, as a boot
// loader or QEMU's -kernel does. Not a bus access: read-only memory (the ROM) is loaded too.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "cpsdrive/board/board_bus.hpp"

namespace cpsdrive::board {

struct elf_image_info {
  std::uint32_t entry = 0;
  unsigned loaded_segments = 0;
  std::uint64_t loaded_bytes = 0;  // memsz summed over the loaded segments
};

// Throws std::runtime_error "<name>: <problem>" when the bytes are not an ELF file, not 32-bit, not
// little-endian, not RISC-V, not an executable, truncated (a header or segment beyond the end), or
// a segment lies (partly) outside every mapped memory_region.
elf_image_info load_elf_bytes(board_bus& bus, std::span<const std::uint8_t> bytes, const std::string& name);
// Reads the file (std::runtime_error naming it if it cannot) and loads it; returns the entry point.
std::uint32_t load_elf(board_bus& bus, const std::string& path);

}  // namespace cpsdrive::board
