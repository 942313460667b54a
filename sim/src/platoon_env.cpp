// cpsdrive::sim Gym-style platoon environment (sim/include/cpsdrive/sim/platoon_env.hpp).
#include "cpsdrive/sim/platoon_env.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "cpsdrive/base/angle.hpp"
#include "worker_pool.hpp"

namespace cpsdrive::sim {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

float to_float(double v) {
  return static_cast<float>(v);
}

}  // namespace

std::size_t observation_size_of(observation_layout layout) noexcept {
  return layout == observation_layout::paper_12 ? 12 : observation_size;
}

void validate(const action_levels& l) {
  const auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(l.steer, 0.0, 1.0) || l.steer == 0.0)
    throw std::invalid_argument("cpsdrive::sim action_levels: steer must be in (0, 1]");
  if (!in(l.brake, 0.0, 1.0) || l.brake == 0.0)
    throw std::invalid_argument("cpsdrive::sim action_levels: brake must be in (0, 1]");
  if (!in(l.hold_throttle, 0.0, 1.0) || !in(l.accel_throttle, 0.0, 1.0) ||
      l.accel_throttle <= l.hold_throttle)
    throw std::invalid_argument(
        "cpsdrive::sim action_levels: throttles must be in [0, 1] with accel_throttle > hold_throttle");
}

vehicle_controls action_to_controls(int action, const action_levels& levels) {
  if (action < 0 || action >= env_action_count) {
    throw std::invalid_argument("cpsdrive::sim platoon_env: action " + std::to_string(action) +
                                " outside 0.." + std::to_string(env_action_count - 1));
  }
  const int steer_index = action / 3, longitudinal_index = action % 3;
  vehicle_controls c{};
  c.steer = steer_index == 0 ? levels.steer : steer_index == 2 ? -levels.steer : 0.0;
  c.throttle = longitudinal_index == 1   ? levels.hold_throttle
               : longitudinal_index == 2 ? levels.accel_throttle
                                         : 0.0;
  c.brake = longitudinal_index == 0 ? levels.brake : 0.0;
  c.shifting = gear_mode::automatic;
  return c;
}

platoon_env::platoon_env(env_config config) : config_(std::move(config)), world_(config_.world) {
  validate(config_.actions);
  config_.reward.lane_half_width_m = 0.5 * world_.road().lane_width_m();
  if (std::isnan(config_.response_delay_s) || std::isinf(config_.response_delay_s)) {
    throw std::invalid_argument("cpsdrive::sim platoon_env: response_delay_s must be finite (< 0 = auto)");
  }
  if (beams_.angles_rad.size() != observation_beams) {
    throw std::logic_error("cpsdrive::sim platoon_env: default beams are not nine");
  }
  reset(config_.world.seed);
}

observation platoon_env::reset(std::uint64_t seed) {
  world_.reset(seed);
  prev_lane_ = world_.ego_lane();
  since_lane_change_s_ = infinity;
  const world_state& st = world_.state();
  prev_ego_speed_mps_ = st.ego.vx_mps;
  const lane_neighbor ahead = world_.car_ahead(world_.ego_lane(), st.ego_projection.s_m);
  prev_ahead_car_ = ahead.present ? ahead.car : -1;
  prev_ahead_speed_mps_ = ahead.speed_mps;
  done_ = false;
  obs_ = sense_observation();
  return obs_;
}

