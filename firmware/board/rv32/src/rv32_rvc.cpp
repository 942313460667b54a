// cpsdrive::board RV32C: each 16-bit instruction rewritten as the 32-bit instruction it stands
// for (unprivileged spec 20191213, chapter 16, tables 16.5-16.7), so that both share one
// implementation. Field positions below are the specification's.
#include "cpsdrive/board/rv32_rvc.hpp"

#include <vector>

namespace cpsdrive::board::rv32 {
namespace {

// Bit `from` of the parcel, moved to bit `to`.
constexpr std::uint32_t bit(std::uint32_t c, unsigned from, unsigned to) {
  return ((c >> from) & 1u) << to;
}
// Bits [hi:lo] of the parcel, moved so that lo lands at `to`.
constexpr std::uint32_t bits(std::uint32_t c, unsigned hi, unsigned lo, unsigned to) {
  return ((c >> lo) & ((1u << (hi - lo + 1)) - 1u)) << to;
}
// Sign-extends a `width`-bit value.
constexpr std::uint32_t sext(std::uint32_t v, unsigned width) {
  const std::uint32_t m = 1u << (width - 1);
  return (v ^ m) - m;
}

// 32-bit encoders, one per format.
constexpr std::uint32_t i_type(std::uint32_t imm, unsigned rs1, unsigned f3, unsigned rd, unsigned op) {
  return (imm << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr std::uint32_t s_type(std::uint32_t imm, unsigned rs2, unsigned rs1, unsigned f3, unsigned op) {
  return (((imm >> 5) & 0x7Fu) << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | ((imm & 31u) << 7) | op;
}
constexpr std::uint32_t r_type(unsigned f7, unsigned rs2, unsigned rs1, unsigned f3, unsigned rd,
                               unsigned op) {
  return (f7 << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr std::uint32_t b_type(std::uint32_t imm, unsigned rs2, unsigned rs1, unsigned f3) {
  return (((imm >> 12) & 1u) << 31) | (((imm >> 5) & 0x3Fu) << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) |
         (((imm >> 1) & 0xFu) << 8) | (((imm >> 11) & 1u) << 7) | 0x63u;
}
constexpr std::uint32_t j_type(std::uint32_t imm, unsigned rd) {
  return (((imm >> 20) & 1u) << 31) | (((imm >> 1) & 0x3FFu) << 21) | (((imm >> 11) & 1u) << 20) |
         (((imm >> 12) & 0xFFu) << 12) | (rd << 7) | 0x6Fu;
}

constexpr unsigned op_imm = 0x13, op_reg = 0x33, op_load = 0x03, op_store = 0x23, op_lui = 0x37,
                   op_jalr = 0x67;
constexpr unsigned sp = 2, ra = 1;

std::uint32_t quadrant0(std::uint32_t c) {
  const unsigned rd_ = 8 + ((c >> 2) & 7u);   // rd' / rs2'
  const unsigned rs1_ = 8 + ((c >> 7) & 7u);  // rs1'
  // c.lw / c.sw offset: uimm[5:3] = c[12:10], uimm[2] = c[6], uimm[6] = c[5]
  const std::uint32_t word_off = bits(c, 12, 10, 3) | bit(c, 6, 2) | bit(c, 5, 6);
  switch (c >> 13) {
    case 0: {  // c.addi4spn: nzuimm[5:4|9:6|2|3] = c[12:11|10:7|6|5]; nzuimm = 0 is reserved
      const std::uint32_t imm = bits(c, 12, 11, 4) | bits(c, 10, 7, 6) | bit(c, 6, 2) | bit(c, 5, 3);
      if (imm == 0) return 0;
      return i_type(imm, sp, 0, rd_, op_imm);
    }
    case 2:
      return i_type(word_off, rs1_, 2, rd_, op_load);  // c.lw
    case 6:
      return s_type(word_off, rd_, rs1_, 2, op_store);  // c.sw
    default:
      return 0;  // c.fld, c.flw, c.fsd, c.fsw (no F or D) and the reserved funct3 100
  }
}

std::uint32_t quadrant1(std::uint32_t c) {
  const unsigned rd = (c >> 7) & 31u;
  const unsigned rd_ = 8 + ((c >> 7) & 7u);
  const unsigned rs2_ = 8 + ((c >> 2) & 7u);
  const std::uint32_t imm6 = sext(bit(c, 12, 5) | bits(c, 6, 2, 0), 6);
  // c.j / c.jal offset[11|4|9:8|10|6|7|3:1|5] = c[12|11|10:9|8|7|6|5:3|2]
  const std::uint32_t jump = sext(bit(c, 12, 11) | bit(c, 11, 4) | bits(c, 10, 9, 8) | bit(c, 8, 10) |
                                      bit(c, 7, 6) | bit(c, 6, 7) | bits(c, 5, 3, 1) | bit(c, 2, 5),
                                  12);
  // c.beqz / c.bnez offset[8|4:3|7:6|2:1|5] = c[12|11:10|6:5|4:3|2]
  const std::uint32_t branch =
      sext(bit(c, 12, 8) | bits(c, 11, 10, 3) | bits(c, 6, 5, 6) | bits(c, 4, 3, 1) | bit(c, 2, 5), 9);
  switch (c >> 13) {
    case 0:
      return i_type(imm6 & 0xFFFu, rd, 0, rd, op_imm);  // c.addi (c.nop, hints: still addi)
    case 1:
      return j_type(jump, ra);  // c.jal (RV32 only)
    case 2:
      return i_type(imm6 & 0xFFFu, 0, 0, rd, op_imm);  // c.li
    case 3: {
      if (rd == sp) {  // c.addi16sp: nzimm[9|4|6|8:7|5] = c[12|6|5|4:3|2]
        const std::uint32_t imm =
            sext(bit(c, 12, 9) | bit(c, 6, 4) | bit(c, 5, 6) | bits(c, 4, 3, 7) | bit(c, 2, 5), 10);
        if (imm == 0) return 0;
        return i_type(imm & 0xFFFu, sp, 0, sp, op_imm);
      }
      if (imm6 == 0) return 0;                                // c.lui with nzimm = 0 is reserved
      return ((imm6 & 0xFFFFFu) << 12) | (rd << 7) | op_lui;  // nzimm[17:12] sign-extended
    }
    case 4: {
      const unsigned f2 = (c >> 10) & 3u;
      if (f2 == 0 || f2 == 1) {  // c.srli / c.srai: shamt[5] = 1 is not RV32
        if ((c >> 12) & 1u) return 0;
        const std::uint32_t shamt = bits(c, 6, 2, 0);
        return i_type(shamt | (f2 == 1 ? 0x400u : 0u), rd_, 5, rd_, op_imm);
      }
      if (f2 == 2) return i_type(imm6 & 0xFFFu, rd_, 7, rd_, op_imm);  // c.andi
      if ((c >> 12) & 1u) return 0;                                    // c.subw, c.addw: RV64 only
      switch ((c >> 5) & 3u) {
        case 0:
          return r_type(0x20, rs2_, rd_, 0, rd_, op_reg);  // c.sub
        case 1:
          return r_type(0, rs2_, rd_, 4, rd_, op_reg);  // c.xor
        case 2:
          return r_type(0, rs2_, rd_, 6, rd_, op_reg);  // c.or
        default:
          return r_type(0, rs2_, rd_, 7, rd_, op_reg);  // c.and
      }
    }
    case 5:
      return j_type(jump, 0);  // c.j
    case 6:
      return b_type(branch, 0, rd_, 0);  // c.beqz
    default:
      return b_type(branch, 0, rd_, 1);  // c.bnez
  }
}

std::uint32_t quadrant2(std::uint32_t c) {
  const unsigned rd = (c >> 7) & 31u;
  const unsigned rs2 = (c >> 2) & 31u;
  switch (c >> 13) {
    case 0:  // c.slli
      if ((c >> 12) & 1u) return 0;
      return i_type(bits(c, 6, 2, 0), rd, 1, rd, op_imm);
    case 2: {  // c.lwsp: uimm[5] = c[12], uimm[4:2] = c[6:4], uimm[7:6] = c[3:2]; rd = 0 reserved
      if (rd == 0) return 0;
      return i_type(bit(c, 12, 5) | bits(c, 6, 4, 2) | bits(c, 3, 2, 6), sp, 2, rd, op_load);
    }
    case 4:
      if (((c >> 12) & 1u) == 0) {
        if (rs2 == 0) return rd == 0 ? 0 : i_type(0, rd, 0, 0, op_jalr);  // c.jr (rs1 = 0 reserved)
        return r_type(0, rs2, 0, 0, rd, op_reg);                          // c.mv = add rd, x0, rs2
      }
      if (rs2 == 0) return rd == 0 ? 0x00100073u : i_type(0, rd, 0, ra, op_jalr);  // c.ebreak, c.jalr
      return r_type(0, rs2, rd, 0, rd, op_reg);                                    // c.add
    case 6:  // c.swsp: uimm[5:2] = c[12:9], uimm[7:6] = c[8:7]
      return s_type(bits(c, 12, 9, 2) | bits(c, 8, 7, 6), rs2, sp, 2, op_store);
    default:
      return 0;  // c.fldsp, c.flwsp, c.fsdsp, c.fswsp: no F or D
  }
}

}  // namespace

std::uint32_t expand_compressed(std::uint16_t parcel) noexcept {
  const std::uint32_t c = parcel;
  switch (c & 3u) {
    case 0:
      return quadrant0(c);
    case 1:
      return quadrant1(c);
    case 2:
      return quadrant2(c);
    default:
      return 0;  // a 32-bit instruction's first parcel, not a compressed one
  }
}

const std::uint32_t* compressed_table() noexcept {
  static const std::vector<std::uint32_t> table = [] {
    std::vector<std::uint32_t> t(65536);
    for (std::uint32_t c = 0; c < t.size(); ++c) t[c] = expand_compressed(static_cast<std::uint16_t>(c));
    return t;
  }();
  return table.data();
}

}  // namespace cpsdrive::board::rv32
