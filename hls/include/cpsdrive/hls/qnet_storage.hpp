// cpsdrive/hls/qnet_storage.hpp - fixed-size storage shaped like the Q-network.
//
// Role: the weights, their gradients and the optimizer's momentum all have the network's
// shape; `qnet_tensor<C, T>` holds one such set with element type T, as one plain array pair
// per layer (so HLS can partition each layer's arrays on its own). Layers are reached with
// `layer<L>(t)`, resolved at compile time. Never depends on anything outside hls/.
#pragma once

#include "cpsdrive/hls/qnet_config.hpp"

namespace cpsdrive::hls {

// One dense layer's parameters (or gradients, or momenta): w[out][in] and b[out].
template <class T, unsigned N_IN, unsigned N_OUT>
struct layer_tensor {
  static constexpr unsigned n_in = N_IN, n_out = N_OUT;
  T w[N_OUT][N_IN];
  T b[N_OUT];
};

// Layers L .. n_layers-1 of configuration C, as a compile-time chain.
template <class C, class T, unsigned L = 0, bool End = (L == C::n_layers)>
struct qnet_tensor_chain {
  static constexpr bool is_end = false;
  layer_tensor<T, C::dims[L], C::dims[L + 1]> layer;
  qnet_tensor_chain<C, T, L + 1> rest;
};
template <class C, class T, unsigned L>
struct qnet_tensor_chain<C, T, L, true> {
  static constexpr bool is_end = true;
};

template <class C, class T>
using qnet_tensor = qnet_tensor_chain<C, T, 0>;

// layer<L>(tensor): the L-th layer's arrays (template recursion, no run-time cost).
template <unsigned L, class C, class T, unsigned K>
constexpr auto& layer(qnet_tensor_chain<C, T, K>& t) {
  if constexpr (L == K) {
    return t.layer;
  } else {
    return layer<L>(t.rest);
  }
}
template <unsigned L, class C, class T, unsigned K>
constexpr const auto& layer(const qnet_tensor_chain<C, T, K>& t) {
  if constexpr (L == K) {
    return t.layer;
  } else {
    return layer<L>(t.rest);
  }
}

// What back-propagation needs of one forward pass: every layer's output (hidden ones after
// ReLU; the last one holds the Q-values) and, per neuron, whether its pre-activation was
// positive. The mask is kept apart from the output because an output that rounds to 0 can
// come from a positive pre-activation, whose ReLU derivative is still 1.
template <class C, unsigned L = 0, bool End = (L == C::n_layers)>
struct qnet_activation_chain {
  typename layer_dims<C, L>::out_t out[C::dims[L + 1]];
  bool active[C::dims[L + 1]];
  qnet_activation_chain<C, L + 1> rest;
};
template <class C, unsigned L>
struct qnet_activation_chain<C, L, true> {};

template <class C>
using qnet_activations = qnet_activation_chain<C, 0>;

template <unsigned L, class C, unsigned K>
constexpr auto& layer_active(qnet_activation_chain<C, K>& a) {
  if constexpr (L == K) {
    return a.active;
  } else {
    return layer_active<L>(a.rest);
  }
}

template <unsigned L, class C, unsigned K>
constexpr auto& layer_out(qnet_activation_chain<C, K>& a) {
  if constexpr (L == K) {
    return a.out;
  } else {
    return layer_out<L>(a.rest);
  }
}

// Apply f(dst_elem, src_elem) to every pair of elements of two same-shaped tensors, layer by
// layer; used by the optimizer and the soft update.
template <class DstChain, class SrcChain, class F>
void for_each_pair(DstChain& dst, SrcChain& src, F f) {
  if constexpr (!DstChain::is_end) {
    constexpr unsigned n_in = decltype(dst.layer)::n_in, n_out = decltype(dst.layer)::n_out;
  PairRows:
    for (unsigned o = 0; o < n_out; ++o) {
    PairCols:
      for (unsigned i = 0; i < n_in; ++i) {
#pragma HLS PIPELINE II = 1
        f(dst.layer.w[o][i], src.layer.w[o][i]);
      }
      f(dst.layer.b[o], src.layer.b[o]);
    }
    for_each_pair(dst.rest, src.rest, f);
  }
}

// Apply f(elem) to every element of a (const or mutable) tensor in its canonical order:
// layer by layer, each layer's weights row by row, then its biases. This order defines the
// weight-image layout.
template <class Chain, class F>
void for_each_param(Chain& t, F f) {
  if constexpr (!Chain::is_end) {
    constexpr unsigned n_in = decltype(t.layer)::n_in, n_out = decltype(t.layer)::n_out;
  ParamRows:
    for (unsigned o = 0; o < n_out; ++o) {
    ParamCols:
      for (unsigned i = 0; i < n_in; ++i) {
#pragma HLS PIPELINE II = 1
        f(t.layer.w[o][i]);
      }
    }
  ParamBias:
    for (unsigned o = 0; o < n_out; ++o) f(t.layer.b[o]);
    for_each_param(t.rest, f);
  }
}

// Set every element of a tensor to zero.
template <class C, class T>
void clear(qnet_tensor<C, T>& t) {
  for_each_param(t, [](T& x) { x = T(0); });
}

}  // namespace cpsdrive::hls
