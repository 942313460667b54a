// cpsdrive::board the 16550 UART model (uart16550_model.hpp). Datasheet rules are cited by the
// register they belong to; docs/firmware-uart16550.md has the whole list.
#include "cpsdrive/board/uart16550_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "cpsdrive/fw/drivers/uart16550_regs.h"

namespace cpsdrive::board {
namespace {
namespace fw = cpsdrive::fw;
constexpr std::size_t trigger_levels[4] = {1, 4, 8, 14};
}  // namespace

uart16550_model::uart16550_model(std::uint8_t reg_shift, std::string name)
    : name_(std::move(name)), shift_(reg_shift) {
  if (reg_shift > 4) throw std::invalid_argument(name_ + ": register stride shift above 4");
  reset();
}

void uart16550_model::reset() {
  // PC16550D master reset: IER, FCR, LCR, MCR cleared, IIR 0x01, LSR 0x60, MSR deltas cleared and
  // its upper half the inputs. The divisor latch and the scratch register are not defined by the
  // datasheet: they start at 0 here (no line rate until the firmware programs one).
  ier_ = lcr_ = mcr_ = scr_ = dll_ = dlm_ = 0;
  fifo_on_ = false;
  fcr_bits_ = 0;
  lsr_errors_ = 0;
  rx_fifo_error_ = false;
  thre_pending_ = false;
  timeout_pending_ = false;
  msr_deltas_ = 0;
  msr_state_ = modem_state();
  rbr_last_ = 0;
  tx_.clear();
  tsr_busy_ = false;
  rx_.clear();
  rx_activity_ = now_;
  settle();
}

// ---------------------------------------------------------------- line timing

cycles uart_char_cycles(std::uint8_t lcr, std::uint16_t divisor) noexcept {
  // In sixteenths of a bit (the 16x clock): the 1.5 stop bits of a 5-bit word are 24.
  const unsigned data_bits = 5u + (lcr & fw::uart16550_lcr_wls_mask);
  unsigned sixteenths = 16u + 16u * data_bits;
  if (lcr & fw::uart16550_lcr_pen) sixteenths += 16u;
  if (!(lcr & fw::uart16550_lcr_stb)) {
    sixteenths += 16u;
  } else {
    sixteenths += data_bits == 5 ? 24u : 32u;
  }
  return cycles{sixteenths} * divisor;
}

std::uint8_t uart16550_model::word_mask() const noexcept {
  return static_cast<std::uint8_t>((1u << (5u + (lcr_ & fw::uart16550_lcr_wls_mask))) - 1u);
}

bool uart16550_model::loopback() const noexcept {
  return (mcr_ & fw::uart16550_mcr_loop) != 0;
}

// ---------------------------------------------------------------- bus side

std::uint32_t uart16550_model::read(std::uint32_t offset, unsigned /*bytes*/) {
  // An access off the stride (a byte lane other than the register's lowest) or beyond the eight
  // registers decodes to nothing: it reads 0 and has no side effect.
  if (offset & ((1u << shift_) - 1u)) return 0;
  const unsigned reg = offset >> shift_;
  if (reg >= fw::uart16550_reg_count) return 0;
  const std::uint8_t v = read_reg(reg);
  settle();
  return v;
}

void uart16550_model::write(std::uint32_t offset, std::uint32_t value, unsigned /*bytes*/) {
  if (offset & ((1u << shift_) - 1u)) return;
  const unsigned reg = offset >> shift_;
  if (reg >= fw::uart16550_reg_count) return;
  write_reg(reg, static_cast<std::uint8_t>(value & 0xFFu));
  settle();
}

std::uint8_t uart16550_model::read_reg(unsigned reg) {
  const bool dlab = (lcr_ & fw::uart16550_lcr_dlab) != 0;
  switch (reg) {
    case fw::uart16550_reg_rbr: {
      if (dlab) return dll_;
      // An empty RBR reads its last character again. Reading one clears the timeout (and restarts
      // its timer), and brings the next character's error bits to LSR.
      if (rx_.empty()) return rbr_last_;
      rbr_last_ = rx_.front().data;
      rx_.pop_front();
      if (!rx_.empty()) lsr_errors_ |= rx_.front().errors;
      rx_activity_ = now_;
      timeout_pending_ = false;
      return rbr_last_;
    }
    case fw::uart16550_reg_ier:
      return dlab ? dlm_ : ier_;
    case fw::uart16550_reg_iir: {
      const std::uint8_t v = iir_value();
      // THR empty is cleared by an IIR read only when it is the source this read reports.
      if ((v & 0x0Fu) == fw::uart16550_iir_thre) thre_pending_ = false;
      return v;
    }
    case fw::uart16550_reg_lcr:
      return lcr_;
    case fw::uart16550_reg_mcr:
      return mcr_;
    case fw::uart16550_reg_lsr: {
      const std::uint8_t v = lsr_value();
      lsr_errors_ = 0;
      rx_fifo_error_ = std::any_of(rx_.begin(), rx_.end(), [](const rx_entry& e) { return e.errors != 0; });
      return v;
    }
    case fw::uart16550_reg_msr: {
      const std::uint8_t v = static_cast<std::uint8_t>(msr_state_ | msr_deltas_);
      msr_deltas_ = 0;
      return v;
    }
    default:
      return scr_;
  }
}

void uart16550_model::write_reg(unsigned reg, std::uint8_t v) {
  const bool dlab = (lcr_ & fw::uart16550_lcr_dlab) != 0;
  switch (reg) {
    case fw::uart16550_reg_thr:
      if (dlab) {
        dll_ = v;
        start_tx(now_);  // a transmitter waiting for a line rate may start now
        return;
      }
      thre_pending_ = false;
      if (tx_.size() >= fifo_capacity()) {
        ++tx_overflows_;  // the datasheet leaves it undefined; here the byte is lost
      } else {
        tx_.push_back(v);
      }
      start_tx(now_);
      return;
    case fw::uart16550_reg_ier: {
      if (dlab) {
        dlm_ = v;
        start_tx(now_);
        return;
      }
      const std::uint8_t changed = static_cast<std::uint8_t>((ier_ ^ v) & fw::uart16550_ier_etbei);
      ier_ = static_cast<std::uint8_t>(v & 0x0Fu);
      // Turning ETBEI on while THR is empty raises THR empty at once (8250-family behaviour that
      // drivers rely on, QEMU's too); turning it off forgets a pending one.
      if (changed) thre_pending_ = (ier_ & fw::uart16550_ier_etbei) && tx_.empty();
      return;
    }
    case fw::uart16550_reg_fcr:
      write_fcr(v);
      return;
    case fw::uart16550_reg_lcr:
      lcr_ = v;
      return;
    case fw::uart16550_reg_mcr:
      mcr_ = static_cast<std::uint8_t>(v & 0x1Fu);
      update_modem();  // loopback drives MSR from MCR
      return;
    case fw::uart16550_reg_lsr:
    case fw::uart16550_reg_msr:
      return;  // read-only (the datasheet's factory-test writes are not modelled)
    default:
      scr_ = v;
      return;
  }
}

void uart16550_model::write_fcr(std::uint8_t v) {
  const bool enable = (v & fw::uart16550_fcr_enable) != 0;
  if (enable != fifo_on_) {
    // Changing between FIFO and 16450 mode empties both FIFOs; the first THR-empty interrupt after
    // changing FCR0 is immediate.
    fifo_on_ = enable;
    clear_rx();
    clear_tx();
    thre_pending_ = (ier_ & fw::uart16550_ier_etbei) != 0;
  }
  if (!enable) return;  // the other bits are only programmed while FCR0 is 1
  if (v & fw::uart16550_fcr_rx_reset) clear_rx();
  if (v & fw::uart16550_fcr_tx_reset) clear_tx();
  fcr_bits_ = static_cast<std::uint8_t>(v & (fw::uart16550_fcr_trigger_mask | fw::uart16550_fcr_dma_mode));
}

void uart16550_model::clear_rx() {
  // The characters go, and with them the error bits that belong to them; an overrun stays reported.
  rx_.clear();
  lsr_errors_ &= fw::uart16550_lsr_oe;
  rx_fifo_error_ = false;
  timeout_pending_ = false;
  rx_activity_ = now_;
}

void uart16550_model::clear_tx() {
  // The shift register is not reset: a character on the line finishes.
  if (!tx_.empty()) thre_pending_ = true;
  tx_.clear();
}

std::uint8_t uart16550_model::lsr_value() const noexcept {
  std::uint8_t v = lsr_errors_;
  if (!rx_.empty()) v |= fw::uart16550_lsr_dr;
  if (tx_.empty()) v |= fw::uart16550_lsr_thre;
  if (tx_.empty() && !tsr_busy_) v |= fw::uart16550_lsr_temt;
  if (fifo_on_ && rx_fifo_error_) v |= fw::uart16550_lsr_rx_fifo_error;
  return v;
}

bool uart16550_model::rx_data_available() const noexcept {
  if (!fifo_on_) return !rx_.empty();
  return rx_.size() >= trigger_levels[fcr_bits_ >> 6];
}

std::uint8_t uart16550_model::iir_value() const noexcept {
  std::uint8_t id = fw::uart16550_iir_no_int;
  if ((ier_ & fw::uart16550_ier_elsi) && lsr_errors_) {
    id = fw::uart16550_iir_rls;
  } else if ((ier_ & fw::uart16550_ier_erbfi) && rx_data_available()) {
    id = fw::uart16550_iir_rda;
  } else if ((ier_ & fw::uart16550_ier_erbfi) && timeout_pending_) {
    id = fw::uart16550_iir_cti;
  } else if ((ier_ & fw::uart16550_ier_etbei) && thre_pending_) {
    id = fw::uart16550_iir_thre;
  } else if ((ier_ & fw::uart16550_ier_edssi) && msr_deltas_) {
    id = fw::uart16550_iir_msr;
  }
  return static_cast<std::uint8_t>(id | (fifo_on_ ? fw::uart16550_iir_fifos_on : 0u));
}

// ---------------------------------------------------------------- time

cycles uart16550_model::timeout_deadline() const noexcept {
  // The timeout exists in FIFO mode only: a character waits in the FIFO and none went in or out for
  // four character times.
  if (!fifo_on_ || rx_.empty() || timeout_pending_) return never;
  const cycles c = char_cycles();
  if (c == 0) return never;
  return rx_activity_ + 4 * c;
}

void uart16550_model::advance_to(cycles now) {
  if (now < now_) return;
  run_until(now);
  now_ = now;
  irq_.set((iir_value() & fw::uart16550_iir_no_int) == 0);
}

void uart16550_model::settle() {
  run_until(now_);
  irq_.set((iir_value() & fw::uart16550_iir_no_int) == 0);
}

void uart16550_model::run_until(cycles t) {
  // Events in time order: the shift register finishing a character, a character arriving from the
  // host, the receive timeout expiring. Each is handled at its own time (now_), so what it starts
  // (the next character, the timeout's timer) is timed from there.
  for (;;) {
    const cycles tx_at = tsr_busy_ ? tsr_end_ : never;
    const cycles rx_at = incoming_.empty() ? never : incoming_.front().at;
    const cycles to_at = timeout_deadline();
    const cycles first = std::min({tx_at, rx_at, to_at});
    if (first == never || first > t) return;
    now_ = std::max(now_, first);
    if (tx_at == first) {
      finish_tx(first);
    } else if (rx_at == first) {
      const incoming c = incoming_.front();
      incoming_.pop_front();
      if (loopback()) {
        ++rx_lost_loopback_;  // the receiver's input is disconnected in loopback
      } else {
        receive(c.data, c.errors);
      }
    } else {
      timeout_pending_ = true;
    }
  }
}

void uart16550_model::start_tx(cycles t) {
  const cycles c = char_cycles();
  if (tsr_busy_ || tx_.empty() || c == 0) return;
  tsr_data_ = static_cast<std::uint8_t>(tx_.front() & word_mask());
  tx_.pop_front();
  tsr_busy_ = true;
  tsr_end_ = t + c;  // the character's timing is fixed by LCR and the divisor when it starts
  if (tx_.empty()) thre_pending_ = true;
}

void uart16550_model::finish_tx(cycles t) {
  tsr_busy_ = false;
  if (loopback()) {
    receive(tsr_data_, 0);
  } else {
    line_.push_back({tsr_data_, t});
  }
  start_tx(t);
}

void uart16550_model::receive(std::uint8_t data, std::uint8_t errors) {
  data = static_cast<std::uint8_t>(data & word_mask());
  if (rx_.size() >= fifo_capacity()) {
    ++rx_overruns_;
    lsr_errors_ |= fw::uart16550_lsr_oe;  // reported as soon as it happens, not with a character
    if (!fifo_on_) {
      // 16450 mode: the new character overwrites the unread one in RBR.
      rx_.back() = {data, errors};
      lsr_errors_ |= errors;
      rx_activity_ = now_;
    }
    // FIFO mode: the character in the shift register is lost, the FIFO is untouched.
    return;
  }
  rx_.push_back({data, errors});
  if (rx_.size() == 1) lsr_errors_ |= errors;  // it is the top of the FIFO
  if (errors) rx_fifo_error_ = true;
  rx_activity_ = now_;
}

cycles uart16550_model::next_event() const {
  cycles e = never;
  if (tsr_busy_) e = std::min(e, tsr_end_);
  if (!incoming_.empty()) e = std::min(e, incoming_.front().at);
  e = std::min(e, timeout_deadline());
  return e;
}

// ---------------------------------------------------------------- host side

std::vector<std::uint8_t> line_bytes(const std::vector<uart_line_char>& line) {
  std::vector<std::uint8_t> out;
  out.reserve(line.size());
  for (const uart_line_char& c : line) out.push_back(c.data);
  return out;
}

void uart16550_model::schedule_rx(cycles stop_end, std::uint8_t data, uart_rx_flags flags) {
  if (stop_end < now_) throw std::invalid_argument(name_ + ": a received character cannot end in the past");
  std::uint8_t errors = 0;
  if (flags.parity_error) errors |= fw::uart16550_lsr_pe;
  if (flags.framing_error) errors |= fw::uart16550_lsr_fe;
  if (flags.break_condition) {
    errors |= fw::uart16550_lsr_bi;
    data = 0;  // a break loads one all-zero character
  }
  const auto pos = std::upper_bound(incoming_.begin(), incoming_.end(), stop_end,
                                    [](cycles t, const incoming& c) { return t < c.at; });
  incoming_.insert(pos, {stop_end, data, errors});
  host_free_ = std::max(host_free_, stop_end);
  settle();
}

cycles uart16550_model::host_send(std::span<const std::uint8_t> bytes, uart_rx_flags flags) {
  const cycles c = char_cycles();
  if (c == 0) throw std::logic_error(name_ + ": host_send with the divisor latch at 0 (no line rate)");
  cycles t = std::max(now_, host_free_);
  for (std::uint8_t b : bytes) {
    t += c;
    schedule_rx(t, b, flags);
  }
  return t;
}

cycles uart16550_model::host_send_break() {
  const std::uint8_t zero = 0;
  return host_send(std::span<const std::uint8_t>(&zero, 1), uart_rx_flags{false, false, true});
}

std::uint8_t uart16550_model::modem_state() const noexcept {
  if (!loopback()) return modem_inputs_;
  // Loopback: CTS = RTS, DSR = DTR, RI = OUT1, DCD = OUT2.
  std::uint8_t v = 0;
  if (mcr_ & fw::uart16550_mcr_rts) v |= fw::uart16550_msr_cts;
  if (mcr_ & fw::uart16550_mcr_dtr) v |= fw::uart16550_msr_dsr;
  if (mcr_ & fw::uart16550_mcr_out1) v |= fw::uart16550_msr_ri;
  if (mcr_ & fw::uart16550_mcr_out2) v |= fw::uart16550_msr_dcd;
  return v;
}

void uart16550_model::update_modem() {
  const std::uint8_t now_state = modem_state();
  const std::uint8_t changed = static_cast<std::uint8_t>(now_state ^ msr_state_);
  if (changed & fw::uart16550_msr_cts) msr_deltas_ |= fw::uart16550_msr_dcts;
  if (changed & fw::uart16550_msr_dsr) msr_deltas_ |= fw::uart16550_msr_ddsr;
  if (changed & fw::uart16550_msr_dcd) msr_deltas_ |= fw::uart16550_msr_ddcd;
  // TERI: the RI pin went inactive again (MSR.RI 1 -> 0), the trailing edge of a ring.
  if ((changed & fw::uart16550_msr_ri) && !(now_state & fw::uart16550_msr_ri))
    msr_deltas_ |= fw::uart16550_msr_teri;
  msr_state_ = now_state;
}

void uart16550_model::set_modem_inputs(bool cts, bool dsr, bool ri, bool dcd) {
  modem_inputs_ =
      static_cast<std::uint8_t>((cts ? fw::uart16550_msr_cts : 0u) | (dsr ? fw::uart16550_msr_dsr : 0u) |
                                (ri ? fw::uart16550_msr_ri : 0u) | (dcd ? fw::uart16550_msr_dcd : 0u));
  update_modem();
  settle();
}

}  // namespace cpsdrive::board
