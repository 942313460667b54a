// cpsdrive/golden/error_bound.hpp - a worst-case bound on the kernel's Q-value error.
//
// Role: the documented bound the tests enforce. With the golden model fed the same
// (already quantized) state and the same weights, the kernel's only error sources are the
// round-to-nearest quantizations of each layer's output (the accumulators are exact). ReLU
// is 1-Lipschitz, so an output error e_{l-1} of layer l-1 grows through layer l by at most
// the largest absolute row sum of W_l:
//   e_0 = 0,   e_l = ||W_l||_inf * e_{l-1} + lsb(out_l) / 2,   bound = e_L + float slack,
// where the float slack covers the golden model's own single-precision rounding. The bound
// holds while no activation saturates (inputs normalised to about [-1, 1]).
#pragma once

#include <cmath>

#include "cpsdrive/golden/fixed_bridge.hpp"

namespace cpsdrive::golden {

template <class C>
double q_error_bound(const hls::qnet_params<C>& net) {
  const auto p = to_float_params<double>(net);
  double e = 0.0, scale = 1.0;
  for (std::size_t l = 0; l < p.n_layers(); ++l) {
    const double row_sum = p.w[l].cwiseAbs().rowwise().sum().maxCoeff();
    const bool is_output = l + 1 == p.n_layers();
    const int frac_bits = is_output ? C::q_t::width - C::q_t::iwidth : C::act_t::width - C::act_t::iwidth;
    e = row_sum * e + std::ldexp(0.5, -frac_bits);
    scale = row_sum * scale + 1.0;
  }
  // Single-precision slack of the golden model: a few ulps of the largest magnitudes.
  return e + 1e-5 * scale;
}

}  // namespace cpsdrive::golden
