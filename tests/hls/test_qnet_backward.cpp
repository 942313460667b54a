// Back-propagation: the float model's gradient against finite differences, and the kernel's
// fixed-point gradient against the float model's, for Huber and squared-error losses.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cpsdrive/golden/ddqn_float.hpp"
#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "kernel_test_configs.hpp"

using namespace cpsdrive;

namespace {

// A random batch in both representations (the float one holds the quantized values).
template <class C, class Scalar>
struct twin_batch {
  hls::ddqn_batch<C> fixed{};
  std::vector<golden::float_transition<Scalar>> ref;
  twin_batch(std::uint64_t seed, unsigned n, double reward_scale) {
    golden::splitmix64 rng(seed);
    constexpr unsigned n_in = C::dims[0];
    ref.resize(n);
    for (unsigned k = 0; k < n; ++k) {
      ref[k].state.resize(n_in);
      ref[k].next_state.resize(n_in);
      for (unsigned i = 0; i < n_in; ++i) {
        fixed.state[k][i] = rng.next_uniform(-1.0, 1.0);
        fixed.next_state[k][i] = rng.next_uniform(-1.0, 1.0);
        ref[k].state[i] = static_cast<Scalar>(fixed.state[k][i].to_double());
        ref[k].next_state[i] = static_cast<Scalar>(fixed.next_state[k][i].to_double());
      }
      fixed.action[k] = rng.next_below(C::dims[C::n_layers]);
      fixed.reward[k] = rng.next_uniform(-reward_scale, reward_scale);
      fixed.done[k] = rng.next_below(4) == 0 ? 1 : 0;
      ref[k].action = fixed.action[k];
      ref[k].reward = static_cast<Scalar>(fixed.reward[k].to_double());
      ref[k].done = fixed.done[k] != 0;
    }
  }
};

template <class C>
struct huber_variant : C {
  static constexpr bool huber_loss = true;
};
template <class C>
struct mse_variant : C {
  static constexpr bool huber_loss = false;
};

template <class C>
void check_gradients(std::uint64_t seed, double reward_scale) {
  hls::ddqn_core<C> core{};
  golden::init_he_uniform<C>(core.online, seed);
  golden::init_he_uniform<C>(core.target, seed + 100);  // a target that differs from online
  hls::ddqn_reset_training(core);
  const unsigned n = C::max_batch;
  twin_batch<C, double> b(seed + 7, n, reward_scale);

  // Float model in double precision, starting from the kernel's exact weights.
  golden::ddqn_float<double> ref(golden::to_float_params<double>(core.online));
  ref.target().weights() = golden::to_float_params<double>(core.target);
  const double gamma = 0.9;
  const std::vector<double> y = ref.targets(b.ref, gamma);
  const auto g_ref = ref.gradient(b.ref, y, C::huber_loss);

  // 1. Float gradient against central finite differences of the float loss.
  double max_fd_err = 0.0, max_g = 0.0;
  auto& w = ref.online().weights();
  const double h = 1e-6;
  // Central difference of the loss in one parameter, which is restored afterwards.
  auto central_difference = [&](double& param) {
    const double saved = param;
    param = saved + h;
    const double up = ref.loss(b.ref, y, C::huber_loss);
    param = saved - h;
    const double down = ref.loss(b.ref, y, C::huber_loss);
    param = saved;
    return (up - down) / (2 * h);
  };
  for (std::size_t l = 0; l < w.n_layers(); ++l) {
    for (Eigen::Index k = 0; k < w.w[l].size(); ++k) {
      const double g = g_ref.w[l].data()[k];
      max_fd_err = std::max(max_fd_err, std::fabs(central_difference(w.w[l].data()[k]) - g));
      max_g = std::max(max_g, std::fabs(g));
    }
    for (Eigen::Index k = 0; k < w.b[l].size(); ++k) {
      max_fd_err = std::max(max_fd_err, std::fabs(central_difference(w.b[l][k]) - g_ref.b[l][k]));
    }
  }
  INFO("largest |gradient| " << max_g << ", worst finite-difference error " << max_fd_err);
  REQUIRE(max_g > 1e-3);  // the gradient is not trivially zero
  CHECK(max_fd_err <= 1e-6 * std::max(1.0, max_g));

  // 2. The kernel's fixed-point gradient against the float gradient.
  hls::qnet_tensor<C, typename C::grad_t> g_fx;
  const auto rep = hls::ddqn_gradients<C>(core, b.fixed.state, b.fixed.next_state, b.fixed.action,
                                          b.fixed.reward, b.fixed.done, n, typename C::hyper_t(gamma), g_fx);
  REQUIRE(rep.status == hls::DDQN_ST_OK);
  REQUIRE(rep.n_used == n);
  CHECK(rep.loss.to_double() == Approx(ref.loss(b.ref, y, C::huber_loss)).margin(2e-3).epsilon(2e-3));
  const auto g_fx_f = golden::to_float_params<double>(g_fx);
  double max_err = 0.0;
  for (std::size_t l = 0; l < g_fx_f.n_layers(); ++l) {
    max_err = std::max(max_err, (g_fx_f.w[l] - g_ref.w[l]).cwiseAbs().maxCoeff());
    max_err = std::max(max_err, (g_fx_f.b[l] - g_ref.b[l]).cwiseAbs().maxCoeff());
  }
  INFO("worst |g_fixed - g_float| " << max_err);
  CHECK(max_err <= 0.01 * max_g);
}

}  // namespace

TEST_CASE("Huber loss: float gradient matches finite differences, fixed-point gradient matches float",
          "[hls][backward]") {
  check_gradients<huber_variant<test::small_mlp_config>>(11, 1.0);
  check_gradients<huber_variant<test::small_mlp_config>>(12, 5.0);  // errors beyond the Huber threshold
}

TEST_CASE("squared-error loss: float gradient matches finite differences, fixed-point gradient matches float",
          "[hls][backward]") {
  check_gradients<mse_variant<test::small_mlp_config>>(21, 1.0);
}

TEST_CASE("default network: fixed-point gradient of a 64-transition batch matches float", "[hls][backward]") {
  check_gradients<hls::qnet_default_config>(31, 1.0);
}

TEST_CASE("Huber loss value and derivative on worked examples", "[hls][backward]") {
  using C = hls::qnet_default_config;
  using q_t = C::q_t;
  CHECK(hls::td_loss_value<C>(q_t(0.5)).to_double() == 0.125);  // e^2/2
  CHECK(hls::td_loss_value<C>(q_t(-3.0)).to_double() == 2.5);   // |e| - 1/2
  CHECK(hls::td_loss_grad<C>(q_t(0.25)).to_double() == 0.25);
  CHECK(hls::td_loss_grad<C>(q_t(4.0)).to_double() == 1.0);
  CHECK(hls::td_loss_grad<C>(q_t(-4.0)).to_double() == -1.0);
  using M = mse_variant<C>;
  CHECK(hls::td_loss_value<M>(q_t(-3.0)).to_double() == 4.5);
  CHECK(hls::td_loss_grad<M>(q_t(-3.0)).to_double() == -3.0);
}
