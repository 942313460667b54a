// tests/firmware/rv32core: the smallest console the test images need, at QEMU virt's 16550
// address with its byte-wide register layout: THR at +0 collects the bytes written, LSR at +5
// always reads THRE | TEMT (0x60: a transmitter that is never busy). Not a UART model (that is
// firmware/board/uart16550); just enough for the differential check's output.
#pragma once

#include <cstdint>
#include <string>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board::testing {

class test_console final : public peripheral {
 public:
  static constexpr std::uint32_t qemu_virt_base = 0x10000000u;
  static constexpr std::uint32_t window = 0x100u;

  const char* name() const override { return "test_console"; }
  std::uint32_t read(std::uint32_t offset, unsigned) override { return offset == 5 ? 0x60u : 0u; }
  void write(std::uint32_t offset, std::uint32_t value, unsigned) override {
    if (offset == 0) output_.push_back(static_cast<char>(value & 0xFFu));
  }
  const std::string& output() const noexcept { return output_; }

 private:
  std::string output_;
};

}  // namespace cpsdrive::board::testing
