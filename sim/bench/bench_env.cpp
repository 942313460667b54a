// cpsdrive-sim-bench: control steps per second of the platoon simulator (Google Benchmark).
// The goal (issue 8): at least 200,000 control steps/s on one core with nine beams and eight
// vehicles, single and batched (sim/bench/bench_goal.py checks a run; docs/sim-benchmark.md).
// items_per_second below is control steps per second. Scenarios:
//   BM_world_step          world only (dynamics of ego + leader, IDM/MOBIL traffic, collisions)
//   BM_env_step            + nine noisy beams, observation, reward (what training pays per step)
//   BM_env_batch_step/N/T  N environments stepped in one call (platoon_env_batch) on T threads, per
//                          env step; CPU time of the calling thread, and /real_time variants (wall
//                          time, the only fair measure once T > 1) for the thread scaling
//   BM_reference_driver    env step driven by the reference driver (demonstrations, evaluation)
// Args of the others: number of traffic cars; vehicles = traffic + ego + leader (6 -> 8, 8 -> 10).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "cpsdrive/sim/platoon_env.hpp"
#include "cpsdrive/sim/reference_driver.hpp"

namespace {

using namespace cpsdrive::sim;

env_config bench_config(int traffic_cars) {
  env_config cfg{};
  cfg.world.traffic_cars = traffic_cars;
  cfg.world.max_episode_steps = 1 << 30;     // no truncation inside the timed loop
  cfg.world.terminate_on_collision = false;  // random actions crash; keep stepping the same work
  cfg.world.terminate_on_off_road = false;
  cfg.world.conditions.fixed_weather = weather::rain;  // noise and dropouts drawn every step
  return cfg;
}

// A fixed pseudo-random action sequence, the same for every benchmark, that keeps the car on the road
// most of the time (mostly straight, hold or accelerate).
int next_action(std::uint64_t& state) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  static constexpr int actions[8] = {4, 4, 5, 4, 3, 4, 1, 7};
  return actions[(state >> 33) & 7];
}

void BM_world_step(benchmark::State& state) {
  world w{bench_config(static_cast<int>(state.range(0))).world};
  vehicle_controls c{};
  c.throttle = 0.3;
  std::int64_t k = 0;
  for (auto _ : state) {
    if (++k % 20000 == 0) w.reset(static_cast<std::uint64_t>(k));
    w.step(c);
    benchmark::DoNotOptimize(w.state().ego.x_m);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_env_step(benchmark::State& state) {
  platoon_env env{bench_config(static_cast<int>(state.range(0)))};
  std::uint64_t rng = 1;
  std::int64_t k = 0;
  for (auto _ : state) {
    if (++k % 20000 == 0) env.reset(static_cast<std::uint64_t>(k));
    const step_result r = env.step(next_action(rng));
    benchmark::DoNotOptimize(r.obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_env_batch_step(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto threads = static_cast<std::size_t>(state.range(1));
  platoon_env_batch batch{bench_config(6), n, threads};
  std::vector<std::uint64_t> seeds(n);
  for (std::size_t i = 0; i < n; ++i) seeds[i] = i + 1;
  std::vector<observation> obs(n);
  batch.reset(seeds, obs);
  std::vector<int> actions(n, 4);
  std::vector<step_result> out(n);
  std::uint64_t rng = 1;
  std::int64_t k = 0;
  for (auto _ : state) {
    if (++k % 2000 == 0) {
      for (auto& s : seeds) s += n;
      batch.reset(seeds, obs);
    }
    for (int& a : actions) a = next_action(rng);
    batch.step(actions, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void BM_reference_driver(benchmark::State& state) {
  platoon_env env{bench_config(static_cast<int>(state.range(0)))};
  reference_driver driver{};
  driver.reset(env.sim_world());
  std::int64_t k = 0;
  for (auto _ : state) {
    if (++k % 20000 == 0) {
      env.reset(static_cast<std::uint64_t>(k));
      driver.reset(env.sim_world());
    }
    const step_result r = env.step_controls(driver.act(env.sim_world()));
    benchmark::DoNotOptimize(r.obs.data());
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_world_step)->Arg(6)->Arg(8);
BENCHMARK(BM_env_step)->Arg(6)->Arg(8);
BENCHMARK(BM_env_batch_step)->Args({1, 1})->Args({16, 1})->Args({64, 1});
BENCHMARK(BM_env_batch_step)->Args({64, 1})->Args({64, 2})->UseRealTime();
BENCHMARK(BM_reference_driver)->Arg(6);

}  // namespace

BENCHMARK_MAIN();
