// cpsdrive::sim evaluation of a driving policy by the paper's metrics: collision rate, behaviour
// similarity to the reference driver, distance, speed standard deviation, total reward, timesteps,
// plus time headway and lane-centre error (metrics.hpp). In every state the reference driver is asked
// what it would do (it does not drive), and the policy's action is compared with that.
// Part of sim/. See docs/sim-reward-metrics.md.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "cpsdrive/sim/metrics.hpp"
#include "cpsdrive/sim/platoon_env.hpp"
#include "cpsdrive/sim/reference_driver.hpp"

namespace cpsdrive::sim {

// A discrete policy (the DDQN's): observation -> action 0..8.
using discrete_policy = std::function<int(const observation&)>;
// A continuous one (a controller, a human proxy): the env (its world's state) -> controls.
using controls_policy = std::function<vehicle_controls(const platoon_env&)>;

struct evaluated_episode {
  std::uint64_t seed = 0;
  std::string conditions;  // describe(episode_conditions)
  episode_summary summary{};
  bool terminated = false;
  // How it ended: "truncated" (time limit), "leader" (hit the master car), "traffic" (hit a traffic
  // car), "off-road"; a collision is named before leaving the road when both happen in one step.
  std::string end = "truncated";
};

struct evaluation_result {
  aggregate_summary aggregate{};
  std::vector<evaluated_episode> episodes;
};

// One episode from reset(seed) to termination or truncation. A step counts as "collided" when the ego
// hit a car or left the road (both end the episode by default). The reference driver is reset at the
// start and consulted before every step.
evaluated_episode evaluate_episode(platoon_env& env, const controls_policy& policy,
                                   reference_driver& reference, std::uint64_t seed);
evaluated_episode evaluate_episode(platoon_env& env, const discrete_policy& policy,
                                   reference_driver& reference, std::uint64_t seed);

// Called after each episode with (episodes done, episodes asked).
using evaluation_progress = std::function<void(std::size_t, std::size_t)>;

// One episode per seed, aggregated.
evaluation_result evaluate_policy(platoon_env& env, const discrete_policy& policy,
                                  const reference_driver_params& reference,
                                  std::span<const std::uint64_t> seeds,
                                  const evaluation_progress& progress = {});
evaluation_result evaluate_policy(platoon_env& env, const controls_policy& policy,
                                  const reference_driver_params& reference,
                                  std::span<const std::uint64_t> seeds,
                                  const evaluation_progress& progress = {});

}  // namespace cpsdrive::sim
