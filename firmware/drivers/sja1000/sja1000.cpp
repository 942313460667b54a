// cpsdrive::fw the SJA1000 driver, application side: initialisation, send, receive, state, bus-off
// recovery, statistics (cpsdrive/fw/drivers/sja1000.h).
#include "cpsdrive/fw/drivers/sja1000.h"

#include <string.h>

#include "cpsdrive/fw/hal/cpu.h"
#include "sja1000_io.h"

namespace cpsdrive::fw {

namespace r = sja1000_reg;
using sja1000_io::rd;
using sja1000_io::wr;

namespace {

// A real SJA1000 takes a few internal clock cycles to change mode; the model answers at once.
constexpr unsigned mode_change_polls = 100;

bool set_mode(sja1000* dev, uint8_t mod, bool want_reset) {
  for (unsigned i = 0; i < mode_change_polls; ++i) {
    wr(dev, r::mod, mod);
    if (((rd(dev, r::mod) & r::mod_rm) != 0) == want_reset) return true;
  }
  return false;
}

}  // namespace

sja1000_filter sja1000_filter_standard(uint32_t id, uint32_t must_match) {
  sja1000_filter f{};
  const uint32_t dont_care = ~must_match & can_max_std_id;
  f.code[0] = static_cast<uint8_t>(id >> 3);
  f.code[1] = static_cast<uint8_t>((id & 0x7u) << 5);
  f.mask[0] = static_cast<uint8_t>(dont_care >> 3);
  f.mask[1] = static_cast<uint8_t>(((dont_care & 0x7u) << 5) | 0x1Fu);  // RTR and the unused bits
  f.mask[2] = 0xFF;                                                     // data bytes 1 and 2
  f.mask[3] = 0xFF;
  f.single = true;
  return f;
}

sja1000_config sja1000_board_config() {
  sja1000_config c{};
  c.base = board::can_base;
  c.reg_shift = board::can_reg_shift;
  c.io_bytes = 4;
  c.btr0 = sja1000_btr0_500k;
  c.btr1 = sja1000_btr1_500k;
  c.filter = nullptr;
  c.listen_only = false;
  return c;
}

bool sja1000_init(sja1000* dev, const sja1000_config* config) {
  memset(dev, 0, sizeof(*dev));
  dev->regs.base = config->base;
  dev->regs.shift = config->reg_shift;
  dev->regs.io_bytes = config->io_bytes;
  // Configuration registers can only be written in reset mode.
  if (!set_mode(dev, r::mod_rm, true)) return false;
  wr(dev, r::cdr, static_cast<uint8_t>(r::cdr_pelican | r::cdr_cbp | r::cdr_clock_off));
  if ((rd(dev, r::cdr) & r::cdr_pelican) == 0) return false;
  wr(dev, r::ier, 0);

  sja1000_filter open{};
  for (unsigned i = 0; i < 4; ++i) open.mask[i] = 0xFF;
  open.single = true;
  const sja1000_filter* f = config->filter != nullptr ? config->filter : &open;
  for (unsigned i = 0; i < 4; ++i) {
    wr(dev, r::acr0 + i, f->code[i]);
    wr(dev, r::amr0 + i, f->mask[i]);
  }
  wr(dev, r::btr0, config->btr0);
  wr(dev, r::btr1, config->btr1);
  wr(dev, r::ocr, r::ocr_normal_tx0_push_pull);
  wr(dev, r::ewlr, r::ewlr_default);
  wr(dev, r::rxerr, 0);
  wr(dev, r::txerr, 0);
  // Stale captures and interrupt flags from before: reading releases / clears them.
  (void)rd(dev, r::ecc);
  (void)rd(dev, r::alc);
  (void)rd(dev, r::ir);

  dev->mode = static_cast<uint8_t>((f->single ? r::mod_afm : 0u) | (config->listen_only ? r::mod_lom : 0u));
  wr(dev, r::mod, static_cast<uint8_t>(dev->mode | r::mod_rm));  // mode bits are reset-mode-only too
  wr(dev, r::ier,
     static_cast<uint8_t>(r::irq_ri | r::irq_ti | r::irq_ei | r::irq_doi | r::irq_epi | r::irq_bei));
  if (!set_mode(dev, dev->mode, false)) return false;
  dev->state = sja1000_error_active;
  return true;
}

bool sja1000_send(sja1000* dev, const can_frame* frame) {
  if (frame->id > can_max_std_id || frame->dlc > can_max_dlc) {
    ++dev->stats.tx_invalid;  // only the application side writes this counter
    return false;
  }
  const uint32_t s = hal::irq_save_disable();
  bool accepted = true;
  if (dev->tx_count < sja1000_tx_queue_len) {
    // Through the queue even when the controller is free, so frames keep their order.
    const unsigned tail = (dev->tx_head + dev->tx_count) % sja1000_tx_queue_len;
    dev->tx_queue[tail] = *frame;
    ++dev->tx_count;
    ++dev->stats.tx_queued;
    sja1000_io::start_next(dev);
  } else {
    ++dev->stats.tx_queue_full;
    accepted = false;
  }
  hal::irq_restore(s);
  return accepted;
}

bool sja1000_receive(sja1000* dev, can_frame* out) {
  const uint32_t s = hal::irq_save_disable();
  const bool have = dev->rx_count > 0;
  if (have) {
    *out = dev->rx_ring[dev->rx_head];
    dev->rx_head = static_cast<uint8_t>((dev->rx_head + 1u) % sja1000_rx_ring_len);
    --dev->rx_count;
  }
  hal::irq_restore(s);
  return have;
}

sja1000_bus_state sja1000_state(const sja1000* dev) {
  return dev->state;
}

bool sja1000_recover(sja1000* dev) {
  const uint32_t s = hal::irq_save_disable();
  bool started = false;
  if (dev->state == sja1000_bus_off && !dev->recovering) {
    // Bus-off set RM; clearing it starts the controller's 128 x 11 bit wait.
    wr(dev, r::mod, dev->mode);
    started = (rd(dev, r::mod) & r::mod_rm) == 0;
    dev->recovering = started;
  }
  hal::irq_restore(s);
  return started;
}

void sja1000_get_stats(const sja1000* dev, sja1000_stats* out) {
  const uint32_t s = hal::irq_save_disable();
  *out = dev->stats;
  hal::irq_restore(s);
}

}  // namespace cpsdrive::fw
