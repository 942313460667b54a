// cpsdrive::board the SJA1000 model's register interface: decoding, read side effects, reset-mode-only
// registers, commands (sja1000_model.hpp). The protocol behind the registers is in
// sja1000_model_bus.cpp.
#include <algorithm>

#include "cpsdrive/board/sja1000_model.hpp"
#include "sja1000_bits.hpp"

namespace cpsdrive::board {

using namespace sja1000_bits;

sja1000_model::sja1000_model(std::uint8_t reg_shift, std::uint32_t can_hz, std::uint32_t cpu_hz)
    : shift_(reg_shift), can_hz_(can_hz), cpu_hz_(cpu_hz) {
  reset();
}

void sja1000_model::reset() {
  reset_mode_ = true;
  mode_ = 0;
  sleeping_ = false;
  ir_ = 0;
  ier_ = 0;
  btr0_ = btr1_ = ocr_ = 0;
  cdr_ = 0;  // BasicCAN: the firmware selects PeliCAN
  ewlr_ = 96;
  alc_ = ecc_ = 0;
  alc_held_ = ecc_held_ = false;
  filter_ = {};
  tx_buffer_.fill(0);
  fifo_.power_on();
  dos_ = false;
  counters_.set(0, 0);
  es_ = bs_ = passive_ = false;
  tx_requested_ = false;
  tcs_ = true;
  single_shot_ = self_reception_ = abort_requested_ = false;
  attempt_.reset();
  idle_at_ = now_;
  recovering_ = false;
  update_irq();
}

std::uint32_t sja1000_model::read(std::uint32_t offset, unsigned /*bytes*/) {
  const std::uint32_t stride_mask = (std::uint32_t{1} << shift_) - 1U;
  const std::uint32_t reg = offset >> shift_;
  if ((offset & stride_mask) != 0 || reg >= reg_count) {
    ++stats_.odd_accesses;
    return 0;
  }
  const std::uint8_t v = read_reg(reg);
  update_irq();
  return v;
}

void sja1000_model::write(std::uint32_t offset, std::uint32_t value, unsigned /*bytes*/) {
  const std::uint32_t stride_mask = (std::uint32_t{1} << shift_) - 1U;
  const std::uint32_t reg = offset >> shift_;
  if ((offset & stride_mask) != 0 || reg >= reg_count) {
    ++stats_.odd_accesses;
    return;
  }
  write_reg(reg, static_cast<std::uint8_t>(value));
  update_irq();
}

std::uint8_t sja1000_model::read_reg(unsigned reg) {
  if (!pelican()) {
    // BasicCAN: only the control register's reset bit and CDR are modelled.
    if (reg == reg_mod) return reset_mode_ ? mod_rm : 0;
    if (reg == reg_cdr) return cdr_;
    ++stats_.odd_accesses;
    return 0;
  }
  if (reg >= reg_buffer && reg < reg_buffer + sja1000_buffer_bytes) {
    const unsigned i = reg - reg_buffer;
    if (!reset_mode_) return fifo_.window(i);
    if (i < 4) return filter_.code[i];
    if (i < 8) return filter_.mask[i - 4];
    return 0;
  }
  if (reg >= reg_rx_ram && reg < reg_tx_ram) return fifo_.ram(reg - reg_rx_ram);
  if (reg >= reg_tx_ram && reg < reg_tx_ram + sja1000_buffer_bytes) return tx_buffer_[reg - reg_tx_ram];
  switch (reg) {
    case reg_mod:
      return static_cast<std::uint8_t>((reset_mode_ ? mod_rm : 0U) | mode_ | (sleeping_ ? mod_sm : 0U));
    case reg_cmr:
      return 0;  // write only
    case reg_sr:
      return status();
    case reg_ir:
      return read_interrupts();
    case reg_ier:
      return ier_;
    case reg_btr0:
      return btr0_;
    case reg_btr1:
      return btr1_;
    case reg_ocr:
      return ocr_;
    case reg_alc:
      alc_held_ = false;  // reading re-arms the capture
      return alc_;
    case reg_ecc:
      ecc_held_ = false;
      return ecc_;
    case reg_ewlr:
      return ewlr_;
    case reg_rxerr:
      return static_cast<std::uint8_t>(std::min(counters_.rec(), 255U));
    case reg_txerr:
      return tx_error_register();
    case reg_rmc:
      return static_cast<std::uint8_t>(fifo_.messages());
    case reg_rbsa:
      return fifo_.start();
    case reg_cdr:
      return cdr_;
    default:
      return 0;
  }
}

void sja1000_model::write_reg(unsigned reg, std::uint8_t v) {
  if (!pelican()) {
    if (reg == reg_mod) {
      if ((v & mod_rm) != 0 && !reset_mode_) enter_reset_mode();
      if ((v & mod_rm) == 0 && reset_mode_) leave_reset_mode();
    } else if (reg == reg_cdr) {
      write_clock_divider(v);
    } else {
      ++stats_.odd_accesses;
    }
    return;
  }
  // Registers only reset mode may change: refused (and counted) in operating mode.
  const auto reset_only = [&](auto&& apply) {
    if (reset_mode_) {
      apply();
    } else {
      ++stats_.refused_writes;
    }
  };
  if (reg >= reg_buffer && reg < reg_buffer + sja1000_buffer_bytes) {
    const unsigned i = reg - reg_buffer;
    if (reset_mode_) {
      if (i < 4) filter_.code[i] = v;
      if (i >= 4 && i < 8) filter_.mask[i - 4] = v;
    } else if (!tx_requested_) {
      tx_buffer_[i] = v;
    } else {
      ++stats_.refused_writes;  // the TX buffer is locked while a transmission is pending
    }
    return;
  }
  switch (reg) {
    case reg_mod:
      write_mode(v);
      break;
    case reg_cmr:
      command(v);
      break;
    case reg_ier:
      ier_ = v;
      break;
    case reg_btr0:
      reset_only([&] { btr0_ = v; });
      break;
    case reg_btr1:
      reset_only([&] { btr1_ = v; });
      break;
    case reg_ocr:
      reset_only([&] { ocr_ = v; });
      break;
    case reg_ewlr:
      reset_only([&] { ewlr_ = v; });
      break;
    case reg_rxerr:
      // While bus-off is valid, writing RXERR has no effect.
      reset_only([&] {
        if (!bs_) counters_.set(counters_.tec(), v);
      });
      break;
    case reg_txerr:
      reset_only([&] {
        // 0..254 during bus-off clears the bus-off flag (one bus-free time after RM is cleared);
        // 255 makes leaving reset mode a CPU-forced bus-off (leave_reset_mode).
        if (bs_ && v < 255) bs_ = false;
        counters_.set(v, counters_.rec());
      });
      break;
    case reg_rbsa:
      reset_only([&] { fifo_.set_start(static_cast<std::uint8_t>(v & 0x3FU)); });
      break;
    case reg_cdr:
      write_clock_divider(v);
      break;
    default:
      break;  // read-only, reserved and RAM addresses
  }
}

std::uint8_t sja1000_model::status() const noexcept {
  // Both TS and RS set: waiting for the bus to become idle (in reset mode, after leaving it, during
  // bus-off recovery).
  const bool waiting = reset_mode_ || recovering_ || now_ < idle_at_;
  const bool transmitting = attempt_ && attempt_->started;
  std::uint8_t sr = 0;
  if (bs_) sr |= sr_bs;
  if (es_) sr |= sr_es;
  if (waiting || transmitting) sr |= sr_ts;
  if (waiting) sr |= sr_rs;
  if (tcs_) sr |= sr_tcs;
  if (!tx_requested_) sr |= sr_tbs;
  if (dos_) sr |= sr_dos;
  if (fifo_.messages() > 0) sr |= sr_rbs;
  return sr;
}

std::uint8_t sja1000_model::read_interrupts() {
  // Reading IR clears every bit except RI, which stays while frames are in the FIFO.
  const std::uint8_t v = static_cast<std::uint8_t>(ir_ | ri());
  ir_ = 0;
  return v;
}

std::uint8_t sja1000_model::tx_error_register() const noexcept {
  if (recovering_) {
    // TXERR counts the bus-free sequences down from 127: the recovery's progress.
    const cycles sequence = bit_cycles(bus_free_bits);
    const cycles done = (now_ - recovery_start_) / sequence;
    return static_cast<std::uint8_t>(127U - std::min<cycles>(done, 127U));
  }
  return static_cast<std::uint8_t>(std::min(counters_.tec(), 255U));
}

void sja1000_model::write_mode(std::uint8_t v) {
  const bool was_reset = reset_mode_;
  if (was_reset) {
    mode_ = static_cast<std::uint8_t>(v & mod_reset_only);
    filter_.single = (mode_ & mod_afm) != 0;
  } else if ((v & mod_reset_only) != mode_) {
    ++stats_.refused_writes;
  }
  if ((v & mod_rm) != 0) {
    if (!was_reset) enter_reset_mode();
    return;
  }
  if (was_reset) leave_reset_mode();
  if (reset_mode_) return;  // leaving reset mode forced a bus-off
  if ((v & mod_sm) != 0) {
    if (!sleeping_) request_sleep();
  } else {
    sleeping_ = false;  // the CPU wakes the controller (no wake-up interrupt: no bus activity)
  }
}

void sja1000_model::write_clock_divider(std::uint8_t v) {
  if (reset_mode_) {
    cdr_ = static_cast<std::uint8_t>(v & ~cdr_reserved);
    return;
  }
  if (((v ^ cdr_) & cdr_reset_only) != 0) ++stats_.refused_writes;
  cdr_ = static_cast<std::uint8_t>((cdr_ & cdr_reset_only) | (v & ~cdr_reset_only & ~cdr_reserved));
}

void sja1000_model::command(std::uint8_t v) {
  if ((v & cmr_cdo) != 0) dos_ = false;
  if ((v & cmr_rrb) != 0) fifo_.release();
  const bool tr = (v & cmr_tr) != 0;
  const bool srr = (v & cmr_srr) != 0;
  const bool at = (v & cmr_at) != 0;
  if (tr || srr) {
    // TR with SRR ignores SRR; AT with either makes it a single shot (datasheet, CMR notes).
    request_transmission(srr && !tr, at);
  } else if (at) {
    abort_transmission();
  }
}

cycles sja1000_model::bit_cycles(std::uint64_t bits) const noexcept {
  const std::uint64_t osc = bits * bit_oscillator_cycles();
  return (osc * cpu_hz_ + can_hz_ - 1U) / can_hz_;
}

std::uint32_t sja1000_model::bit_oscillator_cycles() const noexcept {
  // tq = 2 * (BRP + 1) oscillator periods; a bit is SYNC (1 tq) + TSEG1 + 1 + TSEG2 + 1 tq.
  const std::uint32_t brp = btr0_ & 0x3FU;
  const std::uint32_t tseg1 = btr1_ & 0x0FU;
  const std::uint32_t tseg2 = (btr1_ >> 4) & 0x07U;
  return 2U * (brp + 1U) * (3U + tseg1 + tseg2);
}

}  // namespace cpsdrive::board
