// tests/firmware/rv32core: synchronous traps (progs/traps.S): the cause, mepc, mtval and mstatus
// each one leaves for its handler, and that the trapping instruction has no effect.
#include <catch2/catch.hpp>

#include <cstdint>

#include "rv32_test_board.hpp"

using namespace cpsdrive::board;
using cpsdrive::board::testing::rv32_test_board;

namespace {
struct trap_record {
  std::uint32_t mcause, mepc, mtval, mstatus;
};
trap_record record(const rv32_test_board& b, unsigned k) {
  return {b.result(64 + 4 * k), b.result(65 + 4 * k), b.result(66 + 4 * k), b.result(67 + 4 * k)};
}
constexpr std::uint32_t mpp_m = 0x1800u;  // mstatus.MPP reads 11
}  // namespace

TEST_CASE("rv32 core traps with the standard cause mepc and mtval", "[rv32core][trap]") {
  rv32_test_board b;
  b.load("traps");
  REQUIRE(b.run());
  struct expectation {
    const char* what;
    std::uint32_t mcause;
    std::uint32_t mtval;  // or, with tval_is_pc, mtval = mepc
    bool tval_is_pc;
  };
  const expectation expected[] = {
      {"illegal 32-bit (fadd.s): mtval = its bits", rv32::illegal_instruction, 0x00000053u, false},
      {"illegal 16-bit all-zero parcel", rv32::illegal_instruction, 0u, false},
      {"csrw of the read-only cycle", rv32::illegal_instruction, 0xC0001073u, false},
      {"csrr of a CSR that does not exist", rv32::illegal_instruction, 0x7C002573u, false},
      {"sret without supervisor mode", rv32::illegal_instruction, 0x10200073u, false},
      {"ecall", rv32::ecall_from_m, 0u, false},
      {"ebreak: mtval = its address", rv32::breakpoint, 0u, true},
      {"c.ebreak", rv32::breakpoint, 0u, true},
      {"load from nothing", rv32::load_access_fault, 0x30000000u, false},
      {"store to nothing", rv32::store_access_fault, 0x30000004u, false},
      {"misaligned lw", rv32::load_misaligned, 0x80008001u, false},
      {"misaligned sh", rv32::store_misaligned, 0x80008003u, false},
  };
  for (unsigned k = 0; k < std::size(expected); ++k) {
    INFO("trap " << k << ": " << expected[k].what);
    const trap_record r = record(b, k);
    CHECK(r.mcause == expected[k].mcause);
    CHECK(r.mepc == b.result(k));  // the trapping instruction's own address
    CHECK(r.mtval == (expected[k].tval_is_pc ? r.mepc : expected[k].mtval));
    CHECK(r.mstatus == mpp_m);  // MIE was 0, so MPIE is 0
  }
  // Instruction access fault: mepc and mtval are the target that could not be fetched.
  const trap_record fetch = record(b, 12);
  CHECK(fetch.mcause == rv32::instruction_access_fault);
  CHECK(fetch.mepc == 0x30000000u);
  CHECK(fetch.mtval == 0x30000000u);
  // The trap sequence with MIE = 1: MPIE <- 1, MIE <- 0; mret restores MIE.
  const trap_record with_mie = record(b, 13);
  CHECK(with_mie.mcause == rv32::ecall_from_m);
  CHECK(with_mie.mepc == b.result(13));
  CHECK(with_mie.mstatus == (mpp_m | rv32::mstatus_mpie));
  CHECK(b.result(17) == (mpp_m | rv32::mstatus_mpie | rv32::mstatus_mie));
  CHECK(b.result(16) == 0x55u);                        // the faulting load did not write its rd
  CHECK(b.result(18) == 0x80008000u + 256 + 14 * 16);  // exactly 14 traps were recorded
  CHECK(b.core.stats().traps(rv32::illegal_instruction) == 5);
  CHECK(b.core.stats().traps(rv32::breakpoint) == 2);
  CHECK(b.core.stats().traps(rv32::ecall_from_m) == 2);
  CHECK(b.core.stats().traps(rv32::load_access_fault) == 1);
  CHECK(b.core.stats().traps(rv32::instruction_access_fault) == 1);
}

