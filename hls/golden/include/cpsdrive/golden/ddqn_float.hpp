// cpsdrive/golden/ddqn_float.hpp - the float golden model of the Double-DQN training step.
//
// Role: the same algorithm as hls/include/cpsdrive/hls/ddqn_train.hpp, step for step, in floating point, so
// the kernel's fixed-point training can be compared with it and its gradients checked by finite differences.
// Host-side only; never synthesized.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "cpsdrive/golden/qnet_float.hpp"

namespace cpsdrive::golden {

template <class Scalar>
struct float_transition {
  typename qnet_float<Scalar>::vector state, next_state;
  std::uint32_t action = 0;
  Scalar reward = 0;
  bool done = false;
  bool expert = false;  // a demonstration: DQfD's large-margin loss applies (action = a_E)
};

template <class Scalar>
struct float_hyper {
  Scalar lr = Scalar(1e-3);
  Scalar momentum = Scalar(0.9);
  Scalar gamma = Scalar(0.99);
  bool huber = true;
  // DQfD's large-margin loss (Hester et al. 2018): l(a_E, a) = margin off a_E, weighed by
  // margin_weight against the TD loss; 0 = off.
  Scalar margin = Scalar(0.8);
  Scalar margin_weight = Scalar(0);
};

template <class Scalar>
struct float_train_report {
  std::size_t n_used = 0, n_skipped = 0;
  Scalar loss = 0;         // mean loss before the step: TD + margin_weight * mean J_E
  Scalar margin_loss = 0;  // the margin term's share of `loss`
};

template <class Scalar>
class ddqn_float {
 public:
  using net = qnet_float<Scalar>;
  using params = typename net::params;
  using vector = typename net::vector;
  using transition = float_transition<Scalar>;

  explicit ddqn_float(const params& init) : online_(init), target_(init), velocity_(zeros_like(init)) {}

  // y = r + gamma (1 - done) Q_target(s', argmax_a Q_online(s', a)).
  Scalar target_value(const transition& t, Scalar gamma) {
    if (t.done) return t.reward;
    const std::size_t a_star = argmax(online_.forward(t.next_state));
    return t.reward + gamma * target_.forward(t.next_state)[static_cast<Eigen::Index>(a_star)];
  }

  bool valid(const transition& t) const { return t.action < online_.n_actions(); }

  // Mean TD loss of the batch against fixed targets y (one per valid transition).
  Scalar loss(const std::vector<transition>& batch, const std::vector<Scalar>& y, bool huber) {
    Scalar sum = 0;
    std::size_t n = 0, k = 0;
    for (const transition& t : batch) {
      if (!valid(t)) continue;
      const Scalar e = online_.forward(t.state)[t.action] - y[k++];
      sum += loss_value(e, huber);
      ++n;
    }
    return n == 0 ? Scalar(0) : sum / static_cast<Scalar>(n);
  }

  // DQfD's J_E = max_a [q(a) + l(a_e, a)] - q(a_e) for Q-values q; returns the maximising action
  // (ties to the lowest index, as the kernel) and sets j_e.
  static std::size_t margin_argmax(const vector& q, std::uint32_t a_e, Scalar margin, Scalar& j_e) {
    std::size_t best = 0;
    Scalar best_z = q[0] + (a_e == 0 ? Scalar(0) : margin);
    for (Eigen::Index k = 1; k < q.size(); ++k) {
      const Scalar z = q[k] + (static_cast<std::uint32_t>(k) == a_e ? Scalar(0) : margin);
      if (z > best_z) {
        best = static_cast<std::size_t>(k);
        best_z = z;
      }
    }
    j_e = best_z - q[a_e];
    return best;
  }

  // margin_weight times the large-margin loss summed over the valid expert transitions, divided
  // by the number of valid transitions (as the TD loss is averaged).
  Scalar margin_loss(const std::vector<transition>& batch, Scalar margin, Scalar margin_weight) {
    Scalar sum = 0;
    std::size_t n = 0;
    for (const transition& t : batch) {
      if (!valid(t)) continue;
      ++n;
      if (!t.expert) continue;
      Scalar j_e = 0;
      (void)margin_argmax(online_.forward(t.state), t.action, margin, j_e);
      sum += j_e;
    }
    return n == 0 ? Scalar(0) : margin_weight * sum / static_cast<Scalar>(n);
  }

  // Targets of every valid transition, in batch order.
  std::vector<Scalar> targets(const std::vector<transition>& batch, Scalar gamma) {
    std::vector<Scalar> y;
    for (const transition& t : batch) {
      if (valid(t)) y.push_back(target_value(t, gamma));
    }
    return y;
  }

