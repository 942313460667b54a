// cpsdrive::board::cosim the 16550 UART's RTL as a board peripheral (uart16550_rtl.hpp).
#include "cpsdrive/board/cosim/uart16550_rtl.hpp"

#include <algorithm>
#include <stdexcept>

#include "Vuart16550_axil_s0.h"
#include "Vuart16550_axil_s0___024root.h"
#include "Vuart16550_axil_s2.h"
#include "Vuart16550_axil_s2___024root.h"
#include "cpsdrive/board/cosim/verilated_bind.hpp"
#include "cpsdrive/fw/drivers/uart16550_regs.h"

namespace cpsdrive::board::cosim {

// The pins and the registers the wrapper watches, in whichever verilation this instance uses.
struct uart16550_rtl::signals {
  std::uint8_t *sin = nullptr, *sout = nullptr;
  std::uint8_t *cts_n = nullptr, *dsr_n = nullptr, *ri_n = nullptr, *dcd_n = nullptr;
  const std::uint8_t *lcr = nullptr, *dll = nullptr, *dlm = nullptr, *mcr = nullptr;
  const std::uint8_t *rx_level = nullptr, *tx_level = nullptr, *tsr_busy = nullptr;
  const std::uint8_t *rx_overrun_pulse = nullptr, *tx_overflow_pulse = nullptr;
};

namespace {

namespace fwr = cpsdrive::fw;

// Takes the pins and the core's public registers (hierarchical names in the model's root).
template <class V>
bound_model bind_uart(const char* name, uart16550_rtl::signals& s) {
  return bind_model<V>(name, [&s](V& t) {
    s.sin = &t.sin;
    s.sout = &t.sout;
    s.cts_n = &t.cts_n;
    s.dsr_n = &t.dsr_n;
    s.ri_n = &t.ri_n;
    s.dcd_n = &t.dcd_n;
    auto* r = t.rootp;
    s.lcr = &r->uart16550_axil__DOT__core__DOT__lcr;
    s.dll = &r->uart16550_axil__DOT__core__DOT__dll;
    s.dlm = &r->uart16550_axil__DOT__core__DOT__dlm;
    s.mcr = &r->uart16550_axil__DOT__core__DOT__mcr;
    s.rx_level = &r->uart16550_axil__DOT__core__DOT__rx_level;
    s.tx_level = &r->uart16550_axil__DOT__core__DOT__tx_level;
    s.tsr_busy = &r->uart16550_axil__DOT__core__DOT__tsr_busy;
    s.rx_overrun_pulse = &r->uart16550_axil__DOT__core__DOT__rx_overrun_pulse;
    s.tx_overflow_pulse = &r->uart16550_axil__DOT__core__DOT__tx_overflow_pulse;
  });
}

bound_model bind_variant(std::uint8_t shift, const std::string& name, uart16550_rtl::signals& s) {
  if (shift == 2) return bind_uart<Vuart16550_axil_s2>(name.c_str(), s);
  if (shift == 0) return bind_uart<Vuart16550_axil_s0>(name.c_str(), s);
  throw std::invalid_argument(name +
                              ": the RTL UART is verilated for register strides 1 and 4 only (shift 0, 2)");
}

// The AXI UART 16550's registers start at 0x1000 of its window; the byte-wide variant's at 0.
constexpr std::uint32_t reg_offset_of(std::uint8_t shift) {
  return shift == 2 ? fw::board::uart_reg_offset : 0u;
}

constexpr std::uint8_t lcr_pen = fwr::uart16550_lcr_pen;
constexpr std::uint8_t lcr_eps = 1u << 4;  // even parity select
constexpr std::uint8_t lcr_stick = 1u << 5;

}  // namespace

uart16550_rtl::uart16550_rtl(std::uint8_t reg_shift, std::string name)
    : name_(std::move(name)),
      shift_(reg_shift),
      reg_offset_(reg_offset_of(reg_shift)),
      sig_(std::make_unique<signals>()),
      blk_(name_, bind_variant(reg_shift, name_, *sig_), *this) {
  blk_.power_on();
}

uart16550_rtl::~uart16550_rtl() = default;

// ---------------------------------------------------------------- registers

std::uint16_t uart16550_rtl::divisor() const noexcept {
  return static_cast<std::uint16_t>(*sig_->dll | (*sig_->dlm << 8));
}

cycles uart16550_rtl::char_cycles() const noexcept {
  return uart_char_cycles(*sig_->lcr, divisor());
}

std::size_t uart16550_rtl::rx_fifo_level() const noexcept {
  return *sig_->rx_level;
}
std::size_t uart16550_rtl::tx_fifo_level() const noexcept {
  return *sig_->tx_level;
}
bool uart16550_rtl::shift_register_busy() const noexcept {
  return *sig_->tsr_busy != 0;
}

std::uint32_t uart16550_rtl::read(std::uint32_t offset, unsigned bytes) {
  return blk_.read_at(now_, axi_address(offset), bytes);
}

void uart16550_rtl::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  blk_.write_at(now_, axi_address(offset), value, bytes);
}

