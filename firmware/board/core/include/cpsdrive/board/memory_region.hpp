// cpsdrive::board plain memory on the board's bus: block RAM for the rv32 image's code and data,
// and the memory-mapped flash that holds the accelerator's weight image. Little-endian, any
// alignment; a read-only region ignores writes and counts them.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board {

class memory_region final : public peripheral {
 public:
  memory_region(std::string name, std::uint32_t size, bool read_only);
  const char* name() const override { return name_.c_str(); }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;

  // Loads bytes at offset (the board's loader, not a bus access: works on read-only memory too).
  // Throws std::out_of_range when they do not fit.
  void load(std::uint32_t offset, std::span<const std::uint8_t> bytes);
  std::span<const std::uint8_t> contents() const noexcept { return data_; }
  std::uint32_t size() const noexcept { return static_cast<std::uint32_t>(data_.size()); }
  std::uint64_t refused_writes() const noexcept { return refused_writes_; }

 private:
  std::string name_;
  std::vector<std::uint8_t> data_;
  bool read_only_;
  std::uint64_t refused_writes_ = 0;
};

}  // namespace cpsdrive::board
