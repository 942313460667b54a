// cpsdrive::board the instruction-set model of the board's soft core: an RV32IMC + Zicsr hart in
// machine mode that executes the real rv32 firmware image on the same board_bus and peripheral
// models the hosted build uses (docs/firmware-rv32-core.md).
//
// - Every fetch, load and store is decoded by the bus: memory is whatever memory_region is mapped,
//   any other address is a peripheral model accessed through board_bus at the current board time,
//   and an address with nothing behind it is an access fault. (Memory regions, which have no time
//   behaviour, are read directly once the bus has decoded them: the same bytes, much faster.)
// - Timing: CPI 1 (one board cycle per instruction), plus configurable wait cycles per load/store;
//   board time advances with the core (models are brought up to date before every peripheral
//   access and whenever one of them has an event due, so none is ever late). minstret counts
//   retired instructions exactly; a trapping instruction does not retire.
// - Traps follow the privileged specification 1.12: the external interrupt (mcause 0x8000000B)
//   when mstatus.MIE, mie.MEIE and mip.MEIP; ecall, ebreak, illegal instruction (mtval = its bits),
//   access faults (mtval = address), misaligned loads/stores (trapped, mtval = address).
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/memory_region.hpp"
#include "cpsdrive/board/peripheral.hpp"
#include "cpsdrive/board/rv32_isa.hpp"
#include "cpsdrive/board/test_finisher.hpp"

namespace cpsdrive::board {

struct rv32_timing {
  board::cycles memory_wait = 0;     // extra cycles of a load/store to a memory region (block RAM: 0)
  board::cycles mmio_wait = 0;       // extra cycles of a load/store to a peripheral (an AXI-lite round trip)
  board::cycles max_sleep = 100000;  // the longest wfi sleep (1 ms at 100 MHz) before wfi returns anyway
};

// What an ebreak does: trap (mcause 3, the standard behaviour, for firmware with a debugger stub) or
// halt the core at the ebreak without retiring it (for test images and the board's "stop here").
enum class ebreak_policy { trap, halt };

enum class halt_reason {
  none,
  ebreak,        // an ebreak under ebreak_policy::halt; pc is the ebreak's address
  finisher,      // the test finisher was written (stop_on_finish)
  requested,     // request_halt() from outside
  double_fault,  // the first instruction of the trap handler trapped again: nothing could progress
};

struct rv32_stats {
  std::array<std::uint64_t, 16> exceptions{};  // by exception code (mcause without bit 31)
  std::uint64_t external_interrupts = 0;
  std::uint64_t wfi = 0;           // wfi instructions retired
  std::uint64_t wfi_timeouts = 0;  // sleeps that ended at max_sleep with nothing pending
  std::uint64_t sleep_cycles = 0;  // board time spent asleep in wfi
  std::uint64_t mmio_reads = 0;    // loads (and fetches) that went to a peripheral model
  std::uint64_t mmio_writes = 0;
  // Traps taken with this mcause value (an exception code, or interrupt_bit | code).
  std::uint64_t traps(std::uint32_t mcause) const noexcept;
};

class rv32_core {
 public:
  explicit rv32_core(board_bus& bus, rv32_timing timing = {});
  rv32_core(const rv32_core&) = delete;
  rv32_core& operator=(const rv32_core&) = delete;

  // The external interrupt input (the interrupt controller's output line): mip.MEIP is its level.
  void connect_irq(const irq_line* external) noexcept { external_ = external; }
  void set_ebreak_policy(ebreak_policy p) noexcept { ebreak_ = p; }
  // Halts the core (halt_reason::finisher) after the store that writes the finisher.
  void stop_on_finish(test_finisher& finisher);

  // Hart reset: x1..x31 = 0, pc, mstatus.MIE/MPIE = 0, mie = 0, mtvec = 0, counters 0, statistics
  // cleared, not halted, not asleep. Board time is not touched (a board reset is bus.reset_all()).
  void reset(std::uint32_t pc);

  // One instruction, one trap entry, or one stretch of wfi sleep. false (and nothing done) when halted.
  bool step();
  // Until max_instructions more have retired or the core halts; returns how many retired.
  std::uint64_t run(std::uint64_t max_instructions);
  // Until board time reaches t (a wfi sleep ends there too) or the core halts; returns retired.
  std::uint64_t run_until(board::cycles t);

  bool halted() const noexcept { return halt_ != halt_reason::none; }
  halt_reason why_halted() const noexcept { return halt_; }
  // Stops the core after the current instruction (or before the next one, from outside).
  void request_halt(halt_reason why = halt_reason::requested) noexcept { halt_ = why; }
  // Continues after a halt (an ebreak halt stays at the ebreak: move pc past it to go on).
  void resume() noexcept { halt_ = halt_reason::none; }

