#include "cpsdrive/host/rl/demonstrations.hpp"

#include <stdexcept>

#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/base/read_file.hpp"
#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"
#include "cpsdrive/sim/reference_driver.hpp"

namespace cpsdrive::host::rl {

namespace {
constexpr const char* file_tag = "cpsdemo";
constexpr std::uint32_t file_version = 1;
constexpr std::size_t n_obs = sim::observation_size;
// No real file comes near these; they stop a corrupt count from asking for all the memory there is.
constexpr std::uint64_t max_episodes = 10'000'000;
constexpr std::size_t max_episode_steps = 100'000'000;

void append(std::vector<float>& out, const sim::observation& o) {
  out.insert(out.end(), o.begin(), o.end());
}
}  // namespace

std::size_t demonstration_set::transitions() const {
  std::size_t n = 0;
  for (const demonstration_episode& e : episodes) n += e.steps();
  return n;
}

demonstration_set record_demonstrations(const sim::env_config& env_config, const record_options& o,
                                        const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  if (o.skies.empty()) throw std::invalid_argument("record_demonstrations: no weather to record in");
  demonstration_set set;
  set.levels = env_config.actions;
  base::splitmix64 seeds(o.seed);
  std::uint64_t recorded = 0;
  for (std::size_t k = 0; recorded < o.steps; ++k) {
    sim::env_config c = env_config;
    c.world.conditions.random_weather = false;
    c.world.conditions.fixed_weather = o.skies[k % o.skies.size()];
    sim::platoon_env env(c);
    sim::reference_driver driver{};
    demonstration_episode e;
    e.seed = seeds.next();
    e.sky = c.world.conditions.fixed_weather;
    append(e.observations, env.reset(e.seed));
    driver.reset(env.sim_world());
    while (recorded < o.steps) {
      const sim::vehicle_controls controls = driver.act(env.sim_world());
      const sim::step_result r = env.step_controls(controls);
      e.actions.push_back(static_cast<std::uint8_t>(sim::nearest_action(controls, c.actions)));
      e.rewards.push_back(static_cast<float>(r.reward));
      append(e.observations, r.obs);
      ++recorded;
      if (r.terminated || r.truncated) {
        e.terminated = r.terminated;
        break;
      }
    }
    set.episodes.push_back(std::move(e));
    if (progress) progress(recorded, o.steps);
  }
  return set;
}

std::string demonstrations_bytes(const demonstration_set& set) {
  byte_writer w(file_tag, file_version);
  w.put(static_cast<std::uint32_t>(n_obs));
  w.put(set.levels.steer);
  w.put(set.levels.brake);
  w.put(set.levels.hold_throttle);
  w.put(set.levels.accel_throttle);
  w.put(static_cast<std::uint64_t>(set.episodes.size()));
  for (const demonstration_episode& e : set.episodes) {
    w.put(e.seed);
    w.put(static_cast<std::uint8_t>(e.sky));
    w.put(static_cast<std::uint8_t>(e.terminated ? 1 : 0));
    w.put_array(e.observations.data(), e.observations.size());
    w.put_array(e.actions.data(), e.actions.size());
    w.put_array(e.rewards.data(), e.rewards.size());
  }
  return w.finish();
}

void write_demonstrations(const std::string& path, const demonstration_set& set) {
  base::write_file_atomically(path, demonstrations_bytes(set), "demonstrations");
}

demonstration_set read_demonstrations(const std::string& path) {
  const std::string what = "demonstrations '" + path + "'";
  return parse_demonstrations(base::read_file(path, what), what);
}

demonstration_set parse_demonstrations(const std::string& bytes, const std::string& what) {
  byte_reader r(bytes, file_tag, file_version, what);
  r.expect(r.get<std::uint32_t>("observation size") == n_obs, "recorded with another observation size");
  demonstration_set set;
  set.levels.steer = r.get<double>("steer level");
  set.levels.brake = r.get<double>("brake level");
  set.levels.hold_throttle = r.get<double>("hold throttle");
  set.levels.accel_throttle = r.get<double>("accelerate throttle");
  try {
    sim::validate(set.levels);
  } catch (const std::invalid_argument&) {
    r.expect(false, "action levels out of range");
  }
  const auto n = r.get<std::uint64_t>("episode count");
  r.expect(n <= max_episodes, "an episode count of " + std::to_string(n));
  for (std::uint64_t k = 0; k < n; ++k) {
    demonstration_episode e;
    e.seed = r.get<std::uint64_t>("episode seed");
    const auto sky = r.get<std::uint8_t>("weather");
    r.expect(sky <= static_cast<std::uint8_t>(sim::weather::fog), "an unknown weather code");
    e.sky = static_cast<sim::weather>(sky);
    const auto terminated = r.get<std::uint8_t>("terminated flag");
    r.expect(terminated <= 1, "a terminated flag that is neither 0 nor 1");
    e.terminated = terminated == 1;
    e.observations = r.get_vector<float>((max_episode_steps + 1) * n_obs, "observations");
    e.actions = r.get_vector<std::uint8_t>(max_episode_steps, "actions");
    e.rewards = r.get_vector<float>(max_episode_steps, "rewards");
    r.expect(!e.actions.empty(), "an episode without steps");
    r.expect(e.rewards.size() == e.actions.size() && e.observations.size() == (e.actions.size() + 1) * n_obs,
             "an episode whose observations, actions and rewards disagree in length");
    for (const std::uint8_t a : e.actions)
      r.expect(a < sim::env_action_count, "an action label outside 0..8");
    set.episodes.push_back(std::move(e));
  }
  r.finish();
  return set;
}

void fill_demonstration_buffer(const demonstration_set& set, const sim::action_levels& levels, float discount,
                               float reward_scale, replay_buffer& buffer) {
  const auto same = [](const sim::action_levels& a, const sim::action_levels& b) {
    return a.steer == b.steer && a.brake == b.brake && a.hold_throttle == b.hold_throttle &&
           a.accel_throttle == b.accel_throttle;
  };
  if (!same(set.levels, levels)) {
    throw std::invalid_argument("demonstrations: labelled under other action levels than this env's");
  }
  if (buffer.capacity() < set.transitions())
    throw std::invalid_argument("demonstrations: the buffer is too small");
  if (buffer.config().n_inputs > n_obs)
    throw std::invalid_argument("demonstrations: more inputs than recorded");
  for (const demonstration_episode& e : set.episodes) {
    for (std::size_t t = 0; t < e.steps(); ++t) {
      const bool last = t + 1 == e.steps();
      buffer.add(e.observations.data() + t * n_obs, e.actions[t], reward_scale * e.rewards[t],
                 e.observations.data() + (t + 1) * n_obs, last && e.terminated, discount);
    }
  }
}

}  // namespace cpsdrive::host::rl
