// The float back end: Double-DQN and DQN targets on a hand-set network, gradients by finite
// differences (double), Adam and SGD-momentum steps by hand, soft and hard target updates,
// determinism of the weights, checkpoint resume, refusal of corrupt states.
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/ddqn_learner.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"

namespace rl = cpsdrive::host::rl;

namespace {

rl::float_backend_config small_config(std::uint64_t seed) {
  rl::float_backend_config c;
  c.n_inputs = 3;
  c.n_actions = 3;
  c.hidden = {5, 4};
  c.seed = seed;
  return c;
}

// A batch of n random transitions from `seed`, rewards up to +-4 so the Huber loss has both branches.
template <class Scalar>
rl::basic_transition_batch<Scalar> random_batch(std::uint64_t seed, Eigen::Index n, unsigned n_in,
                                                unsigned n_act, bool weights) {
  cpsdrive::base::splitmix64 rng(seed);
  rl::basic_transition_batch<Scalar> b;
  b.resize(n_in, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < n_in; ++k) {
      b.states(k, i) = static_cast<Scalar>(rng.next_uniform(-1, 1));
      b.next_states(k, i) = static_cast<Scalar>(rng.next_uniform(-1, 1));
    }
    b.actions[static_cast<std::size_t>(i)] = rng.next_below(n_act);
    b.rewards[i] = static_cast<Scalar>(rng.next_uniform(-4, 4));
    b.discounts[i] = Scalar(0.99);
    b.dones[i] = rng.next_unit() < 0.25 ? Scalar(1) : Scalar(0);
  }
  if (weights) {
    b.weights.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) b.weights[i] = static_cast<Scalar>(rng.next_uniform(0.2, 1));
  }
  return b;
}

rl::train_options adam_options() {
  rl::train_options o;
  o.learning_rate = 1e-2f;
  o.max_grad_norm = 10.0f;
  return o;
}

// The largest |central finite difference - backprop| over every weight of L's online net, for the loss
// of batch b against targets y (the gradient must have been computed for the same point first).
double worst_gradient_error(rl::ddqn_learner<double>& L, const rl::basic_transition_batch<double>& b,
                            const Eigen::VectorXd& y, rl::td_loss loss, const Eigen::VectorXd& g) {
  Eigen::VectorXd& w = L.online().params();
  double worst = 0;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const double keep = w[k], h = 1e-6;
    w[k] = keep + h;
    const double up = L.loss_and_gradient(b, y, loss);
    w[k] = keep - h;
    const double down = L.loss_and_gradient(b, y, loss);
    w[k] = keep;
    worst = std::max(worst, std::abs((up - down) / (2 * h) - g[k]));
  }
  return worst;
}

}  // namespace

TEST_CASE("double dqn and dqn targets differ as hand computed on a tiny network", "[rl]") {
  rl::float_backend_config c;
  c.n_inputs = 1;
  c.n_actions = 2;
  c.hidden = {1};
  rl::ddqn_learner<double> L(c);
  // Hidden unit: relu(x). Online outputs (1, 2) x, target outputs (3, 1) x, no biases.
  for (auto* net : {&L.online(), &L.target()}) {
    net->weights(0)(0, 0) = 1.0;
    net->bias(0)[0] = 0.0;
    net->bias(1).setZero();
  }
  L.online().weights(1) << 1.0, 2.0;
  L.target().weights(1) << 3.0, 1.0;
  rl::basic_transition_batch<double> b;
  b.resize(1, 2);
  b.states << 0.0, 0.0;
  b.next_states << 1.0, 1.0;
  b.actions = {0, 0};
  b.rewards << 0.5, 0.5;
  b.discounts << 0.9, 0.9;
  b.dones << 0.0, 1.0;
  Eigen::VectorXd y;
  // s' = 1: online Q = (1, 2) picks action 1; the target values it 1 (Double DQN); its own max is 3.
  L.targets(b, rl::td_target::double_dqn, y);
  CHECK(y[0] == Approx(0.5 + 0.9 * 1.0));
  CHECK(y[1] == 0.5);  // terminal: the reward only
  L.targets(b, rl::td_target::dqn, y);
  CHECK(y[0] == Approx(0.5 + 0.9 * 3.0));
  CHECK(y[1] == 0.5);
}

TEST_CASE("backprop gradient matches finite differences in double", "[rl]") {
  for (const rl::td_loss loss : {rl::td_loss::huber, rl::td_loss::mse}) {
    rl::ddqn_learner<double> L(small_config(3));
    const auto b = random_batch<double>(11, 16, 3, 3, true);
    Eigen::VectorXd y;
    L.targets(b, rl::td_target::double_dqn, y);
    L.loss_and_gradient(b, y, loss);
    const Eigen::VectorXd g = L.gradient();
    const double worst = worst_gradient_error(L, b, y, loss, g);
    INFO("worst |numeric - backprop| " << worst);
    CHECK(worst < 1e-7);
    CHECK(g.norm() > 1e-3);  // not a vacuous check
  }
}

