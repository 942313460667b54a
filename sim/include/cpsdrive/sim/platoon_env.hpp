// cpsdrive::sim Gym-style platoon environment on top of the world (world.hpp): reset(seed) ->
// observation, step(action) -> {observation, reward, terminated, truncated, info}, the DDQN's nine
// discrete actions, the accelerator's 16-float observation (or the paper's 12 inputs), and a batch of
// environments.
// Part of sim/: knows nothing of CAN, firmware, the network or hls/. See docs/sim-env.md.
//
// Observation (16 floats, the order of the accelerator's input; layout default_16):
//   0..8  range beams (world::sense_ego_ranges: default_beam_angles -90 -60 -30 -10 0 10 30 60 90 deg,
//         right to left, against the road edges and the other cars, with the episode's weather and
//         sensor noise) / 200 m, in [0, 1]
//   9     ego speed vx as the speed sensor reads it (episode noise) / 50 m/s, >= 0 (1 at 50 m/s)
//   10    brake applied in the last step, [0, 1] (0 after reset)
//   11    gear / 6, [0, 1]
//   12    lateral offset of the ego centre / road half width, + = left ([-1, 1] on the road)
//   13    heading error (ego yaw - track heading, wrapped) / pi, [-1, 1], + = nose left of the road
//   14    gap to the car ahead in the ego's lane (bumper to bumper) / 200 m, clamped to [0, 1]; 1 if none
//   15    relative speed (car ahead - ego) / 20 m/s, clamped to [-1, 1]; 0 if none
// Layout paper_12 (the paper's controller input: nine beams, speed, brake, gear): entries 0..11 as
// above, bit for bit, and 12..15 held at 0, so the array type and the batch stay the same.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "cpsdrive/sim/reward.hpp"
#include "cpsdrive/sim/sensors.hpp"
#include "cpsdrive/sim/world.hpp"

namespace cpsdrive::sim {

inline constexpr int env_action_count = 9;
inline constexpr std::size_t observation_size = 16;
inline constexpr std::size_t observation_beams = 9;
using observation = std::array<float, observation_size>;

// Which inputs the observation carries (see the table at the top).
enum class observation_layout {
  default_16,  // the accelerator's 16 inputs
  paper_12,    // the paper's: nine beams, speed, brake, gear; entries 12..15 are 0
};
// 16 or 12: how many leading entries of the observation array are inputs.
std::size_t observation_size_of(observation_layout layout) noexcept;

// Normalisation constants of the observation.
inline constexpr double obs_range_scale_m = 200.0;
inline constexpr double obs_speed_scale_mps = 50.0;
inline constexpr double obs_gear_scale = 6.0;
inline constexpr double obs_gap_scale_m = 200.0;
inline constexpr double obs_rel_speed_scale_mps = 20.0;

// The discrete actions: action = 3 * steer_index + longitudinal_index, with the levels of
// action_levels (defaults in brackets):
//   steer_index        0: steer +steer (left) [+0.12]   1: 0 (straight)   2: -steer (right) [-0.12]
//   longitudinal_index 0: brake [0.2], throttle 0
//                      1: hold, throttle hold_throttle [0.15]
//                      2: accelerate, throttle accel_throttle [0.5]
//   action | steer  | throttle | brake        action | steer  | throttle | brake
//     0    | +steer |   0      | brake          5    |  0     | accel    |  0
//     1    | +steer |   hold   |  0             6    | -steer |   0      | brake
//     2    | +steer |   accel  |  0             7    | -steer |   hold   |  0
//     3    |  0     |   0      | brake          8    | -steer |   accel  |  0
//     4    |  0     |   hold   |  0
// Why these levels (docs/sim-env.md, "Actions"): the reference driver's |steer| stays below 0.1 at
// 80 mph, so +-0.12 covers every curve it drives with room to correct; it never brakes harder than
// 0.1 and its throttle lies between 0 and 0.6 (a quarter of the time below 0.1 in rain), so a gentle
// hold and a moderate accelerate let a nine-action driver slow down as it does. The reference driver
// rounded to these nine actions (nearest_action) drives 300 episodes without a collision, at a
// behaviour similarity of 0.948; the first levels (brake 0.5, hold 0.35, accelerate 0.8) turned its
// coasting into holding 0.35 and left the road in half the episodes. Automatic gearbox.
struct action_levels {
  double steer = 0.12;          // (0, 1]
  double brake = 0.2;           // (0, 1]
  double hold_throttle = 0.15;  // [0, 1)
  double accel_throttle = 0.5;  // (hold_throttle, 1]
};
// Throws std::invalid_argument naming the level out of range.
void validate(const action_levels& levels);
// Throws std::invalid_argument for an action outside 0..8.
vehicle_controls action_to_controls(int action, const action_levels& levels = {});

struct env_config {
  world_config world{};
  // lane_half_width_m is replaced by half the track's lane width at construction.
  reward_weights reward{};
  double lane_change_safe_gap_m = 10.0;  // a lane change is legitimate when the new lane's follower is
                                         // at least this far behind and the new lane's gap ahead is larger
  observation_layout layout = observation_layout::default_16;
  action_levels actions{};  // what the nine discrete actions apply
  // R_delay of the paper's Eq. 7; < 0 (default) = the episode's actuation delay plus one control step
  // (the command of step k acts from step k + 1 + delay).
  double response_delay_s = -1.0;
};

struct step_info {
  bool collision = false;
  bool off_road = false;
  double gap_m = 0.0;  // to the car ahead in the ego's lane, +infinity when none
  double speed_mps = 0.0;
  int lane = 0;  // track::off_road_lane (-1) when off the road
  bool lane_change = false;
  int step = 0;
  double time_s = 0.0;
  // Eq. 9 finite differences over the control step, as fed to the reward: the ego's, and the car
  // ahead's (0 when none, or on the first step a new car is ahead).
  double ego_accel_mps2 = 0.0;
  double ahead_accel_mps2 = 0.0;
  double response_delay_s = 0.0;  // R_delay used by Eq. 7
  reward_terms reward{};
};

struct step_result {
  observation obs{};
  double reward = 0.0;
  bool terminated = false;  // collision / off road (as the world_config flags ask)
  bool truncated = false;   // max_episode_steps reached without termination
  step_info info{};
};

class platoon_env {
 public:
  explicit platoon_env(env_config config = {});