// The sensors are read once per step (their noise draws advance the world's sensor stream), so the
// observation is kept rather than recomputed by current_observation().
observation platoon_env::sense_observation() {
  std::array<double, observation_beams> ranges{};
  world_.sense_ego_ranges(beams_, ranges);
  const double speed_mps = world_.sense_ego_speed_mps();
  const world_state& st = world_.state();
  const track& road = world_.road();
  observation obs{};
  for (std::size_t i = 0; i < observation_beams; ++i) {
    obs[i] = to_float(std::clamp(ranges[i] / obs_range_scale_m, 0.0, 1.0));
  }
  obs[9] = to_float(speed_mps / obs_speed_scale_mps);
  obs[10] =
      to_float(std::clamp(std::isfinite(st.ego_controls.brake) ? st.ego_controls.brake : 0.0, 0.0, 1.0));
  obs[11] = to_float(static_cast<double>(st.ego.gear) / obs_gear_scale);
  // The paper's 12 inputs end here. Its layout reads the same sensors with the same noise draws, so
  // entries 0..11 equal the default layout's; the rest stays 0 and needs no computing.
  if (config_.layout == observation_layout::paper_12) return obs;
  obs[12] = to_float(st.ego_projection.offset_m / road.half_width_m());
  const double heading_error = base::wrap_pi(st.ego.yaw_rad - st.ego_projection.heading_rad);
  obs[13] = to_float(std::clamp(heading_error / std::numbers::pi, -1.0, 1.0));
  const lane_neighbor ahead = world_.car_ahead(world_.ego_lane(), st.ego_projection.s_m);
  obs[14] = ahead.present ? to_float(std::clamp(ahead.gap_m / obs_gap_scale_m, 0.0, 1.0)) : 1.0F;
  obs[15] = ahead.present
                ? to_float(std::clamp((ahead.speed_mps - st.ego.vx_mps) / obs_rel_speed_scale_mps, -1.0, 1.0))
                : 0.0F;
  return obs;
}

step_result platoon_env::step(int action) {
  return step_controls(action_to_controls(action, config_.actions));
}

step_result platoon_env::step_controls(const vehicle_controls& controls) {
  if (done_) throw std::logic_error("cpsdrive::sim platoon_env: episode over, call reset()");
  world_.step(controls);
  const world_state& st = world_.state();
  const track& road = world_.road();
  const int lane = world_.ego_lane();
  const double s_m = st.ego_projection.s_m;
  since_lane_change_s_ += control_step_s;

  reward_inputs in{};
  in.ego_speed_mps = std::max(st.ego.vx_mps, 0.0);
  in.target_speed_mps = st.leader_target_speed_mps;  // weather factor and curve advisory included
  const lane_neighbor ahead = world_.car_ahead(lane, s_m);
  in.gap_m = ahead.present ? ahead.gap_m : infinity;
  in.leader_speed_mps = ahead.present ? std::max(ahead.speed_mps, 0.0) : 0.0;
  // Eq. 9 over the control step. The ego's IMU value (accel_long_mps2) is one 2 ms substep's; the
  // finite difference is the paper's definition and serves every car alike, traffic included. A car
  // that was not ahead a step ago (a cut-in, a lane change) has no previous speed: 0 until it has.
  in.ego_accel_mps2 = (st.ego.vx_mps - prev_ego_speed_mps_) / control_step_s;
  in.leader_accel_mps2 = ahead.present && ahead.car == prev_ahead_car_
                             ? (ahead.speed_mps - prev_ahead_speed_mps_) / control_step_s
                             : 0.0;
  in.response_delay_s = config_.response_delay_s >= 0.0
                            ? config_.response_delay_s
                            : static_cast<double>(st.conditions.actuation_delay_steps + 1) * control_step_s;
  const bool lane_change =
      prev_lane_ != track::off_road_lane && lane != track::off_road_lane && lane != prev_lane_;
  if (lane_change) {
    in.lane_change_started = true;
    const lane_neighbor old_ahead = world_.car_ahead(prev_lane_, s_m);
    const lane_neighbor behind = world_.car_behind(lane, s_m);
    const double old_gap = old_ahead.present ? old_ahead.gap_m : infinity;
    const double new_gap = in.gap_m;
    in.lane_change_legitimate =
        new_gap > old_gap && (!behind.present || behind.gap_m >= config_.lane_change_safe_gap_m);
  }
  in.time_since_last_lane_change_s = since_lane_change_s_;
  in.crashed = st.collision || st.off_road;
  const int centre_lane =
      lane != track::off_road_lane ? lane : (st.ego_projection.offset_m > 0.0 ? road.lane_count() - 1 : 0);
  in.lane_centre_offset_m = st.ego_projection.offset_m - road.lane_center_offset_m(centre_lane);

  step_result r{};
  r.info.reward = compute_reward(in, config_.reward);
  r.reward = r.info.reward.total;
  r.info.collision = st.collision;
  r.info.off_road = st.off_road;
  r.info.gap_m = in.gap_m;
  r.info.speed_mps = st.ego.vx_mps;
  r.info.lane = lane;
  r.info.lane_change = lane_change;
  r.info.step = st.step;
  r.info.time_s = st.time_s;
  r.info.ego_accel_mps2 = in.ego_accel_mps2;
  r.info.ahead_accel_mps2 = in.leader_accel_mps2;
  r.info.response_delay_s = in.response_delay_s;
  const world_config& wc = world_.config();
  r.terminated = (st.collision && wc.terminate_on_collision) || (st.off_road && wc.terminate_on_off_road);
  r.truncated = !r.terminated && st.step >= wc.max_episode_steps;
  r.obs = obs_ = sense_observation();

  prev_ego_speed_mps_ = st.ego.vx_mps;
  prev_ahead_car_ = ahead.present ? ahead.car : -1;
  prev_ahead_speed_mps_ = ahead.speed_mps;
  if (lane_change) since_lane_change_s_ = 0.0;
  if (lane != track::off_road_lane) prev_lane_ = lane;
  done_ = r.terminated || r.truncated;
  return r;
}

