// tests/firmware/rv32core: the ELF loader on the assembled test images and on hand-built ELF
// files with exactly one thing wrong each.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "rv32_test_board.hpp"

using namespace cpsdrive::board;
using Catch::Matchers::Contains;
using cpsdrive::board::testing::program_path;
using cpsdrive::board::testing::ram_base;
using cpsdrive::board::testing::rv32_test_board;

namespace {

struct segment {
  std::uint32_t paddr;
  std::vector<std::uint8_t> data;  // p_filesz bytes
  std::uint32_t memsz;
};

void put16(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  b[at] = static_cast<std::uint8_t>(v);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  put16(b, at, v & 0xFFFFu);
  put16(b, at + 2, v >> 16);
}

// An ELF32 little-endian RISC-V executable: header, program headers, then the segments' bytes.
std::vector<std::uint8_t> make_elf(const std::vector<segment>& segments, std::uint32_t entry) {
  const std::size_t phoff = 52;
  std::size_t data_at = phoff + 32 * segments.size();
  std::vector<std::uint8_t> b(data_at, 0);
  b[0] = 0x7F;
  b[1] = 'E';
  b[2] = 'L';
  b[3] = 'F';
  b[4] = 1;           // ELFCLASS32
  b[5] = 1;           // little-endian
  b[6] = 1;           // EV_CURRENT
  put16(b, 16, 2);    // ET_EXEC
  put16(b, 18, 243);  // EM_RISCV
  put32(b, 20, 1);
  put32(b, 24, entry);
  put32(b, 28, static_cast<std::uint32_t>(phoff));
  put16(b, 40, 52);
  put16(b, 42, 32);
  put16(b, 44, static_cast<std::uint32_t>(segments.size()));
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::size_t ph = phoff + 32 * i;
    put32(b, ph, 1);  // PT_LOAD
    put32(b, ph + 4, static_cast<std::uint32_t>(data_at));
    put32(b, ph + 8, segments[i].paddr);
    put32(b, ph + 12, segments[i].paddr);
    put32(b, ph + 16, static_cast<std::uint32_t>(segments[i].data.size()));
    put32(b, ph + 20, segments[i].memsz);
    b.insert(b.end(), segments[i].data.begin(), segments[i].data.end());
    data_at += segments[i].data.size();
  }
  return b;
}

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("elf loader loads the test images at their physical addresses", "[elf]") {
  rv32_test_board b;
  const auto bytes = read_file(program_path("count"));
  REQUIRE(bytes.size() > 52);
  const elf_image_info info = load_elf_bytes(b.bus, bytes, "count.elf");
  CHECK(info.entry == ram_base);
  CHECK(info.loaded_segments == 2);        // text and (empty) data: progs/link.ld's two PT_LOADs
  CHECK(b.word(ram_base) == 0x06400293u);  // addi t0, zero, 100: the first instruction of count.S
  CHECK(load_elf(b.bus, program_path("count")) == ram_base);
}

TEST_CASE("elf loader zero-fills memsz beyond filesz and loads read-only memory", "[elf]") {
  board_bus bus;
  memory_region rom("rom", 0x100, true);
  memory_region ram("ram", 0x100, false);
  bus.map(0x80000000u, 0x100, rom);
  bus.map(0x80100000u, 0x100, ram);
  const std::vector<std::uint8_t> junk(0x100, 0xAA);
  ram.load(0, junk);
  const auto elf = make_elf({{0x80000000u, {1, 2, 3, 4}, 4}, {0x80100010u, {5, 6}, 0x20}}, 0x80000000u);
  const elf_image_info info = load_elf_bytes(bus, elf, "two.elf");
  CHECK(info.loaded_segments == 2);
  CHECK(info.loaded_bytes == 0x24u);
  CHECK(rom.contents()[3] == 4);
  CHECK(ram.contents()[0x0F] == 0xAA);  // before the segment: untouched
  CHECK(ram.contents()[0x10] == 5);
  CHECK(ram.contents()[0x11] == 6);
  for (std::size_t i = 0x12; i < 0x30; ++i) {
    INFO("byte " << i);
    CHECK(ram.contents()[i] == 0);  // .bss
  }
  CHECK(ram.contents()[0x30] == 0xAA);  // after it: untouched
}

