// cpsdrive/hls/qnet_forward.hpp - the Q-network's forward pass and greedy action choice.
//
// Role: state -> Q-values through every layer (template recursion over the layers, so each
// layer's loops keep their own static bounds), and argmax over the Q-values. Never depends
// on anything outside hls/.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/dense.hpp"
#include "cpsdrive/hls/qnet_storage.hpp"

namespace cpsdrive::hls {

template <class C>
using qnet_params = qnet_tensor<C, typename C::w_t>;

// Forward from layer L on, keeping every layer's output in `acts` (needed for training).
template <class C, unsigned L = 0>
void qnet_forward_layers(const qnet_params<C>& net, const typename layer_dims<C, L>::in_t x[C::dims[L]],
                         qnet_activations<C>& acts) {
  auto& y = layer_out<L>(acts);
  dense_forward<C, L>(layer<L>(net), x, y, layer_active<L>(acts));
  if constexpr (L + 1 < C::n_layers) qnet_forward_layers<C, L + 1>(net, y, acts);
}

// The Q-values of the last forward pass held in `acts`.
template <class C>
const typename C::q_t* qnet_q_values(qnet_activations<C>& acts) {
  return layer_out<C::n_layers - 1>(acts);
}

// Index of the largest of n values; ties go to the lowest index, so the choice is defined
// and identical in the fixed-point kernel and the float model.
template <unsigned N, class T>
uint32_t argmax(const T v[N]) {
  uint32_t best = 0;
ArgmaxLoop:
  for (uint32_t k = 1; k < N; ++k) {
#pragma HLS PIPELINE II = 1
    if (v[k] > v[best]) best = k;
  }
  return best;
}

// One inference: Q-values of `state` into q, returns the greedy action.
template <class C>
uint32_t qnet_infer(const qnet_params<C>& net, const typename C::in_t state[C::dims[0]],
                    typename C::q_t q[C::dims[C::n_layers]]) {
  constexpr unsigned n_actions = C::dims[C::n_layers];
  qnet_activations<C> acts;
  qnet_forward_layers<C>(net, state, acts);
  const typename C::q_t* out = qnet_q_values<C>(acts);
CopyQ:
  for (unsigned k = 0; k < n_actions; ++k) q[k] = out[k];
  return argmax<n_actions>(q);
}

}  // namespace cpsdrive::hls
