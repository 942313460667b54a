// cpsdrive::board::cosim one Verilated register block on the board's clock: the RTL top's AXI4-Lite
// slave driven by real handshakes, its pins driven and observed once per cycle, its board time kept.
//
// Time. The RTL's clock is the board clock (fw::board::cpu_hz), one Verilated cycle per board cycle:
// rtl_now() = n means n rising edges have happened, so the RTL shows its state at board time n. The
// wrappers clock it lazily: up to the bus's time when the bus brings the block forward, and through
// an access's handshake cycles when the firmware reads or writes (the RTL is then a cycle or two
// ahead of the bus, as the access took that long; the bus never goes back). Each cycle asks the
// owner for the pin levels going into the edge and shows it the outputs after it.
//
// This header does not include Verilator's: each wrapper binds its Verilated class in its own .cpp
// (bind_model), so users of the wrappers compile without the generated code.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "cpsdrive/board/peripheral.hpp"

namespace cpsdrive::board::cosim {

// The AXI4-Lite slave and reset of a block top, as pointers into the Verilated model's ports (the
// port names axil_regbus gives every block: s_axil_*).
struct axil_ports {
  std::uint8_t* clk;
  std::uint8_t* rst_n;
  std::uint16_t* awaddr;
  std::uint8_t *awvalid, *awready;
  std::uint32_t* wdata;
  std::uint8_t *wstrb, *wvalid, *wready;
  std::uint8_t *bvalid, *bready;
  std::uint16_t* araddr;
  std::uint8_t *arvalid, *arready;
  std::uint32_t* rdata;
  std::uint8_t *rvalid, *rready;
  std::uint8_t* irq;
};

// What a wrapper does around each clock edge.
class pin_owner {
 public:
  virtual ~pin_owner() = default;
  // Sets the model's input pins to their levels at the edge that ends cycle `edge` (edge = rtl_now()+1).
  virtual void drive_pins(cycles edge) = 0;
  // Reads the outputs after edge `edge`.
  virtual void observe_pins(cycles edge) = 0;
};

// A Verilated model with its context, type-erased: how to evaluate it, trace it, and free it.
struct bound_model {
  std::shared_ptr<void> keep;                     // owns the context and the model
  std::function<void()> eval;                     // model->eval()
  std::function<void(const std::string&)> trace;  // opens a VCD of every signal (needs --trace)
  std::function<void(std::uint64_t)> dump;        // writes the trace at a time in ns (if open)
  std::function<void()> close;                    // flushes and closes the trace
  axil_ports ports{};
};

class verilated_block {
 public:
  verilated_block(std::string name, bound_model model, pin_owner& owner);
  ~verilated_block();
  verilated_block(const verilated_block&) = delete;
  verilated_block& operator=(const verilated_block&) = delete;

  const std::string& name() const noexcept { return name_; }
  cycles rtl_now() const noexcept { return now_; }

  // Clocks until rtl_now() >= t.
  void run_until(cycles t);
  // One clock cycle.
  void cycle();

  // One AXI4-Lite transaction at the byte address `addr` of the block's window. A write drives
  // WSTRB `strb` with the data on its lanes; a read returns the whole 32-bit word. Throws
  // std::runtime_error naming the block when the slave does not answer within 64 cycles (a hung
  // handshake is an RTL bug the firmware would hang on).
  void axil_write(std::uint32_t addr, std::uint32_t data, std::uint8_t strb);
  std::uint32_t axil_read(std::uint32_t addr);
  // A board access of 1, 2 or 4 bytes at addr as the bus makes it: a read returns those bytes of the
  // word (from their lanes, right-aligned), a write puts value on them under their strobes.
  std::uint32_t read_bytes(std::uint32_t addr, unsigned bytes);
  void write_bytes(std::uint32_t addr, std::uint32_t value, unsigned bytes);
  // The same at the bus's time `now` (the block is first clocked up to it): a wrapper's read/write.
  std::uint32_t read_at(cycles now, std::uint32_t addr, unsigned bytes) {
    run_until(now);
    return read_bytes(addr, bytes);
  }
  void write_at(cycles now, std::uint32_t addr, std::uint32_t value, unsigned bytes) {
    run_until(now);
    write_bytes(addr, value, bytes);
  }

  // ARESETn low for four cycles, then high (board reset).
  void pulse_reset();
  // The reset at power-on, after which board time is 0: the owner calls it once its own members,
  // which drive_pins reads, exist (the block's constructor cannot: the owner is still being built).
  void power_on();
  bool irq() const noexcept { return *model_.ports.irq != 0; }

  // A VCD trace of the whole block from now on (the model must be verilated with TRACE).
  void start_trace(const std::string& path);
  void stop_trace();

 private:
  void edge();  // clk high after the inputs settled with clk low

  std::string name_;
  bound_model model_;
  pin_owner& owner_;
  cycles now_ = 0;
  bool tracing_ = false;
};

// bind_model<V>(name, bind_more): a Verilated top class V (its AXI ports named as axil_regbus's) into
// a bound_model. In verilated_bind.hpp, which includes Verilator's headers: wrappers' .cpp files only.

}  // namespace cpsdrive::board::cosim
