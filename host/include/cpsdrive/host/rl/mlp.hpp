// cpsdrive::host::rl the float back end's network: a multilayer perceptron (ReLU hidden layers, linear
// output) whose weights are one flat vector, so the optimizer, gradient clipping, the soft target
// update and checkpoints each touch one contiguous array. The batch is the columns of the input, so a
// layer is one matrix product for the whole batch. Templated on the scalar so the gradient check can
// run in double; the trainer uses float. Header-only; depends on Eigen and base/splitmix64 only.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/base/splitmix64.hpp"

namespace cpsdrive::host::rl {

template <class Scalar>
class mlp {
 public:
  using matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using weight_map = Eigen::Map<matrix>;
  using const_weight_map = Eigen::Map<const matrix>;
  using bias_map = Eigen::Map<vector>;
  using const_bias_map = Eigen::Map<const vector>;

  // Per-call buffers: a[l] is layer l's output (its ReLU mask too: a > 0 exactly where z > 0), delta[l]
  // the loss gradient at layer l's pre-activation. Kept between calls so a steady batch size allocates
  // nothing after the first step.
  struct workspace {
    std::vector<matrix> a, delta;
  };

  // dims = {n_inputs, hidden..., n_outputs}; the weights start at zero (init() draws them).
  explicit mlp(std::vector<unsigned> dims) : dims_(std::move(dims)) {
    constexpr base::arg_check require{"cpsdrive::host::rl mlp"};
    require(dims_.size() >= 2, "needs at least an input and an output size");
    std::size_t n = 0;
    for (std::size_t l = 0; l + 1 < dims_.size(); ++l) {
      require(dims_[l] > 0 && dims_[l + 1] > 0, "every layer size must be > 0");
      w_offset_.push_back(n);
      n += std::size_t{dims_[l]} * dims_[l + 1];
      b_offset_.push_back(n);
      n += dims_[l + 1];
    }
    params_ = vector::Zero(static_cast<Eigen::Index>(n));
  }

  // PyTorch's nn.Linear default: W and b uniform in [-1/sqrt(fan_in), 1/sqrt(fan_in)) (Kaiming-uniform
  // with a = sqrt(5)), drawn from splitmix64(seed) layer by layer, W column-major first, then b.
  void init(std::uint64_t seed) {
    base::splitmix64 rng(seed);
    for (std::size_t l = 0; l < n_layers(); ++l) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(dims_[l]));
      weight_map w = weights(l);
      for (Eigen::Index k = 0; k < w.size(); ++k)
        w.data()[k] = static_cast<Scalar>(rng.next_uniform(-bound, bound));
      bias_map b = bias(l);
      for (Eigen::Index k = 0; k < b.size(); ++k) b[k] = static_cast<Scalar>(rng.next_uniform(-bound, bound));
    }
  }

  std::size_t n_layers() const { return dims_.size() - 1; }
  std::size_t n_inputs() const { return dims_.front(); }
  std::size_t n_outputs() const { return dims_.back(); }
  const std::vector<unsigned>& dims() const { return dims_; }
  vector& params() { return params_; }
  const vector& params() const { return params_; }

  weight_map weights(std::size_t l) {
    return weight_map(params_.data() + w_offset_[l], dims_[l + 1], dims_[l]);
  }
  const_weight_map weights(std::size_t l) const {
    return const_weight_map(params_.data() + w_offset_[l], dims_[l + 1], dims_[l]);
  }
  bias_map bias(std::size_t l) { return bias_map(params_.data() + b_offset_[l], dims_[l + 1]); }
  const_bias_map bias(std::size_t l) const {
    return const_bias_map(params_.data() + b_offset_[l], dims_[l + 1]);
  }

  // Outputs (n_outputs x batch) for inputs x (n_inputs x batch); the result lives in ws.
  const matrix& forward(const matrix& x, workspace& ws) const {
    ws.a.resize(n_layers());
    for (std::size_t l = 0; l < n_layers(); ++l) {
      const matrix& in = l == 0 ? x : ws.a[l - 1];
      matrix& out = ws.a[l];
      out.resize(dims_[l + 1], x.cols());
      out.noalias() = weights(l) * in;
      out.colwise() += bias(l);
      if (l + 1 < n_layers()) out = out.cwiseMax(Scalar(0));
    }
    return ws.a.back();
  }

  // grad = dL/dparams for the forward pass of x that ws holds, given dL/doutputs (n_outputs x batch).
  // Overwrites grad (same layout as params()).
  void backward(const matrix& x, workspace& ws, const matrix& d_out, vector& grad) const {
    grad.resize(params_.size());
    ws.delta.resize(n_layers());
    ws.delta.back() = d_out;
    for (std::size_t l = n_layers(); l-- > 0;) {
      const matrix& in = l == 0 ? x : ws.a[l - 1];
      const matrix& delta = ws.delta[l];
      weight_map(grad.data() + w_offset_[l], dims_[l + 1], dims_[l]).noalias() = delta * in.transpose();
      bias_map(grad.data() + b_offset_[l], dims_[l + 1]) = delta.rowwise().sum();
      if (l > 0) {
        matrix& back = ws.delta[l - 1];
        back.resize(dims_[l], x.cols());
        back.noalias() = weights(l).transpose() * delta;
        back.array() *= (ws.a[l - 1].array() > Scalar(0)).template cast<Scalar>();
      }
    }
  }

 private:
  std::vector<unsigned> dims_;
  std::vector<std::size_t> w_offset_, b_offset_;
  vector params_;
};

}  // namespace cpsdrive::host::rl
