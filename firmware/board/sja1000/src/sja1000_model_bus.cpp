// cpsdrive::board the SJA1000 model's protocol side: reset and operating mode, transmission attempts
// in bus time, reception into the RX FIFO, bus errors and the error states, bus-off and its recovery,
// sleep, the interrupt output (sja1000_model.hpp).
#include <algorithm>

#include "cpsdrive/board/sja1000_model.hpp"
#include "sja1000_bits.hpp"

namespace cpsdrive::board {

using namespace sja1000_bits;

namespace {

std::uint8_t tx_fault_code(can_tx_fault f) noexcept {
  return f == can_tx_fault::no_ack ? static_cast<std::uint8_t>(ecc_other | seg_ack_slot)
                                   : static_cast<std::uint8_t>(ecc_bit | seg_data_field);
}

std::uint8_t rx_fault_code(can_rx_fault f) noexcept {
  switch (f) {
    case can_rx_fault::crc:
      return static_cast<std::uint8_t>(ecc_other | ecc_rx | seg_crc_sequence);
    case can_rx_fault::stuff:
      return static_cast<std::uint8_t>(ecc_stuff | ecc_rx | seg_data_field);
    case can_rx_fault::form:
      break;
  }
  return static_cast<std::uint8_t>(ecc_form | ecc_rx | seg_crc_delimiter);
}

}  // namespace

// ---------------------------------------------------------------- time

void sja1000_model::advance_to(cycles now) {
  // Events in time order, each at its own time, so what one starts (a retransmission, the bus
  // becoming free after a recovery) is itself processed before `now` if it is due.
  for (cycles e = internal_next_event(); e != never && e <= now; e = internal_next_event()) {
    now_ = std::max(now_, e);
    if (recovering_ && recovery_end_ == e) {
      finish_recovery();
    } else if (attempt_ && !attempt_->started) {
      begin_attempt();
    } else {
      finish_attempt();
    }
  }
  now_ = std::max(now_, now);
  update_irq();
}

cycles sja1000_model::next_event() const {
  return internal_next_event();
}

cycles sja1000_model::internal_next_event() const noexcept {
  cycles e = never;
  if (recovering_) e = recovery_end_;
  if (attempt_) e = std::min(e, attempt_->started ? attempt_->end : attempt_->start);
  return e;
}

// ---------------------------------------------------------------- modes

void sja1000_model::enter_reset_mode() {
  reset_mode_ = true;
  sleeping_ = false;
  if (tx_requested_) {
    // The pending request is dropped: TBS released, TCS stays 0 (not completed).
    tx_requested_ = false;
    ++stats_.tx_dropped;
  }
  attempt_.reset();
  single_shot_ = self_reception_ = abort_requested_ = false;
  fifo_.clear();
  dos_ = false;
  if (recovering_) {
    // Recovery interrupted: it starts again from the beginning when RM is cleared again.
    recovering_ = false;
    counters_.set(127, 0);
  }
}

void sja1000_model::leave_reset_mode() {
  reset_mode_ = false;
  if (bs_) {
    // Bus-off recovery: 128 occurrences of 11 consecutive recessive bits (the bus is assumed quiet).
    recovering_ = true;
    recovery_start_ = now_;
    recovery_end_ = now_ + bit_cycles(std::uint64_t{recovery_sequences} * bus_free_bits);
    idle_at_ = recovery_end_;
    return;
  }
  idle_at_ = now_ + bit_cycles(bus_free_bits);
  if (counters_.tec() == 255) {
    // CPU-forced bus-off: handled as if bus errors had caused it, reset mode entered again.
    enter_bus_off();
    return;
  }
  // Status and interrupts follow counters and EWLR written in reset mode only now.
  update_error_state();
}

void sja1000_model::enter_bus_off() {
  ++stats_.bus_off;
  bs_ = true;
  es_ = true;
  counters_.set(127, 0);
  enter_reset_mode();
  raise(ir_ei);
}

void sja1000_model::finish_recovery() {
  recovering_ = false;
  bs_ = false;
  es_ = false;
  passive_ = false;
  counters_.set(0, 0);
  ++stats_.recoveries;
  raise(ir_ei);
}

void sja1000_model::request_sleep() {
  // Refused with a wake-up interrupt while the controller is busy or an interrupt is pending.
  if (tx_requested_ || (ir_ | ri()) != 0) {
    raise(ir_wui);
    return;
  }
  sleeping_ = true;
}

// ---------------------------------------------------------------- transmission

void sja1000_model::request_transmission(bool self_reception, bool single_shot) {
  if (reset_mode_ || (mode_ & mod_lom) != 0 || tx_requested_) {
    ++stats_.tx_refused;
    return;
  }
  sleeping_ = false;
  tx_requested_ = true;
  tcs_ = false;
  self_reception_ = self_reception;
  single_shot_ = single_shot;
  abort_requested_ = false;
  tx_frame_ = decode_tx_buffer(tx_buffer_);
  schedule_attempt(now_);
}

void sja1000_model::abort_transmission() {
  if (!tx_requested_) return;
  if (attempt_ && !attempt_->started) {
    // Not on the bus yet: cancelled at once.
    attempt_.reset();
    ++stats_.tx_aborted;
    release_tx_buffer();
    return;
  }
  abort_requested_ = true;  // the attempt on the bus finishes; no retransmission after it
}

void sja1000_model::schedule_attempt(cycles from) {
  attempt a;
  a.start = std::max(from, idle_at_);
  attempt_ = a;
  if (a.start <= now_) begin_attempt();
}

void sja1000_model::begin_attempt() {
  attempt& a = *attempt_;
  a.started = true;
  std::uint64_t bits = wire_bits(tx_frame_);
  if (arbitration_bit_) {
    // The winner's frame occupies the bus for its whole length.
    a.result = outcome::lost;
    bits = wire_bits(arbitration_winner_);
  } else if (tx_faults_ > 0) {
    --tx_faults_;
    a.fault = tx_fault_;
    if (tx_fault_ == can_tx_fault::no_ack && (mode_ & mod_stm) != 0) {
      a.result = outcome::sent;  // self test mode needs no acknowledge
    } else {
      a.result = outcome::error;
      bits = (tx_fault_ == can_tx_fault::no_ack ? bits_to_ack_slot(tx_frame_) : bit_error_at) +
             error_frame_bits + (passive_ ? suspend_bits : 0U);
    }
  }
  a.end = a.start + bit_cycles(bits);
}

void sja1000_model::finish_attempt() {
  const attempt a = *attempt_;
  attempt_.reset();
  switch (a.result) {
    case outcome::sent: {
      ++stats_.frames_sent;
      counters_.tx_success();
      fw::can_frame out{};
      if (to_fw_frame(tx_frame_, &out)) {
        if (wire_ != nullptr) wire_->transmit(out, a.end);
      } else {
        ++stats_.not_on_wire;
      }
      if (self_reception_) receive(tx_frame_, true);
      tcs_ = true;
      release_tx_buffer();
      update_error_state();
      return;
    }
    case outcome::error:
      ++stats_.tx_errors;
      counters_.tx_error(a.fault == can_tx_fault::no_ack);
      bus_error(tx_fault_code(a.fault));
      update_error_state();
      if (bs_) return;  // bus-off dropped the request
      break;
    case outcome::lost:
      ++stats_.arbitration_lost;
      if (!alc_held_) {
        alc_ = static_cast<std::uint8_t>(*arbitration_bit_ & 0x1FU);
        alc_held_ = true;
      }
      arbitration_bit_.reset();
      raise(ir_ali);
      receive(arbitration_winner_, false);  // having lost, this node is a receiver of the winner
      break;
  }
  if (single_shot_ || abort_requested_) {
    ++stats_.tx_aborted;
    release_tx_buffer();  // TCS stays 0: not transmitted
    return;
  }
  schedule_attempt(a.end);
}

void sja1000_model::release_tx_buffer() {
  tx_requested_ = false;
  single_shot_ = self_reception_ = abort_requested_ = false;
  raise(ir_ti);  // TBS 0 -> 1
}

// ---------------------------------------------------------------- reception

void sja1000_model::deliver(const fw::can_frame& frame) {
  deliver(from_fw_frame(frame));
}

void sja1000_model::deliver(const sja1000_frame& frame) {
  if (sleeping_) {
    // Bus activity wakes the controller; the frame that woke it is not received.
    sleeping_ = false;
    raise(ir_wui);
    ++stats_.frames_missed;
    update_irq();
    return;
  }
  if (!pelican() || reset_mode_ || bs_ || recovering_ || now_ < idle_at_) {
    ++stats_.frames_missed;
    return;
  }
  if (rx_faults_ > 0) {
    --rx_faults_;
    ++stats_.rx_errors;
    if ((mode_ & mod_lom) == 0) counters_.rx_error();
    bus_error(rx_fault_code(rx_fault_));
    update_error_state();
    update_irq();
    return;
  }
  receive(frame, false);
  update_irq();
}

void sja1000_model::receive(const sja1000_frame& f, bool own) {
  // Listen only mode freezes the counters; the own frame of a self reception is not a reception.
  if (!own && (mode_ & mod_lom) == 0) counters_.rx_success();
  if (!sja1000_accepts(filter_, f)) {
    ++stats_.frames_filtered;
  } else {
    sja1000_buffer bytes;
    const unsigned n = encode_rx_layout(f, &bytes);
    if (fifo_.push(bytes, n)) {
      ++stats_.frames_received;
    } else {
      ++stats_.frames_overrun;
      if (!dos_) {
        dos_ = true;
        raise(ir_doi);  // on DOS 0 -> 1 only
      }
    }
  }
  update_error_state();
}

// ---------------------------------------------------------------- errors

void sja1000_model::fail_transmissions(unsigned n, can_tx_fault fault) {
  tx_faults_ = n;
  tx_fault_ = fault;
}

void sja1000_model::corrupt_receptions(unsigned n, can_rx_fault fault) {
  rx_faults_ = n;
  rx_fault_ = fault;
}

void sja1000_model::lose_arbitration(std::uint8_t alc_bit, const sja1000_frame& winner) {
  arbitration_bit_ = alc_bit;
  arbitration_winner_ = winner;
}

void sja1000_model::bus_error(std::uint8_t ecc) {
  if (!ecc_held_) {
    ecc_ = ecc;
    ecc_held_ = true;
  }
  raise(ir_bei);
}

void sja1000_model::update_error_state() {
  if (reset_mode_ || bs_) return;
  if (counters_.bus_off()) {
    enter_bus_off();
    return;
  }
  const bool es = counters_.warning(ewlr_);
  if (es != es_) {
    es_ = es;
    raise(ir_ei);
  }
  const bool passive = counters_.passive();
  if (passive != passive_) {
    passive_ = passive;
    raise(ir_epi);
  }
}

// ---------------------------------------------------------------- interrupt output

std::uint8_t sja1000_model::ri() const noexcept {
  return ((ier_ & ir_ri) != 0 && fifo_.messages() > 0) ? ir_ri : 0;
}

void sja1000_model::raise(std::uint8_t ir_bit) noexcept {
  // An interrupt bit is only set when its enable bit is set; IER does not mask bits already set.
  if ((ier_ & ir_bit) != 0) ir_ = static_cast<std::uint8_t>(ir_ | ir_bit);
}

void sja1000_model::update_irq() noexcept {
  irq_.set((ir_ | ri()) != 0);
}

}  // namespace cpsdrive::board
