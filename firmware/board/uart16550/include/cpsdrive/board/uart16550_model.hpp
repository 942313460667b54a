// cpsdrive::board the 16550 UART model: the register semantics of the National/TI PC16550D as
// Xilinx's AXI UART 16550 (PG143) implements them, with line timing in board time, and the host's
// side of the serial line (what the transmitter sent, characters the host sends in). Host-only.
//
// Register index n is at byte offset n << reg_shift (2 for the AXI IP's 4-byte stride, 0 for a
// byte-wide 16550 such as QEMU virt's); only the low 8 bits of an access carry data. The reference
// clock is the board clock (fw::board::uart_hz = cpu_hz): one bit is 16 * divisor cycles.
// docs/firmware-uart16550.md lists what is modelled and what is not.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "cpsdrive/board/device_ports.hpp"
#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board {

// How a character the host sends arrives at the receiver: what the receiver will detect in it
// (the model does not check them against LCR: the sender decides what went wrong on the wire).
struct uart_rx_flags {
  bool parity_error = false;
  bool framing_error = false;
  bool break_condition = false;  // the line held low: the character is 0x00 with LSR.BI
};

// One character the transmitter put on the line, with the board time its stop bit(s) ended.
struct uart_line_char {
  std::uint8_t data;
  cycles stop_end;
};

// One character's line time in cycles at an LCR and divisor: start bit, 5-8 data bits, parity, 1, 1.5
// or 2 stop bits, 16 reference-clock cycles per bit and divisor (0 while the divisor is 0).
cycles uart_char_cycles(std::uint8_t lcr, std::uint16_t divisor) noexcept;

// The bytes of a line's characters, in order.
std::vector<std::uint8_t> line_bytes(const std::vector<uart_line_char>& line);

class uart16550_model final : public uart_device {
 public:
  explicit uart16550_model(std::uint8_t reg_shift = fw::board::uart_reg_shift,
                           std::string name = "uart16550");

  const char* name() const override { return name_.c_str(); }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  void reset() override;

  // The interrupt output: high while an enabled source is pending (IIR bit 0 clear).
  const irq_line& irq() const noexcept override { return irq_; }
  // The bytes the register block decodes (8 registers at the stride).
  std::uint32_t window_size() const noexcept override { return 8u << shift_; }

  // ------------------------------------------------------------ line timing at the current LCR and divisor
  std::uint16_t divisor() const noexcept { return static_cast<std::uint16_t>(dll_ | (dlm_ << 8)); }
  cycles bit_cycles() const noexcept { return 16u * cycles{divisor()}; }
  // One character: start bit, 5-8 data bits, parity, 1, 1.5 or 2 stop bits (0 while the divisor is 0).
  cycles char_cycles() const noexcept { return uart_char_cycles(lcr_, divisor()); }

  // ------------------------------------------------------------ the host's side of the line
  // What the transmitter has sent, in order (not in loopback: the line then stays marking).
  const std::vector<uart_line_char>& transmitted() const noexcept { return line_; }
  std::vector<std::uint8_t> transmitted_bytes() const override { return line_bytes(line_); }
  void clear_transmitted() override { line_.clear(); }

  // One character whose stop bit ends at board time `stop_end` (>= now): it enters the receiver
  // then. Throws std::invalid_argument for a time in the past.
  void schedule_rx(cycles stop_end, std::uint8_t data, uart_rx_flags flags = {});
  // The host's transmitter sends `bytes` back to back at the UART's current line settings, starting
  // now or when its previous character ends; returns when the last stop bit ends. Throws
  // std::logic_error while the divisor is 0 (no line rate to send at).
  cycles host_send(std::span<const std::uint8_t> bytes, uart_rx_flags flags = {});
  cycles host_send_break();
  // The modem inputs (CTS, DSR, RI, DCD asserted = true), as MSR bits 4-7 show them.
  void set_modem_inputs(bool cts, bool dsr, bool ri, bool dcd);

  // ------------------------------------------------------------ observation without side effects
  std::size_t rx_fifo_level() const noexcept { return rx_.size(); }
  std::size_t tx_fifo_level() const noexcept { return tx_.size(); }
  bool shift_register_busy() const noexcept { return tsr_busy_; }
  std::uint64_t rx_overruns() const noexcept { return rx_overruns_; }    // characters lost to a full RX FIFO
  std::uint64_t tx_overflows() const noexcept { return tx_overflows_; }  // THR writes to a full TX FIFO
  std::uint64_t rx_lost_in_loopback() const noexcept { return rx_lost_loopback_; }

 private:
  struct rx_entry {
    std::uint8_t data;
    std::uint8_t errors;  // LSR PE | FE | BI of this character
  };
  struct incoming {
    cycles at;
    std::uint8_t data;
    std::uint8_t errors;
  };

  std::uint8_t read_reg(unsigned reg);
  void write_reg(unsigned reg, std::uint8_t v);
  void write_fcr(std::uint8_t v);
  std::uint8_t lsr_value() const noexcept;
  std::uint8_t iir_value() const noexcept;
  bool rx_data_available() const noexcept;
  cycles timeout_deadline() const noexcept;
  std::size_t fifo_capacity() const noexcept { return fifo_on_ ? 16 : 1; }
  std::uint8_t word_mask() const noexcept;
  bool loopback() const noexcept;

  void run_until(cycles t);
  void settle();  // events due now, then the interrupt output
  void start_tx(cycles t);
  void finish_tx(cycles t);
  void receive(std::uint8_t data, std::uint8_t errors);
  void clear_rx();
  void clear_tx();
  std::uint8_t modem_state() const noexcept;
  void update_modem();

  std::string name_;
  std::uint8_t shift_;
  irq_line irq_;

  // registers
  std::uint8_t ier_ = 0, lcr_ = 0, mcr_ = 0, scr_ = 0, dll_ = 0, dlm_ = 0;
  bool fifo_on_ = false;
  std::uint8_t fcr_bits_ = 0;    // trigger level (7:6) and DMA mode (3) as last written
  std::uint8_t lsr_errors_ = 0;  // OE, PE, FE, BI as latched (cleared by reading LSR)
  bool rx_fifo_error_ =
      false;  // LSR bit 7 (set by an errored character, cleared by an LSR read when none is left)
  bool thre_pending_ = false;      // the THR-empty interrupt latch
  bool timeout_pending_ = false;   // the character-timeout interrupt latch
  std::uint8_t msr_deltas_ = 0;    // MSR 3:0
  std::uint8_t msr_state_ = 0;     // MSR 7:4 as last sampled
  std::uint8_t modem_inputs_ = 0;  // the pins, as MSR 7:4
  std::uint8_t rbr_last_ = 0;

  // transmitter and receiver
  std::deque<std::uint8_t> tx_;
  bool tsr_busy_ = false;
  std::uint8_t tsr_data_ = 0;
  cycles tsr_end_ = 0;
  std::deque<rx_entry> rx_;
  cycles rx_activity_ = 0;  // the last character into or out of the RX FIFO (the timeout's start)

  // the host side
  std::deque<incoming> incoming_;  // by arrival time
  cycles host_free_ = 0;           // when the host's transmitter finishes its last character
  std::vector<uart_line_char> line_;
  std::uint64_t rx_overruns_ = 0, tx_overflows_ = 0, rx_lost_loopback_ = 0;
};

}  // namespace cpsdrive::board
