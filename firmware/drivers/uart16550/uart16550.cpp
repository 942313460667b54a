// cpsdrive::fw the interrupt-driven 16550 driver (uart16550.h). Register names: uart16550_regs.h.
#include "cpsdrive/fw/drivers/uart16550.h"

#include "cpsdrive/fw/hal/cpu.h"

namespace cpsdrive::fw {
namespace {

constexpr uint32_t tx_mask = uart16550_tx_ring_size - 1;
constexpr uint32_t rx_mask = uart16550_rx_ring_size - 1;
static_assert((uart16550_tx_ring_size & tx_mask) == 0, "the TX ring wraps by masking");
static_assert((uart16550_rx_ring_size & rx_mask) == 0, "the RX ring wraps by masking");

constexpr uint8_t line_8n1 = uart16550_lcr_wls_8;  // 8 data bits, no parity, 1 stop bit
// The bytes whose error bits say the data itself is bad (dropped); OE is about a character lost
// before this one, not about this one.
constexpr uint8_t lsr_bad_char = uart16550_lsr_pe | uart16550_lsr_fe | uart16550_lsr_bi;
// Bounds on the ISR's loops, so a device that never reports "done" (a wrong base address reads
// IIR = 0x00, "modem status", forever) cannot hang the processor: the ISR returns and the
// level-triggered line brings it back, where the application's watchdog can see the storm.
constexpr unsigned isr_max_rounds = 16;
constexpr unsigned rx_max_per_round = 2 * uart16550_fifo_depth;

uint8_t rd(const uart16550* u, unsigned reg) {
  return hal::read_reg8(u->cfg.regs, reg);
}
void wr(const uart16550* u, unsigned reg, uint8_t v) {
  hal::write_reg8(u->cfg.regs, reg, v);
}

void set_ier(uart16550* u, uint8_t ier) {
  u->ier = ier;
  wr(u, uart16550_reg_ier, ier);
}

// Each LSR read clears OE/PE/FE/BI, so every read's errors are counted exactly once here. A break
// usually shows a framing error too (the stop bit is a 0): it counts as a break only.
void count_line_errors(uart16550* u, uint8_t lsr) {
  if (lsr & uart16550_lsr_oe) ++u->stats.overrun;
  if (lsr & uart16550_lsr_bi) {
    ++u->stats.breaks;
    return;
  }
  if (lsr & uart16550_lsr_pe) ++u->stats.parity;
  if (lsr & uart16550_lsr_fe) ++u->stats.framing;
}

// Reads LSR before every RBR read: the 16550 shows the error bits of the character at the top of
// the RX FIFO, i.e. of the byte the next RBR read returns.
void drain_rx(uart16550* u) {
  for (unsigned i = 0; i < rx_max_per_round; ++i) {
    const uint8_t lsr = rd(u, uart16550_reg_lsr);
    count_line_errors(u, lsr);
    if (!(lsr & uart16550_lsr_dr)) return;
    const uint8_t byte = rd(u, uart16550_reg_rbr);
    if (lsr & lsr_bad_char) continue;
    if (u->rx_head - u->rx_tail == uart16550_rx_ring_size) {
      ++u->stats.rx_dropped;
      continue;
    }
    u->rx_ring[u->rx_head & rx_mask] = byte;
    ++u->rx_head;
  }
}

// On "THR empty" the TX FIFO is empty: up to 16 bytes go in at once. ETBEI goes off as soon as the
// ring is empty, so the FIFO's last bytes drain without one more interrupt; write() turns it on again.
void fill_tx(uart16550* u) {
  uint32_t n = u->tx_head - u->tx_tail;
  if (n > uart16550_fifo_depth) n = uart16550_fifo_depth;
  for (uint32_t i = 0; i < n; ++i) {
    wr(u, uart16550_reg_thr, u->tx_ring[u->tx_tail & tx_mask]);
    ++u->tx_tail;
  }
  if (u->tx_head == u->tx_tail) set_ier(u, static_cast<uint8_t>(u->ier & ~uart16550_ier_etbei));
}

}  // namespace

uint32_t uart16550_divisor(uint32_t ref_hz, uint32_t baud) {
  if (baud == 0) return 0;
  // round(ref_hz / (16 baud)) in 32-bit arithmetic (no 64-bit division on rv32): floor first, then
  // round up when the remainder is at least half of 16 baud. d * 16 * baud <= ref_hz cannot overflow.
  const uint32_t d = (ref_hz / baud) / 16u;
  const uint32_t rem = ref_hz - d * 16u * baud;
  const bool up = baud < (1u << 29) && rem >= 8u * baud;  // 8 baud >= 2^32 > rem otherwise
  const uint32_t rounded = d + (up ? 1u : 0u);
  return rounded >= 1u && rounded <= 0xFFFFu ? rounded : 0u;
}

bool uart16550_init(uart16550* u, const uart16550_config* cfg) {
  const uint32_t divisor = uart16550_divisor(cfg->ref_hz, cfg->baud);
  if (divisor == 0) return false;
  u->cfg = *cfg;
  u->tx_head = u->tx_tail = 0;
  u->rx_head = u->rx_tail = 0;
  u->stats = uart16550_stats{};
  set_ier(u, 0);  // quiet while the line is reprogrammed
  wr(u, uart16550_reg_lcr, uart16550_lcr_dlab | line_8n1);
  wr(u, uart16550_reg_dll, static_cast<uint8_t>(divisor & 0xFFu));
  wr(u, uart16550_reg_dlm, static_cast<uint8_t>(divisor >> 8));
  wr(u, uart16550_reg_lcr, line_8n1);
  wr(u, uart16550_reg_fcr,
     uart16550_fcr_enable | uart16550_fcr_rx_reset | uart16550_fcr_tx_reset | uart16550_fcr_trigger_8);
  wr(u, uart16550_reg_mcr, uart16550_mcr_dtr | uart16550_mcr_rts | uart16550_mcr_out2);
  // Stale state from before the reset would raise an interrupt the moment it is enabled.
  (void)rd(u, uart16550_reg_lsr);
  (void)rd(u, uart16550_reg_msr);
  set_ier(u, uart16550_ier_erbfi | uart16550_ier_elsi);
  return true;
}

size_t uart16550_write(uart16550* u, const uint8_t* data, size_t n) {
  if (n == 0) return 0;
  const uint32_t s = hal::irq_save_disable();
  const size_t room = uart16550_tx_ring_size - (u->tx_head - u->tx_tail);
  const size_t k = n < room ? n : room;
  for (size_t i = 0; i < k; ++i) u->tx_ring[(u->tx_head + i) & tx_mask] = data[i];
  u->tx_head += static_cast<uint32_t>(k);
  u->stats.tx_dropped += static_cast<uint32_t>(n - k);
  // Turning ETBEI on while THR is empty raises "THR empty" at once; while the FIFO still drains,
  // it is raised when the FIFO runs empty.
  if (k != 0 && !(u->ier & uart16550_ier_etbei)) set_ier(u, u->ier | uart16550_ier_etbei);
  hal::irq_restore(s);
  return k;
}

size_t uart16550_read(uart16550* u, uint8_t* out, size_t max) {
  const uint32_t s = hal::irq_save_disable();
  const size_t avail = u->rx_head - u->rx_tail;
  const size_t k = max < avail ? max : avail;
  for (size_t i = 0; i < k; ++i) out[i] = u->rx_ring[(u->rx_tail + i) & rx_mask];
  u->rx_tail += static_cast<uint32_t>(k);
  hal::irq_restore(s);
  return k;
}

size_t uart16550_tx_pending(const uart16550* u) {
  // One aligned 32-bit load each; the ISR only ever lowers the result.
  return u->tx_head - u->tx_tail;
}

void uart16550_isr(uart16550* u) {
  ++u->stats.interrupts;
  for (unsigned round = 0; round < isr_max_rounds; ++round) {
    const uint8_t iir = rd(u, uart16550_reg_iir);
    if (iir & uart16550_iir_no_int) return;
    switch (iir & uart16550_iir_id_mask) {
      case uart16550_iir_rls:  // drain_rx reads LSR first, which clears it
      case uart16550_iir_rda:
      case uart16550_iir_cti:
        drain_rx(u);
        break;
      case uart16550_iir_thre:  // reading IIR cleared it; fill_tx writes THR
        fill_tx(u);
        break;
      default:  // modem status (0x00): the driver does not use the modem lines; reading MSR clears it
        (void)rd(u, uart16550_reg_msr);
        break;
    }
  }
}

void uart16550_get_stats(const uart16550* u, uart16550_stats* out) {
  const uint32_t s = hal::irq_save_disable();
  *out = u->stats;
  hal::irq_restore(s);
}

bool uart16550_flush_polled(uart16550* u, uint32_t max_polls) {
  const uint32_t s = hal::irq_save_disable();
  bool done = false;
  for (uint32_t polls = 0; polls < max_polls; ++polls) {
    const uint8_t lsr = rd(u, uart16550_reg_lsr);
    count_line_errors(u, lsr);  // this read cleared them
    if (u->tx_head != u->tx_tail) {
      if (lsr & uart16550_lsr_thre) fill_tx(u);
    } else if (lsr & uart16550_lsr_temt) {
      done = true;
      break;
    }
  }
  hal::irq_restore(s);
  return done;
}

}  // namespace cpsdrive::fw
