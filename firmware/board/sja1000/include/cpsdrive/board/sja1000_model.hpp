// cpsdrive::board the emulated board's CAN controller: an NXP (Philips) SJA1000 in PeliCAN mode, the
// register map of the OpenCores CAN protocol controller that FPGA designs use as soft CAN IP.
// Modelled from the SJA1000 datasheet (2000 Jan 04); docs/firmware-sja1000.md lists what is simplified.
//
// Registers are bytes at CAN address << reg_shift (the board: shift 2, 32-bit accesses, only the low
// byte carries data). After power-on the controller is in reset mode and, as the real part, in
// BasicCAN mode: the firmware sets CDR bit 7 (in reset mode) to select PeliCAN. BasicCAN itself is not
// modelled (only its reset bit and CDR answer).
//
// The bus side: the frames the controller sends go to a can_wire (the emulated bus) when their last
// bit has left, and frames from the bus arrive through deliver(). Bus time follows the bit timing
// that BTR0/BTR1 set at the oscillator frequency (fw::board::can_hz): a transmission takes its frame's
// bit count (cpsdrive/fw/can_bits.h) times the bit time. Faults are injected from the host side
// (fail_transmissions, corrupt_receptions, lose_arbitration) and move the error counters by the CAN
// fault confinement rules (can_fault_confinement.hpp), through error warning, error passive and
// bus-off, with the datasheet's bus-off recovery (128 x 11 recessive bits after the CPU clears RM).
#pragma once

#include <cstdint>
#include <optional>

#include "cpsdrive/board/can_fault_confinement.hpp"
#include "cpsdrive/board/peripheral.hpp"
#include "cpsdrive/board/sja1000_acceptance.hpp"
#include "cpsdrive/board/sja1000_frame.hpp"
#include "cpsdrive/board/sja1000_rx_fifo.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/can_frame.h"

namespace cpsdrive::board {

// The bus a CAN controller model transmits onto (the host side implements it: a bridge to a host
// bus, a test's recorder). `when` is the board time at which the frame's last bit left the wire.
struct can_wire {
  virtual ~can_wire() = default;
  virtual void transmit(const fw::can_frame& frame, cycles when) = 0;
};

// What goes wrong on the next transmissions: nobody acknowledges (the usual fault of a node alone on
// the bus or with a broken cable), or the transmitter reads back a bit it did not send.
enum class can_tx_fault { no_ack, bit_error };
// What goes wrong on the next receptions.
enum class can_rx_fault { crc, stuff, form };

struct sja1000_model_stats {
  std::uint64_t frames_sent = 0;      // transmissions completed
  std::uint64_t not_on_wire = 0;      // of those, extended or remote frames the emulated bus cannot carry
  std::uint64_t frames_received = 0;  // stored in the RX FIFO (self-received frames included)
  std::uint64_t frames_filtered = 0;  // rejected by the acceptance filter
  std::uint64_t frames_overrun = 0;   // accepted but lost: no room in the RX FIFO (data overrun)
  std::uint64_t frames_missed = 0;    // arrived while the controller could not receive (reset mode,
                                      // bus-off, waiting for bus idle, asleep, BasicCAN)
  std::uint64_t tx_errors = 0;        // failed transmission attempts
  std::uint64_t rx_errors = 0;        // corrupted receptions
  std::uint64_t arbitration_lost = 0;
  std::uint64_t bus_off = 0;         // bus-off events
  std::uint64_t recoveries = 0;      // completed bus-off recoveries
  std::uint64_t tx_dropped = 0;      // requests dropped by entering reset mode or bus-off
  std::uint64_t tx_aborted = 0;      // requests ended by the abort command (or single shot) unsent
  std::uint64_t tx_refused = 0;      // TR/SRR in reset mode, in listen only mode, or while one is pending
  std::uint64_t refused_writes = 0;  // reset-mode-only registers written in operating mode, the TX
                                     // buffer written while locked
  std::uint64_t odd_accesses = 0;    // between registers, beyond CAN address 127, BasicCAN registers
};

class sja1000_model final : public peripheral {
 public:
  // PeliCAN CAN addresses (datasheet Table "PeliCAN address allocation").
  enum address : std::uint8_t {
    reg_mod = 0,
    reg_cmr = 1,
    reg_sr = 2,
    reg_ir = 3,
    reg_ier = 4,
    reg_btr0 = 6,
    reg_btr1 = 7,
    reg_ocr = 8,
    reg_alc = 11,
    reg_ecc = 12,
    reg_ewlr = 13,
    reg_rxerr = 14,
    reg_txerr = 15,
    reg_buffer =
        16,  // TX buffer (write) / RX window (read) in operating mode; ACR0..3, AMR0..3 in reset mode
    reg_rmc = 29,
    reg_rbsa = 30,
    reg_cdr = 31,
    reg_rx_ram = 32,  // the RX FIFO's 64 bytes
    reg_tx_ram = 96,  // the TX buffer's 13 bytes
    reg_count = 128,
  };

  explicit sja1000_model(std::uint8_t reg_shift = fw::board::can_reg_shift,
                         std::uint32_t can_hz = fw::board::can_hz, std::uint32_t cpu_hz = fw::board::cpu_hz);

