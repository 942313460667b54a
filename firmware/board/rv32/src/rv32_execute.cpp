// cpsdrive::board the semantics of RV32I and M, and the SYSTEM instructions (ecall, ebreak, mret,
// wfi), as the unprivileged specification 20191213 and the privileged 1.12 define them. Compressed
// instructions arrive here already expanded (rv32_rvc.cpp) with their own length.
#include <cstdint>
#include <limits>

#include "cpsdrive/board/rv32_core.hpp"

namespace cpsdrive::board {
namespace {

constexpr std::uint32_t imm_i(std::uint32_t in) {
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(in) >> 20);
}
constexpr std::uint32_t imm_s(std::uint32_t in) {
  return (static_cast<std::uint32_t>(static_cast<std::int32_t>(in) >> 20) & ~31u) | ((in >> 7) & 31u);
}
constexpr std::uint32_t imm_b(std::uint32_t in) {
  const std::uint32_t sign = static_cast<std::uint32_t>(static_cast<std::int32_t>(in) >> 31);
  return (sign << 12) | (((in >> 7) & 1u) << 11) | (((in >> 25) & 0x3Fu) << 5) | (((in >> 8) & 0xFu) << 1);
}
constexpr std::uint32_t imm_j(std::uint32_t in) {
  const std::uint32_t sign = static_cast<std::uint32_t>(static_cast<std::int32_t>(in) >> 31);
  return (sign << 20) | (in & 0xFF000u) | (((in >> 20) & 1u) << 11) | (((in >> 21) & 0x3FFu) << 1);
}
constexpr std::int32_t s(std::uint32_t v) {
  return static_cast<std::int32_t>(v);
}
constexpr std::uint32_t u(std::int64_t v) {
  return static_cast<std::uint32_t>(v);
}

// M extension, with the results the specification defines where C++ would be undefined:
// division by zero gives all ones (quotient) and the dividend (remainder); INT_MIN / -1 gives
// INT_MIN and remainder 0.
std::uint32_t muldiv(std::uint32_t f3, std::uint32_t a, std::uint32_t b) {
  constexpr std::int32_t int_min = std::numeric_limits<std::int32_t>::min();
  switch (f3) {
    case 0:  // mul
      return a * b;
    case 1:  // mulh
      return u((std::int64_t{s(a)} * std::int64_t{s(b)}) >> 32);
    case 2:  // mulhsu: |a| <= 2^31 and b < 2^32, so the product fits in int64
      return u((std::int64_t{s(a)} * static_cast<std::int64_t>(b)) >> 32);
    case 3:  // mulhu
      return static_cast<std::uint32_t>((std::uint64_t{a} * std::uint64_t{b}) >> 32);
    case 4:  // div
      if (b == 0) return ~0u;
      if (s(a) == int_min && s(b) == -1) return a;
      return static_cast<std::uint32_t>(s(a) / s(b));
    case 5:  // divu
      return b == 0 ? ~0u : a / b;
    case 6:  // rem
      if (b == 0) return a;
      if (s(a) == int_min && s(b) == -1) return 0;
      return static_cast<std::uint32_t>(s(a) % s(b));
    default:  // remu
      return b == 0 ? a : a % b;
  }
}

// The base integer operations shared by OP and OP-IMM (funct3), with `alt` the funct7 0x20 variant
// (sub, sra). Shift amounts are the low 5 bits of b.
std::uint32_t alu(std::uint32_t f3, bool alt, std::uint32_t a, std::uint32_t b) {
  switch (f3) {
    case 0:
      return alt ? a - b : a + b;
    case 1:
      return a << (b & 31u);
    case 2:
      return s(a) < s(b) ? 1u : 0u;
    case 3:
      return a < b ? 1u : 0u;
    case 4:
      return a ^ b;
    case 5:
      return alt ? static_cast<std::uint32_t>(s(a) >> (b & 31u)) : a >> (b & 31u);
    case 6:
      return a | b;
    default:
      return a & b;
  }
}

}  // namespace

