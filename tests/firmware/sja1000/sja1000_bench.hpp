// Test benches of the SJA1000 tests: the model mapped on a board bus at the board's address, register
// access by CAN address, a wire that records what the model transmits, and the datasheet's register
// numbers and bits spelled a third time (neither the model's nor the driver's constants), so a test
// checks the model against the datasheet rather than against itself.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/sja1000_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/can_bits.h"

namespace sja1000_test {

namespace board = cpsdrive::board;
namespace fw = cpsdrive::fw;

// PeliCAN CAN addresses (datasheet, "PeliCAN address allocation")
enum : unsigned {
  MOD = 0,
  CMR = 1,
  SR = 2,
  IR = 3,
  IER = 4,
  BTR0 = 6,
  BTR1 = 7,
  OCR = 8,
  ALC = 11,
  ECC = 12,
  EWLR = 13,
  RXERR = 14,
  TXERR = 15,
  BUF = 16,  // TX buffer / RX window (operating mode), ACR0..3 AMR0..3 (reset mode)
  ACR0 = 16,
  AMR0 = 20,
  RMC = 29,
  RBSA = 30,
  CDR = 31,
  RX_RAM = 32,
};

struct recording_wire final : board::can_wire {
  std::vector<std::pair<fw::can_frame, board::cycles>> frames;
  void transmit(const fw::can_frame& f, board::cycles when) override { frames.emplace_back(f, when); }
};

inline fw::can_frame make_frame(std::uint32_t id, std::vector<std::uint8_t> bytes) {
  fw::can_frame f{};
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}

inline bool same_frame(const fw::can_frame& a, const fw::can_frame& b) {
  if (a.id != b.id || a.dlc != b.dlc) return false;
  for (unsigned i = 0; i < a.dlc; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

// 500 kbit/s at 16 MHz and 100 MHz board time: 2 us = 200 cycles per bit.
inline constexpr board::cycles cycles_per_bit_500k = 200;

struct model_bench {
  board::board_bus bus;
  board::sja1000_model can;
  recording_wire wire;

  model_bench() {
    bus.map(fw::board::can_base, fw::board::can_window, can);
    can.attach_wire(&wire);
  }
  std::uint8_t rd(unsigned reg) {
    std::uint32_t v = 0;
    bus.read(fw::board::can_base + (reg << 2), 4, &v);
    return static_cast<std::uint8_t>(v);
  }
  void wr(unsigned reg, std::uint8_t v) { bus.write(fw::board::can_base + (reg << 2), v, 4); }
  void after(board::cycles n) { bus.advance_to(bus.now() + n); }
  board::cycles now() const { return bus.now(); }

  // Reset mode, PeliCAN, 500 kbit/s, open single filter, the given interrupt enables, then
  // operating mode and the 11 bus-free bits after it, so the controller is ready to receive.
  void start(std::uint8_t ier = 0xFF, std::uint8_t mod = 0x08) {
    wr(MOD, 0x01);
    wr(CDR, 0x80);
    wr(BTR0, 0x00);
    wr(BTR1, 0x1C);
    for (unsigned i = 0; i < 4; ++i) {
      wr(ACR0 + i, 0x00);
      wr(AMR0 + i, 0xFF);
    }
    wr(MOD, static_cast<std::uint8_t>(mod | 0x01));
    wr(IER, ier);
    wr(MOD, mod);
    after(11 * cycles_per_bit_500k);
  }
  // A standard frame into the TX buffer (operating mode).
  void load(const fw::can_frame& f) {
    wr(BUF + 0, static_cast<std::uint8_t>(f.dlc & 0x0F));
    wr(BUF + 1, static_cast<std::uint8_t>(f.id >> 3));
    wr(BUF + 2, static_cast<std::uint8_t>((f.id & 7) << 5));
    for (unsigned i = 0; i < f.dlc; ++i) wr(BUF + 3 + i, f.data[i]);
  }
  // The standard data frame in the RX window (operating mode).
  fw::can_frame window() {
    fw::can_frame f{};
    const std::uint8_t info = rd(BUF);
    f.dlc = static_cast<std::uint8_t>(info & 0x0F);
    f.id = (std::uint32_t{rd(BUF + 1)} << 3) | (std::uint32_t{rd(BUF + 2)} >> 5);
    for (unsigned i = 0; i < f.dlc && i < 8; ++i) f.data[i] = rd(BUF + 3 + i);
    return f;
  }
  board::cycles frame_cycles(const fw::can_frame& f) const {
    return fw::can_frame_bits_exact(f).total_bits * cycles_per_bit_500k;
  }
};

}  // namespace sja1000_test
