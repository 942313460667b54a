#include "cpsdrive/host/rl/driving_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "cpsdrive/host/rl/kernel_networks.hpp"

namespace cpsdrive::host::rl {

namespace {

template <class Policy>
weathers_evaluation evaluate_all(const env_of_weather& env_of, const std::vector<sim::weather>& skies,
                                 int episodes, std::uint64_t seed_base, const Policy& policy,
                                 const episode_progress& progress) {
  weathers_evaluation out;
  sim::episode_aggregate all;
  const auto total = static_cast<std::int64_t>(skies.size()) * episodes;
  std::int64_t done = 0;
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < episodes; ++k) seeds.push_back(seed_base + static_cast<std::uint64_t>(k));
  for (const sim::weather sky : skies) {
    sim::platoon_env env(env_of(sky));
    const sim::evaluation_result r = sim::evaluate_policy(env, policy, sim::reference_driver_params{}, seeds,
                                                          [&](std::size_t, std::size_t) {
                                                            if (progress) progress(++done, total);
                                                          });
    out.per_weather.push_back(r.aggregate);
    out.ends_per_weather.emplace_back();
    for (const sim::evaluated_episode& e : r.episodes) {
      ++out.ends_per_weather.back()[e.end];
      ++out.ends[e.end];
      all.add_episode(e.summary);
      out.episodes.push_back(e);
    }
  }
  out.all = all.summary();
  return out;
}

}  // namespace

weathers_evaluation evaluate_weathers(const env_of_weather& env_of, const std::vector<sim::weather>& skies,
                                      int episodes, std::uint64_t seed_base,
                                      const sim::discrete_policy& policy, const episode_progress& progress) {
  return evaluate_all(env_of, skies, episodes, seed_base, policy, progress);
}

weathers_evaluation evaluate_weathers(const env_of_weather& env_of, const std::vector<sim::weather>& skies,
                                      int episodes, std::uint64_t seed_base,
                                      const sim::controls_policy& policy, const episode_progress& progress) {
  return evaluate_all(env_of, skies, episodes, seed_base, policy, progress);
}

sim::discrete_policy greedy_driving_policy(q_backend& backend) {
  auto greedy = std::make_shared<greedy_policy>(backend);
  return [greedy](const sim::observation& obs) { return static_cast<int>(greedy->act(obs.data())); };
}

q_accuracy measure_q_accuracy(q_backend& backend, const env_of_weather& env_of,
                              const std::vector<sim::weather>& skies, int episodes, std::uint64_t seed_base,
                              double gamma, double reward_scale) {
  greedy_policy greedy(backend);
  double sum_q = 0, sum_g = 0;
  std::int64_t n = 0;
  const auto horizon = static_cast<std::size_t>(std::ceil(5.0 / (1.0 - std::min(gamma, 0.999))));
  std::vector<double> predicted, rewards, g;
  for (const sim::weather sky : skies) {
    sim::platoon_env env(env_of(sky));
    for (int k = 0; k < episodes; ++k) {
      sim::observation obs = env.reset(seed_base + static_cast<std::uint64_t>(k));
      predicted.clear();
      rewards.clear();
      bool terminated = false;
      for (;;) {
        const std::uint32_t a = greedy.act(obs.data());
        predicted.push_back(greedy.q_values()(a, 0) / reward_scale);  // in the env's reward units
        const sim::step_result r = env.step(static_cast<int>(a));
        rewards.push_back(r.reward);
        obs = r.obs;
        if (r.terminated || r.truncated) {
          terminated = r.terminated;
          break;
        }
      }
      g.assign(rewards.size() + 1, 0.0);
      for (std::size_t t = rewards.size(); t-- > 0;) g[t] = rewards[t] + gamma * g[t + 1];
      const std::size_t usable =
          terminated ? rewards.size() : (rewards.size() > horizon ? rewards.size() - horizon : 0);
      for (std::size_t t = 0; t < usable; ++t) {
        sum_q += predicted[t];
        sum_g += g[t];
        ++n;
      }
    }
  }
  q_accuracy out;
  out.samples = n;
  if (n > 0) {
    out.mean_predicted_q = sum_q / static_cast<double>(n);
    out.mean_discounted_return = sum_g / static_cast<double>(n);
  }
  return out;
}

}  // namespace cpsdrive::host::rl
