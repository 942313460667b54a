// The C-simulation fast paths (hls/include/cpsdrive/hls/csim_fast.hpp) against the plain
// fixed-point loops the accelerator runs: same bits for random words, boundary words (the most
// negative and largest codes, zero, +-1 LSB), rounding ties and saturating values, loop by loop,
// element by element, and over whole training runs. Each test also counts the ties and
// saturations it produced, so a generator that stopped reaching them would fail.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "kernel_test_configs.hpp"

#if CPSDRIVE_HLS_CSIM_FAST

using namespace cpsdrive;

namespace {

using C = hls::qnet_default_config;
// The default network with the fast paths switched off: the plain loops on the same formats.
struct plain_config : C {
  static constexpr bool csim_plain = true;
};
// The 3-5-4-3 test network, with and without the fast paths.
using S = test::small_mlp_config;
struct plain_small : S {
  static constexpr bool csim_plain = true;
};
// The default network with a gradient format the fast paths were not derived for.
struct other_grad_config : C {
  using grad_t = hls::fixed<40, 12, hls::AP_TRN, hls::AP_SAT>;
};

__extension__ typedef __int128 i128;

// Raw words of W bits drawn to reach the corners: a quarter uniform over the whole range, an
// eighth boundary codes, the rest small magnitudes or a small odd number shifted left (which
// makes products and sums land on rounding ties).
std::int64_t draw_raw(golden::splitmix64& rng, int w) {
  const std::int64_t max = (std::int64_t(1) << (w - 1)) - 1;
  const std::int64_t min = -max - 1;
  const std::uint32_t kind = rng.next_below(8);
  if (kind < 2) {
    const std::uint64_t u = rng.next() >> (64 - w);
    return static_cast<std::int64_t>(u << (64 - w)) >> (64 - w);
  }
  if (kind == 2) {
    const std::int64_t edge[] = {min, max, 0, 1, -1, min + 1, max - 1};
    return edge[rng.next_below(7)];
  }
  if (kind < 6) {
    const int bits = 1 + static_cast<int>(rng.next_below(static_cast<std::uint32_t>(w - 1)));
    const std::int64_t m = static_cast<std::int64_t>(rng.next() >> (64 - bits));
    return rng.next_below(2) != 0 ? -m : m;
  }
  const std::int64_t odd = 2 * static_cast<std::int64_t>(rng.next_below(8)) + 1;
  const int sh = static_cast<int>(rng.next_below(static_cast<std::uint32_t>(w - 4)));
  const std::int64_t v = odd << sh;
  return rng.next_below(2) != 0 ? -v : v;
}

template <class T>
T draw(golden::splitmix64& rng) {
  return hls::from_raw_bits<T>(draw_raw(rng, T::width));
}

template <class T, unsigned N_IN, unsigned N_OUT>
void fill(hls::layer_tensor<T, N_IN, N_OUT>& t, golden::splitmix64& rng) {
  for (unsigned o = 0; o < N_OUT; ++o) {
    for (unsigned i = 0; i < N_IN; ++i) t.w[o][i] = draw<T>(rng);
    t.b[o] = draw<T>(rng);
  }
}

template <class Chain>
void fill_tensor(Chain& t, golden::splitmix64& rng) {
  hls::for_each_param(t, [&rng](auto& x) { x = draw<std::remove_reference_t<decltype(x)>>(rng); });
}

template <class Chain>
std::vector<std::int64_t> words(const Chain& t) {
  std::vector<std::int64_t> out;
  hls::for_each_param(t, [&out](const auto& x) { out.push_back(hls::to_raw_bits(x)); });
  return out;
}

// Whether the exact value v * 2^-k sits on a tie of a k-bit rounding, and whether its rounded
// value leaves a signed W-bit word.
bool is_tie(i128 v, int k) {
  const i128 mask = (i128(1) << k) - 1;
  return (v & mask) == (i128(1) << (k - 1));
}
bool saturates(i128 v, int k, int w) {
  const i128 q = (v + (i128(1) << (k - 1))) >> k;  // close enough to judge the range
  return q > (i128(1) << (w - 1)) - 1 || q < -(i128(1) << (w - 1));
}

template <unsigned L>
void check_forward_layer(std::uint64_t seed, unsigned trials, unsigned& ties, unsigned& sats) {
  using D = hls::layer_dims<C, L>;
  golden::splitmix64 rng(seed);
  for (unsigned t = 0; t < trials; ++t) {
    hls::layer_tensor<C::w_t, D::n_in, D::n_out> p;
    fill(p, rng);
    typename D::in_t x[D::n_in];
    for (auto& v : x) v = draw<typename D::in_t>(rng);
    typename D::out_t y_plain[D::n_out], y_fast[D::n_out];
    bool a_plain[D::n_out], a_fast[D::n_out];
    hls::dense_forward_plain<C, L>(p, x, y_plain, a_plain);
    hls::csim_fast::dense_forward<C, L>(p, x, y_fast, a_fast);
    for (unsigned o = 0; o < D::n_out; ++o) {
      REQUIRE(hls::to_raw_bits(y_fast[o]) == hls::to_raw_bits(y_plain[o]));
      REQUIRE(a_fast[o] == a_plain[o]);
      std::uint32_t acc = static_cast<std::uint32_t>(p.b[o].raw()) << 10;
      for (unsigned i = 0; i < D::n_in; ++i) acc += static_cast<std::uint32_t>(p.w[o][i].raw() * x[i].raw());
      const i128 a = static_cast<std::int32_t>(acc);
      const int k = D::is_output ? 3 : 13;
      if (D::is_output || a > 0) {
        ties += is_tie(a, k) ? 1u : 0u;
        sats += saturates(a, k, D::out_t::width) ? 1u : 0u;
      }
    }
  }
}

template <unsigned L>
void check_backward_layer(std::uint64_t seed, unsigned trials, unsigned& ties, unsigned& sats) {
  using D = hls::layer_dims<C, L>;
  golden::splitmix64 rng(seed);
  for (unsigned t = 0; t < trials; ++t) {
    hls::layer_tensor<C::w_t, D::n_in, D::n_out> p;
    fill(p, rng);
    hls::layer_tensor<C::grad_t, D::n_in, D::n_out> g_plain;
    fill(g_plain, rng);
    hls::layer_tensor<C::grad_t, D::n_in, D::n_out> g_fast = g_plain;
    typename D::in_t x[D::n_in];
    bool x_active[D::n_in];
    for (unsigned i = 0; i < D::n_in; ++i) {
      x[i] = draw<typename D::in_t>(rng);
      x_active[i] = rng.next_below(4) != 0;
    }
    C::delta_t dout[D::n_out];
    const bool sparse = rng.next_below(2) != 0;  // as the kernel sees them: many rows of 0
    for (auto& d : dout) d = sparse && rng.next_below(2) != 0 ? C::delta_t(0) : draw<C::delta_t>(rng);
    C::delta_t din_plain[D::n_in], din_fast[D::n_in];
    for (unsigned i = 0; i < D::n_in; ++i) din_plain[i] = din_fast[i] = C::delta_t(0);
    for (unsigned o = 0; o < D::n_out; ++o) {
      for (unsigned i = 0; i < D::n_in; ++i) {
        const i128 s = i128(g_plain.w[o][i].raw()) * 4 + i128(dout[o].raw()) * x[i].raw();
        ties += is_tie(s, 2) ? 1u : 0u;
        sats += saturates(s, 2, 40) ? 1u : 0u;
      }
    }
    hls::dense_backward_plain<C, L>(p, x, x_active, dout, g_plain, din_plain);
    hls::csim_fast::dense_backward<C, L>(p, x, x_active, dout, g_fast, din_fast);
    for (unsigned o = 0; o < D::n_out; ++o) {
      REQUIRE(hls::to_raw_bits(g_fast.b[o]) == hls::to_raw_bits(g_plain.b[o]));
      for (unsigned i = 0; i < D::n_in; ++i)
        REQUIRE(hls::to_raw_bits(g_fast.w[o][i]) == hls::to_raw_bits(g_plain.w[o][i]));
    }
    for (unsigned i = 0; i < D::n_in; ++i) {
      REQUIRE(hls::to_raw_bits(din_fast[i]) == hls::to_raw_bits(din_plain[i]));
      if constexpr (L > 0) {
        i128 sum = 0;
        for (unsigned o = 0; o < D::n_out; ++o) sum += i128(p.w[o][i].raw()) * dout[o].raw();
        ties += is_tie(sum, 13) ? 1u : 0u;
        sats += saturates(sum, 13, 32) ? 1u : 0u;
      }
    }
  }
}

}  // namespace

