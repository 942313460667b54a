// Forward pass of the fixed-point kernel against the float golden model, argmax rules and
// the defined handling of non-finite state features.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "cpsdrive/golden/error_bound.hpp"
#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/golden/qnet_float.hpp"
#include "cpsdrive/hls/qnet_forward.hpp"
#include "kernel_test_configs.hpp"

using namespace cpsdrive;
using C = hls::qnet_default_config;

TEST_CASE("default network: Q error within the documented bound and argmax agrees on >= 99% of 10,000 states",
          "[hls][forward]") {
  for (std::uint64_t seed : {1ull, 7ull, 2025ull}) {
    hls::qnet_params<C> net{};
    golden::init_he_uniform<C>(net, seed);
    golden::qnet_float<float> ref(golden::to_float_params<float>(net));
    const double bound = golden::q_error_bound<C>(net);
    // The bound itself must be small enough to be useful: below 5% of the Q-values' scale
    // (about 1 for these inputs and weights).
    REQUIRE(bound < 0.05);

    golden::splitmix64 rng(seed * 31 + 1);
    const unsigned n_states = 10000;
    double max_err = 0.0;
    unsigned agree = 0;
    C::in_t s[16];
    golden::qnet_float<float>::vector x(16);
    for (unsigned n = 0; n < n_states; ++n) {
      for (unsigned i = 0; i < 16; ++i) {
        s[i] = rng.next_uniform(-1.0, 1.0);
        x[i] = static_cast<float>(s[i].to_double());
      }
      C::q_t q[9];
      const std::uint32_t a = hls::qnet_infer<C>(net, s, q);
      const auto& q_ref = ref.forward(x);
      for (unsigned k = 0; k < 9; ++k) max_err = std::max(max_err, std::fabs(q[k].to_double() - q_ref[k]));
      agree += golden::argmax(q_ref) == a ? 1u : 0u;
    }
    INFO("seed " << seed << ": max |dQ| " << max_err << ", bound " << bound << ", agreement " << agree);
    CHECK(max_err <= bound);
    CHECK(max_err > 0.0);  // the comparison is live: fixed point is not bit-identical to float
    CHECK(agree >= 9900u);
  }
}

TEST_CASE("a linear layer computes W s + b exactly for representable values", "[hls][forward]") {
  using L = test::linear2_config;
  hls::qnet_params<L> net{};
  auto& lay = hls::layer<0>(net);
  lay.w[0][0] = 0.5;
  lay.w[0][1] = -0.25;
  lay.b[0] = 0.125;
  lay.w[1][0] = 1.0;
  lay.w[1][1] = 2.0;
  lay.b[1] = -1.0;
  L::in_t s[2] = {1.5, -0.5};
  L::q_t q[2];
  const std::uint32_t a = hls::qnet_infer<L>(net, s, q);
  CHECK(q[0].to_double() == 0.5 * 1.5 + 0.25 * 0.5 + 0.125);  // 1.0
  CHECK(q[1].to_double() == 1.5 - 1.0 - 1.0);                 // -0.5
  CHECK(a == 0);
}

TEST_CASE("hidden layers apply ReLU and the output layer is linear", "[hls][forward]") {
  using S = test::small_mlp_config;
  hls::qnet_params<S> net{};
  // Layer 0: neuron 0 = s0 (positive), neuron 1 = -s0 (negative, clipped by ReLU).
  hls::layer<0>(net).w[0][0] = 1.0;
  hls::layer<0>(net).w[1][0] = -1.0;
  // Layer 1 passes neuron 0 and 1 through; layer 2 outputs n0 - n1 and a negative bias.
  hls::layer<1>(net).w[0][0] = 1.0;
  hls::layer<1>(net).w[1][1] = 1.0;
  hls::layer<2>(net).w[0][0] = 1.0;
  hls::layer<2>(net).w[0][1] = -1.0;
  hls::layer<2>(net).b[1] = -3.0;
  S::in_t s[3] = {2.0, 0.0, 0.0};
  S::q_t q[3];
  hls::qnet_infer<S>(net, s, q);
  CHECK(q[0].to_double() == 2.0);   // relu(2) - relu(-2) = 2
  CHECK(q[1].to_double() == -3.0);  // linear output keeps the negative bias
  CHECK(q[2].to_double() == 0.0);
}

TEST_CASE("argmax breaks ties toward the lowest action index", "[hls][forward]") {
  using q_t = C::q_t;
  q_t v[4] = {1.0, 3.0, 3.0, -2.0};
  CHECK(hls::argmax<4>(v) == 1u);
  q_t same[3] = {0.5, 0.5, 0.5};
  CHECK(hls::argmax<3>(same) == 0u);
  CHECK(golden::argmax(Eigen::Vector3f(0.5f, 0.5f, 0.5f)) == 0u);
}

TEST_CASE("a NaN state feature becomes 0 and is counted; infinities saturate", "[hls][forward][bad-input]") {
  float x[16] = {};
  for (unsigned i = 0; i < 16; ++i) x[i] = 0.25f * static_cast<float>(i % 4);
  x[3] = std::numeric_limits<float>::quiet_NaN();
  x[5] = std::numeric_limits<float>::infinity();
  x[6] = -std::numeric_limits<float>::infinity();
  C::in_t s[16];
  CHECK(golden::quantize_state<C>(x, s) == 3u);
  CHECK(s[3].to_double() == 0.0);
  CHECK(s[5].to_double() == golden::largest<C::in_t>().to_double());
  CHECK(s[5].to_double() > 31.99);
  CHECK(s[6].to_double() == -32.0);
  CHECK(s[4].to_double() == 0.0);
  CHECK(s[7].to_double() == 0.75);

  // The action for the sanitised state is defined: the same as with 0 put there by hand.
  hls::qnet_params<C> net{};
  golden::init_he_uniform<C>(net, 3);
  C::in_t by_hand[16];
  for (unsigned i = 0; i < 16; ++i) by_hand[i] = s[i];
  by_hand[3] = 0.0;
  C::q_t q1[9], q2[9];
  CHECK(hls::qnet_infer<C>(net, s, q1) == hls::qnet_infer<C>(net, by_hand, q2));
  for (unsigned k = 0; k < 9; ++k) CHECK(q1[k] == q2[k]);
}

TEST_CASE("the float model refuses a state of the wrong size", "[hls][forward][bad-input]") {
  hls::qnet_params<C> net{};
  golden::qnet_float<float> ref(golden::to_float_params<float>(net));
  CHECK_THROWS_WITH(ref.forward(Eigen::VectorXf::Zero(15)),
                    Catch::Contains("15 features") && Catch::Contains("16"));
}
