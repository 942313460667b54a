// cpsdrive::board the ELF32 loader of rv32 images (elf_loader.hpp). Reads the few header fields
// the System V ABI and the RISC-V ELF psABI define for an executable; everything is checked
// against the file's size before it is read, and every segment is placed before any is loaded,
// so a bad file leaves the board's memories untouched.
#include "cpsdrive/board/elf_loader.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "cpsdrive/board/memory_region.hpp"

namespace cpsdrive::board {
namespace {

constexpr std::size_t ehdr_size = 52;
constexpr std::size_t phdr_size = 32;
constexpr std::uint16_t et_exec = 2;
constexpr std::uint16_t em_riscv = 243;
constexpr std::uint32_t pt_load = 1;

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

struct reader {
  std::span<const std::uint8_t> bytes;
  std::uint32_t u16(std::size_t at) const { return bytes[at] | (std::uint32_t{bytes[at + 1]} << 8); }
  std::uint32_t u32(std::size_t at) const { return u16(at) | (u16(at + 2) << 16); }
};

// One piece of a segment that lands in one memory region.
struct piece {
  memory_region* region;
  std::uint32_t offset;  // in the region
  std::uint64_t length;
  std::uint64_t file_from;   // where its bytes start in the file
  std::uint64_t file_bytes;  // how many come from the file (the rest is zero fill)
};

[[noreturn]] void fail(const std::string& name, const std::string& problem) {
  throw std::runtime_error(name + ": " + problem);
}

}  // namespace

elf_image_info load_elf_bytes(board_bus& bus, std::span<const std::uint8_t> bytes, const std::string& name) {
  const reader r{bytes};
  if (bytes.size() < 4 || bytes[0] != 0x7F || bytes[1] != 'E' || bytes[2] != 'L' || bytes[3] != 'F') {
    fail(name, "not an ELF file (no \\x7fELF magic)");
  }
  if (bytes.size() < ehdr_size)
    fail(name, "truncated: " + std::to_string(bytes.size()) + " bytes, shorter than an ELF header");
  if (bytes[4] != 1)
    fail(name, "not a 32-bit ELF file (EI_CLASS " + std::to_string(bytes[4]) + ", want 1 = ELFCLASS32)");
  if (bytes[5] != 1) fail(name, "not a little-endian ELF file (EI_DATA " + std::to_string(bytes[5]) + ")");
  if (r.u16(18) != em_riscv)
    fail(name, "not a RISC-V ELF file (e_machine " + std::to_string(r.u16(18)) + ", want 243)");
  if (r.u16(16) != et_exec)
    fail(name, "not an executable (e_type " + std::to_string(r.u16(16)) + ", want 2 = ET_EXEC)");

  const std::uint64_t phoff = r.u32(28);
  const std::uint32_t phentsize = r.u16(42);
  const std::uint32_t phnum = r.u16(44);
  if (phnum != 0 && phentsize < phdr_size)
    fail(name, "program header entries of " + std::to_string(phentsize) + " bytes");
  if (phoff + std::uint64_t{phnum} * phentsize > bytes.size()) {
    fail(name,
         "truncated: the program headers end beyond the file's " + std::to_string(bytes.size()) + " bytes");
  }

  elf_image_info info;
  info.entry = r.u32(24);
  std::vector<piece> pieces;
  for (std::uint32_t i = 0; i < phnum; ++i) {
    const std::size_t ph = static_cast<std::size_t>(phoff + std::uint64_t{i} * phentsize);
    if (r.u32(ph) != pt_load) continue;
    const std::uint64_t offset = r.u32(ph + 4), paddr = r.u32(ph + 12);
    const std::uint64_t filesz = r.u32(ph + 16), memsz = r.u32(ph + 20);
    const std::string seg =
        "segment " + std::to_string(i) + " [" + hex(paddr) + ", " + hex(paddr + memsz) + ")";
    if (filesz > memsz) fail(name, seg + " has p_filesz > p_memsz");
    if (offset + filesz > bytes.size()) {
      fail(name, "truncated: " + seg + " needs file bytes up to " + hex(offset + filesz) + ", the file has " +
                     hex(bytes.size()));
    }
    if (paddr + memsz > (std::uint64_t{1} << 32)) fail(name, seg + " ends beyond the 32-bit address space");
    // Place it: region by region, each piece as far as the bus decodes the same memory_region.
    std::uint64_t done = 0;
    while (done < memsz) {
      const auto addr = static_cast<std::uint32_t>(paddr + done);
      std::uint32_t region_off = 0;
      peripheral* p = bus.find(addr, &region_off);
      auto* region = dynamic_cast<memory_region*>(p);
      if (!region) {
        fail(name,
             seg + " is outside the board's memory: at " + hex(addr) + " " +
                 (p ? std::string("is ") + p->name() + ", not memory" : std::string("nothing is mapped")));
      }
      std::uint64_t length = std::min<std::uint64_t>(memsz - done, region->size() - region_off);
      // The bus window may be smaller than the region: shrink to what still decodes to it.
      while (length > 0) {
        std::uint32_t last_off = 0;
        if (bus.find(static_cast<std::uint32_t>(addr + length - 1), &last_off) == region &&
            last_off == region_off + length - 1) {
          break;
        }
        length /= 2;
      }
      if (length == 0) fail(name, seg + " cannot be placed at " + hex(addr));
      const std::uint64_t from_file = done < filesz ? std::min(length, filesz - done) : 0;
      pieces.push_back({region, region_off, length, offset + done, from_file});
      done += length;
    }
    ++info.loaded_segments;
    info.loaded_bytes += memsz;
  }

  for (const piece& pc : pieces) {
    pc.region->load(pc.offset, bytes.subspan(static_cast<std::size_t>(pc.file_from),
                                             static_cast<std::size_t>(pc.file_bytes)));
    if (pc.length > pc.file_bytes) {
      const std::vector<std::uint8_t> zeros(static_cast<std::size_t>(pc.length - pc.file_bytes), 0);
      pc.region->load(static_cast<std::uint32_t>(pc.offset + pc.file_bytes), zeros);
    }
  }
  return info;
}

std::uint32_t load_elf(board_bus& bus, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path + ": cannot read the file");
  return load_elf_bytes(bus, bytes, path).entry;
}

}  // namespace cpsdrive::board
