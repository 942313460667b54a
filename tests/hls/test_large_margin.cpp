// DQfD's large-margin loss in the kernel's training step (issue 10): hand-worked gradients on a
// linear network, the margin's tie rule, margin weight 0 as the plain step bit for bit, a
// demonstration that already wins by the margin, and the golden J_E against finite differences
// and against the kernel's fixed-point gradient.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cpsdrive/golden/ddqn_float.hpp"
#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/ddqn_execute.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "kernel_test_configs.hpp"

using namespace cpsdrive;

namespace {

// Q = W s + b with 2 inputs and 3 actions: small enough to work by hand, and with three actions
// the maximising action can differ from both a_E and the plain argmax.
struct linear3_config : hls::qnet_default_config {
  static constexpr unsigned n_layers = 1;
  static constexpr unsigned dims[n_layers + 1] = {2, 3};
  static constexpr unsigned max_batch = 4;
};
using L = linear3_config;

// Online weights with state (1, 0) giving Q = q0 (column 0) and state (0, 1) giving q1; b = 0.
void set_columns(hls::ddqn_core<L>& core, const double q0[3], const double q1[3]) {
  auto& lay = hls::layer<0>(core.online);
  for (unsigned o = 0; o < 3; ++o) {
    lay.w[o][0] = q0[o];
    lay.w[o][1] = q1[o];
    lay.b[o] = 0.0;
  }
  core.target = core.online;
  hls::ddqn_reset_training(core);
}

// Gradient of one batch with the margin off and on (same core, same batch).
struct margin_pair {
  hls::ddqn_train_report<L> off, on;
  hls::qnet_tensor<L, L::grad_t> g_off, g_on;
};
margin_pair gradients_off_and_on(const hls::ddqn_core<L>& core, const hls::ddqn_batch<L>& b, unsigned n,
                                 double margin, double weight) {
  margin_pair p;
  const L::hyper_t gamma = 0.5;
  p.off = hls::ddqn_gradients<L>(core, b.state, b.next_state, b.action, b.reward, b.done, n, gamma, p.g_off);
  const hls::ddqn_margin<L> m{L::hyper_t(margin), L::hyper_t(weight)};
  p.on = hls::ddqn_gradients<L>(core, b.state, b.next_state, b.action, b.reward, b.done, b.expert, n, gamma,
                                m, p.g_on);
  return p;
}

double grad_w(const hls::qnet_tensor<L, L::grad_t>& g, unsigned o, unsigned i) {
  return hls::layer<0>(g).w[o][i].to_double();
}
double grad_b(const hls::qnet_tensor<L, L::grad_t>& g, unsigned o) {
  return hls::layer<0>(g).b[o].to_double();
}

// Every raw word of two tensors equal.
template <class C, class T>
bool same_bits(const hls::qnet_tensor<C, T>& a, const hls::qnet_tensor<C, T>& b) {
  std::vector<std::int64_t> wa, wb;
  hls::for_each_param(a, [&wa](const T& x) { wa.push_back(hls::to_raw_bits(x)); });
  hls::for_each_param(b, [&wb](const T& x) { wb.push_back(hls::to_raw_bits(x)); });
  return wa == wb;
}

// A random batch in both representations (the float one holds the quantized values); every
// `expert_every`-th transition is a demonstration.
template <class C, class Scalar>
struct twin_batch {
  hls::ddqn_batch<C> fixed{};
  std::vector<golden::float_transition<Scalar>> ref;
  twin_batch(std::uint64_t seed, unsigned n, unsigned expert_every) {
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
      fixed.reward[k] = rng.next_uniform(-1.0, 1.0);
      fixed.done[k] = rng.next_below(4) == 0 ? 1 : 0;
      fixed.expert[k] = k % expert_every == 0 ? 1 : 0;
      ref[k].action = fixed.action[k];
      ref[k].reward = static_cast<Scalar>(fixed.reward[k].to_double());
      ref[k].done = fixed.done[k] != 0;
      ref[k].expert = fixed.expert[k] != 0;
    }
  }
};

}  // namespace