TEST_CASE("csim fast paths are taken for the default formats and only for them", "[hls][csim_fast]") {
  STATIC_REQUIRE(hls::csim_fast::forward_fast_ok<C, 0>());
  STATIC_REQUIRE(hls::csim_fast::forward_fast_ok<C, 1>());
  STATIC_REQUIRE(hls::csim_fast::forward_fast_ok<C, 2>());
  STATIC_REQUIRE(hls::csim_fast::backward_fast_ok<C, 0>());
  STATIC_REQUIRE(hls::csim_fast::backward_fast_ok<C, 2>());
  STATIC_REQUIRE(hls::csim_fast::update_fast_ok<C>());
  STATIC_REQUIRE_FALSE(hls::csim_fast::forward_fast_ok<plain_config, 0>());
  STATIC_REQUIRE_FALSE(hls::csim_fast::backward_fast_ok<plain_config, 1>());
  STATIC_REQUIRE_FALSE(hls::csim_fast::update_fast_ok<plain_config>());
  STATIC_REQUIRE(hls::csim_fast::forward_fast_ok<other_grad_config, 1>());
  STATIC_REQUIRE_FALSE(hls::csim_fast::backward_fast_ok<other_grad_config, 1>());
  STATIC_REQUIRE_FALSE(hls::csim_fast::update_fast_ok<other_grad_config>());
}

