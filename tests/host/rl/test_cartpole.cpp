// CartPole-v1: Gym's equations stepped by hand, its termination and truncation rules, auto-reset.
#include <catch2/catch.hpp>
#include <cmath>

#include "cpsdrive/host/rl/cartpole.hpp"

namespace rl = cpsdrive::host::rl;

TEST_CASE("cartpole steps from rest match Gym's equations by hand", "[rl]") {
  // From rest, pushing right: temp = 10/1.1 = 100/11, thetaacc = -(100/11) / (0.5 (4/3 - 0.1/1.1)) =
  // -600/41, xacc = 100/11 + 0.05 (600/41) / 1.1 = 4400/451; Euler with tau = 0.02.
  rl::cartpole_state s = rl::cartpole_dynamics({0, 0, 0, 0}, 1);
  CHECK(s[0] == 0.0);
  CHECK(s[1] == Approx(0.02 * 4400.0 / 451.0).epsilon(1e-14));
  CHECK(s[2] == 0.0);
  CHECK(s[3] == Approx(-0.02 * 600.0 / 41.0).epsilon(1e-14));
  // Second step: positions move with the old velocities; theta was still 0, so the accelerations repeat.
  s = rl::cartpole_dynamics(s, 1);
  CHECK(s[0] == Approx(0.02 * 0.02 * 4400.0 / 451.0).epsilon(1e-14));
  CHECK(s[1] == Approx(2 * 0.02 * 4400.0 / 451.0).epsilon(1e-14));
  CHECK(s[2] == Approx(-0.02 * 0.02 * 600.0 / 41.0).epsilon(1e-14));
  CHECK(s[3] == Approx(-2 * 0.02 * 600.0 / 41.0).epsilon(1e-14));
}

TEST_CASE("cartpole step from a tilted moving state matches Gym's float64 step", "[rl]") {
  // Reference values from Gym's step() expressions evaluated in Python (float64).
  const rl::cartpole_state s0{0.03, -0.2, 0.1, 0.5};
  const rl::cartpole_state left = rl::cartpole_dynamics(s0, 0);
  CHECK(left[0] == Approx(0.026).epsilon(1e-14));
  CHECK(left[1] == Approx(-0.3963789924645712).epsilon(1e-13));
  CHECK(left[2] == Approx(0.11).epsilon(1e-14));
  CHECK(left[3] == Approx(0.822447897707193).epsilon(1e-13));
  const rl::cartpole_state right = rl::cartpole_dynamics(s0, 1);
  CHECK(right[1] == Approx(-0.006419476403295904).epsilon(1e-12));
  CHECK(right[3] == Approx(0.2404308835510348).epsilon(1e-13));
}

TEST_CASE("cartpole terminates beyond 12 degrees or 2.4 m and not at the limits", "[rl]") {
  const double th = 12.0 * 2.0 * M_PI / 360.0;
  CHECK_FALSE(rl::cartpole_terminated({2.4, 0, th, 0}));
  CHECK_FALSE(rl::cartpole_terminated({-2.4, 0, -th, 0}));
  CHECK(rl::cartpole_terminated({2.4000001, 0, 0, 0}));
  CHECK(rl::cartpole_terminated({-2.4000001, 0, 0, 0}));
  CHECK(rl::cartpole_terminated({0, 0, th + 1e-9, 0}));
  CHECK(rl::cartpole_terminated({0, 0, -th - 1e-9, 0}));
}

TEST_CASE("cartpole reset draws every state component in plus or minus 0.05 per seed", "[rl]") {
  rl::cartpole_vector_env env(3);
  rl::matrix_f a, b;
  env.reset({7, 8, 7}, a);
  env.reset({7, 8, 7}, b);
  CHECK(a == b);
  CHECK(a.col(0) == a.col(2));
  CHECK(a.col(0) != a.col(1));
  CHECK(a.cwiseAbs().maxCoeff() <= 0.05f);
}

TEST_CASE("cartpole pays 1 on the terminating step and auto-resets keeping the final observation", "[rl]") {
  rl::cartpole_vector_env env(1);
  rl::matrix_f obs;
  env.reset({1}, obs);
  const double th = 12.0 * 2.0 * M_PI / 360.0;
  // theta just below the threshold and falling: the next step crosses it.
  env.set_state(0, {0.0, 0.0, th - 1e-4, 1.0}, 10);
  const rl::cartpole_state expected = rl::cartpole_dynamics(env.state(0), 1);
  rl::vector_step st;
  env.step({1}, st);
  CHECK(st.reward[0] == 1.0f);
  CHECK(st.terminated[0] == 1);
  CHECK(st.truncated[0] == 0);
  CHECK(st.final_obs(2, 0) == static_cast<float>(expected[2]));
  CHECK(st.final_obs(3, 0) == static_cast<float>(expected[3]));
  CHECK(std::abs(st.obs(2, 0)) <= 0.05f);  // the new episode's start
}

TEST_CASE("cartpole truncates at 500 steps without terminating", "[rl]") {
  rl::cartpole_vector_env env(1);
  rl::matrix_f obs;
  env.reset({1}, obs);
  env.set_state(0, {0, 0, 0, 0}, 498);
  rl::vector_step st;
  env.step({1}, st);
  CHECK(st.truncated[0] == 0);  // step 499
  env.step({0}, st);
  CHECK(st.truncated[0] == 1);  // step 500
  CHECK(st.terminated[0] == 0);
  CHECK(st.reward[0] == 1.0f);
  // The final observation is the state after step 500, not the new start.
  CHECK(st.final_obs(1, 0) == Approx(0.0).margin(1e-6));
  CHECK(env.state(0) != rl::cartpole_state{0, 0, 0, 0});
}
