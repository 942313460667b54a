// cpsdrive::board::cosim the 16550 UART's RTL (rtl/uart16550, Verilated) as a board peripheral, with
// the C++ model's host side (uart16550_model): the same registers reached through real AXI4-Lite
// handshakes, and a serial line made of pin levels. The host's characters become a waveform on `sin`
// (start, data, parity, stop bits at the UART's current settings; a parity error is the parity bit
// inverted, a framing error a stop bit low for its first three quarters, a break the line low from
// the start bit to three quarters into the stop bit); what the RTL drives on `sout` is decoded at
// mid-bit by an independent line monitor, which records each character with the board time its stop
// bit ends, as the model's transmitted() does.
//
// next_event: the RTL's future is not known without clocking it, so while anything is in flight (a
// character on either line, bytes in a FIFO, a modem pin passing the synchronizer) the block asks to
// be brought forward every half bit; otherwise never. A sleeping processor therefore sees an
// interrupt at most half a bit late (4.3 us at 115200 baud). Host-only.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cpsdrive/board/cosim/verilated_block.hpp"
#include "cpsdrive/board/device_ports.hpp"
#include "cpsdrive/board/uart16550_model.hpp"
#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board::cosim {

class uart16550_rtl final : public uart_device, private pin_owner {
 public:
  // reg_shift 2 (the board's AXI UART 16550, registers from window offset 0x1000) or 0 (a byte-wide
  // 16550, QEMU virt's layout); each is its own verilation. Throws std::invalid_argument otherwise.
  explicit uart16550_rtl(std::uint8_t reg_shift = fw::board::uart_reg_shift,
                         std::string name = "uart16550_rtl");
  ~uart16550_rtl() override;

  const char* name() const override { return name_.c_str(); }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  void reset() override;

  const irq_line& irq() const noexcept override { return irq_; }
  std::uint32_t window_size() const noexcept override { return 8u << shift_; }

  // ------------------------------------------------------------ line timing, from the RTL's registers
  std::uint16_t divisor() const noexcept;
  cycles bit_cycles() const noexcept { return 16u * cycles{divisor()}; }
  cycles char_cycles() const noexcept;

  // ------------------------------------------------------------ the host's side of the line (as the model)
  const std::vector<uart_line_char>& transmitted() const noexcept { return line_; }
  std::vector<std::uint8_t> transmitted_bytes() const override { return line_bytes(line_); }
  void clear_transmitted() override { line_.clear(); }
  // Throws std::invalid_argument for a character that would start in the past or overlap the one
  // before (a wire carries one at a time), std::logic_error for a parity error on a line without
  // parity or while the divisor is 0.
  void schedule_rx(cycles stop_end, std::uint8_t data, uart_rx_flags flags = {});
  cycles host_send(std::span<const std::uint8_t> bytes, uart_rx_flags flags = {});
  cycles host_send_break();
  void set_modem_inputs(bool cts, bool dsr, bool ri, bool dcd);

  // ------------------------------------------------------------ observation (RTL signals, no bus access)
  std::size_t rx_fifo_level() const noexcept;
  std::size_t tx_fifo_level() const noexcept;
  bool shift_register_busy() const noexcept;
  std::uint64_t rx_overruns() const noexcept { return rx_overruns_; }
  std::uint64_t tx_overflows() const noexcept { return tx_overflows_; }
  std::uint64_t rx_lost_in_loopback() const noexcept { return rx_lost_loopback_; }
  // Stop bits the monitor saw low on sout (an RTL that breaks its own framing): 0 when healthy.
  std::uint64_t line_framing_errors() const noexcept { return monitor_framing_errors_; }

  // ------------------------------------------------------------ the RTL itself
  void start_trace(const std::string& vcd_path) { blk_.start_trace(vcd_path); }
  void stop_trace() { blk_.stop_trace(); }
  cycles rtl_now() const noexcept { return blk_.rtl_now(); }

  // The Verilated model's pins and watched signals (defined in the .cpp, with the Verilated class).
  struct signals;

 private:
  struct segment {
    cycles from, to;  // [from, to)
    bool level;
  };
  struct monitor_state {
    bool in_char = false;
    cycles end = 0, next_sample = 0, stop_sample = 0;
    cycles bit = 0;
    unsigned data_bits = 0, taken = 0;
    std::uint8_t data = 0;
  };

  void drive_pins(cycles edge) override;
  void observe_pins(cycles edge) override;
  std::uint32_t axi_address(std::uint32_t offset) const noexcept { return reg_offset_ + offset; }

  std::string name_;
  std::uint8_t shift_;
  std::uint32_t reg_offset_;
  std::unique_ptr<signals> sig_;
  verilated_block blk_;
  irq_line irq_;

  std::deque<segment> rx_wave_;      // the host's characters on sin, in time order
  std::deque<cycles> rx_stop_ends_;  // ... and when each one's stop bit ends
  cycles host_free_ = 0;
  cycles modem_settled_ = 0;          // modem pins changed: through the synchronizer by then
  std::uint8_t modem_pins_n_ = 0x0F;  // cts_n, dsr_n, ri_n, dcd_n (bits 0..3), all deasserted

  monitor_state mon_;
  bool last_sout_ = true;
  std::vector<uart_line_char> line_;
  std::uint64_t rx_overruns_ = 0, tx_overflows_ = 0, rx_lost_loopback_ = 0, monitor_framing_errors_ = 0;
};

}  // namespace cpsdrive::board::cosim
