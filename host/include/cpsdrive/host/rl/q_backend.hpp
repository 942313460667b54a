// cpsdrive::host::rl the Q-learning back end: the one interface the trainer talks to, whatever runs the
// network (the Eigen float MLP of float_backend.hpp now, the hls kernel's C-simulation later).
// Host-only; depends on Eigen and the C++ library, never on sim/ or the firmware.
//
// The two back ends: float_backend.hpp (Eigen, every option) and fixed_backend.hpp (the hls kernel
// `ddqn_top` in C-simulation, trained through the accelerator's own operations). What the kernel
// fixes, and the fixed back end therefore refuses by name: one scalar discount per batch (so n-step
// returns cut short by a truncation, gamma^k with k < n, cannot share a batch with full ones), no
// importance-sampling weights, Double DQN only, the loss chosen at synthesis, SGD with momentum, no
// gradient clipping, batches of at most DDQN_MAX_BATCH (64), the kernel's own n_in / n_actions.
// update_target(tau) maps to DDQN_OP_SOFT_UPDATE with phi = 1 - tau (the kernel's phi weighs the
// target).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cpsdrive::host::rl {

// Column-major float matrix: the batch is the columns (one state per column), as the back ends compute.
using matrix_f = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
using vector_f = Eigen::Matrix<float, Eigen::Dynamic, 1>;

// A batch of transitions (s, a, R, s', done, discount), one column or entry per transition.
// `discount` is gamma^n of the return R that the transition carries (gamma for one-step transitions,
// gamma^k when an n-step return was cut short by a truncation), so n-step returns fit unchanged.
// `done` is 1 when s' is terminal (terminated, never merely truncated): then nothing is bootstrapped.
template <class Scalar>
struct basic_transition_batch {
  using matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  matrix states;       // n_inputs x batch
  matrix next_states;  // n_inputs x batch
  std::vector<std::uint32_t> actions;
  vector rewards;    // R: the (n-step) return
  vector discounts;  // gamma^n
  vector dones;      // 1 = terminated at s', 0 otherwise
  vector weights;    // importance-sampling weights; empty = all 1 (uniform replay)
  // 1 = a demonstration (the reference driver's action): the large-margin loss of DQfD applies to it
  // (train_options::margin_weight). Empty = no demonstrations in this batch.
  std::vector<std::uint8_t> expert;

  std::size_t size() const { return actions.size(); }
  void resize(Eigen::Index n_inputs, Eigen::Index batch) {
    states.resize(n_inputs, batch);
    next_states.resize(n_inputs, batch);
    actions.resize(static_cast<std::size_t>(batch));
    rewards.resize(batch);
    discounts.resize(batch);
    dones.resize(batch);
  }
};
using transition_batch = basic_transition_batch<float>;

enum class td_target : unsigned char {
  double_dqn,  // y = R + discount (1 - done) Q_target(s', argmax_a Q_online(s', a))   (Eqs. 11-12)
  dqn,         // y = R + discount (1 - done) max_a Q_target(s', a)
};

enum class td_loss : unsigned char {
  huber,  // 0.5 e^2 for |e| <= 1, |e| - 0.5 beyond (PyTorch smooth_l1 with beta 1)
  mse,    // 0.5 e^2 (Eq. 13 up to the factor 1/2, so its gradient is e)
};

struct train_options {
  td_target target = td_target::double_dqn;
  td_loss loss = td_loss::huber;
  float learning_rate = 1e-3f;
  float max_grad_norm = 0.0f;  // clip the gradient's global L2 norm to this; 0 = no clipping
  // DQfD's supervised large-margin loss on demonstrations (Hester et al. 2018, J_E), added to the TD
  // loss: for each expert transition, margin_weight * (max_a [Q(s, a) + l(a_E, a)] - Q(s, a_E)) with
  // l = margin for a != a_E and 0 for a_E, averaged over the batch like the TD loss. Its gradient is
  // +margin_weight/B on the maximizing action and -margin_weight/B on a_E (none when they agree).
  // margin_weight 0 = off. The kernel takes both in its hyper_t format: each below 2.
  float margin = 0.8f;
  float margin_weight = 0.0f;
};

struct train_report {
  float loss = 0;                // (weighted) mean loss of the batch, before the step
  float mean_abs_td = 0;         // mean |Q(s, a) - y|
  float mean_q_taken = 0;        // mean Q(s, a) of the taken actions, before the step
  float margin_loss = 0;         // the large-margin term's share of `loss` (0 without expert transitions)
  std::vector<float> td_errors;  // Q(s, a) - y per transition (for prioritized replay)
};

class q_backend {
 public:
  virtual ~q_backend() = default;
  virtual std::size_t n_inputs() const = 0;
  virtual std::size_t n_actions() const = 0;

  // Q-values of the online network: states is n_inputs x batch, q becomes n_actions x batch.
  virtual void q_values(const matrix_f& states, matrix_f& q) = 0;

  // One gradient step on the batch's TD loss; the report describes the batch before the step. The
  // report is an out-parameter so a trainer that reuses it allocates nothing per step.
  virtual void train(const transition_batch& batch, const train_options& options, train_report& report) = 0;
  train_report train(const transition_batch& batch, const train_options& options) {
    train_report r;
    train(batch, options, r);
    return r;
  }

  // target <- tau online + (1 - tau) target; tau = 1 is the hard copy. This is Algorithm 1's soft
  // update with its phi weighing the *online* net (phi = tau); the kernel's phi is 1 - tau.
  virtual void update_target(float tau) = 0;

  // The whole state (online, target, optimizer) as bytes, and back; deserialize() throws
  // std::runtime_error naming the problem for anything that is not a state of this back end's shape.
  virtual std::string serialize() const = 0;
  virtual void deserialize(const std::string& bytes) = 0;
};

}  // namespace cpsdrive::host::rl
