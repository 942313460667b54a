// cpsdrive/hls_tools/fpga_estimate.hpp - an analytic FPGA estimate of the kernel, from its own
// loop bounds, initiation intervals, unroll factors and operand widths.
//
// Role: the numbers a user sees before running Vitis HLS (which is not available on the
// project's build machines): cycles per inference and per training step, DSP and BRAM
// counts, at a stated clock. It is a model, not a synthesis report; docs/hls-kernel.md gives
// every formula, and hls/vitis/run_hls.tcl produces the tool's real report. Never depends on
// anything outside hls/.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/qnet_config.hpp"

namespace cpsdrive::hls {

// Device assumptions: DSP48E2 (27x18 signed multiplier), BRAM18 (18 Kibit), fabric at
// 200 MHz, as on a Zynq UltraScale+ xczu3eg (Ultra96 / ZCU-class boards).
struct fpga_target {
  static constexpr double clock_mhz = 200.0;
  static constexpr unsigned dsp_a_bits = 27, dsp_b_bits = 18;
  static constexpr unsigned bram18_bits = 18u * 1024u;
  static constexpr unsigned lutram_max_depth = 64;  // shallower memories become LUTRAM
  static constexpr unsigned mult_latency = 3;       // pipelined DSP multiply
  static constexpr unsigned mem_read_latency = 1;
  static constexpr unsigned write_back_latency = 1;  // quantize + activation + store
  static constexpr unsigned call_overhead = 4;       // ap_ctrl_hs start/done handshake
};

namespace estimate_detail {
constexpr unsigned ceil_div(unsigned a, unsigned b) {
  return (a + b - 1) / b;
}
constexpr unsigned ceil_log2(unsigned n) {
  unsigned k = 0;
  while ((1u << k) < n) ++k;
  return k;
}
constexpr unsigned max_u(unsigned a, unsigned b) {
  return a > b ? a : b;
}
constexpr unsigned min_u(unsigned a, unsigned b) {
  return a < b ? a : b;
}
}  // namespace estimate_detail

// DSP48 slices for one a x b-bit signed multiplier: the wider operand is split into 27-bit
// pieces and the narrower into 18-bit pieces (one slice per piece pair).
constexpr unsigned dsp_per_mult(unsigned a_bits, unsigned b_bits) {
  using namespace estimate_detail;
  const unsigned wide = max_u(a_bits, b_bits), narrow = min_u(a_bits, b_bits);
  return ceil_div(wide, fpga_target::dsp_a_bits) * ceil_div(narrow, fpga_target::dsp_b_bits);
}

// BRAM18 blocks for one memory of depth x width bits (0 when it is shallow enough for
// LUTRAM, where a partitioned weight bank of n_out x reuse words ends up).
constexpr unsigned bram18_for(unsigned depth, unsigned width) {
  using namespace estimate_detail;
  if (depth <= fpga_target::lutram_max_depth) return 0;
  const unsigned by_width = ceil_div(width, 36);
  const unsigned by_depth = ceil_div(depth * ceil_div(width, by_width), fpga_target::bram18_bits);
  return by_width * (by_depth == 0 ? 1 : by_depth);
}

template <class C>
struct fpga_estimate {
  // --- cycles -----------------------------------------------------------------------------
  // A pipelined loop of N iterations at II with iteration depth D takes (N - 1) * II + D.
  static constexpr unsigned pipelined(unsigned trips, unsigned ii, unsigned depth) {
    return (trips - 1) * ii + depth;
  }
  // Forward layer L: ForwardRows (n_out trips, II = reuse), each row a tree of
  // ceil(n_in / reuse) products summed over `reuse` cycles.
  static constexpr unsigned forward_layer_cycles(unsigned l) {
    using namespace estimate_detail;
    const unsigned n_in = C::dims[l], n_out = C::dims[l + 1];
    const unsigned n_mult = ceil_div(n_in, C::reuse);
    const unsigned depth = fpga_target::mem_read_latency + fpga_target::mult_latency + ceil_log2(n_mult) +
                           C::reuse + fpga_target::write_back_latency;
    return pipelined(n_out, C::reuse, depth);
  }
  static constexpr unsigned forward_cycles() {
    unsigned c = 0;
    for (unsigned l = 0; l < C::n_layers; ++l) c += forward_layer_cycles(l);
    return c;
  }
  static constexpr unsigned argmax_cycles() { return pipelined(C::dims[C::n_layers] - 1, 1, 2); }
  // One DDQN_OP_INFER call: read the state from BRAM, forward, argmax, write Q-values.
  static constexpr unsigned inference_cycles() {
    return fpga_target::call_overhead + C::dims[0] + forward_cycles() + argmax_cycles() +
           C::dims[C::n_layers];
  }
  // Backward layer L: GradRows (n_out trips, II 1, n_in products unrolled) and, for L > 0,
  // ErrorCols (n_in trips, II 1, n_out products summed by a tree).
  static constexpr unsigned backward_layer_cycles(unsigned l) {
    using namespace estimate_detail;
    const unsigned n_in = C::dims[l], n_out = C::dims[l + 1];
    const unsigned grad_depth =
        fpga_target::mem_read_latency + fpga_target::mult_latency + 1 + fpga_target::write_back_latency;
    unsigned c = pipelined(n_out, 1, grad_depth);
    if (l > 0) {
      c += pipelined(n_in, 1,
                     fpga_target::mem_read_latency + fpga_target::mult_latency + ceil_log2(n_out) +
                         fpga_target::write_back_latency);
    }
    return c;
  }
  static constexpr unsigned backward_cycles() {
    unsigned c = 0;
    for (unsigned l = 0; l < C::n_layers; ++l) c += backward_layer_cycles(l);
    return c;
  }
  // DQfD's large-margin choice on an expert transition (MarginArgmax): n_actions - 1 compare-selects
  // of Q(s, a) + l(a_E, a) at II 1, each an add, a compare and a select, then J_E's subtraction.
  // Adders and comparators only: no DSP. Counted for every transition (the schedule is static).
  static constexpr unsigned margin_cycles() { return pipelined(C::dims[C::n_layers] - 1, 1, 3) + 1; }
  // Per transition: Q_online(s') and Q_target(s') for the target, Q_online(s), the margin choice and
  // backward.
  static constexpr unsigned per_sample_cycles() {
    return 3 * (forward_cycles() + argmax_cycles()) + margin_cycles() + backward_cycles() + 4;
  }
  // Every parameter once per optimizer pass (velocity, then weights), II 1.
  static constexpr unsigned parameter_pass_cycles() {
    return pipelined(qnet_dims<C>::n_params(), 1,
                     fpga_target::mem_read_latency + fpga_target::mult_latency + 2);
  }
  static constexpr unsigned train_step_cycles(unsigned batch) {
    return fpga_target::call_overhead + parameter_pass_cycles() /* clear grads */ + batch +
           batch * per_sample_cycles() + 2 * parameter_pass_cycles();
  }
  static constexpr unsigned soft_update_cycles() {
    return fpga_target::call_overhead + parameter_pass_cycles();
  }
  static constexpr double cycles_to_us(unsigned cycles) { return cycles / fpga_target::clock_mhz; }