  const char* name() const override { return "sja1000"; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  void reset() override;  // power-on values (statistics and injected faults stay)

  // The interrupt output (the datasheet's active-low INT, here active high): any IR bit set.
  const irq_line& irq() const noexcept { return irq_; }
  void attach_wire(can_wire* wire) noexcept { wire_ = wire; }

  // A frame from the bus, complete at the model's current time: received (and acceptance-filtered
  // into the RX FIFO) if the controller is receiving.
  void deliver(const fw::can_frame& frame);
  void deliver(const sja1000_frame& frame);

  // The next n transmission attempts fail (each retransmission is an attempt).
  void fail_transmissions(unsigned n, can_tx_fault fault = can_tx_fault::no_ack);
  // The next n frames delivered are received with an error (not stored).
  void corrupt_receptions(unsigned n, can_rx_fault fault = can_rx_fault::crc);
  // The next transmission attempt loses arbitration at ALC bit number `alc_bit` (0 = ID.28 .. 31 = RTR)
  // to `winner`, which this controller then receives; its own frame follows when the bus is free.
  void lose_arbitration(std::uint8_t alc_bit, const sja1000_frame& winner);

  // Board time of `bits` bit times at the current BTR0/BTR1 (rounded up to whole CPU cycles).
  cycles bit_cycles(std::uint64_t bits) const noexcept;
  // Oscillator cycles per bit: 2 * (BRP + 1) * (3 + TSEG1 + TSEG2).
  std::uint32_t bit_oscillator_cycles() const noexcept;

  const sja1000_model_stats& stats() const noexcept { return stats_; }
  bool in_reset_mode() const noexcept { return reset_mode_; }
  bool pelican() const noexcept { return (cdr_ & 0x80U) != 0; }

 private:
  enum class outcome { sent, error, lost };
  struct attempt {
    cycles start = 0;
    bool started = false;
    cycles end = 0;
    outcome result = outcome::sent;
    can_tx_fault fault = can_tx_fault::no_ack;
  };

  // registers (sja1000_model.cpp)
  std::uint8_t read_reg(unsigned reg);
  void write_reg(unsigned reg, std::uint8_t v);
  std::uint8_t status() const noexcept;
  std::uint8_t read_interrupts();
  std::uint8_t tx_error_register() const noexcept;
  void write_mode(std::uint8_t v);
  void write_clock_divider(std::uint8_t v);
  void command(std::uint8_t v);

  // protocol and time (sja1000_model_bus.cpp)
  void enter_reset_mode();
  void leave_reset_mode();
  void enter_bus_off();
  void finish_recovery();
  void request_transmission(bool self_reception, bool single_shot);
  void abort_transmission();
  void schedule_attempt(cycles from);
  void begin_attempt();
  void finish_attempt();
  void release_tx_buffer();
  void receive(const sja1000_frame& f, bool own);
  void bus_error(std::uint8_t ecc);
  void update_error_state();
  void request_sleep();
  void raise(std::uint8_t ir_bit) noexcept;
  void update_irq() noexcept;
  std::uint8_t ri() const noexcept;
  cycles internal_next_event() const noexcept;

  std::uint8_t shift_;
  std::uint32_t can_hz_;
  std::uint32_t cpu_hz_;

  // register state
  bool reset_mode_ = true;
  std::uint8_t mode_ = 0;  // MOD.LOM | MOD.STM | MOD.AFM
  bool sleeping_ = false;  // MOD.SM
  std::uint8_t ir_ = 0;    // latched interrupt bits; RI is not latched, it follows the FIFO
  std::uint8_t ier_ = 0;
  std::uint8_t btr0_ = 0;
  std::uint8_t btr1_ = 0;
  std::uint8_t ocr_ = 0;
  std::uint8_t cdr_ = 0;
  std::uint8_t ewlr_ = 96;
  std::uint8_t alc_ = 0;
  std::uint8_t ecc_ = 0;
  bool alc_held_ = false;  // a capture waits to be read; later events do not overwrite it
  bool ecc_held_ = false;
  sja1000_acceptance filter_;
  sja1000_buffer tx_buffer_{};
  sja1000_rx_fifo fifo_;
  bool dos_ = false;

  // error state as SR and IR report it
  can_fault_confinement counters_;
  bool es_ = false;
  bool bs_ = false;
  bool passive_ = false;

  // transmission
  bool tx_requested_ = false;  // TBS = 0
  bool tcs_ = true;
  bool single_shot_ = false;
  bool self_reception_ = false;
  bool abort_requested_ = false;
  sja1000_frame tx_frame_;
  std::optional<attempt> attempt_;

  // the bus as this node sees it
  cycles idle_at_ = 0;  // bus-free (11 recessive bits) detected from here on
  bool recovering_ = false;
  cycles recovery_start_ = 0;
  cycles recovery_end_ = 0;

  // injected faults
  unsigned tx_faults_ = 0;
  can_tx_fault tx_fault_ = can_tx_fault::no_ack;
  unsigned rx_faults_ = 0;
  can_rx_fault rx_fault_ = can_rx_fault::crc;
  std::optional<std::uint8_t> arbitration_bit_;
  sja1000_frame arbitration_winner_;

  irq_line irq_;
  can_wire* wire_ = nullptr;
  sja1000_model_stats stats_;
};

}  // namespace cpsdrive::board
