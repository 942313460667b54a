// cpsdrive::board the rv32 core's hart: stepping, time, traps, wfi and the memory path
// (rv32_core.hpp). Instruction semantics are in rv32_execute.cpp, the CSRs in rv32_csr.cpp.
#include "cpsdrive/board/rv32_core.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

#include "cpsdrive/board/rv32_rvc.hpp"

namespace cpsdrive::board {

std::uint64_t rv32_stats::traps(std::uint32_t mcause) const noexcept {
  if (mcause == rv32::machine_external_interrupt) return external_interrupts;
  if ((mcause & rv32::interrupt_bit) != 0 || mcause >= exceptions.size()) return 0;
  return exceptions[mcause];
}

rv32_core::rv32_core(board_bus& bus, rv32_timing timing)
    : bus_(bus), timing_(timing), compressed_(rv32::compressed_table()) {
  reset(0);
}

void rv32_core::stop_on_finish(test_finisher& finisher) {
  finisher.on_finish([this](const test_finisher&) { request_halt(halt_reason::finisher); });
}

void rv32_core::reset(std::uint32_t pc) {
  x_.fill(0);
  pc_ = pc & ~1u;
  mstatus_ = mie_ = mtvec_ = mscratch_ = mepc_ = mcause_ = mtval_ = 0;
  instret_ = cycles_ = minstret_offset_ = mcycle_offset_ = 0;
  minstret_written_ = mcycle_written_ = false;
  time_ = bus_.now();
  extra_cycles_ = 0;
  asleep_ = entered_trap_ = handler_first_ = trapped_ = false;
  halt_ = halt_reason::none;
  stats_ = {};
}

void rv32_core::set_reg(unsigned i, std::uint32_t value) noexcept {
  if ((i & 31u) != 0) x_[i & 31u] = value;
}

bool rv32_core::step() {
  if (halted()) return false;
  time_ = std::max(time_, bus_.now());
  step_once(never);
  sync_bus();
  return true;
}

std::uint64_t rv32_core::run(std::uint64_t max_instructions) {
  return run_loop(max_instructions, never);
}

std::uint64_t rv32_core::run_until(board::cycles t) {
  return run_loop(std::numeric_limits<std::uint64_t>::max(), t);
}

std::uint64_t rv32_core::run_loop(std::uint64_t max_instructions, board::cycles deadline) {
  // Nothing but this core moves board time while it runs, so the bus is only synchronised when a
  // model has an event due or is accessed (step_once, load, store) and once at the end.
  time_ = std::max(time_, bus_.now());
  const std::uint64_t start = instret_;
  while (!halted() && instret_ - start < max_instructions && time_ < deadline) step_once(deadline);
  sync_bus();
  return instret_ - start;
}

void rv32_core::step_once(board::cycles deadline) {
  // A model with an event due changes state (an interrupt line, say) at that time: bring the
  // models up to the core's time before the interrupt check, as an eager clock would have.
  if (time_ >= bus_.next_event()) sync_bus();
  if (asleep_) {
    if (!wake_pending()) {
      sleep(deadline);
      return;
    }
    asleep_ = false;
  }
  handler_first_ = entered_trap_;
  entered_trap_ = false;
  if (interrupt_due()) {
    // The interrupt is taken between two instructions: mepc is the next one, nothing retires, and
    // the redirect costs one cycle.
    take_trap(rv32::machine_external_interrupt, 0);
    spend(1);
    return;
  }
  trapped_ = false;
  extra_cycles_ = 0;
  std::uint32_t insn = 0, length = 0;
  if (!fetch(&insn, &length)) {
    if (trapped_) spend(1 + extra_cycles_);
    return;
  }
  std::uint32_t raw = insn;
  if (length == 2) {
    insn = compressed_[raw];
    if (insn == 0) {
      raise(rv32::illegal_instruction, raw);
      if (trapped_) spend(1);
      return;
    }
  }
  if (execute(insn, raw, length)) {
    retire();
  } else if (trapped_) {
    spend(1 +
          extra_cycles_);  // a trapping instruction takes its cycle (and its bus access) but does not retire
  }
  // else: halted at an ebreak, which neither retires nor takes time
}

void rv32_core::retire() {
  ++instret_;
  spend(1 + extra_cycles_);
  // A CSR write to a counter is done instead of that instruction's increment.
  if (minstret_written_) {
    minstret_offset_ = minstret_value_ - instret_;
    minstret_written_ = false;
  }
  if (mcycle_written_) {
    mcycle_offset_ = mcycle_value_ - cycles_;
    mcycle_written_ = false;
  }
}

void rv32_core::raise(std::uint32_t cause, std::uint32_t tval) {
  trapped_ = true;
  if (cause < stats_.exceptions.size()) ++stats_.exceptions[cause];
  if (handler_first_) {
    // The handler's first instruction faults (mtvec points at nothing, or at garbage): every
    // further step would trap there again. Stop with the first trap's mepc/mcause/mtval intact.
    halt_ = halt_reason::double_fault;
    return;
  }
  take_trap(cause, tval);
}

void rv32_core::take_trap(std::uint32_t cause, std::uint32_t tval) {
  // Privileged spec 1.12, 3.1.6.1 and 3.3.1: MPIE <- MIE, MIE <- 0, MPP <- M (hard-wired), then
  // mepc, mcause, mtval and the vector.
  mstatus_ = (mstatus_ & rv32::mstatus_mie) != 0 ? rv32::mstatus_mpie : 0u;
  mepc_ = pc_;
  mcause_ = cause;
  mtval_ = tval;
  const std::uint32_t base = mtvec_ & ~3u;
  const bool vectored = (mtvec_ & 1u) != 0 && (cause & rv32::interrupt_bit) != 0;
  pc_ = vectored ? base + 4u * (cause & ~rv32::interrupt_bit) : base;
  if (cause == rv32::machine_external_interrupt) ++stats_.external_interrupts;
  entered_trap_ = true;
}

bool rv32_core::interrupt_due() const noexcept {
  return (mstatus_ & rv32::mstatus_mie) != 0 && (mie_ & rv32::mie_meie) != 0 && external_ != nullptr &&
         external_->level();
}

bool rv32_core::wake_pending() const noexcept {
  // wfi resumes on any interrupt pending and enabled in mie, whether or not mstatus.MIE is set.
  return (mie_ & rv32::mie_meie) != 0 && external_ != nullptr && external_->level();
}

void rv32_core::sleep(board::cycles deadline) {
  // Skip straight to the next model event (the only time an interrupt can appear), the sleep's
  // bound or the caller's deadline, whichever is first; at least one cycle so time always moves.
  board::cycles target = std::min({bus_.next_event(), sleep_until_, deadline});
  target = std::max(target, time_ + 1);
  const board::cycles slept = target - time_;
  spend(slept);
  stats_.sleep_cycles += slept;
  sync_bus();
  if (wake_pending()) {
    asleep_ = false;
  } else if (time_ >= sleep_until_) {
    asleep_ = false;  // the bound: wfi may return early, firmware loops around it
    ++stats_.wfi_timeouts;
  }
}

const rv32_core::memory_window* rv32_core::memory_at(std::uint32_t addr, unsigned bytes) {
  auto fits = [addr, bytes](const memory_window& w) {
    const std::uint32_t off = addr - w.base;
    return off < w.size && w.size - off >= bytes;
  };
  if (last_window_ && fits(*last_window_)) return last_window_;
  for (unsigned i = 0; i < window_count_; ++i) {
    if (fits(windows_[i])) return last_window_ = &windows_[i];
  }
  // Not seen yet: let the bus decode it. Only a memory_region may be read around the bus, and
  // only as far as the bus's window for it reaches (a window may be smaller than the region).
  std::uint32_t off = 0;
  auto* region = dynamic_cast<memory_region*>(bus_.find(addr, &off));
  if (!region || window_count_ == windows_.size()) return nullptr;
  const std::uint32_t base = addr - off;
  const std::uint32_t size = region->size();
  std::uint32_t last_off = 0;
  if (size == 0 || bus_.find(base + (size - 1), &last_off) != region || last_off != size - 1) return nullptr;
  memory_window& w = windows_[window_count_++];
  w = {base, size, region->contents().data(), region};
  last_window_ = &w;
  return fits(w) ? &w : nullptr;
}

namespace {
std::uint32_t little_endian(const std::uint8_t* p, unsigned bytes) {
  if constexpr (std::endian::native == std::endian::little) {
    if (bytes == 4) {  // one load instead of four on the hot fetch path
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
  std::uint32_t v = 0;
  for (unsigned i = 0; i < bytes; ++i) v |= std::uint32_t{p[i]} << (8 * i);
  return v;
}
}  // namespace

bool rv32_core::fetch(std::uint32_t* insn, std::uint32_t* length) {
  // The common case first: the whole word inside the memory the last fetch came from.
  if (fetch_window_ != nullptr) {
    const std::uint32_t off = pc_ - fetch_window_->base;
    if (off < fetch_window_->size && fetch_window_->size - off >= 4) {
      const std::uint32_t word = little_endian(fetch_window_->bytes + off, 4);
      const bool full = (word & 3u) == 3u;
      *insn = full ? word : word & 0xFFFFu;
      *length = full ? 4 : 2;
      return true;
    }
  }
  return fetch_parcels(insn, length);
}

bool rv32_core::fetch_parcels(std::uint32_t* insn, std::uint32_t* length) {
  // Two 16-bit parcels: a compressed instruction needs only the first, and a 32-bit one may end in
  // unmapped memory, which faults with mtval = the address of the missing parcel.
  std::uint32_t lo = 0;
  if (const memory_window* w = memory_at(pc_, 2)) {
    fetch_window_ = w;
    lo = little_endian(w->bytes + (pc_ - w->base), 2);
  } else {
    sync_bus();
    ++stats_.mmio_reads;
    if (!bus_.read(pc_, 2, &lo)) {
      raise(rv32::instruction_access_fault, pc_);
      return false;
    }
  }
  if ((lo & 3u) != 3u) {
    *insn = lo;
    *length = 2;
    return true;
  }
  std::uint32_t hi = 0;
  const std::uint32_t next = pc_ + 2;
  if (const memory_window* w = memory_at(next, 2)) {
    hi = little_endian(w->bytes + (next - w->base), 2);
  } else {
    sync_bus();
    ++stats_.mmio_reads;
    if (!bus_.read(next, 2, &hi)) {
      raise(rv32::instruction_access_fault, next);
      return false;
    }
  }
  *insn = lo | (hi << 16);
  *length = 4;
  return true;
}

bool rv32_core::load(std::uint32_t addr, unsigned bytes, std::uint32_t* value) {
  if ((addr & (bytes - 1)) != 0) {
    raise(rv32::load_misaligned, addr);
    return false;
  }
  if (const memory_window* w = memory_at(addr, bytes)) {
    *value = little_endian(w->bytes + (addr - w->base), bytes);
    extra_cycles_ += timing_.memory_wait;
    return true;
  }
  sync_bus();
  ++stats_.mmio_reads;
  extra_cycles_ += timing_.mmio_wait;
  if (!bus_.read(addr, bytes, value)) {
    raise(rv32::load_access_fault, addr);
    return false;
  }
  return true;
}

bool rv32_core::store(std::uint32_t addr, std::uint32_t value, unsigned bytes) {
  if ((addr & (bytes - 1)) != 0) {
    raise(rv32::store_misaligned, addr);
    return false;
  }
  if (const memory_window* w = memory_at(addr, bytes)) {
    w->region->write(addr - w->base, value, bytes);  // a read-only region refuses and counts it
    extra_cycles_ += timing_.memory_wait;
    return true;
  }
  sync_bus();
  ++stats_.mmio_writes;
  extra_cycles_ += timing_.mmio_wait;
  if (!bus_.write(addr, value, bytes)) {
    raise(rv32::store_access_fault, addr);
    return false;
  }
  return true;
}

}  // namespace cpsdrive::board
