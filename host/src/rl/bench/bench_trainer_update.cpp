// bench_trainer_update.cpp - the trainer's whole update on the kernel's network (16-32-32-9), batch 1,
// 32 and 64, for both back ends, the figures that hls/bench/torch_ratios.py sets against PyTorch's:
//   BM_trainer_update_float/B   float back end: Double-DQN target, Huber, backward, Adam, soft update
//   BM_trainer_update_fixed/B   fixed back end: the kernel's TRAIN operation (SGD momentum) and its
//                               SOFT_UPDATE operation, inputs quantized on the way in
// One thread. Run:
//   build/default/host/src/rl/cpsdrive-rl-bench --benchmark_repetitions=5 --benchmark_format=json > rl.json
#include <benchmark/benchmark.h>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/fixed_backend.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"

namespace {

using namespace cpsdrive;
using namespace cpsdrive::host::rl;
using C = hls::qnet_default_config;
constexpr float tau = 0.005f;

transition_batch bench_batch(std::size_t n) {
  base::splitmix64 rng(2);
  transition_batch b;
  b.resize(C::dims[0], static_cast<Eigen::Index>(n));
  for (Eigen::Index j = 0; j < b.states.cols(); ++j) {
    for (Eigen::Index i = 0; i < b.states.rows(); ++i) {
      b.states(i, j) = static_cast<float>(rng.next_uniform(-1.0, 1.0));
      b.next_states(i, j) = static_cast<float>(rng.next_uniform(-1.0, 1.0));
    }
    b.actions[static_cast<std::size_t>(j)] = static_cast<std::uint32_t>(rng.next_below(C::dims[C::n_layers]));
    b.rewards[j] = static_cast<float>(rng.next_uniform(-1.0, 1.0));
    b.discounts[j] = 0.99f;
    b.dones[j] = 0.0f;
  }
  return b;
}

// One update (train + soft target update) per iteration, on the same batch.
void run_updates(benchmark::State& state, q_backend& backend) {
  const transition_batch b = bench_batch(static_cast<std::size_t>(state.range(0)));
  train_options o;
  train_report r;
  for (auto _ : state) {
    backend.train(b, o, r);
    backend.update_target(tau);
    benchmark::DoNotOptimize(r.loss);
  }
}

void BM_trainer_update_float(benchmark::State& state) {
  float_backend_config c;
  c.n_inputs = C::dims[0];
  c.n_actions = C::dims[C::n_layers];
  c.hidden = {C::dims[1], C::dims[2]};
  c.seed = 1;
  float_backend backend(c);
  run_updates(state, backend);
}

void BM_trainer_update_fixed(benchmark::State& state) {
  fixed_backend<C> backend({0.9f, 1, false});  // no diagnostics: the kernel's work only
  run_updates(state, backend);
}

}  // namespace

BENCHMARK(BM_trainer_update_float)->Arg(1)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_trainer_update_fixed)->Arg(1)->Arg(32)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
