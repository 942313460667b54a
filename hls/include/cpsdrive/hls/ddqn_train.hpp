// cpsdrive/hls/ddqn_train.hpp - one Double-DQN training step on a batch of transitions.
//
// Role: the learning half of the paper's Algorithm 1, in fixed point:
//   for each transition (s, a, r, s', done) of the batch:
//     a* = argmax_a' Q_online(s', a')                       (online net selects)
//     y  = r + gamma * (1 - done) * Q_target(s', a*)       (target net evaluates)
//     e  = Q_online(s, a) - y;  L = Huber(e) or e^2/2
//   for an expert transition (a = a_E, a demonstration), DQfD's large-margin term
//     J_E = max_a' [Q_online(s, a') + l(a_E, a')] - Q_online(s, a_E), l = margin off a_E;
//     L += lambda J_E                                      (Hester et al. 2018)
//   g = mean over the batch of dL/dtheta; v <- mu v + g; theta <- theta - lr v
// plus the soft target update theta' <- phi theta' + (1 - phi) theta.
// Never depends on anything outside hls/.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/ddqn_status.hpp"
#include "cpsdrive/hls/qnet_forward.hpp"
#include "cpsdrive/hls/td_loss.hpp"

namespace cpsdrive::hls {

// Everything the accelerator keeps between operations. The forward passes read the 16-bit
// copies `online` and `target`; training updates the 28-bit masters and rounds them into
// the copies after every change, so steps smaller than a 16-bit LSB accumulate.
template <class C>
struct ddqn_core {
  qnet_params<C> online;
  qnet_params<C> target;
  qnet_tensor<C, typename C::master_t> online_master;
  qnet_tensor<C, typename C::master_t> target_master;
  qnet_tensor<C, typename C::vel_t> velocity;  // SGD momentum buffer
};

// Round the master weights into the forward copies.
template <class C>
void ddqn_round_masters(ddqn_core<C>& core) {
  using w_t = typename C::w_t;
  using master_t = typename C::master_t;
  for_each_pair(core.online, core.online_master, [](w_t& w, const master_t& m) { w = m; });
  for_each_pair(core.target, core.target_master, [](w_t& w, const master_t& m) { w = m; });
}

// Start training from the current forward copies: masters <- copies, momentum <- 0.
template <class C>
void ddqn_reset_training(ddqn_core<C>& core) {
  using w_t = typename C::w_t;
  using master_t = typename C::master_t;
  for_each_pair(core.online_master, core.online, [](master_t& m, const w_t& w) { m = w; });
  for_each_pair(core.target_master, core.target, [](master_t& m, const w_t& w) { m = w; });
  clear(core.velocity);
}

template <class C>
struct ddqn_hyper {
  typename C::hyper_t lr;        // learning rate
  typename C::hyper_t momentum;  // SGD momentum mu
  typename C::hyper_t gamma;     // discount factor
};

// A batch of transitions as the accelerator's input buffers hold them.
template <class C>
struct ddqn_batch {
  typename C::in_t state[C::max_batch][C::dims[0]];
  typename C::in_t next_state[C::max_batch][C::dims[0]];
  uint32_t action[C::max_batch];
  typename C::reward_t reward[C::max_batch];
  uint8_t done[C::max_batch];    // nonzero: s' is terminal, no bootstrap
  uint8_t expert[C::max_batch];  // nonzero: a demonstration, the large-margin loss applies
};

// DQfD's large-margin loss on demonstrations: l(a_E, a) = margin for a != a_E, weighed by
// lambda = weight against the TD loss. weight 0 turns it off and the step is bit for bit the
// plain Double-DQN step.
template <class C>
struct ddqn_margin {
  typename C::hyper_t margin;
  typename C::hyper_t weight;
};

template <class C>
struct ddqn_train_report {
  uint32_t status;                 // ddqn_status
  uint32_t n_used;                 // transitions that contributed to the step
  uint32_t n_skipped;              // transitions refused (action index out of range)
  typename C::loss_t loss;         // mean loss over the used transitions (before the step): TD + margin
  typename C::loss_t margin_loss;  // the large-margin term's share of `loss`: lambda mean J_E
};

// The Double-DQN target y for one transition.
template <class C>
typename C::q_t ddqn_target(const qnet_params<C>& online, const qnet_params<C>& target,
                            const typename C::in_t next_state[C::dims[0]], const typename C::reward_t& reward,
                            bool done, const typename C::hyper_t& gamma) {
  using q_t = typename C::q_t;
  constexpr unsigned n_actions = C::dims[C::n_layers];
  if (done) return q_t(reward);
  q_t q_online[n_actions];
  q_t q_target[n_actions];
  const uint32_t a_star = qnet_infer<C>(online, next_state, q_online);
  (void)qnet_infer<C>(target, next_state, q_target);
  return q_t(reward + gamma * q_target[a_star]);
}

// The large-margin term of one expert transition with action a_e: returns the action a_max that
// maximises Q(s, a) + l(a_e, a) (ties to the lowest index, the rule of argmax) and sets
// j_e = Q(s, a_max) + l(a_e, a_max) - Q(s, a_e) >= 0. The sums are exact (one bit wider than
// q_t), so the comparison chain decides as the exact arithmetic would.
template <class C>
uint32_t large_margin_argmax(const typename C::q_t q[C::dims[C::n_layers]], uint32_t a_e,
                             const typename C::q_t& margin, typename C::loss_t& j_e) {
  using q_t = typename C::q_t;
  constexpr unsigned n_actions = C::dims[C::n_layers];
  uint32_t best = 0;
  q_t best_l = a_e == 0 ? q_t(0) : margin;
MarginArgmax:
  for (uint32_t k = 1; k < n_actions; ++k) {
#pragma HLS PIPELINE II = 1
    const q_t l_k = k == a_e ? q_t(0) : margin;
    if (q[k] + l_k > q[best] + best_l) {
      best = k;
      best_l = l_k;
    }
  }
  j_e = q[best] + best_l - q[a_e];
  return best;
}

// Back-propagate from layer L down to layer 0, accumulating gradients.
template <class C, unsigned L>
void qnet_backward_layers(const qnet_params<C>& net, const typename C::in_t state[C::dims[0]],
                          qnet_activations<C>& acts, const typename C::delta_t dout[C::dims[L + 1]],
                          qnet_tensor<C, typename C::grad_t>& grads) {
  typename C::delta_t din[C::dims[L]];
  if constexpr (L == 0) {
    const bool input_mask[C::dims[0]] = {};  // the network input has no ReLU below it
    dense_backward<C, 0>(layer<0>(net), state, input_mask, dout, layer<0>(grads), din);
  } else {
    dense_backward<C, L>(layer<L>(net), layer_out<L - 1>(acts), layer_active<L - 1>(acts), dout,
                         layer<L>(grads), din);
    qnet_backward_layers<C, L - 1>(net, state, acts, din, grads);
  }
}

// 1/n for n = 1..max_batch as a ROM computed at compile time (no divider in hardware),
// rounded to nearest in the hyper_t format.
template <class C>
struct reciprocal_rom {
  static constexpr int frac_bits = C::hyper_t::width - C::hyper_t::iwidth;
  int64_t raw[C::max_batch + 1];
  constexpr reciprocal_rom() : raw() {
    for (unsigned k = 1; k <= C::max_batch; ++k) {
      raw[k] = ((int64_t(1) << frac_bits) + int64_t(k / 2)) / int64_t(k);
    }
  }
};

template <class C>
typename C::hyper_t reciprocal_of_count(uint32_t n) {
  static constexpr reciprocal_rom<C> rom{};
  return from_raw_bits<typename C::hyper_t>(rom.raw[n <= C::max_batch ? n : 0]);
}

// SGD with momentum on the master weights: v <- mu v + g; theta <- theta - lr v; then the
// forward copy is rounded from the new master.
// This is the loop the accelerator runs; sgd_momentum_step (below) is what callers use.
template <class C>
void sgd_momentum_step_plain(ddqn_core<C>& core, const qnet_tensor<C, typename C::grad_t>& grads,
                             const ddqn_hyper<C>& h) {
  using vel_t = typename C::vel_t;
  using master_t = typename C::master_t;
  using w_t = typename C::w_t;
  using grad_t = typename C::grad_t;
  for_each_pair(core.velocity, grads, [&h](vel_t& v, const grad_t& g) { v = h.momentum * v + g; });
  for_each_pair(core.online_master, core.velocity, [&h](master_t& m, const vel_t& v) { m = m - h.lr * v; });
  for_each_pair(core.online, core.online_master, [](w_t& w, const master_t& m) { w = m; });
}

// SGD with momentum (see sgd_momentum_step_plain). In C-simulation with the native type and
// the default formats, the same bits come from raw-integer loops (csim_fast.hpp).
template <class C>
void sgd_momentum_step(ddqn_core<C>& core, const qnet_tensor<C, typename C::grad_t>& grads,
                       const ddqn_hyper<C>& h) {
#if CPSDRIVE_HLS_CSIM_FAST
  if constexpr (csim_fast::update_fast_ok<C>()) {
    csim_fast::sgd_layer<C, 0>(core.velocity, grads, core.online_master, core.online, h.momentum.raw(),
                               h.lr.raw());
    return;
  }
#endif
  sgd_momentum_step_plain(core, grads, h);
}

// The soft target update of the paper's Algorithm 1: target <- phi target + (1 - phi) online
// (on the masters; the target's forward copy is rounded from its new master).
// This is the loop the accelerator runs; ddqn_soft_update (below) is what callers use.
template <class C>
void ddqn_soft_update_plain(ddqn_core<C>& core, const typename C::hyper_t& phi) {
  using master_t = typename C::master_t;
  using w_t = typename C::w_t;
  using hyper_t = typename C::hyper_t;
  const hyper_t one_minus_phi = hyper_t(1) - phi;
  for_each_pair(core.target_master, core.online_master, [&](master_t& t, const master_t& o) {
    t = phi * t + one_minus_phi * o;  // both products exact, quantized once
  });
  for_each_pair(core.target, core.target_master, [](w_t& w, const master_t& m) { w = m; });
}

// The soft target update (see ddqn_soft_update_plain). In C-simulation with the native type
// and the default formats, the same bits come from raw-integer loops (csim_fast.hpp).
template <class C>
void ddqn_soft_update(ddqn_core<C>& core, const typename C::hyper_t& phi) {
#if CPSDRIVE_HLS_CSIM_FAST
  if constexpr (csim_fast::update_fast_ok<C>()) {
    using hyper_t = typename C::hyper_t;
    const hyper_t one_minus_phi = hyper_t(1) - phi;
    csim_fast::soft_layer<C, 0>(core.target_master, core.online_master, core.target, phi.raw(),
                                one_minus_phi.raw());
    return;
  }
#endif
  ddqn_soft_update_plain(core, phi);
}

// The batch-mean gradient of the TD loss plus lambda times the large-margin loss of the expert
// transitions with respect to the online weights (the targets y are held constant, as in DQN),
// into `grads`. Transitions whose action index is out of range are skipped and counted; both
// means are over the transitions used. The margin term puts +lambda/n on the output of the
// maximising action and -lambda/n on a_E's, nothing when they are the same action. Reports the
// mean loss and the margin term's share. Nothing but `grads` is written.
template <class C>
ddqn_train_report<C> ddqn_gradients(const ddqn_core<C>& core,
                                    const typename C::in_t state[C::max_batch][C::dims[0]],
                                    const typename C::in_t next_state[C::max_batch][C::dims[0]],
                                    const uint32_t action[C::max_batch],
                                    const typename C::reward_t reward[C::max_batch],
                                    const uint8_t done[C::max_batch], const uint8_t expert[C::max_batch],
                                    uint32_t batch_size, const typename C::hyper_t& gamma,
                                    const ddqn_margin<C>& margin, qnet_tensor<C, typename C::grad_t>& grads) {
  using q_t = typename C::q_t;
  using delta_t = typename C::delta_t;
  using loss_t = typename C::loss_t;
  constexpr unsigned n_actions = C::dims[C::n_layers];
  ddqn_train_report<C> rep{DDQN_ST_OK, 0, 0, loss_t(0), loss_t(0)};
  clear(grads);
  if (batch_size == 0 || batch_size > C::max_batch) {
    rep.status = DDQN_ST_BAD_BATCH;
    return rep;
  }
CountValid:
  for (uint32_t n = 0; n < C::max_batch; ++n) {
    if (n < batch_size && action[n] < n_actions) ++rep.n_used;
  }
  rep.n_skipped = batch_size - rep.n_used;
  if (rep.n_used == 0) {
    rep.status = DDQN_ST_NO_VALID_SAMPLE;
    return rep;
  }
  const typename C::hyper_t inv_n = reciprocal_of_count<C>(rep.n_used);
  typename C::acc_t loss_sum = 0;
  // lambda / n, the margin gradient on each of the two outputs it touches; 0 when the term is
  // off, which makes every margin addition below an exact no-op.
  const typename C::hyper_t margin_step = margin.weight * inv_n;
  const q_t margin_q = margin.margin;  // l at Q's resolution, so the chain compares q_t sums
  loss_t margin_sum = 0;               // sum of J_E (loss_t: 64 terms of a few units fit)
Samples:
  for (uint32_t n = 0; n < C::max_batch; ++n) {
    if (n >= batch_size || action[n] >= n_actions) continue;
    const uint32_t a = action[n];
    const q_t y = ddqn_target<C>(core.online, core.target, next_state[n], reward[n], done[n] != 0, gamma);
    qnet_activations<C> acts;
    qnet_forward_layers<C>(core.online, state[n], acts);
    const q_t* q = qnet_q_values<C>(acts);
    const q_t q_sa = q[a];
    const auto e = q_sa - y;
    loss_sum += td_loss_value<C>(e);
    const delta_t dq_a = td_loss_grad<C>(e) * inv_n;
    uint32_t a_max = a;
    delta_t dq_margin = delta_t(0);
    if (expert[n] != 0) {
      loss_t j_e = loss_t(0);
      a_max = large_margin_argmax<C>(q, a, margin_q, j_e);
      margin_sum += j_e;
      if (a_max != a) dq_margin = margin_step;
    }
    delta_t dq[n_actions];
  OutputError:
    for (unsigned k = 0; k < n_actions; ++k) {
      delta_t d = k == a ? dq_a : delta_t(0);
      if (k == a) d = d - dq_margin;
      if (k == a_max) d = d + dq_margin;
      dq[k] = d;
    }
    qnet_backward_layers<C, C::n_layers - 1>(core.online, state[n], acts, dq, grads);
  }
  const loss_t td_mean = loss_sum * inv_n;
  rep.margin_loss = margin_sum * margin_step;
  rep.loss = td_mean + rep.margin_loss;
  if (rep.n_skipped != 0) rep.status = DDQN_ST_ACTION_SKIPPED;
  return rep;
}

// The TD loss alone (no demonstrations): the step as it was before the margin term existed.
template <class C>
ddqn_train_report<C> ddqn_gradients(
    const ddqn_core<C>& core, const typename C::in_t state[C::max_batch][C::dims[0]],
    const typename C::in_t next_state[C::max_batch][C::dims[0]], const uint32_t action[C::max_batch],
    const typename C::reward_t reward[C::max_batch], const uint8_t done[C::max_batch], uint32_t batch_size,
    const typename C::hyper_t& gamma, qnet_tensor<C, typename C::grad_t>& grads) {
  const uint8_t no_expert[C::max_batch] = {};
  const ddqn_margin<C> off{typename C::hyper_t(0), typename C::hyper_t(0)};
  return ddqn_gradients<C>(core, state, next_state, action, reward, done, no_expert, batch_size, gamma, off,
                           grads);
}

// One training step: gradients, then SGD with momentum. A batch with no valid transition
// (or a bad size) changes nothing.
template <class C>
ddqn_train_report<C> ddqn_train_step(ddqn_core<C>& core,
                                     const typename C::in_t state[C::max_batch][C::dims[0]],
                                     const typename C::in_t next_state[C::max_batch][C::dims[0]],
                                     const uint32_t action[C::max_batch],
                                     const typename C::reward_t reward[C::max_batch],
                                     const uint8_t done[C::max_batch], const uint8_t expert[C::max_batch],
                                     uint32_t batch_size, const ddqn_hyper<C>& h,
                                     const ddqn_margin<C>& margin) {
  qnet_tensor<C, typename C::grad_t> grads;
  const ddqn_train_report<C> rep = ddqn_gradients<C>(core, state, next_state, action, reward, done, expert,
                                                     batch_size, h.gamma, margin, grads);
  if (rep.status == DDQN_ST_OK || rep.status == DDQN_ST_ACTION_SKIPPED) sgd_momentum_step(core, grads, h);
  return rep;
}

// Without demonstrations (no expert flags, margin off).
template <class C>
ddqn_train_report<C> ddqn_train_step(ddqn_core<C>& core,
                                     const typename C::in_t state[C::max_batch][C::dims[0]],
                                     const typename C::in_t next_state[C::max_batch][C::dims[0]],
                                     const uint32_t action[C::max_batch],
                                     const typename C::reward_t reward[C::max_batch],
                                     const uint8_t done[C::max_batch], uint32_t batch_size,
                                     const ddqn_hyper<C>& h) {
  const uint8_t no_expert[C::max_batch] = {};
  const ddqn_margin<C> off{typename C::hyper_t(0), typename C::hyper_t(0)};
  return ddqn_train_step<C>(core, state, next_state, action, reward, done, no_expert, batch_size, h, off);
}

// The same steps on a batch held in one struct (host-side convenience); the batch's expert
// flags count only when the margin is on.
template <class C>
ddqn_train_report<C> ddqn_train_step(ddqn_core<C>& core, const ddqn_batch<C>& batch, uint32_t batch_size,
                                     const ddqn_hyper<C>& h, const ddqn_margin<C>& margin) {
  return ddqn_train_step<C>(core, batch.state, batch.next_state, batch.action, batch.reward, batch.done,
                            batch.expert, batch_size, h, margin);
}
template <class C>
ddqn_train_report<C> ddqn_train_step(ddqn_core<C>& core, const ddqn_batch<C>& batch, uint32_t batch_size,
                                     const ddqn_hyper<C>& h) {
  return ddqn_train_step<C>(core, batch.state, batch.next_state, batch.action, batch.reward, batch.done,
                            batch_size, h);
}

}  // namespace cpsdrive::hls
