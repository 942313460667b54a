// cpsdrive::host::rl the float back end's optimizers on a flat parameter vector: Adam (PyTorch's form:
// bias-corrected moments, eps added to the corrected second-moment root) and SGD with momentum (the
// kernel's and PyTorch's form: v <- mu v + g, w <- w - lr v). Header-only; Eigen only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace cpsdrive::host::rl {

enum class optimizer_kind : std::uint8_t { adam = 0, sgd_momentum = 1 };

struct optimizer_config {
  optimizer_kind kind = optimizer_kind::adam;
  double beta1 = 0.9;     // Adam: decay of the first moment
  double beta2 = 0.999;   // Adam: decay of the second moment
  double eps = 1e-8;      // Adam: added to sqrt(v_hat)
  double momentum = 0.9;  // SGD: momentum mu
};

template <class Scalar>
class optimizer {
 public:
  using vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  optimizer(const optimizer_config& c, Eigen::Index n_params)
      : c_(c), m_(vector::Zero(n_params)), v_(vector::Zero(c.kind == optimizer_kind::adam ? n_params : 0)) {}

  void step(vector& params, const vector& grad, Scalar lr) {
    ++t_;
    if (c_.kind == optimizer_kind::sgd_momentum) {
      m_ = Scalar(c_.momentum) * m_ + grad;
      params.noalias() -= lr * m_;
      return;
    }
    const Scalar b1 = Scalar(c_.beta1), b2 = Scalar(c_.beta2);
    m_ = b1 * m_ + (Scalar(1) - b1) * grad;
    v_ = b2 * v_ + (Scalar(1) - b2) * grad.cwiseAbs2();
    // Bias corrections in double (t can be large), applied as PyTorch does.
    const double bc1 = 1.0 - std::pow(c_.beta1, static_cast<double>(t_));
    const double bc2 = 1.0 - std::pow(c_.beta2, static_cast<double>(t_));
    const Scalar step_size = static_cast<Scalar>(static_cast<double>(lr) / bc1);
    const Scalar inv_sqrt_bc2 = static_cast<Scalar>(1.0 / std::sqrt(bc2));
    const Scalar eps = Scalar(c_.eps);
    params.array() -= step_size * m_.array() / (v_.array().sqrt() * inv_sqrt_bc2 + eps);
  }

  const optimizer_config& config() const { return c_; }
  std::uint64_t steps() const { return t_; }
  vector& first_moment() { return m_; }   // Adam m, or SGD's velocity
  vector& second_moment() { return v_; }  // Adam v (empty for SGD)
  const vector& first_moment() const { return m_; }
  const vector& second_moment() const { return v_; }
  void set_steps(std::uint64_t t) { t_ = t; }

 private:
  optimizer_config c_;
  vector m_, v_;
  std::uint64_t t_ = 0;
};

}  // namespace cpsdrive::host::rl