TEST_CASE("fast forward layers give the plain loops' bits on random and boundary words", "[hls][csim_fast]") {
  unsigned ties = 0, sats = 0;
  check_forward_layer<0>(11, 3000, ties, sats);
  check_forward_layer<1>(12, 3000, ties, sats);
  check_forward_layer<2>(13, 3000, ties, sats);
  CHECK(ties > 1000);
  CHECK(sats > 10000);
}

TEST_CASE("fast forward layers round ties to even and saturate as the plain loops do", "[hls][csim_fast]") {
  // One weight of 1 LSB (2^-13) times x raw k gives acc = k LSBs of 2^-23: ties at odd multiples of
  // 2^12 for the hidden layers (13 bits dropped) and of 2^2 for the output layer (3 bits).
  const std::int64_t xs[] = {4096, 12288, 20480, 4095, 4097, -4096, -12288, 32767, -32768, 4, 12, -4, -12, 0};
  hls::layer_tensor<C::w_t, 16, 32> p0{};
  hls::layer_tensor<C::w_t, 32, 9> p2{};
  for (unsigned o = 0; o < 32; ++o)
    for (unsigned i = 0; i < 16; ++i) p0.w[o][i] = C::w_t(0);
  for (unsigned o = 0; o < 9; ++o)
    for (unsigned i = 0; i < 32; ++i) p2.w[o][i] = C::w_t(0);
  for (unsigned o = 0; o < 32; ++o) p0.b[o] = C::w_t(0);
  for (unsigned o = 0; o < 9; ++o) p2.b[o] = C::w_t(0);
  p0.w[0][0] = hls::from_raw_bits<C::w_t>(1);
  p0.w[1][0] = hls::from_raw_bits<C::w_t>(-1);
  p0.w[2][0] = hls::from_raw_bits<C::w_t>(32767);  // 4 x 32: saturates act_t at +32
  p0.b[3] = hls::from_raw_bits<C::w_t>(32767);
  p2.w[0][0] = hls::from_raw_bits<C::w_t>(1);
  p2.w[1][0] = hls::from_raw_bits<C::w_t>(-1);
  for (const std::int64_t xr : xs) {
    C::in_t x0[16];
    C::act_t x2[32];
    for (auto& v : x0) v = C::in_t(0);
    for (auto& v : x2) v = C::act_t(0);
    x0[0] = hls::from_raw_bits<C::in_t>(xr);
    x2[0] = hls::from_raw_bits<C::act_t>(xr);
    C::act_t y_plain[32], y_fast[32];
    bool a_plain[32], a_fast[32];
    hls::dense_forward_plain<C, 0>(p0, x0, y_plain, a_plain);
    hls::csim_fast::dense_forward<C, 0>(p0, x0, y_fast, a_fast);
    for (unsigned o = 0; o < 32; ++o) {
      REQUIRE(hls::to_raw_bits(y_fast[o]) == hls::to_raw_bits(y_plain[o]));
      REQUIRE(a_fast[o] == a_plain[o]);
    }
    C::q_t q_plain[9], q_fast[9];
    bool b_plain[9], b_fast[9];
    hls::dense_forward_plain<C, 2>(p2, x2, q_plain, b_plain);
    hls::csim_fast::dense_forward<C, 2>(p2, x2, q_fast, b_fast);
    for (unsigned o = 0; o < 9; ++o) {
      REQUIRE(hls::to_raw_bits(q_fast[o]) == hls::to_raw_bits(q_plain[o]));
      REQUIRE(b_fast[o] == b_plain[o]);
    }
  }
  // The hand-worked values: 4096 / 8192 = 0.5 LSB rounds to 0, 12288 / 8192 = 1.5 to 2.
  C::in_t x0[16];
  for (auto& v : x0) v = C::in_t(0);
  x0[0] = hls::from_raw_bits<C::in_t>(12288);
  C::act_t y[32];
  bool a[32];
  hls::csim_fast::dense_forward<C, 0>(p0, x0, y, a);
  CHECK(hls::to_raw_bits(y[0]) == 2);
  CHECK(hls::to_raw_bits(y[2]) == 32767);  // 32767 x 12288 / 2^13 = 49150.5 LSBs: saturates at +32
  CHECK(hls::to_raw_bits(y[3]) == 4096);   // the bias 32767 x 2^-13 = 4095.875 LSBs of 2^-10: rounds up
  x0[0] = hls::from_raw_bits<C::in_t>(4096);
  hls::csim_fast::dense_forward<C, 0>(p0, x0, y, a);
  CHECK(hls::to_raw_bits(y[0]) == 0);
  CHECK(a[0]);  // the pre-activation is positive although the output rounds to 0
}

