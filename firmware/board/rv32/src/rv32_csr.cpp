// cpsdrive::board the rv32 core's control and status registers (machine mode only, privileged
// spec 1.12): which exist, what reads back (WARL fields), and the counters.
#include <cstdint>

#include "cpsdrive/board/rv32_core.hpp"

namespace cpsdrive::board {
namespace {
constexpr std::uint32_t lo(std::uint64_t v) {
  return static_cast<std::uint32_t>(v);
}
constexpr std::uint32_t hi(std::uint64_t v) {
  return static_cast<std::uint32_t>(v >> 32);
}
constexpr bool in(std::uint16_t n, std::uint16_t first, std::uint16_t last) {
  return n >= first && n <= last;
}
}  // namespace

bool rv32_core::csr_read(std::uint16_t n, std::uint32_t* v) const {
  namespace c = rv32::csr;
  const std::uint64_t mcycle = cycles_ + mcycle_offset_;
  const std::uint64_t minstret = instret_ + minstret_offset_;
  switch (n) {
    case c::mstatus:
      *v = (mstatus_ & (rv32::mstatus_mie | rv32::mstatus_mpie)) | rv32::mstatus_mpp;
      return true;
    case c::mstatush:
      *v = 0;
      return true;  // little-endian only: MBE = 0
    case c::misa:
      *v = rv32::misa_value;
      return true;
    case c::mie:
      *v = mie_;
      return true;
    case c::mtvec:
      *v = mtvec_;
      return true;
    case c::mscratch:
      *v = mscratch_;
      return true;
    case c::mepc:
      *v = mepc_;
      return true;
    case c::mcause:
      *v = mcause_;
      return true;
    case c::mtval:
      *v = mtval_;
      return true;
    case c::mip:
      *v = (external_ != nullptr && external_->level()) ? rv32::mip_meip : 0u;
      return true;
    case c::mcycle:
    case c::cycle:
      *v = lo(mcycle);
      return true;
    case c::mcycleh:
    case c::cycleh:
      *v = hi(mcycle);
      return true;
    case c::minstret:
    case c::instret:
      *v = lo(minstret);
      return true;
    case c::minstreth:
    case c::instreth:
      *v = hi(minstret);
      return true;
    case c::time:
      *v = lo(time_);
      return true;  // board time: CPU cycles at 100 MHz since power-on
    case c::timeh:
      *v = hi(time_);
      return true;
    case c::mvendorid:
    case c::marchid:
    case c::mimpid:
    case c::mhartid:
    case c::mconfigptr:
      *v = 0;
      return true;
    default:
      break;
  }
  // The event counters the specification requires to exist, hard-wired to zero here.
  if (in(n, c::mhpmevent3, c::mhpmevent31) || in(n, c::mhpmcounter3, c::mhpmcounter31) ||
      in(n, c::mhpmcounter3h, c::mhpmcounter31h) || in(n, c::hpmcounter3, c::hpmcounter31) ||
      in(n, c::hpmcounter3h, c::hpmcounter31h)) {
    *v = 0;
    return true;
  }
  return false;  // medeleg/mideleg/mcounteren (no S or U mode), debug, custom, ...: not there
}

bool rv32_core::csr_write(std::uint16_t n, std::uint32_t v, bool by_instruction) {
  namespace c = rv32::csr;
  std::uint32_t ignored = 0;
  if (rv32::csr::read_only(n) || !csr_read(n, &ignored)) return false;
  const std::uint64_t mcycle = cycles_ + mcycle_offset_;
  const std::uint64_t minstret = instret_ + minstret_offset_;
  auto set_mcycle = [&](std::uint64_t value) {
    if (by_instruction) {
      mcycle_written_ = true;
      mcycle_value_ = value;
    } else {
      mcycle_offset_ = value - cycles_;
    }
  };
  auto set_minstret = [&](std::uint64_t value) {
    if (by_instruction) {
      minstret_written_ = true;
      minstret_value_ = value;
    } else {
      minstret_offset_ = value - instret_;
    }
  };
  switch (n) {
    case c::mstatus:
      mstatus_ = v & (rv32::mstatus_mie | rv32::mstatus_mpie);
      break;
    case c::mie:
      mie_ = v & rv32::mie_meie;
      break;  // the only interrupt there is
    // Direct (0) or vectored (1); the reserved modes 2 and 3 read back as 0 and 1 (WARL).
    case c::mtvec:
      mtvec_ = v & ~2u;
      break;
    case c::mscratch:
      mscratch_ = v;
      break;
    case c::mepc:
      mepc_ = v & ~1u;
      break;  // IALIGN = 16 with C
    case c::mcause:
      mcause_ = v;
      break;
    case c::mtval:
      mtval_ = v;
      break;
    case c::mcycle:
      set_mcycle((mcycle & ~std::uint64_t{0xFFFFFFFFu}) | v);
      break;
    case c::mcycleh:
      set_mcycle((std::uint64_t{v} << 32) | lo(mcycle));
      break;
    case c::minstret:
      set_minstret((minstret & ~std::uint64_t{0xFFFFFFFFu}) | v);
      break;
    case c::minstreth:
      set_minstret((std::uint64_t{v} << 32) | lo(minstret));
      break;
    default:
      break;  // misa, mstatush, mip and the event counters: writable, nothing changes (WARL)
  }
  return true;
}

bool rv32_core::read_csr(std::uint16_t number, std::uint32_t* value) const {
  return csr_read(number, value);
}

bool rv32_core::write_csr(std::uint16_t number, std::uint32_t value) {
  return csr_write(number, value, false);
}

}  // namespace cpsdrive::board
