// cpsdrive/hls/csim_fast.hpp - C-simulation-only raw-integer versions of the hot loops.
//
// Role: the hot loops of inference and training (the forward layer, back-propagation's
// gradient and error sums, SGD with momentum, the soft target update) written on the raw
// integer words of the native
// fixed-point type, for the exact formats of qnet_default_config only, so that a host that
// trains through the kernel's C-simulation runs at native integer speed. Each function
// computes the same bits as the plain fixed-point loop it replaces, for every input
// (tests/hls/test_csim_fast.cpp compares them on random and boundary words); the derivation
// of each formula is written beside it.
//
// What the accelerator computes is defined by the plain loops (dense.hpp, ddqn_train.hpp):
// this header is compiled only for C-simulation with the native type (not under Vitis HLS'
// __SYNTHESIS__, not with Xilinx's ap_fixed, not with CPSDRIVE_HLS_NO_CSIM_FAST), and each
// caller falls back to its plain loop (if constexpr on the configuration's types) whenever a
// format differs from the one a formula was derived for.
//
// Never depends on anything outside hls/. Plain loops only: no intrinsics headers, no STL.
// docs/hls-kernel.md ("C-simulation fast paths") lists the twins and how they were checked.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/qnet_config.hpp"
#include "cpsdrive/hls/qnet_storage.hpp"

#if !defined(__SYNTHESIS__) && !defined(CPSDRIVE_USE_AP_FIXED) && !defined(CPSDRIVE_HLS_NO_CSIM_FAST)
#define CPSDRIVE_HLS_CSIM_FAST 1
#else
#define CPSDRIVE_HLS_CSIM_FAST 0
#endif

#if CPSDRIVE_HLS_CSIM_FAST