TEST_CASE("fast back-propagation gives the plain loops' bits on random and boundary words",
          "[hls][csim_fast]") {
  unsigned ties = 0, sats = 0;
  check_backward_layer<0>(21, 1500, ties, sats);
  check_backward_layer<1>(22, 1500, ties, sats);
  check_backward_layer<2>(23, 1500, ties, sats);
  CHECK(ties > 10000);
  CHECK(sats > 10000);
}

TEST_CASE("fast optimizer and soft-update formulas give the plain expressions' bits", "[hls][csim_fast]") {
  using hyper_t = C::hyper_t;
  using vel_t = C::vel_t;
  using grad_t = C::grad_t;
  using master_t = C::master_t;
  using w_t = C::w_t;
  golden::splitmix64 rng(31);
  unsigned ties_v = 0, ties_m = 0, ties_w = 0, ties_t = 0, sats_v = 0, sats_m = 0, sats_w = 0, sats_t = 0;
  for (unsigned n = 0; n < 400000; ++n) {
    const hyper_t mu = draw<hyper_t>(rng), lr = draw<hyper_t>(rng), phi = draw<hyper_t>(rng);
    const vel_t v = draw<vel_t>(rng);
    grad_t g = draw<grad_t>(rng);
    const master_t m = draw<master_t>(rng), t = draw<master_t>(rng), o = draw<master_t>(rng);
    if (n % 4 == 0) {
      // Force a tie of v's rounding: the low 30 bits of mu v + g 2^26 equal to 2^29.
      const i128 p = i128(mu.raw()) * v.raw();
      const std::int64_t need =
          static_cast<std::int64_t>(((i128(1) << 29) - (p & ((i128(1) << 30) - 1))) & ((i128(1) << 30) - 1));
      if (need % (std::int64_t(1) << 26) == 0) {
        const std::int64_t gl = need >> 26;
        g = hls::from_raw_bits<grad_t>((g.raw() & ~std::int64_t(15)) | gl);
      }
    }
    const vel_t v_plain = mu * v + g;
    const std::int64_t v_fast = hls::csim_fast::momentum_raw(mu.raw(), v.raw(), g.raw());
    REQUIRE(v_fast == hls::to_raw_bits(v_plain));
    const i128 sv = i128(mu.raw()) * v.raw() + i128(g.raw()) * (i128(1) << 26);
    ties_v += is_tie(sv, 30) ? 1u : 0u;
    sats_v += saturates(sv, 30, 32) ? 1u : 0u;

    const master_t m_plain = m - lr * v;
    REQUIRE(hls::csim_fast::descent_raw(m.raw(), lr.raw(), v.raw()) == hls::to_raw_bits(m_plain));
    const i128 sm = i128(m.raw()) * (i128(1) << 30) - i128(lr.raw()) * v.raw();
    ties_m += is_tie(sm, 30) ? 1u : 0u;
    sats_m += saturates(sm, 30, 28) ? 1u : 0u;

    const w_t w_plain = m;
    REQUIRE(hls::csim_fast::forward_copy_raw(m.raw()) == hls::to_raw_bits(w_plain));
    ties_w += is_tie(m.raw(), 11) ? 1u : 0u;
    sats_w += saturates(m.raw(), 11, 16) ? 1u : 0u;

    const hyper_t omp = hyper_t(1) - phi;
    const master_t t_plain = phi * t + omp * o;
    REQUIRE(hls::csim_fast::soft_raw(phi.raw(), t.raw(), omp.raw(), o.raw()) == hls::to_raw_bits(t_plain));
    const i128 st = i128(phi.raw()) * t.raw() + i128(omp.raw()) * o.raw();
    ties_t += is_tie(st, 30) ? 1u : 0u;
    sats_t += saturates(st, 30, 28) ? 1u : 0u;
  }
  CHECK(ties_v > 5000);
  CHECK(ties_m > 500);
  CHECK(ties_w > 1000);
  CHECK(ties_t > 300);
  CHECK(sats_v > 10000);
  CHECK(sats_m > 10000);
  CHECK(sats_w > 10000);
  CHECK(sats_t > 10000);
}

