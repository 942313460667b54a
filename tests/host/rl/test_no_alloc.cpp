// The float back end's training step allocates nothing once its buffers have the batch's size: the
// learner runs with Eigen's runtime malloc check armed (this file only; it turns eigen_assert on).
#undef NDEBUG
#define EIGEN_RUNTIME_NO_MALLOC
#include <catch2/catch.hpp>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/ddqn_learner.hpp"

namespace rl = cpsdrive::host::rl;

TEST_CASE("a float train step allocates no heap memory after warm-up at the cartpole size", "[rl]") {
  rl::float_backend_config c;  // RL-Zoo's network: 4 -> 256 -> 256 -> 2
  rl::ddqn_learner<float> L(c);
  cpsdrive::base::splitmix64 rng(5);
  rl::transition_batch b;
  b.resize(4, 64);
  for (Eigen::Index i = 0; i < 64; ++i) {
    for (Eigen::Index k = 0; k < 4; ++k) {
      b.states(k, i) = static_cast<float>(rng.next_uniform(-1, 1));
      b.next_states(k, i) = static_cast<float>(rng.next_uniform(-1, 1));
    }
    b.actions[static_cast<std::size_t>(i)] = rng.next_below(2);
    b.rewards[i] = 1.0f;
    b.discounts[i] = 0.99f;
    b.dones[i] = 0.0f;
  }
  rl::train_options o;
  o.max_grad_norm = 10.0f;
  rl::train_report r;
  L.train(b, o, r);  // warm-up: every buffer takes its size
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 3; ++k) L.train(b, o, r);
  L.update_target(0.5f);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(r.td_errors.size() == 64);
}