  observation reset(std::uint64_t seed);
  // Throws std::invalid_argument for an invalid action and std::logic_error when the episode has
  // ended (terminated or truncated) and reset() was not called.
  step_result step(int action);
  step_result step_controls(const vehicle_controls& controls);

  // The observation returned by the last reset() or step() (sensors are read once per step).
  const observation& current_observation() const { return obs_; }
  const world& sim_world() const { return world_; }
  const env_config& config() const { return config_; }
  // Inputs in use: 16 (default_16) or 12 (paper_12); the rest of the array is 0.
  std::size_t active_observation_size() const noexcept { return observation_size_of(config_.layout); }
  bool done() const { return done_; }

 private:
  env_config config_;
  world world_;
  observation sense_observation();

  range_beams beams_{};
  observation obs_{};
  int prev_lane_ = 0;
  double since_lane_change_s_ = 0.0;
  // Speeds of the previous step for Eq. 9's finite differences.
  double prev_ego_speed_mps_ = 0.0;
  int prev_ahead_car_ = -1;
  double prev_ahead_speed_mps_ = 0.0;
  bool done_ = false;
};

namespace detail {
class worker_pool;
}

// N independent environments (env i gets actions[i]), stepped on `threads` threads: the envs are
// split into that many contiguous blocks, one per thread (the calling thread takes the first). Each
// env is stepped exactly as alone, so the results are the same, bit for bit, whatever the thread
// count. threads is clamped to [1, count].
class platoon_env_batch {
 public:
  platoon_env_batch(const env_config& config, std::size_t count, std::size_t threads = 1);
  ~platoon_env_batch();
  platoon_env_batch(platoon_env_batch&&) noexcept;
  platoon_env_batch& operator=(platoon_env_batch&&) noexcept;

  std::size_t size() const { return envs_.size(); }
  std::size_t threads() const;
  // Every env has the same config, so the same layout: 16 or 12 (0 for an empty batch).
  std::size_t active_observation_size() const noexcept {
    return envs_.empty() ? 0 : envs_.front().active_observation_size();
  }
  platoon_env& env(std::size_t i) { return envs_.at(i); }
  const platoon_env& env(std::size_t i) const { return envs_.at(i); }

  // seeds.size() and out.size() must equal size() (std::invalid_argument otherwise).
  void reset(std::span<const std::uint64_t> seeds, std::span<observation> out);
  // actions.size() and out.size() must equal size(); no heap allocation. Checked before any env steps:
  // every action in 0..8 (std::invalid_argument) and no env whose episode is over (std::logic_error).
  void step(std::span<const int> actions, std::span<step_result> out);

 private:
  std::vector<platoon_env> envs_;
  std::unique_ptr<detail::worker_pool> pool_;  // null when stepping on the calling thread only
};

}  // namespace cpsdrive::sim