TEST_CASE("adam steps match a hand computation with bias correction", "[rl]") {
  rl::optimizer<double> opt(rl::optimizer_config{}, 2);
  Eigen::VectorXd p(2), g(2);
  p << 1.0, -2.0;
  g << 0.5, -0.1;
  opt.step(p, g, 0.1);
  // Step 1: m_hat = g, v_hat = g^2, so each weight moves lr * g / (|g| + 1e-8).
  CHECK(p[0] == Approx(0.900000002).epsilon(1e-12));
  CHECK(p[1] == Approx(-1.90000001).epsilon(1e-12));
  g << 0.5, 0.3;
  opt.step(p, g, 0.1);
  // Step 2 (computed by hand in float64): m = 0.9 m + 0.1 g, v = 0.999 v + 0.001 g^2,
  // w -= 0.1 / (1 - 0.9^2) m / (sqrt(v) / sqrt(1 - 0.999^2) + 1e-8).
  CHECK(p[0] == Approx(0.8000000040000006).epsilon(1e-12));
  CHECK(p[1] == Approx(-1.9494189911200654).epsilon(1e-12));
}

TEST_CASE("sgd momentum steps as v = mu v + g and w = w - lr v", "[rl]") {
  rl::optimizer_config c;
  c.kind = rl::optimizer_kind::sgd_momentum;
  c.momentum = 0.5;
  rl::optimizer<double> opt(c, 1);
  Eigen::VectorXd p(1), g(1);
  p << 1.0;
  g << 2.0;
  opt.step(p, g, 0.1);
  CHECK(p[0] == Approx(0.8));
  opt.step(p, g, 0.1);  // v = 0.5 * 2 + 2 = 3
  CHECK(p[0] == Approx(0.5));
}

TEST_CASE("soft target update weighs the online net by tau and tau 1 copies", "[rl]") {
  rl::float_backend be(small_config(5));
  auto& L = be.learner();
  CHECK(L.target().params() == L.online().params());  // the target starts as a copy
  const auto b = random_batch<float>(2, 32, 3, 3, false);
  for (int k = 0; k < 5; ++k) be.train(b, adam_options());
  const Eigen::VectorXf before = L.target().params();
  const Eigen::VectorXf online = L.online().params();
  REQUIRE(before != online);
  be.update_target(0.25f);
  const Eigen::VectorXf expected = 0.25f * online + 0.75f * before;
  CHECK((L.target().params() - expected).cwiseAbs().maxCoeff() < 1e-6f);
  be.update_target(1.0f);
  CHECK(L.target().params() == online);
  CHECK_THROWS_AS(be.update_target(0.0f), std::invalid_argument);
}

TEST_CASE("train report gives per-sample td errors and the mean q of the taken actions", "[rl]") {
  rl::float_backend be(small_config(6));
  const auto b = random_batch<float>(4, 8, 3, 3, false);
  rl::matrix_f q;
  be.q_values(b.states, q);
  const rl::train_report r = be.train(b, adam_options());
  REQUIRE(r.td_errors.size() == 8);
  double q_mean = 0, abs_td = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    q_mean += q(b.actions[i], static_cast<Eigen::Index>(i)) / 8.0;
    abs_td += std::abs(r.td_errors[i]) / 8.0;
  }
  CHECK(r.mean_q_taken == Approx(q_mean).epsilon(1e-5));
  CHECK(r.mean_abs_td == Approx(abs_td).epsilon(1e-5));
  CHECK(r.loss > 0);
}

namespace {
std::string run(std::uint64_t seed, int steps, const std::string& resume_from = {}, int resume_steps = 0) {
  rl::float_backend be(small_config(seed));
  if (!resume_from.empty()) be.deserialize(resume_from);
  for (int k = resume_steps; k < steps; ++k) {
    const auto b = random_batch<float>(100 + static_cast<std::uint64_t>(k), 32, 3, 3, k % 2 == 0);
    be.train(b, adam_options());
    if (k % 4 == 3) be.update_target(k % 8 == 7 ? 1.0f : 0.1f);
  }
  return be.serialize();
}
}  // namespace

