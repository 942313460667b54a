// cpsdrive::board::cosim bind_model<V>: a Verilated top class into a bound_model (verilated_block.hpp);
// bind_more(V&) lets the wrapper take pointers to its pins and watched signals.
// Includes Verilator's headers: for the wrappers' .cpp files only.
#pragma once

#include <verilated.h>
#include <stdexcept>
#include <string>
#include <verilated_vcd_c.h>

#include "cpsdrive/board/cosim/verilated_block.hpp"

namespace cpsdrive::board::cosim {

template <class V, class F>
bound_model bind_model(const char* name, F&& bind_more) {
  struct holder {
    VerilatedContext context;
    std::unique_ptr<V> top;
    std::unique_ptr<VerilatedVcdC> vcd;
    // A model's scopes unregister from the thread's current context (Verilated::threadContextp), which
    // is whichever model was evaluated last: with several models on a board that may be one already
    // destroyed. Each model is torn down with its own context current.
    ~holder() {
      Verilated::threadContextp(&context);
      vcd.reset();
      top.reset();
    }
  };
  auto h = std::make_shared<holder>();
  h->context.traceEverOn(true);
  h->top = std::make_unique<V>(&h->context, name);
  V* t = h->top.get();
  bound_model m;
  m.eval = [t] { t->eval(); };
  m.trace = [h, label = std::string(name)](const std::string& path) {
    if constexpr (requires(V& v, VerilatedVcdC* f) { v.trace(f, 99); }) {
      h->vcd = std::make_unique<VerilatedVcdC>();
      h->top->trace(h->vcd.get(), 99);
      h->vcd->open(path.c_str());
    } else {
      throw std::logic_error(label + ": this model was verilated without --trace");
    }
  };
  m.dump = [h](std::uint64_t ns) {
    if (h->vcd) h->vcd->dump(ns);
  };
  m.close = [h] {
    if (h->vcd) h->vcd->close();
    h->vcd.reset();
  };
  m.ports = {&t->clk,
             &t->rst_n,
             &t->s_axil_awaddr,
             &t->s_axil_awvalid,
             &t->s_axil_awready,
             &t->s_axil_wdata,
             &t->s_axil_wstrb,
             &t->s_axil_wvalid,
             &t->s_axil_wready,
             &t->s_axil_bvalid,
             &t->s_axil_bready,
             &t->s_axil_araddr,
             &t->s_axil_arvalid,
             &t->s_axil_arready,
             &t->s_axil_rdata,
             &t->s_axil_rvalid,
             &t->s_axil_rready,
             &t->irq};
  bind_more(*t);  // the wrapper's own pins and watched signals
  m.keep = std::move(h);
  return m;
}

}  // namespace cpsdrive::board::cosim
