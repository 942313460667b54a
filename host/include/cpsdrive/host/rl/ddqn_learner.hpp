// cpsdrive::host::rl the float back end's algorithm: online and target MLPs, the (Double-)DQN target
// with terminal masking, the Huber or squared TD loss with optional importance weights, gradient
// clipping by global norm and the optimizer step, all as batched matrix work (the batch is the
// columns); the only per-transition loops pick one Q-value per column (argmax, the taken action).
// Templated on the scalar so the gradient check runs in double; float_backend wraps the float one.
// Header-only; Eigen, base/ and the rl headers only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"
#include "cpsdrive/host/rl/mlp.hpp"
#include "cpsdrive/host/rl/optimizer.hpp"
#include "cpsdrive/host/rl/q_backend.hpp"

namespace cpsdrive::host::rl {

struct float_backend_config {
  unsigned n_inputs = 4;
  unsigned n_actions = 2;
  std::vector<unsigned> hidden{256, 256};  // hidden layer widths (ReLU)
  optimizer_config optimizer{};
  std::uint64_t seed = 0;  // weight initialisation (the target starts as a copy of the online net)
  // > 0: every weight and bias is kept in [-weight_limit, weight_limit] after each step (projected
  // gradient descent), so a network trained for the accelerator fits its fixed-point weight type
  // (kernel_networks sets the kernel's range) and converts with no more than rounding error. 0 = off.
  double weight_limit = 0.0;
};

template <class Scalar>
class ddqn_learner {
 public:
  using net = mlp<Scalar>;
  using matrix = typename net::matrix;
  using vector = typename net::vector;
  using batch_type = basic_transition_batch<Scalar>;

  explicit ddqn_learner(const float_backend_config& c)
      : online_(dims_of(c)),
        target_(dims_of(c)),
        opt_(c.optimizer, 0),
        weight_limit_(Scalar(c.weight_limit)) {
    online_.init(c.seed);
    target_.params() = online_.params();
    opt_ = optimizer<Scalar>(c.optimizer, online_.params().size());
  }

  net& online() { return online_; }
  net& target() { return target_; }
  const net& online() const { return online_; }
  const net& target() const { return target_; }
  optimizer<Scalar>& opt() { return opt_; }

  const matrix& q_values(const matrix& states) { return online_.forward(states, ws_query_); }

  // Fills y (the TD targets) for the batch: y = R + discount (1 - done) Q_target(s', a'), with a' the
  // online net's argmax (Double DQN, ties to the lowest index) or the target's own max (DQN).
  void targets(const batch_type& b, td_target kind, vector& y) {
    const Eigen::Index n = static_cast<Eigen::Index>(b.size());
    const matrix& qt = target_.forward(b.next_states, ws_next_target_);
    next_value_.resize(n);
    if (kind == td_target::double_dqn) {
      const matrix& qo = online_.forward(b.next_states, ws_next_online_);
      for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::Index best = 0;
        for (Eigen::Index k = 1; k < qo.rows(); ++k) best = qo(k, i) > qo(best, i) ? k : best;
        next_value_[i] = qt(best, i);
      }
    } else {
      next_value_ = qt.colwise().maxCoeff().transpose();
    }
    y = b.rewards.array() + b.discounts.array() * (Scalar(1) - b.dones.array()) * next_value_.array();
  }