TEST_CASE("same seed and data give bit-identical states and another seed differs", "[rl]") {
  const std::string a = run(1, 20), b = run(1, 20), c = run(2, 20);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("checkpoint serialize deserialize and continue equals the uninterrupted run", "[rl]") {
  const std::string half = run(1, 10);
  const std::string resumed = run(99, 20, half, 10);  // another seed's weights, all overwritten
  CHECK(resumed == run(1, 20));
}

TEST_CASE("a corrupt or truncated or mismatched state is refused naming the problem", "[rl]") {
  rl::float_backend be(small_config(1));
  const std::string good = run(1, 3);
  const std::string original = be.serialize();
  auto refused = [&](const std::string& bytes, const std::string& problem) {
    try {
      be.deserialize(bytes);
      FAIL("accepted");
    } catch (const std::runtime_error& e) {
      CHECK_THAT(e.what(), Catch::Contains(problem));
    }
    CHECK(be.serialize() == original);  // nothing was half loaded
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  refused(flipped, "checksum mismatch");
  refused(good.substr(0, good.size() - 100), "checksum mismatch");
  refused(good.substr(0, 10), "truncated");
  refused(std::string(40, 'x'), "wrong tag");
  rl::float_backend_config other = small_config(1);
  other.hidden = {5, 5};
  refused(rl::float_backend(other).serialize(), "layer sizes differ");
  be.deserialize(good);
  CHECK(be.serialize() == good);
}

TEST_CASE("a batch with an action out of range or wrong shapes is refused", "[rl]") {
  rl::float_backend be(small_config(1));
  auto b = random_batch<float>(1, 4, 3, 3, false);
  b.actions[2] = 3;
  CHECK_THROWS_AS(be.train(b, adam_options()), std::invalid_argument);
  auto c = random_batch<float>(1, 4, 3, 3, false);
  c.rewards.resize(3);
  CHECK_THROWS_AS(be.train(c, adam_options()), std::invalid_argument);
}

TEST_CASE("gradient clipping scales the step to the global norm limit", "[rl]") {
  rl::float_backend_config c = small_config(8);
  c.optimizer.kind = rl::optimizer_kind::sgd_momentum;
  rl::ddqn_learner<double> probe(c), clipped(c), free(c);
  const auto b = random_batch<double>(21, 16, 3, 3, false);
  Eigen::VectorXd y;
  probe.targets(b, rl::td_target::double_dqn, y);
  probe.loss_and_gradient(b, y, rl::td_loss::huber);
  const Eigen::VectorXd g = probe.gradient();
  const Eigen::VectorXd w0 = probe.online().params();
  rl::train_options o;
  o.learning_rate = 1.0f;
  rl::train_report r;
  // First SGD step: w = w0 - lr g. With the limit at a tenth of |g|, g is scaled by limit / (|g| + 1e-6).
  o.max_grad_norm = static_cast<float>(0.1 * g.norm());
  clipped.train(b, o, r);
  const double scale = static_cast<double>(o.max_grad_norm) / (g.norm() + 1e-6);
  CHECK((clipped.online().params() - (w0 - scale * g)).cwiseAbs().maxCoeff() < 1e-12);
  // A limit above |g| leaves the step alone.
  o.max_grad_norm = static_cast<float>(10 * g.norm());
  free.train(b, o, r);
  CHECK((free.online().params() - (w0 - g)).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("the large-margin demonstration loss matches finite differences and its hand gradient", "[rl]") {
  rl::ddqn_learner<double> L(small_config(5));
  auto b = random_batch<double>(13, 12, 3, 3, false);
  b.expert.assign(12, 0);
  for (std::size_t i = 0; i < 12; i += 2) b.expert[i] = 1;
  L.set_margin(0.8, 1.5);
  Eigen::VectorXd y;
  L.targets(b, rl::td_target::double_dqn, y);
  const double with_margin = L.loss_and_gradient(b, y, rl::td_loss::huber);
  const Eigen::VectorXd g = L.gradient();
  CHECK(worst_gradient_error(L, b, y, rl::td_loss::huber, g) < 1e-6);
  // The margin term by hand: lambda / B * sum over experts of max_a [Q + l] - Q(a_E).
  rl::mlp<double>::workspace ws;
  const Eigen::MatrixXd q = L.online().forward(b.states, ws);
  double expected = 0;
  for (Eigen::Index i = 0; i < 12; i += 2) {
    const auto a_e = static_cast<Eigen::Index>(b.actions[static_cast<std::size_t>(i)]);
    double best = -1e300;
    for (Eigen::Index k = 0; k < 3; ++k) best = std::max(best, q(k, i) + (k == a_e ? 0.0 : 0.8));
    expected += best - q(a_e, i);
  }
  L.set_margin(0.8, 0.0);
  const double without = L.loss_and_gradient(b, y, rl::td_loss::huber);
  CHECK(with_margin - without == Approx(1.5 * expected / 12).epsilon(1e-12));
}

TEST_CASE("margin steps make the demonstrated action the greedy one", "[rl]") {
  rl::float_backend fb(small_config(9));
  auto b = random_batch<float>(17, 8, 3, 3, false);
  b.expert.assign(8, 1);
  b.dones.setOnes();  // y = r: the TD part alone does not care which action is greedy
  rl::train_options o;
  o.learning_rate = 0.01f;
  o.margin_weight = 1.0f;
  rl::train_report r;
  for (int k = 0; k < 400; ++k) fb.train(b, o, r);
  CHECK(r.margin_loss == 0.0f);  // every a_E now wins by the margin
  rl::matrix_f q;
  fb.q_values(b.states, q);
  for (Eigen::Index i = 0; i < 8; ++i) {
    Eigen::Index best = 0;
    for (Eigen::Index k = 1; k < 3; ++k) best = q(k, i) > q(best, i) ? k : best;
    CHECK(best == static_cast<Eigen::Index>(b.actions[static_cast<std::size_t>(i)]));
  }
  rl::train_options bad = o;
  bad.margin = -1.0f;
  CHECK_THROWS_AS(fb.train(b, bad, r), std::invalid_argument);
}
