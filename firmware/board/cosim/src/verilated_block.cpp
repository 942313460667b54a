// cpsdrive::board::cosim one Verilated register block on the board's clock (verilated_block.hpp).
#include "cpsdrive/board/cosim/verilated_block.hpp"

#include <stdexcept>

namespace cpsdrive::board::cosim {
namespace {

constexpr int handshake_limit = 64;
constexpr std::uint64_t ns_per_cycle = 10;  // 100 MHz, for the trace's time axis

}  // namespace

verilated_block::verilated_block(std::string name, bound_model model, pin_owner& owner)
    : name_(std::move(name)), model_(std::move(model)), owner_(owner) {
  axil_ports& p = model_.ports;
  *p.awvalid = *p.wvalid = *p.arvalid = 0;
  *p.bready = *p.rready = 0;
  *p.rst_n = 0;
  *p.clk = 1;
  model_.eval();
}

verilated_block::~verilated_block() {
  stop_trace();
}

void verilated_block::edge() {
  *model_.ports.clk = 1;
  model_.eval();
  ++now_;
  if (tracing_) model_.dump(now_ * ns_per_cycle);
  owner_.observe_pins(now_);
}

void verilated_block::cycle() {
  owner_.drive_pins(now_ + 1);
  *model_.ports.clk = 0;
  model_.eval();
  if (tracing_) model_.dump(now_ * ns_per_cycle + ns_per_cycle / 2);
  edge();
}

void verilated_block::run_until(cycles t) {
  while (now_ < t) cycle();
}

void verilated_block::axil_write(std::uint32_t addr, std::uint32_t data, std::uint8_t strb) {
  axil_ports& p = model_.ports;
  *p.awaddr = static_cast<std::uint16_t>(addr);
  *p.wdata = data;
  *p.wstrb = strb;
  *p.awvalid = 1;
  *p.wvalid = 1;
  *p.bready = 1;
  // A channel's handshake happens at the edge where VALID and READY are both high: READY is
  // looked at with the inputs settled (clk low), before that edge.
  bool aw = false, w = false, b = false;
  for (int i = 0; i < handshake_limit && !b; ++i) {
    owner_.drive_pins(now_ + 1);
    *p.clk = 0;
    model_.eval();
    if (tracing_) model_.dump(now_ * ns_per_cycle + ns_per_cycle / 2);
    const bool aw_now = *p.awvalid && *p.awready;
    const bool w_now = *p.wvalid && *p.wready;
    const bool b_now = *p.bvalid && *p.bready;
    edge();
    if (aw_now) {
      aw = true;
      *p.awvalid = 0;
    }
    if (w_now) {
      w = true;
      *p.wvalid = 0;
    }
    if (b_now) b = true;
  }
  *p.awvalid = *p.wvalid = 0;
  *p.bready = 0;
  if (!(aw && w && b)) throw std::runtime_error(name_ + ": the AXI4-Lite write handshake did not complete");
}

std::uint32_t verilated_block::axil_read(std::uint32_t addr) {
  axil_ports& p = model_.ports;
  *p.araddr = static_cast<std::uint16_t>(addr);
  *p.arvalid = 1;
  *p.rready = 1;
  bool ar = false;
  for (int i = 0; i < handshake_limit; ++i) {
    owner_.drive_pins(now_ + 1);
    *p.clk = 0;
    model_.eval();
    if (tracing_) model_.dump(now_ * ns_per_cycle + ns_per_cycle / 2);
    const bool ar_now = *p.arvalid && *p.arready;
    const bool r_now = *p.rvalid && *p.rready;
    const std::uint32_t data = *p.rdata;
    edge();
    if (ar_now) {
      ar = true;
      *p.arvalid = 0;
    }
    if (r_now && ar) {
      *p.rready = 0;
      return data;
    }
  }
  *p.arvalid = 0;
  *p.rready = 0;
  throw std::runtime_error(name_ + ": the AXI4-Lite read handshake did not complete");
}

void verilated_block::power_on() {
  pulse_reset();
  now_ = 0;  // board time starts with the block out of reset
}

std::uint32_t verilated_block::read_bytes(std::uint32_t addr, unsigned bytes) {
  const std::uint32_t word = axil_read(addr);
  const unsigned lane = addr & 3u;
  const std::uint32_t mask = bytes >= 4 ? 0xFFFFFFFFu : (1u << (8u * bytes)) - 1u;
  return (word >> (8u * lane)) & mask;
}

void verilated_block::write_bytes(std::uint32_t addr, std::uint32_t value, unsigned bytes) {
  const unsigned lane = addr & 3u;
  const unsigned n = bytes < 4u - lane ? bytes : 4u - lane;
  const auto strb = static_cast<std::uint8_t>(((1u << n) - 1u) << lane);
  axil_write(addr, value << (8u * lane), strb);
}

void verilated_block::pulse_reset() {
  // Long enough for every synchronizer to fill with the pins' levels (the UART's modem inputs come out
  // of reset as they are, without deltas): three stages and one to spare.
  *model_.ports.rst_n = 0;
  for (int i = 0; i < 4; ++i) cycle();
  *model_.ports.rst_n = 1;
}

void verilated_block::start_trace(const std::string& path) {
  stop_trace();
  model_.trace(path);
  tracing_ = true;
  model_.dump(now_ * ns_per_cycle);
}

void verilated_block::stop_trace() {
  if (!tracing_) return;
  model_.close();
  tracing_ = false;
}

}  // namespace cpsdrive::board::cosim
