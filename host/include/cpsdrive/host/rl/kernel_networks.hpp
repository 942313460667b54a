// cpsdrive::host::rl the two networks the accelerator is built for, chosen at run time: the default
// 16-input network (qnet_default_config) and the paper's 12-input one (qnet_paper12_config), each as a
// float or a fixed-point back end, fresh from a seed or loaded from a weight image. The trainer and the
// eval command use this so that a weight image always matches the network that produced it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cpsdrive/hls/qnet_config.hpp"
#include "cpsdrive/host/rl/q_backend.hpp"

namespace cpsdrive::host::rl {

enum class kernel_network : unsigned char { default_16, paper_12 };
enum class backend_kind : unsigned char { float_eigen, fixed_kernel };

struct network_options {
  kernel_network network = kernel_network::default_16;
  backend_kind backend = backend_kind::float_eigen;
  std::uint64_t seed = 0;  // initial weights (PyTorch-like uniform; the fixed one converted from it)
  // Float back end only: the optimizer (the kernel has SGD with momentum; its momentum is below).
  bool adam = true;
  double momentum = 0.9;
};

unsigned network_inputs(kernel_network n);
std::string network_name(kernel_network n);  // "16-32-32-9", "12-32-32-9"

// A back end of that network, initialised from options.seed.
std::unique_ptr<q_backend> make_network(const network_options& options);

// The accelerator's weight image of the back end's online network (float weights converted; the
// conversion's worst forward-weight error in *max_error when given).
std::vector<std::int32_t> network_weight_image(q_backend& backend, const network_options& options,
                                               double* max_error = nullptr);

// Loads a weight image into a fresh back end of that network (target = online); throws
// std::runtime_error naming `what` and the problem when the image is not one of this network.
std::unique_ptr<q_backend> network_from_image(const network_options& options,
                                              const std::vector<std::int32_t>& words,
                                              const std::string& what);
// Reads and validates a weight image file for that network.
std::vector<std::int32_t> read_network_image(kernel_network n, const std::string& path);

// argmax_a Q(s, a) of one state (ties to the lowest action, as the kernel's INFER), reusing buffers.
class greedy_policy {
 public:
  explicit greedy_policy(q_backend& backend) : backend_(backend), s_(backend.n_inputs(), 1) {}
  std::uint32_t act(const float* observation);
  // The Q-values of the last act() (n_actions x 1).
  const matrix_f& q_values() const { return q_; }

 private:
  q_backend& backend_;
  matrix_f s_, q_;
};

}  // namespace cpsdrive::host::rl