TEST_CASE("large-margin gradient on a hand-worked case: plus lambda over n on the maximiser and minus on a_E",
          "[hls][margin]") {
  hls::ddqn_core<L> core{};
  // State (1, 0): Q = (0.5, 0.25, -0.5). State (0, 1): Q = (0, 0, 0.75).
  const double q0[3] = {0.5, 0.25, -0.5}, q1[3] = {0.0, 0.0, 0.75};
  set_columns(core, q0, q1);
  hls::ddqn_batch<L> b{};
  // Transition 0: a demonstration of action 1 in state (1, 0). With margin 0.5 the margined values
  // are (1.0, 0.25, 0.0): action 0 maximises, J_E = 1.0 - 0.25 = 0.75.
  b.state[0][0] = 1.0;
  b.action[0] = 1;
  b.expert[0] = 1;
  // Transition 1: not a demonstration (action 0 in state (0, 1), where action 2 leads): no margin term.
  b.state[1][1] = 1.0;
  b.action[1] = 0;
  for (unsigned k = 0; k < 2; ++k) {
    b.next_state[k][0] = 1.0;
    b.reward[k] = 0.25;
  }
  const double lambda = 0.5;
  const margin_pair p = gradients_off_and_on(core, b, 2, 0.5, lambda);
  REQUIRE(p.on.status == hls::DDQN_ST_OK);
  REQUIRE(p.on.n_used == 2u);
  // lambda J_E / n = 0.5 * 0.75 / 2, exactly (every value is a short binary fraction).
  CHECK(p.on.margin_loss.to_double() == 0.1875);
  CHECK(p.off.margin_loss.to_double() == 0.0);
  CHECK(p.on.loss.to_double() == p.off.loss.to_double() + 0.1875);
  // The margin adds lambda/n = 0.25 to the output of action 0 and takes it from action 1, for
  // state (1, 0): dW[0][0] += 0.25, dW[1][0] -= 0.25 and the same on the biases; nothing else.
  const double step = lambda / 2;
  for (unsigned o = 0; o < 3; ++o) {
    const double expect = o == 0 ? step : (o == 1 ? -step : 0.0);
    INFO("output " << o);
    CHECK(grad_w(p.g_on, o, 0) - grad_w(p.g_off, o, 0) == expect);
    CHECK(grad_b(p.g_on, o) - grad_b(p.g_off, o) == expect);
    CHECK(grad_w(p.g_on, o, 1) == grad_w(p.g_off, o, 1));  // input 1 is 0 in the expert's state
  }
  // The same batch without the expert flag: the margin changes nothing although its weight is on.
  b.expert[0] = 0;
  const margin_pair none = gradients_off_and_on(core, b, 2, 0.5, lambda);
  CHECK(same_bits(none.g_on, none.g_off));
  CHECK(none.on.margin_loss.to_double() == 0.0);
}

TEST_CASE("large-margin argmax: the margin moves the choice and ties go to the lowest index",
          "[hls][margin]") {
  using q_t = L::q_t;
  const q_t margin = 0.5;
  L::loss_t j_e = 0;
  // Q = (0.5, 1.0, 0.25), a_E = 1: margined (1.0, 1.0, 0.75). Actions 0 and 1 tie; the lowest
  // index wins, as in the kernel's argmax, so action 0 gets the gradient though J_E = 0.
  const q_t tie[3] = {0.5, 1.0, 0.25};
  CHECK(hls::large_margin_argmax<L>(tie, 1, margin, j_e) == 0u);
  CHECK(j_e.to_double() == 0.0);
  // a_E = 0 with Q = (0.5, 1.0, 0.25): margined (0.5, 1.5, 0.75), action 1, J_E = 1.0.
  CHECK(hls::large_margin_argmax<L>(tie, 0, margin, j_e) == 1u);
  CHECK(j_e.to_double() == 1.0);
  // a_E = 2 is below action 1 by less than the margin: margined (1.0, 1.5, 0.25), J_E = 1.25.
  CHECK(hls::large_margin_argmax<L>(tie, 2, margin, j_e) == 1u);
  CHECK(j_e.to_double() == 1.25);
  // Negative Q-values: a_E = 2 wins by 0.75 > margin, J_E = 0.
  const q_t neg[3] = {-2.0, -1.5, -0.75};
  CHECK(hls::large_margin_argmax<L>(neg, 2, margin, j_e) == 2u);
  CHECK(j_e.to_double() == 0.0);
}