  std::uint32_t reg(unsigned i) const noexcept { return x_[i & 31u]; }
  void set_reg(unsigned i, std::uint32_t value) noexcept;
  std::uint32_t pc() const noexcept { return pc_; }
  void set_pc(std::uint32_t pc) noexcept { pc_ = pc & ~1u; }
  bool asleep() const noexcept { return asleep_; }

  // Retired instructions and cycles since reset (what minstret / mcycle count unless written).
  std::uint64_t instret() const noexcept { return instret_; }
  std::uint64_t cycles() const noexcept { return cycles_; }
  // Debugger access to a CSR, without the side effects of an instruction. false if it does not
  // exist (reading it would be an illegal instruction) or, for writes, is read-only.
  bool read_csr(std::uint16_t number, std::uint32_t* value) const;
  bool write_csr(std::uint16_t number, std::uint32_t value);

  const rv32_stats& stats() const noexcept { return stats_; }
  const rv32_timing& timing() const noexcept { return timing_; }
  board_bus& bus() noexcept { return bus_; }

 private:
  // A memory region the bus has decoded once: read straight from its bytes afterwards.
  struct memory_window {
    std::uint32_t base = 0, size = 0;
    const std::uint8_t* bytes = nullptr;
    memory_region* region = nullptr;
  };
  const memory_window* memory_at(std::uint32_t addr, unsigned bytes);

  bool fetch(std::uint32_t* insn, std::uint32_t* length);
  bool fetch_parcels(std::uint32_t* insn, std::uint32_t* length);
  bool load(std::uint32_t addr, unsigned bytes, std::uint32_t* value);
  bool store(std::uint32_t addr, std::uint32_t value, unsigned bytes);
  bool execute(std::uint32_t insn, std::uint32_t raw, std::uint32_t length);
  bool execute_system(std::uint32_t insn, std::uint32_t length);
  bool execute_csr(std::uint32_t insn);
  bool csr_read(std::uint16_t number, std::uint32_t* value) const;

  bool csr_write(std::uint16_t number, std::uint32_t value, bool by_instruction);

  void step_once(board::cycles deadline);
  void retire();
  void raise(std::uint32_t cause, std::uint32_t tval);
  void take_trap(std::uint32_t cause, std::uint32_t tval);
  bool interrupt_due() const noexcept;
  bool wake_pending() const noexcept;
  void sleep(board::cycles deadline);
  void spend(board::cycles n) noexcept {
    time_ += n;
    cycles_ += n;
  }
  void sync_bus() { bus_.advance_to(time_); }
  std::uint64_t run_loop(std::uint64_t max_instructions, board::cycles deadline);
  void write_reg(unsigned rd, std::uint32_t value) noexcept {
    x_[rd] = value;
    x_[0] = 0;
  }

  board_bus& bus_;
  rv32_timing timing_;
  const irq_line* external_ = nullptr;
  ebreak_policy ebreak_ = ebreak_policy::trap;

  std::array<std::uint32_t, 32> x_{};
  std::uint32_t pc_ = 0;
  std::uint32_t mstatus_ = 0, mie_ = 0, mtvec_ = 0, mscratch_ = 0, mepc_ = 0, mcause_ = 0, mtval_ = 0;
  // minstret / mcycle read instret_ / cycles_ plus an offset that a CSR write sets.
  std::uint64_t instret_ = 0, cycles_ = 0, minstret_offset_ = 0, mcycle_offset_ = 0;
  // A counter write replaces that instruction's increment (unprivileged spec, Zicsr): applied at
  // retirement, when the increment is known.
  bool minstret_written_ = false, mcycle_written_ = false;
  std::uint64_t minstret_value_ = 0, mcycle_value_ = 0;

  board::cycles time_ = 0;          // board time as the core sees it; the bus catches up lazily
  board::cycles extra_cycles_ = 0;  // wait cycles of the current instruction
  board::cycles sleep_until_ = 0;
  bool asleep_ = false;
  bool entered_trap_ = false;   // the last step entered a trap handler (double fault detection)
  bool handler_first_ = false;  // the current instruction is the first one of a trap handler
  bool trapped_ = false;        // the current instruction raised an exception
  halt_reason halt_ = halt_reason::none;

  std::array<memory_window, 16> windows_{};
  unsigned window_count_ = 0;
  const memory_window* last_window_ = nullptr;   // of the last load or store
  const memory_window* fetch_window_ = nullptr;  // of the last fetch
  const std::uint32_t* compressed_ = nullptr;    // rv32::compressed_table()
  rv32_stats stats_;
};

}  // namespace cpsdrive::board
