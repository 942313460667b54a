// cpsdrive/hls/qnet_config.hpp - compile-time configuration of the Q-network kernel.
//
// Role: one struct carries every size, numeric type and parallelism knob of the network,
// and is passed to each kernel template as `C`, so one kernel serves many networks and the
// numbers live in one place. Never depends on anything outside hls/.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/fixed.hpp"

namespace cpsdrive::hls {

// The default network, sized for the paper's observation and action set.
//
// Input (16 features, normalised by the host): 9 range beams (the paper's nine range
// sensors), speed, brake, gear (the paper's remaining inputs), plus what our simulator adds
// for lane keeping and platooning: lateral offset, heading error, gap to the car ahead and
// relative speed. Output: 9 discrete actions = 3 steering levels x 3 acceleration levels.
struct qnet_default_config {
  // Dense layers: dims[0] inputs, dims[n_layers] outputs; every hidden layer is ReLU, the
  // output layer is linear (Q-values).
  static constexpr unsigned n_layers = 3;
  static constexpr unsigned dims[n_layers + 1] = {16, 32, 32, 9};
  static constexpr unsigned max_batch = 64;  // largest training batch the kernel accepts

  // Initiation interval of each layer's row pipeline: every row (output neuron) reuses its
  // ceil(n_in / reuse) multipliers `reuse` times. 1 = one multiplier per input column.
  static constexpr unsigned reuse = 1;

  // Numeric types (see docs/hls-kernel.md, "Fixed-point widths"). The forward datapath is
  // 16 x 16 bits (one DSP48 multiplier each, and packed multiply-adds in C-simulation);
  // training keeps 28-bit master weights so that small SGD steps are not lost.
  using in_t = fixed<16, 6, AP_RND_CONV, AP_SAT>;       // normalised state features, +-32
  using act_t = fixed<16, 6, AP_RND_CONV, AP_SAT>;      // hidden activations (after ReLU)
  using w_t = fixed<16, 3, AP_RND_CONV, AP_SAT>;        // forward weights and biases, LSB 2^-13
  using master_t = fixed<28, 4, AP_RND_CONV, AP_SAT>;   // training master weights, LSB 2^-24
  using acc_t = fixed<32, 9>;                           // 16x16 products exactly (23 frac bits)
  using q_t = fixed<32, 12, AP_RND_CONV, AP_SAT>;       // Q-values, +-2048
  using reward_t = fixed<24, 10, AP_RND_CONV, AP_SAT>;  // per-step reward, +-512
  using delta_t = fixed<32, 12, AP_RND_CONV, AP_SAT>;   // back-propagated error signals
  using bacc_t = fixed<64, 31>;                         // w x delta products exactly (33 frac bits)
  using grad_t = fixed<40, 12, AP_RND_CONV, AP_SAT>;    // gradient accumulators, LSB 2^-28
  using vel_t = fixed<32, 8, AP_RND_CONV, AP_SAT>;      // SGD momentum buffer, LSB 2^-24
  using hyper_t = fixed<32, 2, AP_RND_CONV, AP_SAT>;    // lr, momentum, gamma, phi in [-2, 2)
  using loss_t = fixed<40, 16, AP_RND_CONV, AP_SAT>;    // reported mean TD loss

  // Loss of the temporal-difference error: Huber with threshold 1 (true) or squared error.
  static constexpr bool huber_loss = true;
};

// The paper's controller input (its "nine range beams, speed, brake and gear"): the default network
// with 12 inputs, the first twelve features of the default observation. Same widths and sizes
// otherwise, so one accelerator design serves both (only the first layer's width differs).
struct qnet_paper12_config : qnet_default_config {
  static constexpr unsigned dims[n_layers + 1] = {12, 32, 32, 9};
};

// pick_type<B, T, F>::type is T when B holds, else F (the kernel avoids <type_traits>).
template <bool B, class T, class F>
struct pick_type {
  using type = T;
};
template <class T, class F>
struct pick_type<false, T, F> {
  using type = F;
};

// Derived sizes of layer L of a configuration (constexpr, so they are static loop bounds).
template <class C, unsigned L>
struct layer_dims {
  static_assert(L < C::n_layers, "layer index out of range");
  static constexpr unsigned n_in = C::dims[L];
  static constexpr unsigned n_out = C::dims[L + 1];
  static constexpr bool is_output = (L + 1 == C::n_layers);
  using in_t = typename pick_type<L == 0, typename C::in_t, typename C::act_t>::type;
  using out_t = typename pick_type<is_output, typename C::q_t, typename C::act_t>::type;
};

// Sizes of the whole network.
template <class C>
struct qnet_dims {
  static constexpr unsigned n_params() {
    unsigned n = 0;
    for (unsigned l = 0; l < C::n_layers; ++l) n += C::dims[l] * C::dims[l + 1] + C::dims[l + 1];
    return n;
  }
  // A signature of the layout (sizes and widths) stored in weight images, so that weights of
  // another network are refused instead of misread. FNV-1a over the numbers.
  static constexpr uint32_t layout_signature() {
    uint32_t h = 2166136261u;
    auto mix = [&h](uint32_t v) {
      for (unsigned k = 0; k < 4; ++k) {
        h ^= (v >> (8 * k)) & 0xFFu;
        h *= 16777619u;
      }
    };
    mix(C::n_layers);
    for (unsigned l = 0; l <= C::n_layers; ++l) mix(C::dims[l]);
    mix(static_cast<uint32_t>(C::master_t::width));
    mix(static_cast<uint32_t>(C::master_t::iwidth));
    return h;
  }
};

}  // namespace cpsdrive::hls
