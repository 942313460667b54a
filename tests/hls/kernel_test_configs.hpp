// kernel_test_configs.hpp - small Q-network configurations for the kernel's unit tests.
// They keep the default's numeric types and change only the sizes, so hand-worked examples
// stay small.
#pragma once

#include "cpsdrive/hls/qnet_config.hpp"

namespace cpsdrive::test {

// A single linear layer, 2 inputs -> 2 actions: Q = W s + b, easy to work by hand.
struct linear2_config : hls::qnet_default_config {
  static constexpr unsigned n_layers = 1;
  static constexpr unsigned dims[n_layers + 1] = {2, 2};
  static constexpr unsigned max_batch = 4;
};

// 3 -> 5 -> 4 -> 3 ReLU network for gradient checks.
struct small_mlp_config : hls::qnet_default_config {
  static constexpr unsigned n_layers = 3;
  static constexpr unsigned dims[n_layers + 1] = {3, 5, 4, 3};
  static constexpr unsigned max_batch = 8;
};

// The chain-walk task of the convergence test: one-hot state of 6 cells, 2 actions.
struct chain_config : hls::qnet_default_config {
  static constexpr unsigned n_layers = 2;
  static constexpr unsigned dims[n_layers + 1] = {6, 16, 2};
  static constexpr unsigned max_batch = 32;
};

}  // namespace cpsdrive::test