namespace cpsdrive::hls::csim_fast {

// True when T is exactly the signed native fixed<W, I, Q, O>.
template <class T, int W, int I, ap_q_mode Q, ap_o_mode O>
struct is_format {
  static constexpr bool value = false;
};
template <int W, int I, ap_q_mode Q, ap_o_mode O>
struct is_format<native_fixed<W, I, Q, O, 0, true>, W, I, Q, O> {
  static constexpr bool value = true;
};
template <class T, int W, int I>
inline constexpr bool is_rnd_sat = is_format<T, W, I, AP_RND_CONV, AP_SAT>::value;

// A configuration may opt out with `static constexpr bool csim_plain = true;` (the tests use
// this to run the plain loops on the default formats and compare).
template <class C>
constexpr bool enabled() {
  if constexpr (requires { C::csim_plain; }) {
    return !C::csim_plain;
  } else {
    return true;
  }
}

// The value of type T whose raw word is r (r already in T's range).
template <class T>
inline T raw_value(int64_t r) {
  return T(detail::raw_tag{}, static_cast<typename T::raw_t>(r));
}

// floor(s / 2^K) rounded to nearest, ties to even (AP_RND_CONV dropping K bits):
// quantize() adds 1 to the floor when the half bit is set and (the floor is odd or a lower
// bit is set). Adding 2^(K-1) - 1 + (bit K of s) before the floor does exactly that: the sum
// carries past bit K iff the dropped part is > half, or == half with an odd floor.
// Needs |s| + 2^K < 2^63 (every caller's s is far smaller).
template <int K>
inline int64_t rne_shift(int64_t s) {
  static_assert(K >= 1 && K < 62, "rne_shift: shift out of range");
  return (s + ((int64_t(1) << (K - 1)) - 1) + ((s >> K) & 1)) >> K;
}

// AP_SAT into a signed W-bit word. One unsigned comparison finds both overflows; they are rare
// in training, so the branch is predicted and the common path costs two instructions.
template <int W>
inline int64_t saturate(int64_t q) {
  constexpr int64_t hi = (int64_t(1) << (W - 1)) - 1;
  constexpr int64_t lo = -hi - 1;
  if (__builtin_expect(static_cast<uint64_t>(q - lo) > static_cast<uint64_t>(hi - lo), 0))
    return q < lo ? lo : hi;
  return q;
}

// ---------------------------------------------------------------------------------------
// Forward pass of one dense layer (dense.hpp, dense_forward_plain).
//
// Formats: x fixed<16,6> (10 fraction bits), w fixed<16,3> (13), acc fixed<32,9> TRN/WRAP
// (23 = 13 + 10, so every product is exact in acc's LSBs and acc_t += w * x is a 32-bit
// addition modulo 2^32); the bias converts exactly, shifted left by 10 (it fits 26 bits).
// A 16 x 16-bit product fits 31 bits, so it is formed in int32 and summed in uint32 (the
// modular sum, and g++ turns the loop into packed 16-bit multiply-adds).
//   hidden: y = RND_CONV drops 13 bits of max(acc, 0), SAT clamps to 16 bits (act fixed<16,6>);
//   output: y = RND_CONV drops 3 bits of acc, SAT to 32 bits (q fixed<32,12>, 20 fraction bits).
template <class C, unsigned L>
constexpr bool forward_fast_ok() {
  using D = layer_dims<C, L>;
  return enabled<C>() && is_rnd_sat<typename D::in_t, 16, 6> && is_rnd_sat<typename C::w_t, 16, 3> &&
         is_format<typename C::acc_t, 32, 9, AP_TRN, AP_WRAP>::value &&
         (D::is_output ? is_rnd_sat<typename D::out_t, 32, 12> : is_rnd_sat<typename D::out_t, 16, 6>);
}

template <class C, unsigned L>
void dense_forward(const layer_tensor<typename C::w_t, C::dims[L], C::dims[L + 1]>& p,
                   const typename layer_dims<C, L>::in_t x[C::dims[L]],
                   typename layer_dims<C, L>::out_t y[C::dims[L + 1]], bool active[C::dims[L + 1]]) {
  using D = layer_dims<C, L>;
  using out_t = typename D::out_t;
  constexpr unsigned n_in = D::n_in, n_out = D::n_out;
  int16_t xr[n_in];
  for (unsigned i = 0; i < n_in; ++i) xr[i] = x[i].raw();
  for (unsigned o = 0; o < n_out; ++o) {
    const typename C::w_t* wr = p.w[o];
    uint32_t acc = static_cast<uint32_t>(int32_t(p.b[o].raw()) * 1024);
    // Not unrolled before vectorization: g++ 12 would otherwise vectorize across rows, with
    // shuffles, instead of along the row with packed multiply-adds.
#pragma GCC unroll 1
    for (unsigned i = 0; i < n_in; ++i) acc += static_cast<uint32_t>(int32_t(wr[i].raw()) * int32_t(xr[i]));
    const int32_t a = static_cast<int32_t>(acc);
    active[o] = a > 0;
    if constexpr (D::is_output) {
      y[o] = raw_value<out_t>(saturate<32>(rne_shift<3>(a)));
    } else {
      y[o] = raw_value<out_t>(saturate<16>(rne_shift<13>(a > 0 ? a : 0)));
    }
  }
}

// ---------------------------------------------------------------------------------------
// Back-propagation through one dense layer (dense.hpp, dense_backward_plain).
//
// Formats: x fixed<16,6> (10 fraction bits), delta fixed<32,12> (20), grad fixed<40,12>
// (28), w fixed<16,3> (13), bacc fixed<64,31> TRN/WRAP (33).
//   g.b += d     : grad + delta is exact at 28 fraction bits: sat40(g + d * 2^8).
//   g.w += d * x : the product is exact at 30 fraction bits (48 bits), the sum with g * 2^2
//                  too (49 bits), then RND_CONV drops 2 bits and SAT clamps to 40 bits.
//   din = sum_o w * d : every product is exact at 33 fraction bits = bacc's, summed modulo
//                  2^64; no term exceeds 2^46 in magnitude, so for n_out <= 64 the sum stays
//                  below 2^52, nothing wraps and the order does not matter (and a double holds
//                  every partial sum exactly); RND_CONV drops 13 bits, SAT clamps to 32 bits.
// A row whose delta is 0 is skipped: the plain loop adds 0 to each accumulator there, which
// converts back to the same value, and a zero product adds nothing to an exact sum.
template <class C, unsigned L>
constexpr bool backward_fast_ok() {
  using D = layer_dims<C, L>;
  return enabled<C>() && is_rnd_sat<typename D::in_t, 16, 6> && is_rnd_sat<typename C::delta_t, 32, 12> &&
         is_rnd_sat<typename C::grad_t, 40, 12> && is_rnd_sat<typename C::w_t, 16, 3> &&
         is_format<typename C::bacc_t, 64, 31, AP_TRN, AP_WRAP>::value && D::n_out <= 64u;
}

template <class C, unsigned L>
void dense_backward(const layer_tensor<typename C::w_t, C::dims[L], C::dims[L + 1]>& p,
                    const typename layer_dims<C, L>::in_t x[C::dims[L]], const bool x_active[C::dims[L]],
                    const typename C::delta_t dout[C::dims[L + 1]],
                    layer_tensor<typename C::grad_t, C::dims[L], C::dims[L + 1]>& g,
                    typename C::delta_t din[C::dims[L]]) {
  using grad_t = typename C::grad_t;
  using delta_t = typename C::delta_t;
  constexpr unsigned n_in = C::dims[L], n_out = C::dims[L + 1];
  // The non-zero inputs: a zero input adds a zero product, which changes nothing either (the
  // hidden layers' inputs are ReLU outputs, about half of them 0).
  unsigned nz[n_in];
  int64_t xr[n_in];
  unsigned n_nz = 0;
  for (unsigned i = 0; i < n_in; ++i) {
    const int64_t v = x[i].raw();
    nz[n_nz] = i;
    xr[n_nz] = v;
    n_nz += v != 0 ? 1u : 0u;
  }
  for (unsigned o = 0; o < n_out; ++o) {
    const int64_t d = dout[o].raw();
    if (d == 0) continue;
    g.b[o] = raw_value<grad_t>(saturate<40>(g.b[o].raw() + d * 256));
    grad_t* gw = g.w[o];
    for (unsigned k = 0; k < n_nz; ++k) {
      grad_t& gi = gw[nz[k]];
      gi = raw_value<grad_t>(saturate<40>(rne_shift<2>(gi.raw() * 4 + d * xr[k])));
    }
  }
  if constexpr (L > 0) {
    // Summed in doubles, exactly: each product is an integer below 2^47 and the sum of at most
    // 64 of them stays below 2^53, so no addition rounds (whatever the rounding mode), and the
    // loop is packed at the baseline ISA, which has no 64-bit integer multiply.
    double sum[n_in];
    for (unsigned i = 0; i < n_in; ++i) sum[i] = 0.0;
    for (unsigned o = 0; o < n_out; ++o) {
      const int64_t d = dout[o].raw();
      if (d == 0) continue;
      const double dd = static_cast<double>(d);
      const typename C::w_t* wr = p.w[o];
      for (unsigned i = 0; i < n_in; ++i) sum[i] += static_cast<double>(wr[i].raw()) * dd;
    }
    for (unsigned i = 0; i < n_in; ++i) {
      const int64_t q = saturate<32>(rne_shift<13>(static_cast<int64_t>(sum[i])));
      din[i] = raw_value<delta_t>(x_active[i] ? q : 0);
    }
  } else {
    (void)p;
    (void)x_active;
    (void)din;
  }
}

// ---------------------------------------------------------------------------------------
// SGD with momentum and the soft update (ddqn_train.hpp).
//
// Formats: hyper fixed<32,2> (30 fraction bits), vel fixed<32,8> (24), master fixed<28,4>
// (24), grad fixed<40,12> (28), w fixed<16,3> (13).
//   v = mu * v + g : mu * v is exact at 54 fraction bits (|.| <= 2^62); g * 2^26 may need 66
//                    bits, so g = gh * 2^4 + gl (0 <= gl < 16) is split: the exact sum is
//                    s = gh * 2^30 + t with t = mu * v + gl * 2^26 (fits 64 bits), and as
//                    gh * 2^30 is a multiple of the 30 dropped bits, RND_CONV of s is
//                    gh + floor((t + 2^29 - 1 + b) / 2^30), b = bit 30 of s = the parity of
//                    gh + floor(t / 2^30). Then SAT to 32 bits.
//   m = m - lr * v : (m * 2^30 - lr * v) is exact in 64 bits (|.| < 2^62 + 2^57); RND_CONV
//                    drops 30 bits, SAT clamps to 28.
//   w = m          : RND_CONV drops 11 bits, SAT clamps to 16.
//   t = phi t + (1 - phi) o : both products exact at 54 fraction bits (|.| <= 2^58), their
//                    sum too; RND_CONV drops 30 bits, SAT clamps to 28.
template <class C>
constexpr bool update_fast_ok() {
  return enabled<C>() && is_rnd_sat<typename C::hyper_t, 32, 2> && is_rnd_sat<typename C::vel_t, 32, 8> &&
         is_rnd_sat<typename C::master_t, 28, 4> && is_rnd_sat<typename C::grad_t, 40, 12> &&
         is_rnd_sat<typename C::w_t, 16, 3>;
}

inline int64_t momentum_raw(int64_t mu, int64_t v, int64_t g) {
  const int64_t gh = g >> 4;
  const int64_t t = mu * v + (g & 15) * (int64_t(1) << 26);
  const int64_t b = (gh + (t >> 30)) & 1;
  return saturate<32>(gh + ((t + ((int64_t(1) << 29) - 1) + b) >> 30));
}
inline int64_t descent_raw(int64_t m, int64_t lr, int64_t v) {
  return saturate<28>(rne_shift<30>(m * (int64_t(1) << 30) - lr * v));
}
inline int64_t forward_copy_raw(int64_t m) {
  return saturate<16>(rne_shift<11>(m));
}
inline int64_t soft_raw(int64_t phi, int64_t t, int64_t one_minus_phi, int64_t o) {
  return saturate<28>(rne_shift<30>(phi * t + one_minus_phi * o));
}

// Element loops of one layer's arrays (w row by row, then b): v, m and w updated in place.
template <class C, unsigned L>
void sgd_layer(qnet_tensor<C, typename C::vel_t>& vel, const qnet_tensor<C, typename C::grad_t>& grads,
               qnet_tensor<C, typename C::master_t>& master, qnet_tensor<C, typename C::w_t>& online,
               int64_t mu, int64_t lr) {
  using vel_t = typename C::vel_t;
  using master_t = typename C::master_t;
  using w_t = typename C::w_t;
  auto& v = layer<L>(vel);
  const auto& g = layer<L>(grads);
  auto& m = layer<L>(master);
  auto& w = layer<L>(online);
  constexpr unsigned n_in = C::dims[L], n_out = C::dims[L + 1];
  for (unsigned o = 0; o < n_out; ++o) {
    for (unsigned i = 0; i < n_in; ++i) {
      const int64_t nv = momentum_raw(mu, v.w[o][i].raw(), g.w[o][i].raw());
      const int64_t nm = descent_raw(m.w[o][i].raw(), lr, nv);
      v.w[o][i] = raw_value<vel_t>(nv);
      m.w[o][i] = raw_value<master_t>(nm);
      w.w[o][i] = raw_value<w_t>(forward_copy_raw(nm));
    }
  }
  for (unsigned o = 0; o < n_out; ++o) {
    const int64_t nv = momentum_raw(mu, v.b[o].raw(), g.b[o].raw());
    const int64_t nm = descent_raw(m.b[o].raw(), lr, nv);
    v.b[o] = raw_value<vel_t>(nv);
    m.b[o] = raw_value<master_t>(nm);
    w.b[o] = raw_value<w_t>(forward_copy_raw(nm));
  }
  if constexpr (L + 1 < C::n_layers) sgd_layer<C, L + 1>(vel, grads, master, online, mu, lr);
}

template <class C, unsigned L>
void soft_layer(qnet_tensor<C, typename C::master_t>& target_master,
                const qnet_tensor<C, typename C::master_t>& online_master,
                qnet_tensor<C, typename C::w_t>& target, int64_t phi, int64_t one_minus_phi) {
  using master_t = typename C::master_t;
  using w_t = typename C::w_t;
  auto& t = layer<L>(target_master);
  const auto& om = layer<L>(online_master);
  auto& w = layer<L>(target);
  constexpr unsigned n_in = C::dims[L], n_out = C::dims[L + 1];
  for (unsigned o = 0; o < n_out; ++o) {
    for (unsigned i = 0; i < n_in; ++i) {
      const int64_t nt = soft_raw(phi, t.w[o][i].raw(), one_minus_phi, om.w[o][i].raw());
      t.w[o][i] = raw_value<master_t>(nt);
      w.w[o][i] = raw_value<w_t>(forward_copy_raw(nt));
    }
  }
  for (unsigned o = 0; o < n_out; ++o) {
    const int64_t nt = soft_raw(phi, t.b[o].raw(), one_minus_phi, om.b[o].raw());
    t.b[o] = raw_value<master_t>(nt);
    w.b[o] = raw_value<w_t>(forward_copy_raw(nt));
  }
  if constexpr (L + 1 < C::n_layers)
    soft_layer<C, L + 1>(target_master, online_master, target, phi, one_minus_phi);
}

}  // namespace cpsdrive::hls::csim_fast

#endif  // CPSDRIVE_HLS_CSIM_FAST
