// cpsdrive::host::rl the Q-learning back end: the one interface the trainer talks to, whatever runs the
// network (the Eigen float MLP of float_backend.hpp now, the hls kernel's C-simulation later).
// Host-only; depends on Eigen and the C++ library, never on sim/ or the firmware.
//
// A second back end, the fixed-point kernel `ddqn_top` (hls/include/cpsdrive/hls/ddqn_top.hpp) in
// C-simulation, computes the Double-DQN target, the loss and an SGD-momentum step inside the kernel.
// To implement this interface it will need, and the trainer must then respect:
// - a scalar discount per call: ddqn_top takes one `gamma`, so every transition of a batch must carry
//   the same `discount` (n-step with truncated episodes mixes gamma^k, k < n: such a batch must be split
//   or n kept at 1); the back end should throw std::invalid_argument on mixed discounts.
// - no importance-sampling weights (the kernel's loss is the plain batch mean): prioritized replay's
//   weights must be empty, and the TD errors the report returns must come from extra forward passes
//   (DDQN_OP_INFER, one state per call, or a kernel extension): the kernel returns only the mean loss.
// - q_values() on a batch: one DDQN_OP_INFER per column (the kernel infers state[0] only).
// - Double DQN only (no plain-DQN switch), Huber or MSE fixed at synthesis (C::huber_loss), SGD with
//   momentum only (no Adam), no gradient clipping, batch size <= DDQN_MAX_BATCH (64) and the kernel's
//   own n_in/n_actions.
// - update_target(tau) maps to DDQN_OP_SOFT_UPDATE with phi = 1 - tau (the kernel's phi weighs the
//   *target*: target <- phi target + (1 - phi) online), tau = 1 to DDQN_OP_SYNC_TARGET.
// - serialize(): DDQN_OP_STORE_WEIGHTS exports the online weights only, and DDQN_OP_LOAD_WEIGHTS
//   resets the target and the momentum, so a bit-exact resume needs the kernel to expose the target,
//   the 28-bit masters and the momentum it keeps in BRAM (a kernel extension).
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
};

struct train_report {
  float loss = 0;                // (weighted) mean loss of the batch, before the step
  float mean_abs_td = 0;         // mean |Q(s, a) - y|
  float mean_q_taken = 0;        // mean Q(s, a) of the taken actions, before the step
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