  // Gradient of loss(batch, y) with respect to the online weights.
  params gradient(const std::vector<transition>& batch, const std::vector<Scalar>& y, bool huber) {
    params g = zeros_like(online_.weights());
    std::size_t n_used = 0;
    for (const transition& t : batch) n_used += valid(t) ? 1 : 0;
    if (n_used == 0) return g;
    const Scalar inv_n = Scalar(1) / static_cast<Scalar>(n_used);
    std::size_t k = 0;
    for (const transition& t : batch) {
      if (!valid(t)) continue;
      const Scalar e = online_.forward(t.state)[t.action] - y[k++];
      vector dq = vector::Zero(static_cast<Eigen::Index>(online_.n_actions()));
      dq[t.action] = loss_grad(e, huber) * inv_n;
      online_.backward(dq, g);
    }
    return g;
  }

  // Gradient of loss(batch, y) + margin_loss(batch, margin, margin_weight): the margin term adds
  // +margin_weight / n on the maximising action's output and -margin_weight / n on a_E's.
  params gradient(const std::vector<transition>& batch, const std::vector<Scalar>& y, bool huber,
                  Scalar margin, Scalar margin_weight) {
    params g = gradient(batch, y, huber);
    if (margin_weight == Scalar(0)) return g;
    std::size_t n_used = 0;
    for (const transition& t : batch) n_used += valid(t) ? 1 : 0;
    if (n_used == 0) return g;
    const Scalar step = margin_weight / static_cast<Scalar>(n_used);
    for (const transition& t : batch) {
      if (!valid(t) || !t.expert) continue;
      Scalar j_e = 0;
      const std::size_t a_max = margin_argmax(online_.forward(t.state), t.action, margin, j_e);
      if (a_max == t.action) continue;
      vector dq = vector::Zero(static_cast<Eigen::Index>(online_.n_actions()));
      dq[static_cast<Eigen::Index>(a_max)] = step;
      dq[t.action] = -step;
      online_.backward(dq, g);
    }
    return g;
  }

  // One optimizer step, as the kernel's ddqn_train_step.
  float_train_report<Scalar> train_step(const std::vector<transition>& batch, const float_hyper<Scalar>& h) {
    float_train_report<Scalar> rep;
    for (const transition& t : batch) (valid(t) ? rep.n_used : rep.n_skipped) += 1;
    if (rep.n_used == 0) return rep;
    const std::vector<Scalar> y = targets(batch, h.gamma);
    rep.margin_loss =
        h.margin_weight == Scalar(0) ? Scalar(0) : margin_loss(batch, h.margin, h.margin_weight);
    rep.loss = loss(batch, y, h.huber) + rep.margin_loss;
    const params g = gradient(batch, y, h.huber, h.margin, h.margin_weight);
    params& w = online_.weights();
    for (std::size_t l = 0; l < w.n_layers(); ++l) {
      velocity_.w[l] = h.momentum * velocity_.w[l] + g.w[l];
      velocity_.b[l] = h.momentum * velocity_.b[l] + g.b[l];
      w.w[l] -= h.lr * velocity_.w[l];
      w.b[l] -= h.lr * velocity_.b[l];
    }
    return rep;
  }

  // target <- phi target + (1 - phi) online (the paper's Algorithm 1).
  void soft_update(Scalar phi) {
    params& t = target_.weights();
    const params& o = online_.weights();
    for (std::size_t l = 0; l < t.n_layers(); ++l) {
      t.w[l] = phi * t.w[l] + (Scalar(1) - phi) * o.w[l];
      t.b[l] = phi * t.b[l] + (Scalar(1) - phi) * o.b[l];
    }
  }

  net& online() { return online_; }
  net& target() { return target_; }

  static Scalar loss_value(Scalar e, bool huber) {
    const Scalar a = std::abs(e);
    return (huber && a > Scalar(1)) ? a - Scalar(0.5) : Scalar(0.5) * e * e;
  }
  static Scalar loss_grad(Scalar e, bool huber) {
    if (huber) return e > Scalar(1) ? Scalar(1) : (e < Scalar(-1) ? Scalar(-1) : e);
    return e;
  }
  static params zeros_like(const params& p) {
    params z = p;
    for (std::size_t l = 0; l < z.n_layers(); ++l) {
      z.w[l].setZero();
      z.b[l].setZero();
    }
    return z;
  }

 private:
  net online_, target_;
  params velocity_;
};

}  // namespace cpsdrive::golden