TEST_CASE("fast optimizer and soft update give the plain loops' bits on whole tensors", "[hls][csim_fast]") {
  golden::splitmix64 rng(41);
  for (unsigned trial = 0; trial < 200; ++trial) {
    hls::ddqn_core<C> fast{};
    fill_tensor(fast.online, rng);
    fill_tensor(fast.target, rng);
    fill_tensor(fast.online_master, rng);
    fill_tensor(fast.target_master, rng);
    fill_tensor(fast.velocity, rng);
    hls::qnet_tensor<C, C::grad_t> grads;
    fill_tensor(grads, rng);
    hls::ddqn_core<C> plain = fast;
    const hls::ddqn_hyper<C> h{draw<C::hyper_t>(rng), draw<C::hyper_t>(rng), draw<C::hyper_t>(rng)};
    hls::sgd_momentum_step(fast, grads, h);
    hls::sgd_momentum_step_plain(plain, grads, h);
    const C::hyper_t phi = draw<C::hyper_t>(rng);
    hls::ddqn_soft_update(fast, phi);
    hls::ddqn_soft_update_plain(plain, phi);
    REQUIRE(words(fast.velocity) == words(plain.velocity));
    REQUIRE(words(fast.online_master) == words(plain.online_master));
    REQUIRE(words(fast.online) == words(plain.online));
    REQUIRE(words(fast.target_master) == words(plain.target_master));
    REQUIRE(words(fast.target) == words(plain.target));
  }
}

