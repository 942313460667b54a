// cpsdrive::sim demonstration logs: the reference driver drives a platoon_env episode and every step
// is written as one CSV row (the observation the agent would see, the driver's continuous controls,
// their nearest discrete action, the reward and the state behind it), for behaviour cloning,
// replay-buffer seeding and the behaviour-similarity metric. The file is written atomically (a temp
// file in the same folder, renamed at the end), so a crash never leaves half a log under the name.
// Part of sim/. Column list: docs/sim-reference-driver.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "cpsdrive/sim/platoon_env.hpp"
#include "cpsdrive/sim/reference_driver.hpp"

namespace cpsdrive::sim {

// The CSV header line (no newline), column names in order.
std::string demonstration_csv_header();

struct demonstration_summary {
  int steps = 0;
  bool terminated = false;  // collision / off road ended the episode early
  bool collided = false;
  bool left_road = false;  // the ego's centre left the road at some step
  double distance_m = 0.0;  // ego odometer
  double total_reward = 0.0;
  int driver_lane_changes = 0;
  std::string conditions;  // describe(episode_conditions)
};

// Called every progress_every steps with (steps done, steps asked).
using demonstration_progress = std::function<void(int, int)>;

// Resets env to `seed`, drives up to `steps` steps (fewer if the episode ends) with `driver` and
// writes the log to `csv_path`. Throws std::invalid_argument for steps <= 0 and std::runtime_error
// naming the path when the file cannot be written (nothing is left under csv_path then).
demonstration_summary record_demonstration(platoon_env& env, reference_driver& driver, std::uint64_t seed,
                                           int steps, const std::filesystem::path& csv_path,
                                           const demonstration_progress& progress = {},
                                           int progress_every = 1000);

}  // namespace cpsdrive::sim