TEST_CASE("an expert transition whose action already wins by more than the margin adds no margin gradient",
          "[hls][margin]") {
  hls::ddqn_core<L> core{};
  // State (1, 0): Q = (0, 1, 0.25); a_E = 1 leads the next best by 0.75 > margin 0.5.
  const double q0[3] = {0.0, 1.0, 0.25}, q1[3] = {0.5, -0.5, 0.0};
  set_columns(core, q0, q1);
  hls::ddqn_batch<L> b{};
  for (unsigned k = 0; k < 3; ++k) {
    b.state[k][k == 2 ? 1 : 0] = 1.0;
    b.next_state[k][1] = 1.0;
    b.reward[k] = -0.5;
    b.action[k] = k == 2 ? 0u : 1u;
    b.expert[k] = k < 2 ? 1 : 0;
  }
  // Transition 2, a demonstration of action 0 in state (0, 1), leads action 2 by exactly the margin:
  // the margined values (0.5, 0, 0.5) tie and the lowest index, a_E itself, wins: J_E = 0.
  b.expert[2] = 1;
  const margin_pair p = gradients_off_and_on(core, b, 3, 0.5, 1.5);
  REQUIRE(p.on.status == hls::DDQN_ST_OK);
  CHECK(p.on.margin_loss.to_double() == 0.0);
  CHECK(hls::to_raw_bits(p.on.loss) == hls::to_raw_bits(p.off.loss));
  CHECK(same_bits(p.g_on, p.g_off));
  // A margin of 1, wider than the leads: margined (1, 1, 1.25) twice, J_E = 0.25 each, and
  // (0.5, 0.5, 1) once, J_E = 0.5; lambda mean J_E = 1.5 * 1 / 3.
  const margin_pair wide = gradients_off_and_on(core, b, 3, 1.0, 1.5);
  CHECK(wide.on.margin_loss.to_double() == Approx(0.5).margin(1e-6));
  CHECK_FALSE(same_bits(wide.g_on, wide.g_off));
}

TEST_CASE("margin weight 0 gives the plain training step bit for bit whatever the expert flags say",
          "[hls][margin]") {
  using C = test::small_mlp_config;
  hls::ddqn_core<C> plain{};
  golden::init_he_uniform<C>(plain.online, 5);
  golden::init_he_uniform<C>(plain.target, 6);
  hls::ddqn_reset_training(plain);
  hls::ddqn_core<C> flagged = plain, via_execute = plain, via_execute_old = plain;
  twin_batch<C, double> b(9, C::max_batch, 2);
  const hls::ddqn_hyper<C> h{0.05, 0.9, 0.9};
  const hls::ddqn_margin<C> zero_weight{C::hyper_t(0.8), C::hyper_t(0)};
  hls::ddqn_call<C> call{hls::DDQN_OP_TRAIN, C::max_batch, h.lr, h.momentum, h.gamma, C::hyper_t(0)};
  call.margin = 0.8;  // margin_weight stays 0
  int32_t image[hls::weight_image_words<C>()] = {};
  C::q_t q_out[C::dims[C::n_layers]] = {};
  uint32_t action_out = 0, used = 0, used_old = 0;
  C::loss_t loss = 0, loss_old = 0, margin_loss = 1;
  for (int step = 0; step < 3; ++step) {  // three steps, so the momentum carries the comparison too
    const auto r0 = hls::ddqn_train_step<C>(plain, b.fixed, C::max_batch, h);
    const auto r1 = hls::ddqn_train_step<C>(flagged, b.fixed, C::max_batch, h, zero_weight);
    CHECK(hls::to_raw_bits(r0.loss) == hls::to_raw_bits(r1.loss));
    CHECK(r1.margin_loss.to_double() == 0.0);
    CHECK(hls::ddqn_execute<C>(via_execute, call, b.fixed.state, b.fixed.next_state, b.fixed.action,
                               b.fixed.reward, b.fixed.done, b.fixed.expert, image, 0, q_out, &action_out,
                               &loss, &margin_loss, &used) == hls::DDQN_ST_OK);
    CHECK(hls::ddqn_execute<C>(via_execute_old, call, b.fixed.state, b.fixed.next_state, b.fixed.action,
                               b.fixed.reward, b.fixed.done, image, 0, q_out, &action_out, &loss_old,
                               &used_old) == hls::DDQN_ST_OK);
    CHECK(hls::to_raw_bits(loss) == hls::to_raw_bits(r0.loss));
    CHECK(hls::to_raw_bits(loss_old) == hls::to_raw_bits(r0.loss));
    CHECK(margin_loss.to_double() == 0.0);
  }
  CHECK(same_bits(plain.online_master, flagged.online_master));
  CHECK(same_bits(plain.velocity, flagged.velocity));
  CHECK(same_bits(plain.online_master, via_execute.online_master));
  CHECK(same_bits(plain.online_master, via_execute_old.online_master));
  CHECK(same_bits(plain.online, via_execute.online));
}

