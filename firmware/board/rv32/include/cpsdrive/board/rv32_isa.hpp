// cpsdrive::board the RISC-V facts the rv32 core model is built on: trap causes, the CSR numbers
// it implements and the mstatus / mie / mip bits, as the privileged specification 1.12 numbers
// them. Kept apart from the core so tests and the board name causes the same way.
#pragma once

#include <cstdint>

namespace cpsdrive::board::rv32 {

// mcause values. Bit 31 marks an interrupt; the rest is the exception or interrupt code.
inline constexpr std::uint32_t interrupt_bit = 0x80000000u;
enum cause : std::uint32_t {
  instruction_misaligned = 0,  // never raised: with C, targets only need 2-byte alignment
  instruction_access_fault = 1,
  illegal_instruction = 2,
  breakpoint = 3,
  load_misaligned = 4,
  load_access_fault = 5,
  store_misaligned = 6,
  store_access_fault = 7,
  ecall_from_m = 11,
  machine_external_interrupt = interrupt_bit | 11u,  // 0x8000000B
};

// mstatus: only MIE and MPIE are state; MPP reads as 11 (machine mode is the only mode).
inline constexpr std::uint32_t mstatus_mie = 1u << 3;
inline constexpr std::uint32_t mstatus_mpie = 1u << 7;
inline constexpr std::uint32_t mstatus_mpp = 3u << 11;
// mie / mip: the external interrupt is the only source (no CLINT: MSIP/MTIP stay 0).
inline constexpr std::uint32_t mie_meie = 1u << 11;
inline constexpr std::uint32_t mip_meip = 1u << 11;
// misa: MXL = 1 (32-bit), extensions I, M, C.
inline constexpr std::uint32_t misa_value =
    (1u << 30) | (1u << ('I' - 'A')) | (1u << ('M' - 'A')) | (1u << ('C' - 'A'));

namespace csr {
inline constexpr std::uint16_t mstatus = 0x300, misa = 0x301, mie = 0x304, mtvec = 0x305, mstatush = 0x310;
inline constexpr std::uint16_t mhpmevent3 = 0x323, mhpmevent31 = 0x33F;
inline constexpr std::uint16_t mscratch = 0x340, mepc = 0x341, mcause = 0x342, mtval = 0x343, mip = 0x344;
inline constexpr std::uint16_t mcycle = 0xB00, minstret = 0xB02, mhpmcounter3 = 0xB03, mhpmcounter31 = 0xB1F;
inline constexpr std::uint16_t mcycleh = 0xB80, minstreth = 0xB82, mhpmcounter3h = 0xB83,
                               mhpmcounter31h = 0xB9F;
inline constexpr std::uint16_t cycle = 0xC00, time = 0xC01, instret = 0xC02, hpmcounter3 = 0xC03,
                               hpmcounter31 = 0xC1F;
inline constexpr std::uint16_t cycleh = 0xC80, timeh = 0xC81, instreth = 0xC82, hpmcounter3h = 0xC83,
                               hpmcounter31h = 0xC9F;
inline constexpr std::uint16_t mvendorid = 0xF11, marchid = 0xF12, mimpid = 0xF13, mhartid = 0xF14,
                               mconfigptr = 0xF15;
// CSR addresses with bits 11:10 = 11 are read-only: writing one is an illegal instruction.
constexpr bool read_only(std::uint16_t number) {
  return (number >> 10) == 3u;
}
}  // namespace csr

}  // namespace cpsdrive::board::rv32
