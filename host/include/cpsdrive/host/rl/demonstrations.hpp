// cpsdrive::host::rl demonstrations: the reference driver's conventional driving (the paper trained on
// ten hours of it: 1.8M steps at 50 Hz), recorded as episodes and replayed into a buffer the trainer
// samples expert transitions from (DQfD's pre-training and its demonstration share of every minibatch).
//
// The reference driver drives with its continuous controls (what a human would do); each step is
// labelled with the nearest of the nine discrete actions (sim::nearest_action under the env's action
// levels, which the file records, so a file is refused for an env with other levels). The labelled
// transition (s, a_label, r, s') thus carries the successor of the continuous control: close to a_label's
// by construction, and the margin loss needs the label, not the exact successor.
//
// File: byte_io's checked format (tag "cpsdemo", version, FNV-1a checksum: machine byte order, as the
// x86-64 and aarch64 machines the project runs on share it), written atomically. Per episode: its seed,
// weather, whether it terminated (collision / off road) and its observations (steps + 1, the full
// 16-feature observation), labels and rewards.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cpsdrive/host/rl/replay_buffer.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/platoon_env.hpp"

namespace cpsdrive::host::rl {

struct demonstration_episode {
  std::uint64_t seed = 0;
  sim::weather sky = sim::weather::clear;
  bool terminated = false;            // ended by a collision or leaving the road
  std::vector<float> observations;    // (steps + 1) x 16, row-major: s_0 .. s_T
  std::vector<std::uint8_t> actions;  // steps: the labels
  std::vector<float> rewards;         // steps
  std::size_t steps() const { return actions.size(); }
};

struct demonstration_set {
  sim::action_levels levels{};
  std::vector<demonstration_episode> episodes;
  std::size_t transitions() const;
};

struct record_options {
  std::uint64_t steps = 1'800'000;  // ten hours at 50 Hz
  std::vector<sim::weather> skies{sim::weather::clear, sim::weather::rain, sim::weather::fog};  // in turn
  std::uint64_t seed = 0;  // episode k's seed: splitmix64 stream of `seed`
};

// Drives the reference driver through episodes of `env` (its weather replaced per episode, in turn
// from options.skies) until options.steps steps are recorded; progress(done, total) after each episode.
demonstration_set record_demonstrations(
    const sim::env_config& env, const record_options& options,
    const std::function<void(std::uint64_t, std::uint64_t)>& progress = {});

void write_demonstrations(const std::string& path, const demonstration_set& set);
std::string demonstrations_bytes(const demonstration_set& set);  // the file's bytes
// Throws std::runtime_error naming the file and the problem (missing, corrupt, truncated, another format).
demonstration_set read_demonstrations(const std::string& path);
// The same from bytes; `what` names them in the errors.
demonstration_set parse_demonstrations(const std::string& bytes, const std::string& what);

// Every transition of the set into `buffer` (n_inputs leading features of each observation: 16, or the
// paper's 12), one-step with `discount`, done at a terminated episode's last step. Throws
// std::invalid_argument when the set's action levels differ from `levels` or the buffer is too small.
// Rewards are multiplied by reward_scale (the trainer's).
void fill_demonstration_buffer(const demonstration_set& set, const sim::action_levels& levels, float discount,
                               float reward_scale, replay_buffer& buffer);

}  // namespace cpsdrive::host::rl
