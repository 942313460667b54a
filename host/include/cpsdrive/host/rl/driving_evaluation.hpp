// cpsdrive::host::rl evaluation of a driving policy over several weathers: sim::evaluate_policy per
// weather on the same seeds (the paper's metrics, beside the reference driver's choices), how the
// episodes ended, and the overestimation measure of a Q-network (van Hasselt et al.: its predicted
// Q(s_t, a_t) against the discounted return G_t it then obtains). `cpsdrive eval` reports these, and
// `cpsdrive train` runs them on validation seeds to keep the best network (docs/training.md).
// Depends on sim/ and the rl back ends.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cpsdrive/host/rl/q_backend.hpp"
#include "cpsdrive/sim/evaluation.hpp"

namespace cpsdrive::host::rl {

// The env of one weather (the task's other settings fixed by the caller).
using env_of_weather = std::function<sim::env_config(sim::weather)>;

struct weathers_evaluation {
  std::vector<sim::aggregate_summary> per_weather;  // in the order of the weathers asked
  sim::aggregate_summary all;
  std::vector<sim::evaluated_episode> episodes;  // weather by weather, seed by seed
  // How the episodes ended (evaluated_episode::end -> count), per weather and over all.
  std::vector<std::map<std::string, int>> ends_per_weather;
  std::map<std::string, int> ends;
};

// `episodes` episodes per weather on seeds seed_base, seed_base + 1, ...; `progress` after each episode
// with (done, total).
using episode_progress = std::function<void(std::int64_t, std::int64_t)>;
weathers_evaluation evaluate_weathers(const env_of_weather& env_of, const std::vector<sim::weather>& skies,
                                      int episodes, std::uint64_t seed_base,
                                      const sim::discrete_policy& policy,
                                      const episode_progress& progress = {});
weathers_evaluation evaluate_weathers(const env_of_weather& env_of, const std::vector<sim::weather>& skies,
                                      int episodes, std::uint64_t seed_base,
                                      const sim::controls_policy& policy,
                                      const episode_progress& progress = {});

// The greedy policy of a Q-network (argmax, ties to the lowest action).
sim::discrete_policy greedy_driving_policy(q_backend& backend);

struct q_accuracy {
  double mean_predicted_q = 0, mean_discounted_return = 0;  // in the env's reward units
  std::int64_t samples = 0;
  double overestimation() const { return mean_predicted_q - mean_discounted_return; }
};

// Greedy episodes (`episodes` per weather from seed_base): Q(s_t, a_t) / reward_scale against
// G_t = sum_k gamma^k r_{t+k}. Steps closer than the discount horizon (5 / (1 - gamma) steps, gamma^h <
// 0.7%) to a truncation are left out, since their return is cut short; a terminated episode's returns
// are complete to its end.
q_accuracy measure_q_accuracy(q_backend& backend, const env_of_weather& env_of,
                              const std::vector<sim::weather>& skies, int episodes, std::uint64_t seed_base,
                              double gamma, double reward_scale);

}  // namespace cpsdrive::host::rl
