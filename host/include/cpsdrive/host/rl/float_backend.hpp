// cpsdrive::host::rl the Eigen float back end of q_backend: ddqn_learner<float> behind the interface.
// Eigen is forced single-threaded (EIGEN_DONT_PARALLELIZE on the library and setNbThreads(1)), so the
// same seed and the same data give bit-identical weights on the same build.
#pragma once

#include <string>

#include "cpsdrive/host/rl/ddqn_learner.hpp"
#include "cpsdrive/host/rl/q_backend.hpp"

namespace cpsdrive::host::rl {

class float_backend final : public q_backend {
 public:
  explicit float_backend(const float_backend_config& c);

  std::size_t n_inputs() const override { return learner_.online().n_inputs(); }
  std::size_t n_actions() const override { return learner_.online().n_outputs(); }
  void q_values(const matrix_f& states, matrix_f& q) override;
  using q_backend::train;
  void train(const transition_batch& batch, const train_options& options, train_report& report) override;
  void update_target(float tau) override { learner_.update_target(tau); }
  std::string serialize() const override { return learner_.serialize(); }
  void deserialize(const std::string& bytes) override { learner_.deserialize(bytes); }

  ddqn_learner<float>& learner() { return learner_; }

 private:
  ddqn_learner<float> learner_;
};

}  // namespace cpsdrive::host::rl