TEST_CASE("training runs through the fast paths end with the plain loops' bits", "[hls][csim_fast]") {
  // The whole kernel (forward passes, targets, back-propagation, SGD, soft updates) on the default
  // network, once through the fast paths and once through the plain loops, from the same start.
  for (const double lr : {1e-3, 0.5, 1.9}) {
    hls::ddqn_core<C> fast{};
    hls::ddqn_core<plain_config> plain{};
    golden::init_core<C>(fast, 5);
    golden::init_core<plain_config>(plain, 5);
    REQUIRE(words(fast.online_master) == words(plain.online_master));
    golden::splitmix64 rng(static_cast<std::uint64_t>(lr * 1000) + 1);
    const double reward_scale = lr > 1 ? 400.0 : 2.0;  // large rewards drive the sums to saturation
    for (unsigned step = 0; step < 40; ++step) {
      hls::ddqn_batch<C> b{};
      hls::ddqn_batch<plain_config> bp{};
      const auto n = 1 + rng.next_below(C::max_batch);
      for (unsigned k = 0; k < C::max_batch; ++k) {
        for (unsigned i = 0; i < C::dims[0]; ++i) {
          b.state[k][i] = bp.state[k][i] = rng.next_uniform(-2.0, 2.0);
          b.next_state[k][i] = bp.next_state[k][i] = rng.next_uniform(-2.0, 2.0);
        }
        b.action[k] = bp.action[k] = rng.next_below(C::dims[C::n_layers] + 1);  // some out of range
        b.reward[k] = bp.reward[k] = rng.next_uniform(-reward_scale, reward_scale);
        b.done[k] = bp.done[k] = rng.next_below(5) == 0 ? 1 : 0;
      }
      const hls::ddqn_hyper<C> h{lr, 0.9, 0.99};
      const hls::ddqn_hyper<plain_config> hp{lr, 0.9, 0.99};
      const auto rf = hls::ddqn_train_step<C>(fast, b, n, h);
      const auto rp = hls::ddqn_train_step<plain_config>(plain, bp, n, hp);
      REQUIRE(rf.status == rp.status);
      REQUIRE(rf.n_used == rp.n_used);
      REQUIRE(hls::to_raw_bits(rf.loss) == hls::to_raw_bits(rp.loss));
      hls::ddqn_soft_update(fast, C::hyper_t(0.995));
      hls::ddqn_soft_update(plain, plain_config::hyper_t(0.995));
      REQUIRE(words(fast.velocity) == words(plain.velocity));
      REQUIRE(words(fast.online_master) == words(plain.online_master));
      REQUIRE(words(fast.online) == words(plain.online));
      REQUIRE(words(fast.target_master) == words(plain.target_master));
      REQUIRE(words(fast.target) == words(plain.target));
    }
  }
}