  // --- DSP slices ---------------------------------------------------------------------------
  static constexpr unsigned forward_dsp() {
    using namespace estimate_detail;
    unsigned d = 0;
    for (unsigned l = 0; l < C::n_layers; ++l) {
      const unsigned in_bits = l == 0 ? C::in_t::width : C::act_t::width;
      d += ceil_div(C::dims[l], C::reuse) * dsp_per_mult(in_bits, C::w_t::width);
    }
    return d;
  }
  static constexpr unsigned training_extra_dsp() {
    unsigned d = 0;
    for (unsigned l = 0; l < C::n_layers; ++l) {
      const unsigned in_bits = l == 0 ? C::in_t::width : C::act_t::width;
      d += C::dims[l] * dsp_per_mult(C::delta_t::width, in_bits);                       // GradCols
      if (l > 0) d += C::dims[l + 1] * dsp_per_mult(C::w_t::width, C::delta_t::width);  // ErrorRows
    }
    d += dsp_per_mult(C::hyper_t::width, C::vel_t::width) * 2;     // mu * v and lr * v
    d += dsp_per_mult(C::hyper_t::width, C::master_t::width) * 2;  // soft update products
    return d;
  }
  static constexpr unsigned total_dsp() { return forward_dsp() + training_extra_dsp(); }

  // --- BRAM18 blocks ------------------------------------------------------------------------
  // Weight, target, master, momentum and gradient arrays are partitioned into ceil(n_in / reuse)
  // banks (cyclic on the input dimension) of depth n_out * reuse each.
  static constexpr unsigned tensor_bram(unsigned width) {
    using namespace estimate_detail;
    unsigned b = 0;
    for (unsigned l = 0; l < C::n_layers; ++l) {
      const unsigned banks = ceil_div(C::dims[l], C::reuse);
      b += banks * bram18_for(C::dims[l + 1] * C::reuse, width) + bram18_for(C::dims[l + 1], width);
    }
    return b;
  }
  static constexpr unsigned batch_buffer_bram() {
    const unsigned n_in = C::dims[0];
    return 2 * bram18_for(C::max_batch * n_in, C::in_t::width) + bram18_for(C::max_batch, 32) +
           bram18_for(C::max_batch, C::reward_t::width) + 2 * bram18_for(C::max_batch, 8);  // done, expert
  }
  // Bits held in LUTRAM (the partitioned banks of the four network-shaped tensors).
  static constexpr unsigned tensor_lutram_bits(unsigned width) {
    using namespace estimate_detail;
    unsigned bits = 0;
    for (unsigned l = 0; l < C::n_layers; ++l) {
      const unsigned depth = C::dims[l + 1] * C::reuse;
      if (bram18_for(depth, width) == 0) bits += ceil_div(C::dims[l], C::reuse) * depth * width;
      if (bram18_for(C::dims[l + 1], width) == 0) bits += C::dims[l + 1] * width;
    }
    return bits;
  }
  static constexpr unsigned lutram_bits() {
    return 2 * tensor_lutram_bits(C::w_t::width) + 2 * tensor_lutram_bits(C::master_t::width) +
           tensor_lutram_bits(C::vel_t::width) + tensor_lutram_bits(C::grad_t::width);
  }
  static constexpr unsigned total_bram18() {
    return 2 * tensor_bram(C::w_t::width) + 2 * tensor_bram(C::master_t::width) +
           tensor_bram(C::vel_t::width) + tensor_bram(C::grad_t::width) + batch_buffer_bram();
  }
};

}  // namespace cpsdrive::hls
