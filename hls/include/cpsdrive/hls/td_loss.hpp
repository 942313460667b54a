// cpsdrive/hls/td_loss.hpp - the temporal-difference loss and its derivative.
//
// Role: given the TD error e = Q(s,a) - y, the loss value and dL/dQ(s,a) for Huber (threshold
// 1, as DQN's gradient clipping) or squared error (L = e^2 / 2). Never depends on anything
// outside hls/.
#pragma once

#include "cpsdrive/hls/fixed.hpp"

namespace cpsdrive::hls {

// dL/de: Huber clips the error to [-1, 1]; squared error passes it through.
template <class C, class E>
typename C::delta_t td_loss_grad(const E& e) {
  using delta_t = typename C::delta_t;
  if constexpr (C::huber_loss) {
    const delta_t one = 1;
    const delta_t minus_one = -1;
    if (e > one) return one;
    if (e < minus_one) return minus_one;
  }
  return delta_t(e);
}

// L(e): Huber = e^2/2 for |e| <= 1, |e| - 1/2 beyond; squared error = e^2/2.
template <class C, class E>
typename C::loss_t td_loss_value(const E& e) {
  using loss_t = typename C::loss_t;
  const loss_t le = e;
  const loss_t abs_e = le < loss_t(0) ? loss_t(-le) : le;
  if constexpr (C::huber_loss) {
    const loss_t one = 1;
    if (abs_e > one) return loss_t(abs_e - loss_t(0.5));
  }
  return loss_t((le * le) >> 1);
}

}  // namespace cpsdrive::hls
