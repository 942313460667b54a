// A fixed-point Double-DQN training run on a small task converges like the float one.
//
// Task: a 6-cell chain walk. Cells 0..4 are states (one-hot), cell 5 is the goal. Action 0
// moves left (cell 0 stays), action 1 moves right; reaching the goal pays 1 and ends the
// episode, every other move pays 0. With gamma = 0.9: Q*(s, right) = 0.9^(4 - s) and
// Q*(s, left) = 0.9 * 0.9^(4 - max(s - 1, 0)), so the optimal policy is "right" everywhere.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cpsdrive/golden/ddqn_float.hpp"
#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "kernel_test_configs.hpp"

using namespace cpsdrive;
using C = test::chain_config;

namespace {

constexpr unsigned n_states = 5, goal = 5;
constexpr double gamma_ = 0.9;

struct chain_transition {
  unsigned s, a, s_next;
  double r;
  bool done;
};

chain_transition step(unsigned s, unsigned a) {
  const unsigned next = a == 1 ? s + 1 : (s == 0 ? 0 : s - 1);
  return {s, a, next, next == goal ? 1.0 : 0.0, next == goal};
}

double q_star(unsigned s, unsigned a) {
  if (a == 1) return std::pow(gamma_, 4 - s);
  const unsigned left = s == 0 ? 0 : s - 1;
  return gamma_ * std::pow(gamma_, 4 - left);
}

}  // namespace

TEST_CASE("fixed-point DDQN on the chain walk converges to Q* like the float model", "[hls][train]") {
  // The replay buffer: every (state, action) pair once.
  std::vector<chain_transition> replay;
  for (unsigned s = 0; s < n_states; ++s)
    for (unsigned a = 0; a < 2; ++a) replay.push_back(step(s, a));

  hls::ddqn_core<C> fx{};
  golden::init_core<C>(fx, 42);
  golden::ddqn_float<double> fl(golden::to_float_params<double>(fx.online));

  const double lr = 0.05, momentum = 0.9, phi = 0.95;
  const hls::ddqn_hyper<C> h{lr, momentum, gamma_};
  const golden::float_hyper<double> fh{lr, momentum, gamma_, C::huber_loss};
  const unsigned batch = 32, steps = 1500;
  golden::splitmix64 rng(99);
  hls::ddqn_batch<C> b{};
  std::vector<golden::float_transition<double>> fb(batch);
  double fx_loss = 0, fl_loss = 0;
  for (unsigned t = 0; t < steps; ++t) {
    for (unsigned k = 0; k < batch; ++k) {
      const chain_transition& tr = replay[rng.next_below(static_cast<std::uint32_t>(replay.size()))];
      fb[k].state = Eigen::VectorXd::Zero(6);
      fb[k].next_state = Eigen::VectorXd::Zero(6);
      fb[k].state[tr.s] = 1.0;
      fb[k].next_state[tr.s_next] = 1.0;
      fb[k].action = tr.a;
      fb[k].reward = tr.r;
      fb[k].done = tr.done;
      for (unsigned i = 0; i < 6; ++i) {
        b.state[k][i] = fb[k].state[i];
        b.next_state[k][i] = fb[k].next_state[i];
      }
      b.action[k] = tr.a;
      b.reward[k] = tr.r;
      b.done[k] = tr.done ? 1 : 0;
    }
    const auto rep = hls::ddqn_train_step<C>(fx, b, batch, h);
    REQUIRE(rep.status == hls::DDQN_ST_OK);
    hls::ddqn_soft_update(fx, C::hyper_t(phi));
    fx_loss = rep.loss.to_double();
    fl_loss = fl.train_step(fb, fh).loss;
    fl.soft_update(phi);
  }
  INFO("final mean TD loss: fixed " << fx_loss << ", float " << fl_loss);
  CHECK(fx_loss < 1e-3);
  CHECK(fl_loss < 1e-3);

  double fx_err = 0, fl_err = 0, fx_vs_fl = 0;
  for (unsigned s = 0; s < n_states; ++s) {
    C::in_t x[6];
    for (unsigned i = 0; i < 6; ++i) x[i] = i == s ? 1.0 : 0.0;  // ap_fixed's {} is not 0
    C::q_t q[2];
    const std::uint32_t a_fx = hls::qnet_infer<C>(fx.online, x, q);
    Eigen::VectorXd xf = Eigen::VectorXd::Zero(6);
    xf[s] = 1.0;
    const Eigen::VectorXd q_fl = fl.online().forward(xf);
    CHECK(a_fx == 1u);                  // the fixed-point policy is optimal
    CHECK(golden::argmax(q_fl) == 1u);  // and so is the float one
    for (unsigned a = 0; a < 2; ++a) {
      fx_err = std::max(fx_err, std::fabs(q[a].to_double() - q_star(s, a)));
      fl_err = std::max(fl_err, std::fabs(q_fl[a] - q_star(s, a)));
      fx_vs_fl = std::max(fx_vs_fl, std::fabs(q[a].to_double() - q_fl[a]));
    }
  }
  INFO("max |Q - Q*|: fixed " << fx_err << ", float " << fl_err << "; max |Q_fixed - Q_float| " << fx_vs_fl);
  CHECK(fx_err < 0.05);
  CHECK(fl_err < 0.05);
  CHECK(fx_vs_fl < 0.02);
}