void uart16550_rtl::advance_to(cycles now) {
  if (now < now_) return;
  now_ = now;
  blk_.run_until(now_);
}

cycles uart16550_rtl::next_event() const {
  const cycles from = std::max(now_, blk_.rtl_now());
  if (from < modem_settled_) return modem_settled_;
  if (divisor() == 0) return never;  // no line rate: nothing moves by itself
  const bool busy =
      !rx_wave_.empty() || mon_.in_char || *sig_->tsr_busy || *sig_->tx_level || *sig_->rx_level;
  if (!busy) return never;
  return from + std::max<cycles>(16, bit_cycles() / 2);
}

void uart16550_rtl::reset() {
  blk_.run_until(now_);
  blk_.pulse_reset();
}

// ---------------------------------------------------------------- pins, once per cycle

void uart16550_rtl::drive_pins(cycles edge) {
  while (!rx_wave_.empty() && rx_wave_.front().to <= edge) rx_wave_.pop_front();
  *sig_->sin = (!rx_wave_.empty() && rx_wave_.front().from <= edge) ? rx_wave_.front().level : 1;
  while (!rx_stop_ends_.empty() && rx_stop_ends_.front() <= edge) {
    if (*sig_->mcr & fwr::uart16550_mcr_loop) ++rx_lost_loopback_;  // the receiver listens to itself
    rx_stop_ends_.pop_front();
  }
  *sig_->cts_n = modem_pins_n_ & 1u;
  *sig_->dsr_n = (modem_pins_n_ >> 1) & 1u;
  *sig_->ri_n = (modem_pins_n_ >> 2) & 1u;
  *sig_->dcd_n = (modem_pins_n_ >> 3) & 1u;
}

void uart16550_rtl::observe_pins(cycles edge) {
  irq_.set(blk_.irq());
  if (*sig_->rx_overrun_pulse) ++rx_overruns_;
  if (*sig_->tx_overflow_pulse) ++tx_overflows_;

  // The line monitor: a falling edge starts a character whose timing the registers give (the RTL
  // fixes a character's timing when it starts, as the model does); bits are read at mid-bit.
  const bool sout = *sig_->sout != 0;
  if (mon_.in_char) {
    if (mon_.taken < mon_.data_bits && edge == mon_.next_sample) {
      if (sout) mon_.data = static_cast<std::uint8_t>(mon_.data | (1u << mon_.taken));
      ++mon_.taken;
      mon_.next_sample += mon_.bit;
    }
    if (edge == mon_.stop_sample && !sout) ++monitor_framing_errors_;
    if (edge == mon_.end) {
      line_.push_back({mon_.data, mon_.end});
      mon_.in_char = false;
    }
  }
  if (!mon_.in_char && last_sout_ && !sout) {
    const std::uint8_t lcr = *sig_->lcr;
    const cycles bit = bit_cycles();
    if (bit != 0) {
      mon_ = {};
      mon_.in_char = true;
      mon_.bit = bit;
      mon_.end = edge + uart_char_cycles(lcr, divisor());
      mon_.data_bits = 5u + (lcr & fwr::uart16550_lcr_wls_mask);
      mon_.next_sample = edge + bit + bit / 2;
      const unsigned before_stop = 1u + mon_.data_bits + ((lcr & lcr_pen) ? 1u : 0u);
      mon_.stop_sample = edge + before_stop * bit + bit / 2;
    }
  }
  last_sout_ = sout;
}

