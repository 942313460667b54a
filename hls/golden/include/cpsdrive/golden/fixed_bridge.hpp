// cpsdrive/golden/fixed_bridge.hpp - moving networks and states between the fixed-point
// kernel's types and the float golden model, and a deterministic weight initialiser.
//
// Role: host-side glue for tests, the C-simulation test bench and training through the
// kernel. The kernel itself never sees floats or heap memory.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/golden/qnet_float.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "cpsdrive/hls/qnet_forward.hpp"

namespace cpsdrive::golden {

template <class C>
std::vector<unsigned> dims_of() {
  return std::vector<unsigned>(C::dims, C::dims + C::n_layers + 1);
}

// The fixed-point network's weights as exact doubles (or rounded to float).
template <class Scalar, class C, class T>
qnet_float_params<Scalar> to_float_params(const hls::qnet_tensor<C, T>& net) {
  auto p = qnet_float_params<Scalar>::zeros(dims_of<C>());
  std::size_t l = 0, k = 0;
  // for_each_param walks layers in order: weights row-major, then biases.
  hls::for_each_param(net, [&](const T& v) {
    const Eigen::Index n_w = p.w[l].size();
    const Eigen::Index n_b = p.b[l].size();
    const auto idx = static_cast<Eigen::Index>(k);
    if (idx < n_w) {
      p.w[l](idx / p.w[l].cols(), idx % p.w[l].cols()) = static_cast<Scalar>(v.to_double());
    } else {
      p.b[l][idx - n_w] = static_cast<Scalar>(v.to_double());
    }
    if (++k == static_cast<std::size_t>(n_w + n_b)) {
      k = 0;
      ++l;
    }
  });
  return p;
}

// The weights and states of the tests and benches come from base's SplitMix64: fully specified, so
// the same seed gives the same weights on every platform (std:: distributions are not).
using splitmix64 = base::splitmix64;

template <class C, unsigned L>
void init_layers(hls::qnet_params<C>& net, splitmix64& rng) {
  if constexpr (L < C::n_layers) {
    auto& lay = hls::layer<L>(net);
    const double bound = std::sqrt(6.0 / C::dims[L]);
    for (unsigned o = 0; o < C::dims[L + 1]; ++o) {
      for (unsigned i = 0; i < C::dims[L]; ++i) lay.w[o][i] = rng.next_uniform(-bound, bound);
      lay.b[o] = 0.0;
    }
    init_layers<C, L + 1>(net, rng);
  }
}

// He-uniform initialisation (bound sqrt(6 / n_in)) of the weights, zero biases, quantized to
// the kernel's weight type: a ReLU network's usual start.
template <class C>
void init_he_uniform(hls::qnet_params<C>& net, std::uint64_t seed) {
  splitmix64 rng(seed);
  init_layers<C, 0>(net, rng);
}

// A training core started from He-uniform weights: target = online, masters = the forward
// copies, momentum 0.
template <class C>
void init_core(hls::ddqn_core<C>& core, std::uint64_t seed) {
  init_he_uniform<C>(core.online, seed);
  core.target = core.online;
  hls::ddqn_reset_training(core);
}

// The largest and smallest values of a fixed-point type.
template <class T>
T largest() {
  return hls::from_raw_bits<T>(static_cast<std::int64_t>((std::uint64_t(1) << (T::width - 1)) - 1));
}
template <class T>
T smallest() {
  return hls::from_raw_bits<T>(-static_cast<std::int64_t>(std::uint64_t(1) << (T::width - 1)));
}

// A finite float converted to a signed RND_CONV / SAT fixed-point type of at most 32 bits, with
// the bits of T(double(f)) but without the general conversion's frexp / ldexp: v = f * 2^F is
// exact in a double (a float's 24-bit significand, F <= 60 fraction bits), values at or beyond
// the range saturate, and inside it v = t + fr with t = trunc(v) and fr exact, so the rounding
// to nearest, ties to even, is decided by comparing fr with +-0.5.
template <class T>
T quantize_finite_float(float f) {
#if CPSDRIVE_HLS_CSIM_FAST
  constexpr int frac = T::width - T::iwidth;
  if constexpr (hls::csim_fast::is_format<T, T::width, T::iwidth, hls::AP_RND_CONV, hls::AP_SAT>::value &&
                T::width <= 32 && frac >= 0 && frac <= 60) {
    const double v = static_cast<double>(f) * static_cast<double>(std::int64_t(1) << frac);
    constexpr double hi = static_cast<double>((std::int64_t(1) << (T::width - 1)) - 1);
    constexpr double lo = -hi - 1.0;
    if (v >= hi) return hls::from_raw_bits<T>(static_cast<std::int64_t>(hi));
    if (v <= lo) return hls::from_raw_bits<T>(static_cast<std::int64_t>(lo));
    const auto t = static_cast<std::int64_t>(v);   // toward zero, exact: |v| < 2^31
    const double fr = v - static_cast<double>(t);  // exact: the fraction bits of v
    // floor(v) and whether the dropped part (fr, or fr + 1 below a negative t) rounds it up.
    const std::int64_t q = fr >= 0.0 ? t : t - 1;
    const bool odd = (q & 1) != 0;
    const bool up = fr >= 0.0 ? (fr > 0.5 || (fr == 0.5 && odd)) : (fr > -0.5 || (fr == -0.5 && odd));
    return hls::from_raw_bits<T>(up ? q + 1 : q);
  }
#endif
  return T(static_cast<double>(f));
}

// A float state quantized to the kernel's input type. Non-finite features are defined:
// NaN becomes 0 and +-inf saturates (the input type saturates); returns how many features
// were not finite, so callers can flag a faulty sensor instead of acting on garbage.
template <class C>
unsigned quantize_state(const float* x, typename C::in_t out[C::dims[0]]) {
  unsigned n_bad = 0;
  for (unsigned i = 0; i < C::dims[0]; ++i) {
    if (std::isnan(x[i])) {
      out[i] = 0;
      ++n_bad;
    } else if (std::isinf(x[i])) {
      out[i] = x[i] > 0 ? largest<typename C::in_t>() : smallest<typename C::in_t>();
      ++n_bad;
    } else {
      out[i] = quantize_finite_float<typename C::in_t>(x[i]);
    }
  }
  return n_bad;
}

}  // namespace cpsdrive::golden
