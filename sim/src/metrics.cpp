// Evaluation metrics of the DDQN driving agent; formulas and sources in docs/sim-reward-metrics.md.
#include "cpsdrive/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/require.hpp"

namespace cpsdrive::sim {

namespace {

constexpr base::arg_check require{"cpsdrive::sim metrics"};

double clamp_unit(double x) {
  return std::clamp(x, -1.0, 1.0);
}
double clamp_pedal(double x) {
  return std::clamp(x, 0.0, 1.0);
}

stat_summary summarise(const running_stats& s) {
  stat_summary out;
  out.count = s.count();
  if (out.count == 0) return out;
  out.mean = s.mean();
  out.std_dev = s.sample_std();
  out.min = s.min();
  out.max = s.max();
  return out;
}

}  // namespace

void running_stats::add(double x) {
  ++n_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(n_);
  m2_ += delta * (x - mean_);
  min_ = std::min(min_, x);
  max_ = std::max(max_, x);
}

double running_stats::population_variance() const {
  return n_ < 1 ? 0.0 : m2_ / static_cast<double>(n_);
}

double running_stats::sample_variance() const {
  return n_ < 2 ? 0.0 : m2_ / static_cast<double>(n_ - 1);
}

double running_stats::population_std() const {
  return std::sqrt(std::max(0.0, population_variance()));
}

double running_stats::sample_std() const {
  return std::sqrt(std::max(0.0, sample_variance()));
}

double action_similarity(const driving_action& ego, const driving_action& reference, similarity_form form) {
  require(std::isfinite(ego.steer) && std::isfinite(ego.throttle) && std::isfinite(ego.brake) &&
              std::isfinite(reference.steer) && std::isfinite(reference.throttle) &&
              std::isfinite(reference.brake),
          "actions must be finite");
  const double d_steer = std::abs(clamp_unit(ego.steer) - clamp_unit(reference.steer));
  const double ego_throttle = clamp_pedal(ego.throttle);
  const double ego_brake = clamp_pedal(ego.brake);
  const double ref_throttle = clamp_pedal(reference.throttle);
  const double ref_brake = clamp_pedal(reference.brake);
  if (form == similarity_form::steer_accel) {
    const double d_accel = std::abs((ego_throttle - ego_brake) - (ref_throttle - ref_brake));
    return 1.0 - (d_steer + d_accel) / 4.0;
  }
  // Each channel divided by its range, so each difference is in [0, 1] and so is their mean.
  const double d_throttle = std::abs(ego_throttle - ref_throttle);
  const double d_brake = std::abs(ego_brake - ref_brake);
  return 1.0 - (d_steer / 2.0 + d_throttle + d_brake) / 3.0;
}

episode_metrics::episode_metrics(double headway_min_speed_mps, similarity_form form)
    : headway_min_speed_mps_(headway_min_speed_mps), form_(form) {
  require(std::isfinite(headway_min_speed_mps) && headway_min_speed_mps > 0.0,
          "headway speed threshold must be finite and > 0");
}

void episode_metrics::add_step(const metrics_step& s) {
  require(std::isfinite(s.distance_m) && s.distance_m >= 0.0, "step distance must be finite and >= 0");
  require(std::isfinite(s.speed_mps) && s.speed_mps >= 0.0, "speed must be finite and >= 0");
  require(std::isfinite(s.leader_speed_mps) && s.leader_speed_mps >= 0.0,
          "leader speed must be finite and >= 0");
  require(std::isfinite(s.reward), "reward must be finite");
  require(!std::isnan(s.gap_m) && s.gap_m >= 0.0, "gap must be >= 0 (+infinity = no car ahead)");
  require(std::isfinite(s.lane_centre_offset_m), "lane-centre offset must be finite");
  const double similarity = action_similarity(s.ego_action, s.reference_action, form_);

  collided_ = collided_ || s.collided;
  total_reward_ += s.reward;
  distance_m_ += s.distance_m;
  speed_.add(s.speed_mps);
  leader_speed_.add(s.leader_speed_mps);
  similarity_.add(similarity);
  if (std::isfinite(s.gap_m) && s.speed_mps >= headway_min_speed_mps_) headway_.add(s.gap_m / s.speed_mps);
  lane_error_.add(std::abs(s.lane_centre_offset_m));
}

void episode_metrics::reset() {
  *this = episode_metrics(headway_min_speed_mps_, form_);
}

episode_summary episode_metrics::summary() const {
  episode_summary e;
  e.collided = collided_;
  e.timesteps = speed_.count();
  e.total_reward = total_reward_;
  e.distance_m = distance_m_;
  e.mean_speed_mps = speed_.mean();
  e.speed_std_mps = speed_.population_std();
  e.mean_leader_speed_mps = leader_speed_.mean();
  e.speed_ratio = e.mean_leader_speed_mps > 0.0 ? e.mean_speed_mps / e.mean_leader_speed_mps : 0.0;
  e.behaviour_similarity = similarity_.mean();
  e.headway_samples = headway_.count();
  if (headway_.count() > 0) {
    e.mean_time_headway_s = headway_.mean();
    e.min_time_headway_s = headway_.min();
  }
  e.mean_lane_centre_error_m = lane_error_.mean();
  return e;
}

void episode_aggregate::add_episode(const episode_summary& e) {
  if (e.collided) ++collided_;
  timesteps_.add(static_cast<double>(e.timesteps));
  total_reward_.add(e.total_reward);
  distance_.add(e.distance_m);
  mean_speed_.add(e.mean_speed_mps);
  speed_std_.add(e.speed_std_mps);
  leader_speed_.add(e.mean_leader_speed_mps);
  speed_ratio_.add(e.speed_ratio);
  similarity_.add(e.behaviour_similarity);
  if (e.headway_samples > 0) {
    mean_headway_.add(e.mean_time_headway_s);
    min_headway_.add(e.min_time_headway_s);
  }
  lane_error_.add(e.mean_lane_centre_error_m);
}

aggregate_summary episode_aggregate::summary() const {
  aggregate_summary a;
  a.episodes = timesteps_.count();
  a.collided_episodes = collided_;
  a.collision_rate = a.episodes == 0 ? 0.0 : static_cast<double>(collided_) / static_cast<double>(a.episodes);
  a.timesteps = summarise(timesteps_);
  a.total_reward = summarise(total_reward_);
  a.distance_m = summarise(distance_);
  a.mean_speed_mps = summarise(mean_speed_);
  a.speed_std_mps = summarise(speed_std_);
  a.mean_leader_speed_mps = summarise(leader_speed_);
  a.speed_ratio = summarise(speed_ratio_);
  a.behaviour_similarity = summarise(similarity_);
  a.mean_time_headway_s = summarise(mean_headway_);
  a.min_time_headway_s = summarise(min_headway_);
  a.mean_lane_centre_error_m = summarise(lane_error_);
  return a;
}

}  // namespace cpsdrive::sim