// ---------------------------------------------------------------- the host's side

void uart16550_rtl::schedule_rx(cycles stop_end, std::uint8_t data, uart_rx_flags flags) {
  const std::uint8_t lcr = *sig_->lcr;
  const cycles bit = bit_cycles();
  const cycles c = char_cycles();
  if (c == 0)
    throw std::logic_error(name_ + ": a character to receive with the divisor latch at 0 (no line rate)");
  if (stop_end < c || stop_end - c < blk_.rtl_now()) {
    throw std::invalid_argument(name_ + ": a received character cannot start in the past");
  }
  const cycles start = stop_end - c;
  if (!rx_wave_.empty() && start < rx_wave_.back().to) {
    throw std::invalid_argument(name_ + ": a received character overlaps the one before it on the line");
  }
  const bool parity_on = (lcr & lcr_pen) != 0;
  if (flags.parity_error && !parity_on) {
    throw std::logic_error(name_ + ": a parity error on a line without parity (LCR.PEN is clear)");
  }
  const unsigned data_bits = 5u + (lcr & fwr::uart16550_lcr_wls_mask);
  if (flags.break_condition) data = 0;
  cycles t = start;
  const auto put = [&](bool level, cycles length) {
    if (!rx_wave_.empty() && rx_wave_.back().level == level && rx_wave_.back().to == t) {
      rx_wave_.back().to = t + length;
    } else {
      rx_wave_.push_back({t, t + length, level});
    }
    t += length;
  };
  put(false, bit);  // start bit
  unsigned ones = 0;
  for (unsigned i = 0; i < data_bits; ++i) {
    const bool b = !flags.break_condition && ((data >> i) & 1u);
    ones += b ? 1u : 0u;
    put(b, bit);
  }
  if (parity_on) {
    bool p;
    if (lcr & lcr_stick) {
      p = !(lcr & lcr_eps);  // stick parity: EPS 0 sends 1, EPS 1 sends 0
    } else {
      p = (lcr & lcr_eps) ? (ones & 1u) != 0 : (ones & 1u) == 0;  // even: the count of ones is even
    }
    if (flags.parity_error) p = !p;
    put(!flags.break_condition && p, bit);
  }
  const cycles stop = stop_end - t;
  if (flags.framing_error || flags.break_condition) {
    // Low through the first stop bit's middle, where the receiver samples it; high again before the
    // character's end, so a character right after it has a falling edge to start on.
    const cycles low = bit * 3 / 4;
    put(false, low);
    put(true, stop - low);
  } else {
    put(true, stop);
  }
  rx_stop_ends_.push_back(stop_end);
  host_free_ = std::max(host_free_, stop_end);
}

cycles uart16550_rtl::host_send(std::span<const std::uint8_t> bytes, uart_rx_flags flags) {
  const cycles c = char_cycles();
  if (c == 0) throw std::logic_error(name_ + ": host_send with the divisor latch at 0 (no line rate)");
  cycles t = std::max(blk_.rtl_now(), host_free_);
  for (std::uint8_t b : bytes) {
    t += c;
    schedule_rx(t, b, flags);
  }
  return t;
}

cycles uart16550_rtl::host_send_break() {
  const std::uint8_t zero = 0;
  return host_send(std::span<const std::uint8_t>(&zero, 1), uart_rx_flags{false, false, true});
}

void uart16550_rtl::set_modem_inputs(bool cts, bool dsr, bool ri, bool dcd) {
  // The pins are active low.
  modem_pins_n_ =
      static_cast<std::uint8_t>((cts ? 0u : 1u) | (dsr ? 0u : 2u) | (ri ? 0u : 4u) | (dcd ? 0u : 8u));
  modem_settled_ = blk_.rtl_now() + 4;  // two synchronizer stages, the MSR update, the interrupt
}

}  // namespace cpsdrive::board::cosim