bool rv32_core::execute(std::uint32_t in, std::uint32_t raw, std::uint32_t length) {
  const unsigned rd = (in >> 7) & 31u;
  const unsigned rs1 = (in >> 15) & 31u;
  const unsigned rs2 = (in >> 20) & 31u;
  const std::uint32_t f3 = (in >> 12) & 7u;
  const std::uint32_t f7 = in >> 25;
  const std::uint32_t a = x_[rs1];
  const std::uint32_t b = x_[rs2];
  std::uint32_t next = pc_ + length;
  auto illegal = [&] {
    raise(rv32::illegal_instruction, raw);
    return false;
  };

  switch (in & 0x7Fu) {
    case 0x37:  // lui
      write_reg(rd, in & 0xFFFFF000u);
      break;
    case 0x17:  // auipc
      write_reg(rd, pc_ + (in & 0xFFFFF000u));
      break;
    case 0x6F: {  // jal: with C, every target is 2-byte aligned, so no misaligned-target trap exists
      const std::uint32_t target = pc_ + imm_j(in);
      write_reg(rd, next);
      next = target;
      break;
    }
    case 0x67: {  // jalr: the target is computed before rd is written (rd may be rs1)
      if (f3 != 0) return illegal();
      const std::uint32_t target = (a + imm_i(in)) & ~1u;
      write_reg(rd, next);
      next = target;
      break;
    }
    case 0x63: {  // branches
      bool taken = false;
      switch (f3) {
        case 0:
          taken = a == b;
          break;
        case 1:
          taken = a != b;
          break;
        case 4:
          taken = s(a) < s(b);
          break;
        case 5:
          taken = s(a) >= s(b);
          break;
        case 6:
          taken = a < b;
          break;
        case 7:
          taken = a >= b;
          break;
        default:
          return illegal();
      }
      if (taken) next = pc_ + imm_b(in);
      break;
    }
    case 0x03: {  // loads
      const std::uint32_t addr = a + imm_i(in);
      std::uint32_t v = 0;
      switch (f3) {
        case 0:
          if (!load(addr, 1, &v)) return false;
          v = static_cast<std::uint32_t>(static_cast<std::int32_t>(static_cast<std::int8_t>(v)));
          break;
        case 1:
          if (!load(addr, 2, &v)) return false;
          v = static_cast<std::uint32_t>(static_cast<std::int32_t>(static_cast<std::int16_t>(v)));
          break;
        case 2:
          if (!load(addr, 4, &v)) return false;
          break;
        case 4:
          if (!load(addr, 1, &v)) return false;
          break;
        case 5:
          if (!load(addr, 2, &v)) return false;
          break;
        default:
          return illegal();
      }
      write_reg(rd, v);
      break;
    }
    case 0x23: {  // stores
      if (f3 > 2) return illegal();
      if (!store(a + imm_s(in), b, 1u << f3)) return false;
      break;
    }
    case 0x13: {  // OP-IMM
      // Only the shifts have a funct7 (imm[11:5]): 0 for slli / srli, 0x20 for srai; imm[5] set is
      // reserved on RV32, and so is every other value. The shift amount is imm[4:0] = rs2.
      const bool shift = f3 == 1 || f3 == 5;
      if (shift && !(f7 == 0 || (f3 == 5 && f7 == 0x20))) return illegal();
      write_reg(rd, alu(f3, shift && f7 == 0x20, a, shift ? rs2 : imm_i(in)));
      break;
    }
    case 0x33: {  // OP and the M extension
      std::uint32_t v = 0;
      if (f7 == 1) {
        v = muldiv(f3, a, b);
      } else if (f7 == 0 || (f7 == 0x20 && (f3 == 0 || f3 == 5))) {
        v = alu(f3, f7 == 0x20, a, b);
      } else {
        return illegal();
      }
      write_reg(rd, v);
      break;
    }
    case 0x0F:  // fence, fence.i: one hart, no caches, no reordering: nothing to order
      if (f3 > 1) return illegal();
      break;
    case 0x73:
      if (f3 == 0) return execute_system(in, length);
      if (f3 == 4) return illegal();
      if (!execute_csr(in)) return false;
      break;
    default:
      return illegal();
  }
  pc_ = next;
  return true;
}

bool rv32_core::execute_system(std::uint32_t in, std::uint32_t length) {
  switch (in) {
    case 0x00000073u:  // ecall
      raise(rv32::ecall_from_m, 0);
      return false;
    case 0x00100073u:  // ebreak (c.ebreak expands to it): mtval = its address, as QEMU reports it
      if (ebreak_ == ebreak_policy::halt) {
        halt_ = halt_reason::ebreak;
        return false;
      }
      raise(rv32::breakpoint, pc_);
      return false;
    case 0x30200073u:  // mret: MIE <- MPIE, MPIE <- 1, MPP <- M (the only mode), pc <- mepc
      mstatus_ = ((mstatus_ & rv32::mstatus_mpie) != 0 ? rv32::mstatus_mie : 0u) | rv32::mstatus_mpie;
      pc_ = mepc_;
      return true;
    case 0x10500073u:  // wfi: retires, then the hart sleeps until an enabled interrupt is pending
      ++stats_.wfi;
      pc_ += length;
      if (!wake_pending()) {
        asleep_ = true;
        sleep_until_ = time_ + 1 + timing_.max_sleep;
      }
      return true;
    default:  // uret, sret, sfence.vma, ...: no user or supervisor mode here
      raise(rv32::illegal_instruction, in);
      return false;
  }
}

bool rv32_core::execute_csr(std::uint32_t in) {
  const unsigned rd = (in >> 7) & 31u;
  const unsigned rs1 = (in >> 15) & 31u;  // the register, or the 5-bit immediate of the *i forms
  const std::uint32_t f3 = (in >> 12) & 7u;
  const auto number = static_cast<std::uint16_t>(in >> 20);
  // csrrw always writes; csrrs/csrrc write only with a nonzero source field (x0 or uimm 0), so
  // `csrr` of a read-only CSR is legal and `csrw` of one is not.
  const bool writes = (f3 & 3u) == 1u || rs1 != 0;
  std::uint32_t old = 0;
  if (!csr_read(number, &old) || (writes && rv32::csr::read_only(number))) {
    raise(rv32::illegal_instruction, in);
    return false;
  }
  const std::uint32_t src = (f3 & 4u) != 0 ? rs1 : x_[rs1];
  std::uint32_t value = src;
  if ((f3 & 3u) == 2u) value = old | src;
  if ((f3 & 3u) == 3u) value = old & ~src;
  if (writes) csr_write(number, value, true);
  write_reg(rd, old);
  return true;
}

}  // namespace cpsdrive::board
