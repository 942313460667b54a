// cpsdrive::fw::hal memory-mapped register access: the only way the portable firmware touches
// hardware. On the soft MCU (rv32) an access is a volatile load or store. In the hosted build
// (CPSDRIVE_FW_HOSTED, native code running on the emulated board) it is a call into the board,
// which routes it to the peripheral model behind the address, so read side effects (a 16550's
// IIR, a CAN controller's interrupt register) happen exactly as often as the driver reads.
//
// Addresses are the board's 32-bit bus addresses (cpsdrive/fw/board_map.h); the hosted build
// never dereferences them. Freestanding: C headers only.
#pragma once

#include <stdint.h>

#if defined(CPSDRIVE_FW_HOSTED)
// Provided by the emulated board (firmware/board/core). `bytes` is 1, 2 or 4.
extern "C" uint32_t cpsdrive_fw_mmio_read(uint32_t addr, unsigned bytes);
extern "C" void cpsdrive_fw_mmio_write(uint32_t addr, uint32_t value, unsigned bytes);
#endif

namespace cpsdrive::fw::hal {

#if defined(CPSDRIVE_FW_HOSTED)
inline uint8_t read8(uint32_t addr) {
  return static_cast<uint8_t>(cpsdrive_fw_mmio_read(addr, 1));
}
inline uint16_t read16(uint32_t addr) {
  return static_cast<uint16_t>(cpsdrive_fw_mmio_read(addr, 2));
}
inline uint32_t read32(uint32_t addr) {
  return cpsdrive_fw_mmio_read(addr, 4);
}
inline void write8(uint32_t addr, uint8_t v) {
  cpsdrive_fw_mmio_write(addr, v, 1);
}
inline void write16(uint32_t addr, uint16_t v) {
  cpsdrive_fw_mmio_write(addr, v, 2);
}
inline void write32(uint32_t addr, uint32_t v) {
  cpsdrive_fw_mmio_write(addr, v, 4);
}
#else
inline uint8_t read8(uint32_t addr) {
  return *reinterpret_cast<volatile const uint8_t*>(static_cast<uintptr_t>(addr));
}
inline uint16_t read16(uint32_t addr) {
  return *reinterpret_cast<volatile const uint16_t*>(static_cast<uintptr_t>(addr));
}
inline uint32_t read32(uint32_t addr) {
  return *reinterpret_cast<volatile const uint32_t*>(static_cast<uintptr_t>(addr));
}
inline void write8(uint32_t addr, uint8_t v) {
  *reinterpret_cast<volatile uint8_t*>(static_cast<uintptr_t>(addr)) = v;
}
inline void write16(uint32_t addr, uint16_t v) {
  *reinterpret_cast<volatile uint16_t*>(static_cast<uintptr_t>(addr)) = v;
}
inline void write32(uint32_t addr, uint32_t v) {
  *reinterpret_cast<volatile uint32_t*>(static_cast<uintptr_t>(addr)) = v;
}
#endif

// A register of a byte-wide peripheral (16550, SJA1000) that sits on a bus with a register
// stride of 1 << shift bytes and is accessed `io_bytes` wide (Xilinx's AXI IP: shift 2, 4-byte
// accesses; QEMU's virt 16550: shift 0, byte accesses). Only the low 8 bits carry data.
struct reg8_window {
  uint32_t base;
  uint8_t shift;
  uint8_t io_bytes;  // 1 or 4
};
inline uint8_t read_reg8(const reg8_window& w, unsigned reg) {
  const uint32_t a = w.base + (static_cast<uint32_t>(reg) << w.shift);
  return w.io_bytes == 1 ? read8(a) : static_cast<uint8_t>(read32(a));
}
inline void write_reg8(const reg8_window& w, unsigned reg, uint8_t v) {
  const uint32_t a = w.base + (static_cast<uint32_t>(reg) << w.shift);
  if (w.io_bytes == 1) {
    write8(a, v);
  } else {
    write32(a, v);
  }
}

}  // namespace cpsdrive::fw::hal
