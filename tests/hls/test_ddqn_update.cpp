// The Double-DQN target, SGD with momentum and the soft target update, on worked examples.
#include <catch2/catch.hpp>
#include <cmath>

#include "cpsdrive/hls/ddqn_train.hpp"
#include "kernel_test_configs.hpp"

using namespace cpsdrive;
using L = test::linear2_config;  // Q = W s + b, 2 inputs -> 2 actions

namespace {
void set_linear(hls::qnet_params<L>& net, double w00, double w01, double w10, double w11) {
  auto& lay = hls::layer<0>(net);
  lay.w[0][0] = w00;
  lay.w[0][1] = w01;
  lay.w[1][0] = w10;
  lay.w[1][1] = w11;
  lay.b[0] = 0.0;
  lay.b[1] = 0.0;
}
}  // namespace

TEST_CASE("Double-DQN target: the online net selects the action, the target net evaluates it",
          "[hls][ddqn]") {
  hls::ddqn_core<L> core{};
  // s' = (1, 0). Online: Q = (0.2, 0.9) -> selects action 1. Target: Q = (5.0, 0.5).
  set_linear(core.online, 0.2, 0.0, 0.9, 0.0);
  set_linear(core.target, 5.0, 0.0, 0.5, 0.0);
  const L::in_t s_next[2] = {1.0, 0.0};
  const L::hyper_t gamma = 0.75;
  // y = r + gamma * Q_target(s', argmax Q_online(s')) = 1 + 0.75 * 0.5 = 1.375, not the
  // max over the target net (which plain DQN would take: 1 + 0.75 * 5 = 4.75).
  CHECK(hls::ddqn_target<L>(core.online, core.target, s_next, L::reward_t(1.0), false, gamma).to_double() ==
        1.375);
  // Terminal transitions do not bootstrap: y = r.
  CHECK(hls::ddqn_target<L>(core.online, core.target, s_next, L::reward_t(-2.5), true, gamma).to_double() ==
        -2.5);
}

TEST_CASE("SGD with momentum: v <- mu v + g, w <- w - lr v, over two steps", "[hls][ddqn]") {
  hls::ddqn_core<L> core{};
  set_linear(core.online, 1.0, 0.0, 0.0, 0.0);
  hls::ddqn_reset_training(core);
  hls::qnet_tensor<L, L::grad_t> g{};
  hls::clear(g);
  hls::layer<0>(g).w[0][0] = 0.5;
  const hls::ddqn_hyper<L> h{0.125, 0.5, 0.0};
  hls::sgd_momentum_step(core, g, h);
  // v = 0.5, w = 1 - 0.125 * 0.5 = 0.9375
  CHECK(hls::layer<0>(core.velocity).w[0][0].to_double() == 0.5);
  CHECK(hls::layer<0>(core.online).w[0][0].to_double() == 0.9375);
  hls::sgd_momentum_step(core, g, h);
  // v = 0.5 * 0.5 + 0.5 = 0.75, w = 0.9375 - 0.125 * 0.75 = 0.84375
  CHECK(hls::layer<0>(core.velocity).w[0][0].to_double() == 0.75);
  CHECK(hls::layer<0>(core.online).w[0][0].to_double() == 0.84375);
  CHECK(hls::layer<0>(core.online_master).w[0][0].to_double() == 0.84375);
  // Untouched parameters stay put.
  CHECK(hls::layer<0>(core.online).w[1][1].to_double() == 0.0);
}

TEST_CASE("soft update: target <- phi target + (1 - phi) online; phi = 0 copies", "[hls][ddqn]") {
  hls::ddqn_core<L> core{};
  set_linear(core.online, 1.0, -2.0, 0.5, 3.0);
  set_linear(core.target, 0.0, 2.0, 0.5, -3.0);
  hls::ddqn_reset_training(core);
  hls::ddqn_soft_update(core, L::hyper_t(0.75));
  const auto& t = hls::layer<0>(core.target);
  CHECK(t.w[0][0].to_double() == 0.25);  // 0.75 * 0 + 0.25 * 1
  CHECK(t.w[0][1].to_double() == 1.0);   // 0.75 * 2 + 0.25 * -2
  CHECK(t.w[1][0].to_double() == 0.5);
  CHECK(t.w[1][1].to_double() == -1.5);  // 0.75 * -3 + 0.25 * 3
  hls::ddqn_soft_update(core, L::hyper_t(0.0));
  CHECK(t.w[0][1].to_double() == -2.0);
  CHECK(t.w[1][1].to_double() == 3.0);
  // phi = 1 keeps the target.
  set_linear(core.online, 2.5, 2.5, 2.5, 2.5);
  hls::ddqn_reset_training(core);
  hls::ddqn_soft_update(core, L::hyper_t(1.0));
  CHECK(t.w[0][0].to_double() == 1.0);
}