TEST_CASE("rv32 core reads and writes its CSRs with the WARL values of the model", "[rv32core][csr]") {
  rv32_test_board b;
  b.load("csr");
  REQUIRE(b.run());
  CHECK(b.result(0) == 0x40001104u);  // misa: MXL 1, I, M, C
  CHECK(b.result(1) == 0u);           // mhartid, mvendorid, marchid, mimpid
  CHECK(b.result(2) == mpp_m);        // mstatus after reset
  CHECK(b.result(3) == 0u);           // csrrw returns the old mscratch
  CHECK(b.result(4) == 0x12345678u);
  CHECK(b.result(5) == 0x12345678u);      // csrrs returns the old value
  CHECK(b.result(6) == 0x1234567Fu);      // and sets the bits
  CHECK(b.result(7) == 0x1234560Fu);      // csrrc clears them
  CHECK(b.result(8) == 0x1234560Fu);      // csrrwi returns the old value
  CHECK(b.result(9) == 30u);              // csrrwi 31, csrrsi 0 (no write), csrrci 1
  CHECK(b.result(10) == 0x80000002u);     // mepc bit 0 is always 0
  CHECK(b.result(11) == 0x80000100u);     // mtvec mode 2 (reserved) reads as direct
  CHECK(b.result(12) == 0x80000101u);     // mode 3 reads as vectored
  CHECK(b.result(13) == rv32::mie_meie);  // only MEIE exists in mie
  CHECK(b.result(14) == 0u);              // mip is read-only here (MEIP follows the line)
  CHECK(b.result(15) == 0x40001104u);     // misa ignores writes
  CHECK(b.result(16) == (mpp_m | rv32::mstatus_mpie | rv32::mstatus_mie));  // mstatus = -1
  CHECK(b.result(17) == 0u);           // mhpmcounter3, mconfigptr, mstatush
  CHECK(b.result(18) == 0u);           // csrrs x0 of mvendorid is legal
  CHECK(b.result(19) == 0x8000000Bu);  // mcause holds any value
  CHECK(b.core.stats().traps(rv32::illegal_instruction) == 0);
}

TEST_CASE("rv32 core halts on a double fault instead of trapping forever", "[rv32core][trap]") {
  rv32_test_board b;
  b.load("alu");
  b.core.set_pc(0x30000000u);  // nothing there, and mtvec = 0 has nothing either
  b.core.run(100);
  CHECK(b.core.why_halted() == halt_reason::double_fault);
  std::uint32_t mcause = 0, mepc = 0;
  REQUIRE(b.core.read_csr(rv32::csr::mcause, &mcause));
  REQUIRE(b.core.read_csr(rv32::csr::mepc, &mepc));
  CHECK(mcause == rv32::instruction_access_fault);  // the first trap's record is kept
  CHECK(mepc == 0x30000000u);
  CHECK(b.core.pc() == 0u);
  CHECK(b.core.instret() == 0u);
}

TEST_CASE("rv32 core ebreak policy halt stops at the ebreak without retiring it", "[rv32core][trap]") {
  rv32_test_board b;
  b.load("traps");
  b.core.set_ebreak_policy(ebreak_policy::halt);
  b.core.run(100000);
  REQUIRE(b.core.why_halted() == halt_reason::ebreak);
  CHECK(b.core.pc() == b.result(6));  // stopped on the ebreak
  CHECK(b.core.stats().traps(rv32::breakpoint) == 0);
  const std::uint64_t retired = b.core.instret();
  b.core.run(10);  // halted: nothing runs
  CHECK(b.core.instret() == retired);
  b.core.set_pc(b.core.pc() + 4);
  b.core.resume();
  b.core.set_ebreak_policy(ebreak_policy::trap);
  b.core.run(100000);
  CHECK(b.core.why_halted() == halt_reason::finisher);
}