  // The batch's loss against fixed targets y and its gradient (into grad_); td_ gets Q(s, a) - y.
  // loss = (1/B) sum_i w_i l(e_i), l = Huber(delta 1) or e^2 / 2.
  Scalar loss_and_gradient(const batch_type& b, const vector& y, td_loss loss) {
    const Eigen::Index n = static_cast<Eigen::Index>(b.size());
    const matrix& q = online_.forward(b.states, ws_train_);
    q_taken_.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) q_taken_[i] = q(b.actions[static_cast<std::size_t>(i)], i);
    td_ = q_taken_ - y;
    const bool weighted = b.weights.size() != 0;
    const Scalar inv_n = Scalar(1) / static_cast<Scalar>(n);
    // Per-sample loss and dl/de, elementwise on the whole batch.
    if (loss == td_loss::huber) {
      const auto a = td_.array().abs();
      per_loss_ = (a <= Scalar(1)).select(Scalar(0.5) * td_.array().square(), a - Scalar(0.5));
      per_grad_ = td_.array().max(Scalar(-1)).min(Scalar(1));
    } else {
      per_loss_ = Scalar(0.5) * td_.array().square();
      per_grad_ = td_;
    }
    if (weighted) {
      per_loss_.array() *= b.weights.array();
      per_grad_.array() *= b.weights.array();
    }
    d_out_.setZero(q.rows(), n);
    for (Eigen::Index i = 0; i < n; ++i)
      d_out_(b.actions[static_cast<std::size_t>(i)], i) = per_grad_[i] * inv_n;
    margin_loss_ = add_margin_loss(b, q, inv_n);
    online_.backward(b.states, ws_train_, d_out_, grad_);
    return per_loss_.sum() * inv_n + margin_loss_;
  }

  // The large-margin loss's parameters for loss_and_gradient (train() sets them from its options).
  void set_margin(Scalar margin, Scalar weight) {
    margin_ = margin;
    margin_weight_ = weight;
  }

  // DQfD's large-margin loss on the expert transitions (train_options::margin_weight), added to d_out_:
  // lambda (max_a [Q(s, a) + l(a_E, a)] - Q(s, a_E)) / B, gradient +lambda/B on the maximizing action
  // and -lambda/B on a_E (ties to the lowest index, as the kernel's argmax). Returns its share of the loss.
  Scalar add_margin_loss(const batch_type& b, const matrix& q, Scalar inv_n) {
    if (b.expert.empty() || margin_weight_ == Scalar(0)) return Scalar(0);
    Scalar sum = 0;
    const Scalar g = margin_weight_ * inv_n;
    for (Eigen::Index i = 0; i < q.cols(); ++i) {
      if (b.expert[static_cast<std::size_t>(i)] == 0) continue;
      const auto a_e = static_cast<Eigen::Index>(b.actions[static_cast<std::size_t>(i)]);
      Eigen::Index best = 0;
      Scalar best_v = q(0, i) + (a_e == 0 ? Scalar(0) : margin_);
      for (Eigen::Index k = 1; k < q.rows(); ++k) {
        const Scalar v = q(k, i) + (k == a_e ? Scalar(0) : margin_);
        if (v > best_v) {
          best_v = v;
          best = k;
        }
      }
      if (best == a_e) continue;
      sum += best_v - q(a_e, i);
      d_out_(best, i) += g;
      d_out_(a_e, i) -= g;
    }
    return margin_weight_ * sum * inv_n;
  }

  // One training step; fills the report (its td_errors vector is reused, no allocation once sized).
  void train(const batch_type& b, const train_options& o, train_report& rep) {
    check_batch(b);
    constexpr base::arg_check require{"cpsdrive::host::rl train options"};
    require(std::isfinite(o.margin) && o.margin >= 0.0f && std::isfinite(o.margin_weight) &&
                o.margin_weight >= 0.0f,
            "margin and margin_weight must be finite and >= 0");
    set_margin(Scalar(o.margin), Scalar(o.margin_weight));
    targets(b, o.target, y_);
    const Scalar loss = loss_and_gradient(b, y_, o.loss);
    if (o.max_grad_norm > 0) {
      const Scalar norm = grad_.norm();
      // PyTorch's clip_grad_norm_: scale by max / (norm + 1e-6) when that is below 1.
      const Scalar scale = Scalar(o.max_grad_norm) / (norm + Scalar(1e-6));
      if (scale < Scalar(1)) grad_ *= scale;
    }
    opt_.step(online_.params(), grad_, Scalar(o.learning_rate));
    if (weight_limit_ > Scalar(0))
      online_.params() = online_.params().cwiseMax(-weight_limit_).cwiseMin(weight_limit_);
    const std::size_t n = b.size();
    rep.loss = static_cast<float>(loss);
    rep.mean_abs_td = static_cast<float>(td_.cwiseAbs().mean());
    rep.mean_q_taken = static_cast<float>(q_taken_.mean());
    rep.margin_loss = static_cast<float>(margin_loss_);
    rep.td_errors.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      rep.td_errors[i] = static_cast<float>(td_[static_cast<Eigen::Index>(i)]);
  }

  // target <- tau online + (1 - tau) target (tau = 1: an exact copy).
  void update_target(Scalar tau) {
    constexpr base::arg_check require{"cpsdrive::host::rl update_target"};
    require(tau > Scalar(0) && tau <= Scalar(1), "tau must be in (0, 1]");
    if (tau == Scalar(1)) {
      target_.params() = online_.params();
    } else {
      target_.params() = tau * online_.params() + (Scalar(1) - tau) * target_.params();
    }
  }

  const vector& gradient() const { return grad_; }

  std::string serialize() const {
    byte_writer w(tag, format_version);
    w.put(static_cast<std::uint32_t>(sizeof(Scalar)));
    const auto& d = online_.dims();
    w.put_array(d.data(), d.size());
    w.put(static_cast<std::uint8_t>(opt_.config().kind));
    w.put(opt_.steps());
    w.put_array(online_.params().data(), static_cast<std::size_t>(online_.params().size()));
    w.put_array(target_.params().data(), static_cast<std::size_t>(target_.params().size()));
    w.put_array(opt_.first_moment().data(), static_cast<std::size_t>(opt_.first_moment().size()));
    w.put_array(opt_.second_moment().data(), static_cast<std::size_t>(opt_.second_moment().size()));
    return w.finish();
  }

  // All or nothing: the state is read into copies and swapped in only when every check passed.
  void deserialize(const std::string& bytes) {
    byte_reader r(bytes, tag, format_version, "cpsdrive::host::rl float back end state");
    r.expect(r.get<std::uint32_t>("scalar size") == sizeof(Scalar), "scalar size differs (float vs double)");
    const auto& d = online_.dims();
    std::vector<unsigned> dims(d.size());
    r.get_array(dims.data(), dims.size(), "layer sizes");
    r.expect(dims == d, "layer sizes differ from this back end's network");
    const auto kind = r.get<std::uint8_t>("optimizer kind");
    r.expect(kind == static_cast<std::uint8_t>(opt_.config().kind), "optimizer kind differs");
    const auto steps = r.get<std::uint64_t>("optimizer steps");
    vector on(online_.params().size()), ta(on.size()), m(opt_.first_moment().size()),
        v(opt_.second_moment().size());
    r.get_array(on.data(), static_cast<std::size_t>(on.size()), "online weights");
    r.get_array(ta.data(), static_cast<std::size_t>(ta.size()), "target weights");
    r.get_array(m.data(), static_cast<std::size_t>(m.size()), "optimizer first moment");
    r.get_array(v.data(), static_cast<std::size_t>(v.size()), "optimizer second moment");
    r.finish();
    online_.params() = std::move(on);
    target_.params() = std::move(ta);
    opt_.first_moment() = std::move(m);
    opt_.second_moment() = std::move(v);
    opt_.set_steps(steps);
  }

  static constexpr const char* tag = "cpsddqn";
  static constexpr std::uint32_t format_version = 1;

 private:
  static std::vector<unsigned> dims_of(const float_backend_config& c) {
    std::vector<unsigned> d{c.n_inputs};
    d.insert(d.end(), c.hidden.begin(), c.hidden.end());
    d.push_back(c.n_actions);
    return d;
  }

  void check_batch(const batch_type& b) const {
    constexpr base::arg_check require{"cpsdrive::host::rl train batch"};
    const Eigen::Index n = static_cast<Eigen::Index>(b.size());
    require(n > 0, "is empty");
    require(b.states.rows() == static_cast<Eigen::Index>(online_.n_inputs()) && b.states.cols() == n &&
                b.next_states.rows() == b.states.rows() && b.next_states.cols() == n,
            "states and next_states must be n_inputs x batch");
    require(b.rewards.size() == n && b.discounts.size() == n && b.dones.size() == n,
            "rewards, discounts and dones need one value per transition");
    require(b.weights.size() == 0 || b.weights.size() == n, "weights must be empty or one per transition");
    require(b.expert.empty() || b.expert.size() == b.actions.size(),
            "expert must be empty or one per transition");
    for (const std::uint32_t a : b.actions) require(a < online_.n_outputs(), "action out of range");
  }

  net online_, target_;
  Scalar margin_ = 0, margin_weight_ = 0, margin_loss_ = 0;
  optimizer<Scalar> opt_;
  Scalar weight_limit_ = 0;
  typename net::workspace ws_query_, ws_train_, ws_next_online_, ws_next_target_;
  vector y_, next_value_, q_taken_, td_, per_loss_, per_grad_, grad_;
  matrix d_out_;
};

}  // namespace cpsdrive::host::rl
