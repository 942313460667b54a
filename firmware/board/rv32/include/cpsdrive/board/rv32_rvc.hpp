// cpsdrive::board the compressed (C) instruction set of RV32: every 16-bit instruction is the
// short form of one 32-bit instruction, so the core expands it and executes that; a compressed
// form then cannot behave differently from its 32-bit form. Public so tests can compare the
// expansion with what the assembler emits for the 32-bit form.
#pragma once

#include <cstdint>

namespace cpsdrive::board::rv32 {

// The 32-bit instruction a 16-bit RV32C instruction stands for (the table in the unprivileged
// specification, chapter "C" Standard Extension), or 0 when the parcel is illegal or reserved on
// RV32IMC: all zeros, the F/D loads and stores (no floating point here), the RV64-only forms,
// shamt[5] = 1, the reserved nzimm = 0 / rd = 0 encodings. 0 is never a 32-bit instruction.
std::uint32_t expand_compressed(std::uint16_t parcel) noexcept;

// expand_compressed for every parcel, computed once (65536 entries): what the core decodes with,
// a table lookup instead of a quarter of its time spent re-expanding the same parcels.
const std::uint32_t* compressed_table() noexcept;

}  // namespace cpsdrive::board::rv32