TEST_CASE("golden large-margin loss: gradient matches finite differences and the kernel's gradient",
          "[hls][margin]") {
  using C = test::small_mlp_config;
  hls::ddqn_core<C> core{};
  golden::init_he_uniform<C>(core.online, 41);
  golden::init_he_uniform<C>(core.target, 42);
  hls::ddqn_reset_training(core);
  const unsigned n = C::max_batch;
  twin_batch<C, double> b(43, n, 2);
  const double margin = 0.8, weight = 0.75, gamma = 0.9;

  golden::ddqn_float<double> ref(golden::to_float_params<double>(core.online));
  ref.target().weights() = golden::to_float_params<double>(core.target);
  const std::vector<double> y = ref.targets(b.ref, gamma);
  // The kink of J_E (two margined values equal) must be farther than the step from every sample.
  unsigned active = 0;
  for (const auto& t : b.ref) {
    if (!t.expert) continue;
    const auto q = ref.online().forward(t.state);
    double j_e = 0;
    const std::size_t a_max = ref.margin_argmax(q, t.action, margin, j_e);
    active += a_max != t.action ? 1u : 0u;
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      if (static_cast<std::size_t>(k) == a_max) continue;
      const double z = q[k] + (static_cast<std::uint32_t>(k) == t.action ? 0.0 : margin);
      REQUIRE(std::fabs(z - (j_e + q[t.action])) > 1e-4);
    }
  }
  REQUIRE(active >= 1);  // some demonstration is not yet ahead by the margin
  const auto g_total = ref.gradient(b.ref, y, C::huber_loss, margin, weight);
  const auto g_td = ref.gradient(b.ref, y, C::huber_loss);
  const auto total_loss = [&] {
    return ref.loss(b.ref, y, C::huber_loss) + ref.margin_loss(b.ref, margin, weight);
  };

  // 1. Central finite differences of TD + margin loss against the golden gradient.
  auto& w = ref.online().weights();
  const double h = 1e-6;
  const auto central_difference = [&](double& param) {
    const double saved = param;
    param = saved + h;
    const double up = total_loss();
    param = saved - h;
    const double down = total_loss();
    param = saved;
    return (up - down) / (2 * h);
  };
  double max_fd_err = 0.0, max_g = 0.0, max_margin_part = 0.0;
  for (std::size_t l = 0; l < w.n_layers(); ++l) {
    for (Eigen::Index k = 0; k < w.w[l].size(); ++k) {
      const double g = g_total.w[l].data()[k];
      max_fd_err = std::max(max_fd_err, std::fabs(central_difference(w.w[l].data()[k]) - g));
      max_g = std::max(max_g, std::fabs(g));
      max_margin_part = std::max(max_margin_part, std::fabs(g - g_td.w[l].data()[k]));
    }
    for (Eigen::Index k = 0; k < w.b[l].size(); ++k) {
      max_fd_err = std::max(max_fd_err, std::fabs(central_difference(w.b[l][k]) - g_total.b[l][k]));
    }
  }
  INFO("largest |gradient| " << max_g << ", margin part " << max_margin_part << ", worst FD error "
                             << max_fd_err);
  REQUIRE(max_margin_part > 1e-3);  // the margin term moved the gradient
  CHECK(max_fd_err <= 1e-6 * std::max(1.0, max_g));

  // 2. The kernel's fixed-point gradient and losses against the golden ones.
  hls::qnet_tensor<C, C::grad_t> g_fx;
  const hls::ddqn_margin<C> m{C::hyper_t(margin), C::hyper_t(weight)};
  const auto rep =
      hls::ddqn_gradients<C>(core, b.fixed.state, b.fixed.next_state, b.fixed.action, b.fixed.reward,
                             b.fixed.done, b.fixed.expert, n, C::hyper_t(gamma), m, g_fx);
  REQUIRE(rep.status == hls::DDQN_ST_OK);
  const double ref_margin = ref.margin_loss(b.ref, margin, weight);
  CHECK(rep.margin_loss.to_double() == Approx(ref_margin).margin(2e-3).epsilon(2e-3));
  CHECK(rep.loss.to_double() == Approx(total_loss()).margin(2e-3).epsilon(2e-3));
  const auto g_fx_f = golden::to_float_params<double>(g_fx);
  double max_err = 0.0;
  for (std::size_t l = 0; l < g_fx_f.n_layers(); ++l) {
    max_err = std::max(max_err, (g_fx_f.w[l] - g_total.w[l]).cwiseAbs().maxCoeff());
    max_err = std::max(max_err, (g_fx_f.b[l] - g_total.b[l]).cwiseAbs().maxCoeff());
  }
  INFO("worst |g_fixed - g_float| " << max_err);
  CHECK(max_err <= 0.01 * max_g);
}
