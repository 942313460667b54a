// cpsdrive::fw the SJA1000 driver, interrupt side: drains the RX FIFO, chains the TX queue, handles
// data overrun, error state changes, bus errors and lost arbitration (cpsdrive/fw/drivers/sja1000.h).
#include "cpsdrive/fw/drivers/sja1000.h"
#include "sja1000_io.h"

namespace cpsdrive::fw {

namespace r = sja1000_reg;
using sja1000_io::rd;
using sja1000_io::wr;

namespace {

// IR is read-to-clear (except RI): a few rounds catch what arrives while one is handled, and bound
// the handler if the controller keeps raising something.
constexpr unsigned max_rounds = 4;
// More frames than the 64-byte FIFO can hold (21 frames of 3 bytes): a bound, never reached.
constexpr unsigned max_fifo_frames = 22;

void store_frame(sja1000* dev) {
  const uint8_t info = rd(dev, r::frame_info);
  if ((info & (r::fi_ff | r::fi_rtr)) != 0) {
    // fw::can_frame holds standard data frames only.
    ++dev->stats.rx_not_standard;
    return;
  }
  can_frame f{};
  const uint8_t id_hi = rd(dev, r::frame_info + 1);
  const uint8_t id_lo = rd(dev, r::frame_info + 2);
  f.id = (static_cast<uint32_t>(id_hi) << 3) | (static_cast<uint32_t>(id_lo) >> 5);
  const uint8_t dlc = static_cast<uint8_t>(info & r::fi_dlc);
  f.dlc = dlc > can_max_dlc ? can_max_dlc : dlc;  // a DLC above 8 still carries 8 bytes
  for (uint8_t i = 0; i < f.dlc; ++i) f.data[i] = rd(dev, r::frame_info + 3u + i);
  if (dev->rx_count == sja1000_rx_ring_len) {
    ++dev->stats.rx_ring_full;
    return;
  }
  const unsigned tail = (dev->rx_head + dev->rx_count) % sja1000_rx_ring_len;
  dev->rx_ring[tail] = f;
  ++dev->rx_count;
  ++dev->stats.rx_frames;
}

void drain_rx(sja1000* dev) {
  for (unsigned n = rd(dev, r::rmc); n > 0 && n <= max_fifo_frames; --n) {
    store_frame(dev);
    wr(dev, r::cmr, r::cmr_rrb);  // the next frame moves into the receive window
  }
}

void transmit_done(sja1000* dev) {
  if ((rd(dev, r::sr) & r::sr_tcs) != 0) {
    ++dev->stats.tx_sent;
  } else {
    ++dev->stats.tx_failed;
  }
  dev->tx_busy = false;
  sja1000_io::start_next(dev);
}

sja1000_bus_state classify(uint8_t sr, uint8_t txerr, uint8_t rxerr) {
  if ((sr & r::sr_bs) != 0) return sja1000_bus_off;
  if (txerr >= r::error_passive_limit || rxerr >= r::error_passive_limit) return sja1000_error_passive;
  if ((sr & r::sr_es) != 0) return sja1000_error_warning;
  return sja1000_error_active;
}

void error_state_changed(sja1000* dev) {
  const uint8_t sr = rd(dev, r::sr);
  dev->stats.tx_errors = rd(dev, r::txerr);
  dev->stats.rx_errors = rd(dev, r::rxerr);
  const sja1000_bus_state before = dev->state;
  const sja1000_bus_state now = classify(sr, dev->stats.tx_errors, dev->stats.rx_errors);
  if (now == before) return;
  dev->state = now;
  switch (now) {
    case sja1000_bus_off:
      ++dev->stats.bus_offs;
      // The controller dropped the frame it held (and entered reset mode); the queue waits.
      if (dev->tx_busy) ++dev->stats.tx_lost;
      dev->tx_busy = false;
      dev->recovering = false;
      return;
    case sja1000_error_passive:
      ++dev->stats.passives;
      break;
    case sja1000_error_warning:
      if (before == sja1000_error_active) ++dev->stats.warnings;
      break;
    case sja1000_error_active:
      break;
  }
  if (before == sja1000_bus_off) {
    ++dev->stats.recoveries;
    dev->recovering = false;
    sja1000_io::start_next(dev);  // frames queued during bus-off
  }
}

}  // namespace

void sja1000_isr(sja1000* dev) {
  ++dev->stats.interrupts;
  for (unsigned round = 0; round < max_rounds; ++round) {
    const uint8_t ir = rd(dev, r::ir);
    if (ir == 0) break;
    if ((ir & r::irq_ri) != 0) drain_rx(dev);
    if ((ir & r::irq_doi) != 0) {
      // After the drain, so the FIFO has room when the overrun condition is cleared.
      ++dev->stats.rx_overruns;
      wr(dev, r::cmr, r::cmr_cdo);
    }
    if ((ir & r::irq_bei) != 0) {
      ++dev->stats.bus_errors;
      dev->stats.last_ecc = rd(dev, r::ecc);  // reading re-arms the capture
    }
    if ((ir & r::irq_ali) != 0) {
      ++dev->stats.arbitration_lost;
      dev->stats.last_alc = rd(dev, r::alc);
    }
    if ((ir & (r::irq_ei | r::irq_epi)) != 0) error_state_changed(dev);
    if ((ir & r::irq_ti) != 0) transmit_done(dev);
  }
}

}  // namespace cpsdrive::fw
