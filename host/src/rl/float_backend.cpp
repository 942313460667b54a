#include "cpsdrive/host/rl/float_backend.hpp"

#include <Eigen/Core>

namespace cpsdrive::host::rl {

float_backend::float_backend(const float_backend_config& c) : learner_(c) {
  Eigen::setNbThreads(1);
}

void float_backend::q_values(const matrix_f& states, matrix_f& q) {
  constexpr base::arg_check require{"cpsdrive::host::rl float_backend::q_values"};
  require(states.rows() == static_cast<Eigen::Index>(n_inputs()), "states must have n_inputs rows");
  q = learner_.q_values(states);
}

void float_backend::train(const transition_batch& batch, const train_options& options, train_report& report) {
  learner_.train(batch, options, report);
}

}  // namespace cpsdrive::host::rl