TEST_CASE("soft-update steps far below the 16-bit LSB accumulate in the masters", "[hls][ddqn]") {
  hls::ddqn_core<L> core{};
  set_linear(core.online, 2.0, 0.0, 0.0, 0.0);
  set_linear(core.target, 1.0, 0.0, 0.0, 0.0);
  hls::ddqn_reset_training(core);
  // Each step moves the target by (1 - phi) (2 - t), about 1e-5: a twelfth of w_t's LSB.
  const double phi = 0.99999;
  for (int k = 0; k < 1000; ++k) hls::ddqn_soft_update(core, L::hyper_t(phi));
  const double expect = 2.0 - std::pow(phi, 1000);  // 1.00995
  CHECK(hls::layer<0>(core.target_master).w[0][0].to_double() == Approx(expect).margin(1e-5));
  CHECK(hls::layer<0>(core.target).w[0][0].to_double() == Approx(expect).margin(0x1p-14));
  CHECK(hls::layer<0>(core.target).w[0][0].to_double() > 1.009);  // it did not stall at 1.0
}

TEST_CASE("1/n ROM is rounded to nearest for every batch size", "[hls][ddqn]") {
  for (unsigned n = 1; n <= L::max_batch; ++n) {
    CHECK(hls::reciprocal_of_count<L>(n).to_double() == Approx(1.0 / n).margin(0x1p-31));
  }
  CHECK(hls::reciprocal_of_count<L>(L::max_batch + 1).to_double() == 0.0);
}

TEST_CASE("training step: out-of-range actions are skipped and counted, all-invalid changes nothing",
          "[hls][ddqn][bad-input]") {
  hls::ddqn_core<L> core{};
  set_linear(core.online, 0.5, 0.25, -0.5, 1.0);
  core.target = core.online;
  hls::ddqn_reset_training(core);
  hls::ddqn_batch<L> b{};
  for (unsigned k = 0; k < L::max_batch; ++k) {
    b.state[k][0] = 1.0;
    b.next_state[k][1] = 1.0;
    b.reward[k] = 1.0;
  }
  b.action[0] = 0;
  b.action[1] = 2;            // out of range (2 actions)
  b.action[2] = 0xFFFFFFFFu;  // far out of range
  b.action[3] = 1;
  const hls::ddqn_hyper<L> h{0.1, 0.0, 0.5};
  const auto rep = hls::ddqn_train_step<L>(core, b, 4, h);
  CHECK(rep.status == hls::DDQN_ST_ACTION_SKIPPED);
  CHECK(rep.n_used == 2u);
  CHECK(rep.n_skipped == 2u);

  // Only invalid transitions: no step, weights unchanged.
  const hls::ddqn_core<L> before = core;
  b.action[0] = 7;
  b.action[1] = 9;
  const auto rep2 = hls::ddqn_train_step<L>(core, b, 2, h);
  CHECK(rep2.status == hls::DDQN_ST_NO_VALID_SAMPLE);
  CHECK(rep2.n_used == 0u);
  CHECK(hls::layer<0>(core.online).w[0][0] == hls::layer<0>(before.online).w[0][0]);
  CHECK(hls::layer<0>(core.velocity).w[0][0] == hls::layer<0>(before.velocity).w[0][0]);

  // Bad batch sizes are refused.
  CHECK(hls::ddqn_train_step<L>(core, b, 0, h).status == hls::DDQN_ST_BAD_BATCH);
  CHECK(hls::ddqn_train_step<L>(core, b, L::max_batch + 1, h).status == hls::DDQN_ST_BAD_BATCH);
  CHECK(hls::layer<0>(core.online).w[1][1] == hls::layer<0>(before.online).w[1][1]);
}