platoon_env_batch::platoon_env_batch(const env_config& config, std::size_t count, std::size_t threads) {
  envs_.reserve(count);
  for (std::size_t i = 0; i < count; ++i) envs_.emplace_back(config);
  const std::size_t t = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(count, 1));
  if (t > 1) pool_ = std::make_unique<detail::worker_pool>(t);
}

platoon_env_batch::~platoon_env_batch() = default;
platoon_env_batch::platoon_env_batch(platoon_env_batch&&) noexcept = default;
platoon_env_batch& platoon_env_batch::operator=(platoon_env_batch&&) noexcept = default;

std::size_t platoon_env_batch::threads() const {
  return pool_ ? pool_->tasks() : 1;
}

void platoon_env_batch::reset(std::span<const std::uint64_t> seeds, std::span<observation> out) {
  if (seeds.size() != envs_.size() || out.size() != envs_.size()) {
    throw std::invalid_argument("cpsdrive::sim platoon_env_batch: seeds/out size != batch size");
  }
  for (std::size_t i = 0; i < envs_.size(); ++i) out[i] = envs_[i].reset(seeds[i]);
}

namespace {

struct batch_step_job {
  std::span<platoon_env> envs;
  std::span<const int> actions;
  std::span<step_result> out;
  std::size_t blocks;
};

// Block `task` of `blocks` contiguous, nearly equal blocks: the same split for every call, so each env
// stays on one thread and its state in that core's cache (handing envs to whichever thread is free
// balanced the odd costly reset but moved every env's cache lines between the cores: 1.46x on two
// threads against 1.72x for fixed blocks). Which thread steps an env never changes its result.
void step_block(void* context, std::size_t task) {
  const auto& job = *static_cast<const batch_step_job*>(context);
  const std::size_t n = job.envs.size();
  const std::size_t begin = n * task / job.blocks;
  const std::size_t end = n * (task + 1) / job.blocks;
  for (std::size_t i = begin; i < end; ++i) job.out[i] = job.envs[i].step(job.actions[i]);
}

}  // namespace

void platoon_env_batch::step(std::span<const int> actions, std::span<step_result> out) {
  if (actions.size() != envs_.size() || out.size() != envs_.size()) {
    throw std::invalid_argument("cpsdrive::sim platoon_env_batch: actions/out size != batch size");
  }
  // Checked up front, so that a bad request steps no env at all (rather than some blocks).
  for (std::size_t i = 0; i < envs_.size(); ++i) {
    if (actions[i] < 0 || actions[i] >= env_action_count) {
      throw std::invalid_argument("cpsdrive::sim platoon_env_batch: action " + std::to_string(actions[i]) +
                                  " of env " + std::to_string(i) + " outside 0.." +
                                  std::to_string(env_action_count - 1));
    }
    if (envs_[i].done()) {
      throw std::logic_error("cpsdrive::sim platoon_env_batch: env " + std::to_string(i) +
                             "'s episode is over, reset it first");
    }
  }
  batch_step_job job{envs_, actions, out, threads()};
  if (pool_) {
    pool_->run(&step_block, &job);
  } else {
    step_block(&job, 0);
  }
}

}  // namespace cpsdrive::sim
