// cpsdrive::fw the interrupt-driven SJA1000 (PeliCAN) CAN driver: initialisation with the bit timing
// and acceptance filter, a non-blocking send through a small software TX queue (each transmit
// interrupt loads the next frame), an interrupt handler that drains the controller's RX FIFO into a
// software ring, tracks data overruns and the error state (error active / warning / passive /
// bus-off) and counts every event, and the bus-off recovery the application starts. Frames are
// fw::can_frame (classic, 11-bit ids); extended and remote frames that pass the acceptance filter
// are counted and dropped. docs/firmware-sja1000.md describes the design.
//
// C style: the application owns a `sja1000` (static storage), calls the functions with a pointer to
// it and calls sja1000_isr from its interrupt dispatch for the CAN line. Freestanding: C headers only.
#pragma once

#include <stdbool.h>
#include <stdint.h>

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {

// ---------------------------------------------------------------- bit timing
// BTR0 = SJW (bits 7..6) | BRP (5..0): tq = 2 * (BRP + 1) / f_osc.
// BTR1 = SAM (bit 7) | TSEG2 (6..4) | TSEG1 (3..0): a bit is 1 + (TSEG1 + 1) + (TSEG2 + 1) tq, the
// sample point after 1 + (TSEG1 + 1) tq.
inline constexpr uint32_t sja1000_bitrate(uint32_t osc_hz, uint8_t btr0, uint8_t btr1) {
  return osc_hz / (2u * ((btr0 & 0x3Fu) + 1u) * (3u + (btr1 & 0x0Fu) + ((btr1 >> 4) & 0x07u)));
}
inline constexpr uint32_t sja1000_sample_point_permille(uint8_t btr1) {
  return 1000u * (2u + (btr1 & 0x0Fu)) / (3u + (btr1 & 0x0Fu) + ((btr1 >> 4) & 0x07u));
}
// 500 kbit/s at 16 MHz: BRP 0 (tq = 125 ns), TSEG1 13 tq, TSEG2 2 tq, SJW 1 tq, one sample: 16 tq per
// bit with the sample point at 87.5 % (14 of 16 tq; CiA's recommendation for this rate).
inline constexpr uint8_t sja1000_btr0_500k = 0x00;
inline constexpr uint8_t sja1000_btr1_500k = 0x1C;
static_assert(sja1000_bitrate(board::can_hz, sja1000_btr0_500k, sja1000_btr1_500k) == 500000u,
              "500 kbit/s bit timing");
static_assert(sja1000_sample_point_permille(sja1000_btr1_500k) == 875u, "sample point 87.5 %");

// ---------------------------------------------------------------- configuration
// Acceptance code and mask bytes as the controller takes them (ACR0..3, AMR0..3; a mask bit of 1 is
// "don't care") and the filter mode (single: one 32-bit filter; dual: two short ones).
struct sja1000_filter {
  uint8_t code[4];
  uint8_t mask[4];
  bool single;
};
// A single filter for standard data and remote frames whose identifier matches `id` in the bits set
// in `must_match` (SocketCAN's mask convention); the data bytes are not compared.
sja1000_filter sja1000_filter_standard(uint32_t id, uint32_t must_match);

struct sja1000_config {
  uint32_t base;  // the controller's bus address
  uint8_t reg_shift;
  uint8_t io_bytes;  // 1 or 4
  uint8_t btr0;
  uint8_t btr1;
  const sja1000_filter* filter;  // nullptr: accept every frame
  bool listen_only;
};
// The board's controller (fw::board::can_base, stride 4, 32-bit accesses) at 500 kbit/s, filter open.
sja1000_config sja1000_board_config();

// ---------------------------------------------------------------- state and statistics
enum sja1000_bus_state : uint8_t {
  sja1000_error_active = 0,   // both counters below EWLR
  sja1000_error_warning = 1,  // a counter at or above EWLR (96)
  sja1000_error_passive = 2,  // a counter at or above 128
  sja1000_bus_off = 3,        // TXERR went above 255: off the bus until sja1000_recover
};

struct sja1000_stats {
  uint32_t interrupts;        // sja1000_isr calls
  uint32_t tx_queued;         // frames sja1000_send accepted
  uint32_t tx_sent;           // transmissions the controller completed (TI with TCS)
  uint32_t tx_failed;         // transmit interrupts without TCS (the request ended unsent)
  uint32_t tx_lost;           // frames inside the controller when it went bus-off
  uint32_t tx_queue_full;     // sja1000_send refused: the software queue was full
  uint32_t tx_invalid;        // sja1000_send refused: id above 0x7FF or DLC above 8
  uint32_t rx_frames;         // frames moved into the software ring
  uint32_t rx_ring_full;      // frames dropped: the software ring was full
  uint32_t rx_not_standard;   // extended or remote frames dropped
  uint32_t rx_overruns;       // data overrun interrupts: frames the controller's FIFO lost (it does
                              // not say how many)
  uint32_t bus_errors;        // bus error interrupts
  uint32_t arbitration_lost;  // arbitration lost interrupts (only when enabled by the application)
  uint32_t warnings;          // entries into error warning
  uint32_t passives;          // entries into error passive
  uint32_t bus_offs;          // entries into bus-off
  uint32_t recoveries;        // returns from bus-off
  uint8_t last_ecc;           // the error code capture of the last bus error
  uint8_t last_alc;           // the arbitration lost capture of the last loss
  uint8_t tx_errors;          // TXERR and RXERR as last read (at every error interrupt)
  uint8_t rx_errors;
};

// ---------------------------------------------------------------- the driver
inline constexpr unsigned sja1000_tx_queue_len = 8;  // frames waiting for the controller
inline constexpr unsigned sja1000_rx_ring_len = 32;  // frames waiting for the application

struct sja1000 {
  hal::reg8_window regs;
  uint8_t mode;  // MOD's configuration bits (AFM, LOM), kept when RM is cleared
  // Software TX queue (the frame in the controller is not in it) and RX ring, shared with the
  // interrupt handler: the application side touches them with interrupts disabled.
  can_frame tx_queue[sja1000_tx_queue_len];
  uint8_t tx_head;
  uint8_t tx_count;
  bool tx_busy;  // a frame is in the controller's TX buffer
  can_frame rx_ring[sja1000_rx_ring_len];
  uint8_t rx_head;
  uint8_t rx_count;
  sja1000_bus_state state;
  bool recovering;  // sja1000_recover was called; the controller counts its 128 bus-free times
  sja1000_stats stats;
};

// Resets the controller, selects PeliCAN, programs bit timing, output control, acceptance filter and
// error warning limit, clears counters and pending interrupts, enables RI, TI, EI, DOI, EPI and BEI
// and enters operating mode. false when the controller does not answer (reset mode not entered or
// left, PeliCAN not selected). Interrupts of the processor are the application's to enable.
bool sja1000_init(sja1000* dev, const sja1000_config* config);
// Queues a frame; it goes to the controller at once when its TX buffer is free, else when the
// transmit interrupt of the frame before it arrives. false (counted) when the queue is full or the
// frame is invalid. Frames queued during bus-off wait for the recovery.
bool sja1000_send(sja1000* dev, const can_frame* frame);
// The oldest received frame; false when none is waiting.
bool sja1000_receive(sja1000* dev, can_frame* out);
// The CAN interrupt's handler: call it from the interrupt dispatch.
void sja1000_isr(sja1000* dev);
sja1000_bus_state sja1000_state(const sja1000* dev);
// Starts the bus-off recovery: clears RM; the controller returns to error active after 128
// occurrences of 11 recessive bits (the error interrupt then reports it). false when not bus-off.
bool sja1000_recover(sja1000* dev);
void sja1000_get_stats(const sja1000* dev, sja1000_stats* out);

}  // namespace cpsdrive::fw
