// cpsdrive/golden/qnet_float.hpp - the float golden model of the Q-network (Eigen).
//
// Role: the reference the fixed-point kernel is checked against, written for clarity with
// Eigen: same layers (ReLU hidden, linear output), same Double-DQN algorithm, same optimizer,
// in float or double. Host-side only; never synthesized.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace cpsdrive::golden {

// Weights (or gradients, or momenta) of every layer: w[l] is n_out x n_in, b[l] is n_out.
template <class Scalar>
struct qnet_float_params {
  using matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  std::vector<matrix> w;
  std::vector<vector> b;

  static qnet_float_params zeros(const std::vector<unsigned>& dims) {
    if (dims.size() < 2)
      throw std::invalid_argument("a Q-network needs at least an input and an output size");
    qnet_float_params p;
    for (std::size_t l = 0; l + 1 < dims.size(); ++l) {
      p.w.push_back(matrix::Zero(dims[l + 1], dims[l]));
      p.b.push_back(vector::Zero(dims[l + 1]));
    }
    return p;
  }
  std::size_t n_layers() const { return w.size(); }
  std::size_t n_params() const {
    std::size_t n = 0;
    for (std::size_t l = 0; l < w.size(); ++l) n += static_cast<std::size_t>(w[l].size() + b[l].size());
    return n;
  }
};

// A multilayer perceptron with ReLU hidden layers and a linear output layer. forward()
// keeps every layer's pre-activation and output, which backward() uses.
template <class Scalar>
class qnet_float {
 public:
  using params = qnet_float_params<Scalar>;
  using vector = typename params::vector;

  explicit qnet_float(params p) : p_(std::move(p)) {
    for (std::size_t l = 0; l < p_.n_layers(); ++l) {
      z_.push_back(vector::Zero(p_.w[l].rows()));
      a_.push_back(vector::Zero(p_.w[l].rows()));
    }
  }

  // Q-values of one state.
  const vector& forward(const vector& x) {
    if (x.size() != p_.w.front().cols()) {
      throw std::invalid_argument("state has " + std::to_string(x.size()) + " features, network expects " +
                                  std::to_string(p_.w.front().cols()));
    }
    x_ = x;
    for (std::size_t l = 0; l < p_.n_layers(); ++l) {
      const vector& in = l == 0 ? x_ : a_[l - 1];
      z_[l].noalias() = p_.w[l] * in;
      z_[l] += p_.b[l];
      if (l + 1 < p_.n_layers()) {
        a_[l] = z_[l].cwiseMax(Scalar(0));
      } else {
        a_[l] = z_[l];
      }
    }
    return a_.back();
  }

  // Accumulate dL/dtheta into g for the last forward pass, given dL/dQ.
  void backward(const vector& dq, params& g) const {
    vector delta = dq;
    for (std::size_t l = p_.n_layers(); l-- > 0;) {
      const vector& in = l == 0 ? x_ : a_[l - 1];
      g.w[l].noalias() += delta * in.transpose();
      g.b[l] += delta;
      if (l > 0) {
        vector back = p_.w[l].transpose() * delta;
        delta = (z_[l - 1].array() > Scalar(0)).select(back, vector::Zero(back.size()));
      }
    }
  }

  params& weights() { return p_; }
  const params& weights() const { return p_; }
  std::size_t n_actions() const { return static_cast<std::size_t>(p_.w.back().rows()); }
  std::size_t n_inputs() const { return static_cast<std::size_t>(p_.w.front().cols()); }

 private:
  params p_;
  vector x_;
  std::vector<vector> z_, a_;
};

// Index of the largest value, ties to the lowest index (as the kernel's argmax).
template <class V>
std::size_t argmax(const V& v) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < static_cast<std::size_t>(v.size()); ++k) {
    if (v[static_cast<Eigen::Index>(k)] > v[static_cast<Eigen::Index>(best)]) best = k;
  }
  return best;
}

}  // namespace cpsdrive::golden