TEST_CASE("fast paths on a small network give the plain loops' bits", "[hls][csim_fast]") {
  // The fast paths are templates over the sizes: the 3-5-4-3 test network takes them too.
  STATIC_REQUIRE(hls::csim_fast::backward_fast_ok<S, 1>());
  hls::ddqn_core<S> fast{};
  hls::ddqn_core<plain_small> plain{};
  golden::init_core<S>(fast, 9);
  golden::init_core<plain_small>(plain, 9);
  golden::splitmix64 rng(10);
  for (unsigned step = 0; step < 100; ++step) {
    hls::ddqn_batch<S> b{};
    hls::ddqn_batch<plain_small> bp{};
    for (unsigned k = 0; k < S::max_batch; ++k) {
      for (unsigned i = 0; i < S::dims[0]; ++i) {
        b.state[k][i] = bp.state[k][i] = rng.next_uniform(-1.0, 1.0);
        b.next_state[k][i] = bp.next_state[k][i] = rng.next_uniform(-1.0, 1.0);
      }
      b.action[k] = bp.action[k] = rng.next_below(S::dims[S::n_layers]);
      b.reward[k] = bp.reward[k] = rng.next_uniform(-1.0, 1.0);
      b.done[k] = bp.done[k] = 0;
    }
    const auto rf = hls::ddqn_train_step<S>(fast, b, S::max_batch, hls::ddqn_hyper<S>{0.05, 0.9, 0.9});
    const auto rp = hls::ddqn_train_step<plain_small>(plain, bp, S::max_batch,
                                                      hls::ddqn_hyper<plain_small>{0.05, 0.9, 0.9});
    REQUIRE(hls::to_raw_bits(rf.loss) == hls::to_raw_bits(rp.loss));
    hls::ddqn_soft_update(fast, S::hyper_t(0.9));
    hls::ddqn_soft_update(plain, plain_small::hyper_t(0.9));
    REQUIRE(words(fast.online_master) == words(plain.online_master));
    REQUIRE(words(fast.target_master) == words(plain.target_master));
    REQUIRE(words(fast.velocity) == words(plain.velocity));
  }
}

TEST_CASE("fast float to input conversion gives the general conversion's bits", "[hls][csim_fast]") {
  // golden::quantize_state's conversion of finite features (every finite float was compared once,
  // by a throw-away program: 4,278,190,080 floats, no difference; here a sample and the corners).
  using in_t = C::in_t;
  using r_t = hls::fixed<24, 10, hls::AP_RND_CONV, hls::AP_SAT>;
  const float lsb = 1.0f / 1024;
  std::vector<float> xs = {0.0f,
                           -0.0f,
                           lsb / 2,
                           -lsb / 2,
                           1.5f * lsb,
                           -1.5f * lsb,
                           2.5f * lsb,
                           -2.5f * lsb,
                           lsb / 2 + lsb / 4096,
                           31.999f,
                           31.9995117f,
                           31.99951171875f,
                           32.0f,
                           -32.0f,
                           -32.0004883f,
                           -32.00048828125f,
                           1e30f,
                           -1e30f,
                           1e-45f,
                           -1e-45f,
                           1.17549435e-38f,
                           0.3f,
                           -0.7f,
                           3.4028235e38f,
                           -3.4028235e38f};
  golden::splitmix64 rng(51);
  for (unsigned n = 0; n < 200000; ++n) {
    const auto bits = static_cast<std::uint32_t>(rng.next() >> 32);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (std::isfinite(f)) xs.push_back(f);
    xs.push_back(static_cast<float>(rng.next_uniform(-40.0, 40.0)));
    xs.push_back(static_cast<float>(static_cast<int>(rng.next_below(80000)) - 40000) * (lsb / 2));  // ties
  }
  for (const float f : xs) {
    REQUIRE(hls::to_raw_bits(golden::quantize_finite_float<in_t>(f)) ==
            hls::to_raw_bits(in_t(static_cast<double>(f))));
    REQUIRE(hls::to_raw_bits(golden::quantize_finite_float<r_t>(f)) ==
            hls::to_raw_bits(r_t(static_cast<double>(f))));
  }
  CHECK(hls::to_raw_bits(golden::quantize_finite_float<in_t>(1.5f * lsb)) == 2);  // tie to even, up
  CHECK(hls::to_raw_bits(golden::quantize_finite_float<in_t>(2.5f * lsb)) == 2);  // tie to even, down
  CHECK(hls::to_raw_bits(golden::quantize_finite_float<in_t>(-2.5f * lsb)) == -2);
  CHECK(hls::to_raw_bits(golden::quantize_finite_float<in_t>(40.0f)) == 32767);  // saturates
  CHECK(hls::to_raw_bits(golden::quantize_finite_float<in_t>(-40.0f)) == -32768);
}

#endif  // CPSDRIVE_HLS_CSIM_FAST
