// cpsdrive/hls/dense.hpp - one fully connected layer: forward pass and back-propagation.
//
// Role: the only place that multiplies weights by activations. Forward: y = act(W x + b),
// with ReLU on hidden layers and identity on the output layer. Backward: accumulate dL/dW
// and dL/db, and the error signal for the layer below. Never depends on anything outside hls/.
//
// Hardware shape: the Rows loop is pipelined with II = C::reuse and its Cols loop is
// unrolled, so each layer instantiates ceil(n_in / reuse) multipliers that each serve `reuse`
// products per row; the weight rows are partitioned to feed them in one cycle.
#pragma once

#include "cpsdrive/hls/csim_fast.hpp"
#include "cpsdrive/hls/qnet_config.hpp"
#include "cpsdrive/hls/qnet_storage.hpp"

namespace cpsdrive::hls {

// This is the loop the accelerator runs; dense_forward (below) is what callers use.
template <class C, unsigned L>
void dense_forward_plain(const layer_tensor<typename C::w_t, C::dims[L], C::dims[L + 1]>& p,
                         const typename layer_dims<C, L>::in_t x[C::dims[L]],
                         typename layer_dims<C, L>::out_t y[C::dims[L + 1]], bool active[C::dims[L + 1]]) {
  using D = layer_dims<C, L>;
  using acc_t = typename C::acc_t;
  constexpr unsigned reuse = C::reuse;
  constexpr unsigned n_mult = (D::n_in + reuse - 1) / reuse;
  (void)n_mult;
#pragma HLS ARRAY_PARTITION variable = p.w cyclic factor = n_mult dim = 2
#pragma HLS ARRAY_PARTITION variable = x cyclic factor = n_mult
ForwardRows:
  for (unsigned o = 0; o < D::n_out; ++o) {
#pragma HLS PIPELINE II = reuse
    acc_t acc = p.b[o];
  ForwardCols:
    for (unsigned i = 0; i < D::n_in; ++i) {
      acc += p.w[o][i] * x[i];  // exact: acc_t holds every product bit (see qnet_config)
    }
    active[o] = acc > acc_t(0);
    if constexpr (D::is_output) {
      y[o] = acc;  // linear Q-value output, quantized once
    } else {
      // ReLU, then one quantization. Selecting the accumulator (rather than the result)
      // keeps the C-simulation free of a data-dependent branch per neuron.
      const acc_t relu = active[o] ? acc : acc_t(0);
      y[o] = relu;
    }
  }
}

// Forward pass of layer L (see dense_forward_plain). In C-simulation with the native type and
// the default formats, the same bits come from raw-integer loops (csim_fast.hpp).
template <class C, unsigned L>
void dense_forward(const layer_tensor<typename C::w_t, C::dims[L], C::dims[L + 1]>& p,
                   const typename layer_dims<C, L>::in_t x[C::dims[L]],
                   typename layer_dims<C, L>::out_t y[C::dims[L + 1]], bool active[C::dims[L + 1]]) {
#if CPSDRIVE_HLS_CSIM_FAST
  if constexpr (csim_fast::forward_fast_ok<C, L>()) {
    csim_fast::dense_forward<C, L>(p, x, y, active);
    return;
  }
#endif
  dense_forward_plain<C, L>(p, x, y, active);
}

// Back-propagation through layer L for one sample.
//   x: the layer's input of the forward pass; x_active: the ReLU mask of the layer below
//   (which produced x); dout: dL/d(output), the activation's derivative already applied;
//   g: gradient accumulators (+=); din: dL/d(input) times the ReLU derivative of the layer
//   below (only computed for L > 0: the network input needs no error signal).
// This is the loop the accelerator runs; dense_backward (below) is what callers use.
template <class C, unsigned L>
void dense_backward_plain(const layer_tensor<typename C::w_t, C::dims[L], C::dims[L + 1]>& p,
                          const typename layer_dims<C, L>::in_t x[C::dims[L]],
                          const bool x_active[C::dims[L]], const typename C::delta_t dout[C::dims[L + 1]],
                          layer_tensor<typename C::grad_t, C::dims[L], C::dims[L + 1]>& g,
                          typename C::delta_t din[C::dims[L]]) {
  using D = layer_dims<C, L>;
  using delta_t = typename C::delta_t;
  using bacc_t = typename C::bacc_t;
GradRows:
  for (unsigned o = 0; o < D::n_out; ++o) {
#pragma HLS PIPELINE II = 1
    g.b[o] += dout[o];
  GradCols:
    for (unsigned i = 0; i < D::n_in; ++i) {
      g.w[o][i] += dout[o] * x[i];
    }
  }
  if constexpr (L > 0) {
  ErrorCols:
    for (unsigned i = 0; i < D::n_in; ++i) {
#pragma HLS PIPELINE II = 1
      bacc_t sum = bacc_t(0);
    ErrorRows:
      for (unsigned o = 0; o < D::n_out; ++o) sum += p.w[o][i] * dout[o];  // exact (bacc_t)
      din[i] = x_active[i] ? delta_t(sum) : delta_t(0);  // ReLU derivative of the layer below
    }
  } else {
    (void)x_active;
    (void)din;
  }
}

// Back-propagation through layer L (see dense_backward_plain). In C-simulation with the native
// type and the default formats, the same bits come from raw-integer loops (csim_fast.hpp).
template <class C, unsigned L>
void dense_backward(const layer_tensor<typename C::w_t, C::dims[L], C::dims[L + 1]>& p,
                    const typename layer_dims<C, L>::in_t x[C::dims[L]], const bool x_active[C::dims[L]],
                    const typename C::delta_t dout[C::dims[L + 1]],
                    layer_tensor<typename C::grad_t, C::dims[L], C::dims[L + 1]>& g,
                    typename C::delta_t din[C::dims[L]]) {
#if CPSDRIVE_HLS_CSIM_FAST
  if constexpr (csim_fast::backward_fast_ok<C, L>()) {
    csim_fast::dense_backward<C, L>(p, x, x_active, dout, g, din);
    return;
  }
#endif
  dense_backward_plain<C, L>(p, x, x_active, dout, g, din);
}

}  // namespace cpsdrive::hls
