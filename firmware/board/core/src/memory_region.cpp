// cpsdrive::board block RAM and memory-mapped flash (memory_region.hpp).
#include "cpsdrive/board/memory_region.hpp"

#include <stdexcept>

namespace cpsdrive::board {

memory_region::memory_region(std::string name, std::uint32_t size, bool read_only)
    : name_(std::move(name)), data_(size, 0), read_only_(read_only) {}

std::uint32_t memory_region::read(std::uint32_t offset, unsigned bytes) {
  std::uint32_t v = 0;
  for (unsigned i = 0; i < bytes; ++i) v |= std::uint32_t{data_[offset + i]} << (8 * i);
  return v;
}

void memory_region::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  if (read_only_) {
    ++refused_writes_;
    return;
  }
  for (unsigned i = 0; i < bytes; ++i) data_[offset + i] = static_cast<std::uint8_t>(value >> (8 * i));
}

void memory_region::load(std::uint32_t offset, std::span<const std::uint8_t> bytes) {
  if (std::uint64_t{offset} + bytes.size() > data_.size()) {
    throw std::out_of_range(name_ + ": " + std::to_string(bytes.size()) + " bytes at offset " +
                            std::to_string(offset) + " do not fit its " + std::to_string(data_.size()));
  }
  std::copy(bytes.begin(), bytes.end(), data_.begin() + offset);
}

}  // namespace cpsdrive::board
