// bench_qnet.cpp - the DDQN kernel's C-simulation against the Eigen float golden model, side
// by side in one run: forward latency, and training-step throughput at batch 1, 32 and 64.
//
// Run:  build/default/hls/cpsdrive-hls-bench --benchmark_format=json > bench.json
//       python3 hls/bench/bench_ratios.py bench.json
#include <benchmark/benchmark.h>

#include <vector>

#include "cpsdrive/golden/ddqn_float.hpp"
#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"

namespace {

using namespace cpsdrive;
using C = hls::qnet_default_config;
constexpr unsigned n_in = C::dims[0], n_actions = C::dims[C::n_layers];
constexpr unsigned n_bench_states = 256;  // cycled through, so branch predictors see variety

struct fixture {
  hls::ddqn_core<C> core{};
  hls::ddqn_batch<C> batch{};
  std::vector<golden::float_transition<float>> fbatch;
  C::in_t states[n_bench_states][n_in];
  std::vector<Eigen::VectorXf> fstates;

  fixture() {
    golden::init_core<C>(core, 1);
    golden::splitmix64 rng(2);
    for (unsigned n = 0; n < n_bench_states; ++n) {
      Eigen::VectorXf x(n_in);
      for (unsigned i = 0; i < n_in; ++i) {
        states[n][i] = rng.next_uniform(-1.0, 1.0);
        x[i] = static_cast<float>(states[n][i].to_double());
      }
      fstates.push_back(x);
    }
    fbatch.resize(C::max_batch);
    for (unsigned k = 0; k < C::max_batch; ++k) {
      fbatch[k].state = fstates[k];
      fbatch[k].next_state = fstates[k + 1];
      for (unsigned i = 0; i < n_in; ++i) {
        batch.state[k][i] = states[k][i];
        batch.next_state[k][i] = states[k + 1][i];
      }
      batch.action[k] = rng.next_below(n_actions);
      fbatch[k].action = batch.action[k];
      batch.reward[k] = rng.next_uniform(-1.0, 1.0);
      fbatch[k].reward = static_cast<float>(batch.reward[k].to_double());
      batch.done[k] = 0;
    }
  }
};

fixture& shared() {
  static fixture f;
  return f;
}

void BM_forward_fixed_csim(benchmark::State& st) {
  fixture& f = shared();
  C::q_t q[n_actions];
  unsigned n = 0;
  for (auto _ : st) {
    const std::uint32_t a = hls::qnet_infer<C>(f.core.online, f.states[n++ % n_bench_states], q);
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(q);
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_forward_eigen_float(benchmark::State& st) {
  fixture& f = shared();
  golden::qnet_float<float> net(golden::to_float_params<float>(f.core.online));
  unsigned n = 0;
  for (auto _ : st) {
    const auto& q = net.forward(f.fstates[n++ % n_bench_states]);
    const std::size_t a = golden::argmax(q);
    benchmark::DoNotOptimize(a);
  }
  st.SetItemsProcessed(st.iterations());
}

void BM_train_step_fixed_csim(benchmark::State& st) {
  fixture& f = shared();
  hls::ddqn_core<C> core = f.core;
  const hls::ddqn_hyper<C> h{1e-4, 0.9, 0.99};
  const auto batch = static_cast<std::uint32_t>(st.range(0));
  for (auto _ : st) {
    const auto rep = hls::ddqn_train_step<C>(core, f.batch, batch, h);
    benchmark::DoNotOptimize(rep);
  }
  st.SetItemsProcessed(st.iterations() * batch);  // transitions per second
}

void BM_train_step_eigen_float(benchmark::State& st) {
  fixture& f = shared();
  golden::ddqn_float<float> ref(golden::to_float_params<float>(f.core.online));
  const golden::float_hyper<float> h{1e-4f, 0.9f, 0.99f, C::huber_loss};
  const auto batch = static_cast<std::size_t>(st.range(0));
  const std::vector<golden::float_transition<float>> b(f.fbatch.begin(),
                                                       f.fbatch.begin() + static_cast<long>(batch));
  for (auto _ : st) {
    const auto rep = ref.train_step(b, h);
    benchmark::DoNotOptimize(rep);
  }
  st.SetItemsProcessed(st.iterations() * static_cast<long>(batch));
}

}  // namespace

BENCHMARK(BM_forward_fixed_csim);
BENCHMARK(BM_forward_eigen_float);
BENCHMARK(BM_train_step_fixed_csim)->Arg(1)->Arg(32)->Arg(64);
BENCHMARK(BM_train_step_eigen_float)->Arg(1)->Arg(32)->Arg(64);
BENCHMARK_MAIN();
