// cpsdrive::host::rl the driving task as the trainer's vector_env: N platoon environments
// (sim::platoon_env_batch, stepped on worker threads, the same bits whatever the thread count) with
// auto-reset, the active observation layout (16 features, or the paper's 12) and the nine actions.
//
// Episode seeds: env i's first episode is seeds[i]; every later one draws its seed from env i's own
// splitmix64 stream started at seeds[i], so a run is fixed by its seeds. The adapter also remembers,
// per env, the current episode's seed and the actions taken in it: the simulation is deterministic, so
// that is all a checkpoint needs to rebuild the envs mid-episode exactly (save_state / restore_state).
// Depends on sim/ (this is host code joining sim/ and the trainer), Eigen and base/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/vector_env.hpp"
#include "cpsdrive/sim/platoon_env.hpp"

namespace cpsdrive::host::rl {

// What the finished episodes looked like (for the progress line and the learning curves).
struct platoon_episode_record {
  std::uint64_t seed = 0;
  double total_reward = 0;
  int steps = 0;
  bool collision = false;
  bool off_road = false;
  bool truncated = false;
  double mean_speed_mps = 0;
};

class platoon_vector_env final : public vector_env {
 public:
  platoon_vector_env(const sim::env_config& config, std::size_t n_envs, std::size_t threads = 1);

  std::size_t n_envs() const override { return batch_.size(); }
  unsigned n_obs() const override { return static_cast<unsigned>(batch_.active_observation_size()); }
  unsigned n_actions() const override { return sim::env_action_count; }
  void reset(const std::vector<std::uint64_t>& seeds, matrix_f& obs) override;
  void step(const std::vector<std::uint32_t>& actions, vector_step& out) override;

  // Episodes finished since the last call (in the order they ended).
  std::vector<platoon_episode_record> take_finished();

  // The envs' positions as bytes (per env: its seed stream, its episode seed and the actions so far),
  // and back: restore_state() replays every env's episode to the same step. Throws std::runtime_error
  // naming the problem for bytes that are not such a state for this many envs.
  // The finished episodes not yet taken are part of the state.
  std::string save_state() const override;
  void restore_state(const std::string& bytes) override;

  sim::platoon_env& env(std::size_t i) { return batch_.env(i); }

 private:
  struct env_track {
    base::splitmix64 seeds{0};
    std::uint64_t episode_seed = 0;
    std::vector<std::uint8_t> actions;  // this episode's, to replay it
    double total_reward = 0, speed_sum = 0;
  };
  void start_episode(std::size_t i, std::uint64_t seed);
  void replay(std::vector<env_track>& tracks);  // each env to the end of its track's actions
  void write_obs(const sim::observation& o, matrix_f& m, Eigen::Index col) const;

  sim::platoon_env_batch batch_;
  std::vector<env_track> tracks_;
  std::vector<sim::observation> obs_;
  std::vector<sim::step_result> results_;
  std::vector<int> actions_;
  std::vector<platoon_episode_record> finished_;
  bool started_ = false;
};

}  // namespace cpsdrive::host::rl