TEST_CASE("elf loader spreads a segment over adjacent memory regions", "[elf]") {
  board_bus bus;
  memory_region lo("lo", 0x10, false), hi("hi", 0x10, false);
  bus.map(0x1000u, 0x10, lo);
  bus.map(0x1010u, 0x10, hi);
  std::vector<std::uint8_t> data(0x18);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i + 1);
  load_elf_bytes(bus, make_elf({{0x1004u, data, 0x18}}, 0x1004u), "split.elf");
  CHECK(lo.contents()[4] == 1);
  CHECK(lo.contents()[15] == 12);
  CHECK(hi.contents()[0] == 13);
  CHECK(hi.contents()[11] == 24);
}

TEST_CASE("elf loader names the file and the problem for bad input", "[elf]") {
  rv32_test_board b;
  const auto good = make_elf({{0x80000000u, {0x13, 0, 0, 0}, 4}}, 0x80000000u);
  REQUIRE_NOTHROW(load_elf_bytes(b.bus, good, "good.elf"));

  const std::vector<std::uint8_t> text = {'h', 'e', 'l', 'l', 'o', '\n'};
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, text, "hello.txt"),
                    Contains("hello.txt") && Contains("not an ELF"));

  auto elf64 = good;
  elf64[4] = 2;
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, elf64, "x.elf"), Contains("x.elf") && Contains("not a 32-bit"));

  auto big_endian = good;
  big_endian[5] = 2;
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, big_endian, "x.elf"), Contains("little-endian"));

  auto x86 = good;
  put16(x86, 18, 3);  // EM_386
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, x86, "x86.elf"), Contains("x86.elf") && Contains("not a RISC-V"));

  auto relocatable = good;
  put16(relocatable, 16, 1);  // ET_REL: an object file, not linked
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, relocatable, "a.o"), Contains("not an executable"));

  const std::vector<std::uint8_t> header_cut(good.begin(), good.begin() + 40);
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, header_cut, "cut.elf"),
                    Contains("cut.elf") && Contains("truncated"));
  const std::vector<std::uint8_t> phdr_cut(good.begin(), good.begin() + 60);
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, phdr_cut, "cut.elf"), Contains("truncated"));
  const std::vector<std::uint8_t> data_cut(good.begin(), good.end() - 1);
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, data_cut, "cut.elf"),
                    Contains("truncated") && Contains("segment 0"));

  const auto unmapped = make_elf({{0x40000000u, {1, 2, 3, 4}, 4}}, 0x40000000u);
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, unmapped, "far.elf"),
                    Contains("far.elf") && Contains("outside the board's memory") && Contains("0x40000000"));
  // Running off the end of RAM: the first 0x10 bytes fit, the rest do not.
  const auto overrun = make_elf({{0x8000FFF0u, std::vector<std::uint8_t>(0x20, 1), 0x20}}, 0x8000FFF0u);
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, overrun, "long.elf"), Contains("0x80010000"));
  // A peripheral is not memory.
  const auto on_console = make_elf({{0x10000000u, {1}, 1}}, 0x10000000u);
  CHECK_THROWS_WITH(load_elf_bytes(b.bus, on_console, "mmio.elf"),
                    Contains("test_console") && Contains("not memory"));
  CHECK(b.ram.contents()[0xFFF0] == 0);  // a failed load writes nothing
}

TEST_CASE("elf loader reports a file it cannot open and a truncated file on disk", "[elf]") {
  rv32_test_board b;
  CHECK_THROWS_WITH(load_elf(b.bus, "/nonexistent/image.elf"),
                    Contains("/nonexistent/image.elf") && Contains("cannot open"));
  const auto bytes = read_file(program_path("alu"));
  REQUIRE(bytes.size() > 200);
  const std::string cut = program_path("alu") + ".truncated";
  {
    std::ofstream out(cut, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), 200);
  }
  CHECK_THROWS_WITH(load_elf(b.bus, cut), Contains(cut) && Contains("truncated"));
  std::remove(cut.c_str());
}
