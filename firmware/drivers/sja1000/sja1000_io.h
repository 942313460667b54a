// cpsdrive::fw the SJA1000 driver's internals shared by its two sources (sja1000.cpp, the application
// side; sja1000_isr.cpp, the interrupt side): register access and loading the TX buffer. Private to
// the driver. Freestanding.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/drivers/sja1000.h"
#include "cpsdrive/fw/drivers/sja1000_regs.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw::sja1000_io {

inline uint8_t rd(const sja1000* dev, unsigned reg) {
  return hal::read_reg8(dev->regs, reg);
}
inline void wr(const sja1000* dev, unsigned reg, uint8_t v) {
  hal::write_reg8(dev->regs, reg, v);
}

// Writes a standard data frame into the TX buffer and requests its transmission. The caller has
// made sure the buffer is free (TBS) and runs with interrupts disabled or inside the handler.
inline void load_and_send(sja1000* dev, const can_frame* f) {
  namespace r = sja1000_reg;
  const uint8_t dlc = f->dlc;
  wr(dev, r::frame_info, static_cast<uint8_t>(dlc & r::fi_dlc));  // FF = 0, RTR = 0
  wr(dev, r::frame_info + 1, static_cast<uint8_t>(f->id >> 3));   // ID.28..21
  wr(dev, r::frame_info + 2, static_cast<uint8_t>((f->id & 0x7u) << 5));
  for (uint8_t i = 0; i < dlc; ++i) wr(dev, r::frame_info + 3u + i, f->data[i]);
  wr(dev, r::cmr, r::cmr_tr);
  dev->tx_busy = true;
}

// Hands the oldest queued frame to the controller if it is free and on the bus.
inline void start_next(sja1000* dev) {
  if (dev->tx_busy || dev->tx_count == 0 || dev->state == sja1000_bus_off) return;
  load_and_send(dev, &dev->tx_queue[dev->tx_head]);
  dev->tx_head = static_cast<uint8_t>((dev->tx_head + 1u) % sja1000_tx_queue_len);
  --dev->tx_count;
}

}  // namespace cpsdrive::fw::sja1000_io
