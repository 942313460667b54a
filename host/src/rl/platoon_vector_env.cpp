#include "cpsdrive/host/rl/platoon_vector_env.hpp"

#include <stdexcept>

#include "cpsdrive/base/require.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"

namespace cpsdrive::host::rl {

namespace {
constexpr base::arg_check require{"cpsdrive::host::rl platoon_vector_env"};
constexpr const char* state_tag = "platenv";
constexpr std::uint32_t state_version = 2;  // 2: with the finished episodes not yet taken
}  // namespace

platoon_vector_env::platoon_vector_env(const sim::env_config& config, std::size_t n_envs, std::size_t threads)
    : batch_((require(n_envs > 0, "n_envs must be > 0"), config), n_envs, threads),
      tracks_(n_envs),
      obs_(n_envs),
      results_(n_envs),
      actions_(n_envs) {}

void platoon_vector_env::write_obs(const sim::observation& o, matrix_f& m, Eigen::Index col) const {
  for (Eigen::Index k = 0; k < m.rows(); ++k) m(k, col) = o[static_cast<std::size_t>(k)];
}

void platoon_vector_env::start_episode(std::size_t i, std::uint64_t seed) {
  env_track& t = tracks_[i];
  t.episode_seed = seed;
  t.actions.clear();
  t.total_reward = 0;
  t.speed_sum = 0;
  obs_[i] = batch_.env(i).reset(seed);
}

void platoon_vector_env::reset(const std::vector<std::uint64_t>& seeds, matrix_f& obs) {
  require(seeds.size() == n_envs(), "reset needs one seed per env");
  obs.resize(n_obs(), static_cast<Eigen::Index>(n_envs()));
  for (std::size_t i = 0; i < n_envs(); ++i) {
    tracks_[i].seeds = base::splitmix64(seeds[i]);
    start_episode(i, seeds[i]);
    write_obs(obs_[i], obs, static_cast<Eigen::Index>(i));
  }
  finished_.clear();
  started_ = true;
}

void platoon_vector_env::step(const std::vector<std::uint32_t>& actions, vector_step& out) {
  require(started_, "step before reset");
  require(actions.size() == n_envs(), "step needs one action per env");
  const auto n = static_cast<Eigen::Index>(n_envs());
  for (std::size_t i = 0; i < n_envs(); ++i) {
    require(actions[i] < sim::env_action_count, "action must be in 0..8");
    actions_[i] = static_cast<int>(actions[i]);
  }
  batch_.step(actions_, results_);
  out.obs.resize(n_obs(), n);
  out.final_obs.resize(n_obs(), n);
  out.reward.resize(n);
  out.terminated.resize(n_envs());
  out.truncated.resize(n_envs());
  for (std::size_t i = 0; i < n_envs(); ++i) {
    const sim::step_result& r = results_[i];
    const auto col = static_cast<Eigen::Index>(i);
    env_track& t = tracks_[i];
    t.actions.push_back(static_cast<std::uint8_t>(actions[i]));
    t.total_reward += r.reward;
    t.speed_sum += r.info.speed_mps;
    out.reward[col] = static_cast<float>(r.reward);
    out.terminated[i] = r.terminated ? 1 : 0;
    out.truncated[i] = r.truncated ? 1 : 0;
    if (r.terminated || r.truncated) {
      write_obs(r.obs, out.final_obs, col);
      const int steps = static_cast<int>(t.actions.size());
      finished_.push_back({t.episode_seed, t.total_reward, steps, r.info.collision, r.info.off_road,
                           r.truncated, t.speed_sum / steps});
      start_episode(i, t.seeds.next());
    } else {
      obs_[i] = r.obs;
    }
    write_obs(obs_[i], out.obs, col);
  }
}

std::vector<platoon_episode_record> platoon_vector_env::take_finished() {
  std::vector<platoon_episode_record> out;
  out.swap(finished_);
  return out;
}

std::string platoon_vector_env::save_state() const {
  if (!started_) throw std::logic_error("platoon_vector_env: save_state before reset");
  byte_writer w(state_tag, state_version);
  w.put(static_cast<std::uint64_t>(n_envs()));
  for (const env_track& t : tracks_) {
    w.put(t.seeds.state());
    w.put(t.episode_seed);
    w.put_array(t.actions.data(), t.actions.size());
  }
  w.put(static_cast<std::uint64_t>(finished_.size()));
  for (const platoon_episode_record& e : finished_) {
    w.put(e.seed);
    w.put(e.total_reward);
    w.put(e.steps);
    w.put(static_cast<std::uint8_t>((e.collision ? 1 : 0) | (e.off_road ? 2 : 0) | (e.truncated ? 4 : 0)));
    w.put(e.mean_speed_mps);
  }
  return w.finish();
}

void platoon_vector_env::restore_state(const std::string& bytes) {
  byte_reader r(bytes, state_tag, state_version, "platoon env state");
  const auto n = r.get<std::uint64_t>("env count");
  r.expect(n == n_envs(),
           "a state of " + std::to_string(n) + " envs, this run has " + std::to_string(n_envs()));
  std::vector<env_track> tracks(n_envs());
  for (env_track& t : tracks) {
    t.seeds = base::splitmix64(r.get<std::uint64_t>("seed stream"));  // the state is the seed
    t.episode_seed = r.get<std::uint64_t>("episode seed");
    t.actions = r.get_vector<std::uint8_t>(100'000'000, "episode actions");
    for (const std::uint8_t a : t.actions) r.expect(a < sim::env_action_count, "an action outside 0..8");
  }
  const auto finished_count = r.get<std::uint64_t>("finished episode count");
  r.expect(finished_count <= 100'000'000, "an impossible finished episode count");
  std::vector<platoon_episode_record> finished;
  for (std::uint64_t k = 0; k < finished_count; ++k) {
    platoon_episode_record e;
    e.seed = r.get<std::uint64_t>("finished episode seed");
    e.total_reward = r.get<double>("finished episode return");
    e.steps = r.get<int>("finished episode steps");
    const auto flags = r.get<std::uint8_t>("finished episode flags");
    r.expect(flags < 8 && e.steps > 0, "a finished episode record out of range");
    e.collision = (flags & 1) != 0;
    e.off_road = (flags & 2) != 0;
    e.truncated = (flags & 4) != 0;
    e.mean_speed_mps = r.get<double>("finished episode speed");
    finished.push_back(e);
  }
  r.finish();
  // Replay every env's episode: the same seed and actions give the same world, bit for bit. An episode
  // that ends early is a bad state: the previous one is replayed back, so a refused state changes nothing.
  try {
    replay(tracks);
  } catch (const std::runtime_error&) {
    if (started_) replay(tracks_);
    throw;
  }
  tracks_ = std::move(tracks);
  finished_ = std::move(finished);
  started_ = true;
}

void platoon_vector_env::replay(std::vector<env_track>& tracks) {
  for (std::size_t i = 0; i < n_envs(); ++i) {
    sim::platoon_env& e = batch_.env(i);
    obs_[i] = e.reset(tracks[i].episode_seed);
    double total = 0, speed = 0;
    for (const std::uint8_t a : tracks[i].actions) {
      const sim::step_result s = e.step(a);
      if (s.terminated || s.truncated)
        throw std::runtime_error("platoon env state: an episode ends during its replay");
      total += s.reward;
      speed += s.info.speed_mps;
      obs_[i] = s.obs;
    }
    tracks[i].total_reward = total;
    tracks[i].speed_sum = speed;
  }
}

}  // namespace cpsdrive::host::rl
