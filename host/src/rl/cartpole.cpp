#include "cpsdrive/host/rl/cartpole.hpp"

#include <cmath>
#include <stdexcept>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"

namespace cpsdrive::host::rl {

namespace {
constexpr base::arg_check require{"cpsdrive::host::rl cartpole"};
using C = cartpole_constants;
}  // namespace

cartpole_state cartpole_dynamics(const cartpole_state& s, std::uint32_t action) {
  const auto [x, x_dot, theta, theta_dot] = s;
  const double force = action == 1 ? C::force_mag : -C::force_mag;
  const double costheta = std::cos(theta);
  const double sintheta = std::sin(theta);
  // The same expressions in the same order as Gym's step(), so the float64 results agree.
  const double temp = (force + C::polemass_length * theta_dot * theta_dot * sintheta) / C::total_mass;
  const double thetaacc = (C::gravity * sintheta - costheta * temp) /
                          (C::length * (4.0 / 3.0 - C::masspole * costheta * costheta / C::total_mass));
  const double xacc = temp - C::polemass_length * thetaacc * costheta / C::total_mass;
  return {x + C::tau * x_dot, x_dot + C::tau * xacc, theta + C::tau * theta_dot,
          theta_dot + C::tau * thetaacc};
}

bool cartpole_terminated(const cartpole_state& s) {
  return s[0] < -C::x_threshold || s[0] > C::x_threshold || s[2] < -C::theta_threshold_radians ||
         s[2] > C::theta_threshold_radians;
}

cartpole_vector_env::cartpole_vector_env(std::size_t n_envs) : envs_(n_envs) {
  require(n_envs > 0, "n_envs must be > 0");
}

void cartpole_vector_env::draw_start(env& e) {
  for (double& v : e.s) v = e.rng.next_uniform(-0.05, 0.05);
  e.elapsed = 0;
}

void cartpole_vector_env::write_obs(const cartpole_state& s, matrix_f& m, Eigen::Index col) {
  for (Eigen::Index k = 0; k < 4; ++k) m(k, col) = static_cast<float>(s[static_cast<std::size_t>(k)]);
}

void cartpole_vector_env::reset(const std::vector<std::uint64_t>& seeds, matrix_f& obs) {
  require(seeds.size() == envs_.size(), "reset needs one seed per env");
  obs.resize(4, static_cast<Eigen::Index>(envs_.size()));
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    envs_[i].rng = base::splitmix64(seeds[i]);
    draw_start(envs_[i]);
    write_obs(envs_[i].s, obs, static_cast<Eigen::Index>(i));
  }
  started_ = true;
}

void cartpole_vector_env::step(const std::vector<std::uint32_t>& actions, vector_step& out) {
  require(started_, "step before reset");
  require(actions.size() == envs_.size(), "step needs one action per env");
  const auto n = static_cast<Eigen::Index>(envs_.size());
  out.obs.resize(4, n);
  out.final_obs.resize(4, n);
  out.reward.resize(n);
  out.terminated.resize(envs_.size());
  out.truncated.resize(envs_.size());
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    require(actions[i] < 2, "action must be 0 or 1");
    env& e = envs_[i];
    const auto col = static_cast<Eigen::Index>(i);
    e.s = cartpole_dynamics(e.s, actions[i]);
    ++e.elapsed;
    const bool terminated = cartpole_terminated(e.s);
    const bool truncated = e.elapsed >= C::max_episode_steps;
    out.reward[col] = 1.0f;
    out.terminated[i] = terminated ? 1 : 0;
    out.truncated[i] = truncated ? 1 : 0;
    if (terminated || truncated) {
      write_obs(e.s, out.final_obs, col);
      draw_start(e);
    }
    write_obs(e.s, out.obs, col);
  }
}

std::string cartpole_vector_env::save_state() const {
  if (!started_) throw std::logic_error("cartpole_vector_env: save_state before reset");
  byte_writer w("cartpole", 1);
  w.put(static_cast<std::uint64_t>(envs_.size()));
  for (const env& e : envs_) {
    w.put(e.s);
    w.put(e.elapsed);
    w.put(e.rng.state());
  }
  return w.finish();
}

void cartpole_vector_env::restore_state(const std::string& bytes) {
  byte_reader r(bytes, "cartpole", 1, "cartpole env state");
  const auto n = r.get<std::uint64_t>("env count");
  r.expect(n == envs_.size(),
           "a state of " + std::to_string(n) + " envs, this run has " + std::to_string(envs_.size()));
  std::vector<env> envs(envs_.size());
  for (env& e : envs) {
    e.s = r.get<cartpole_state>("pole state");
    e.elapsed = r.get<unsigned>("elapsed steps");
    r.expect(e.elapsed < C::max_episode_steps, "elapsed steps beyond the time limit");
    e.rng = base::splitmix64(r.get<std::uint64_t>("reset stream"));
  }
  r.finish();
  envs_ = std::move(envs);
  started_ = true;
}

}  // namespace cpsdrive::host::rl
