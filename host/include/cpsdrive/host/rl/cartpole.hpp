// cpsdrive::host::rl CartPole-v1, the environment that checks the trainer. The dynamics, constants,
// termination and reward are Gym's (gymnasium/envs/classic_control/cartpole.py, "euler" integrator):
// reward 1 on every step including the terminating one, terminated when |x| > 2.4 or |theta| >
// 12 degrees, truncated by the TimeLimit at 500 steps, state float64, observation float32. The random
// draws are NOT numpy's: the reset state is uniform in [-0.05, 0.05)^4 from base/splitmix64, so a
// seed here gives a different start than the same seed in Gym. Depends on base/ and vector_env only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/vector_env.hpp"

namespace cpsdrive::host::rl {

struct cartpole_constants {
  static constexpr double gravity = 9.8;
  static constexpr double masscart = 1.0;
  static constexpr double masspole = 0.1;
  static constexpr double total_mass = masspole + masscart;
  static constexpr double length = 0.5;  // half the pole's length
  static constexpr double polemass_length = masspole * length;
  static constexpr double force_mag = 10.0;
  static constexpr double tau = 0.02;  // seconds per step
  static constexpr double theta_threshold_radians = 12.0 * 2.0 * 3.14159265358979323846 / 360.0;
  static constexpr double x_threshold = 2.4;
  static constexpr unsigned max_episode_steps = 500;  // TimeLimit of CartPole-v1
};

// {x, x_dot, theta, theta_dot}
using cartpole_state = std::array<double, 4>;

// One Euler step of Gym's equations (action 1 pushes right, 0 left).
cartpole_state cartpole_dynamics(const cartpole_state& s, std::uint32_t action);
bool cartpole_terminated(const cartpole_state& s);

class cartpole_vector_env final : public vector_env {
 public:
  explicit cartpole_vector_env(std::size_t n_envs);

  std::size_t n_envs() const override { return envs_.size(); }
  unsigned n_obs() const override { return 4; }
  unsigned n_actions() const override { return 2; }
  void reset(const std::vector<std::uint64_t>& seeds, matrix_f& obs) override;
  void step(const std::vector<std::uint32_t>& actions, vector_step& out) override;
  std::string save_state() const override;
  void restore_state(const std::string& bytes) override;

  const cartpole_state& state(std::size_t i) const { return envs_[i].s; }
  void set_state(std::size_t i, const cartpole_state& s, unsigned elapsed_steps = 0) {
    envs_[i].s = s;
    envs_[i].elapsed = elapsed_steps;
  }

 private:
  struct env {
    cartpole_state s{};
    unsigned elapsed = 0;
    base::splitmix64 rng{0};
  };
  static void draw_start(env& e);
  static void write_obs(const cartpole_state& s, matrix_f& m, Eigen::Index col);

  std::vector<env> envs_;
  bool started_ = false;
};

}  // namespace cpsdrive::host::rl
