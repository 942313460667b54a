// cpsdrive::sim evaluation metrics of the DDQN driving agent (Alohali et al., PeerJ Comput. Sci.
// 11:e2823, 2025): collision rate, behaviour similarity to a reference (human) driver, distance
// travelled, speed standard deviation, total reward and timesteps, plus time headway and lane-centre
// error. episode_metrics is fed once per step and summarises one episode; episode_aggregate
// summarises many episodes (mean, std, min, max of each metric).
// Independent of the rest of the project; formulas, sources and worked examples in
// docs/sim-reward-metrics.md. Standard deviations use Welford's update (numerically stable).
#pragma once

#include <cstdint>
#include <limits>

namespace cpsdrive::sim {

// Welford's running mean / variance with min and max.
class running_stats {
 public:
  void add(double x);
  std::int64_t count() const { return n_; }
  double mean() const { return mean_; }  // 0 when empty
  double population_variance() const;    // sum (x - mean)^2 / n; 0 when n < 1
  double sample_variance() const;        // sum (x - mean)^2 / (n - 1); 0 when n < 2
  double population_std() const;
  double sample_std() const;
  double min() const { return min_; }  // +infinity when empty
  double max() const { return max_; }  // -infinity when empty

 private:
  std::int64_t n_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

// A normalised driving action, the three channels the paper's Eq. 16 compares: steer in [-1, 1]
// (+1 = full left), throttle and brake in [0, 1]. Values outside are clamped by the metrics.
struct driving_action {
  double steer = 0.0;
  double throttle = 0.0;
  double brake = 0.0;
  double accel() const { return throttle - brake; }  // the combined pedal channel, [-1, 1]
};

// How one step's actions are compared (docs: "Behaviour similarity").
enum class similarity_form {
  // Eq. 16: 1 - (|steer - steer_ref| / 2 + |throttle - throttle_ref| + |brake - brake_ref|) / 3, each
  // channel scaled to [0, 1] by its range; 1 = identical, 0 = opposite extremes on all three.
  paper_steer_throttle_brake,
  // Before issue 10: 1 - (|steer - steer_ref| + |accel - accel_ref|) / 4 with accel = throttle - brake.
  steer_accel,
};

// One step's similarity in [0, 1], on clamped actions. Throws std::invalid_argument on a non-finite
// channel.
double action_similarity(const driving_action& ego, const driving_action& reference,
                         similarity_form form = similarity_form::paper_steer_throttle_brake);

// What the metrics need from one step.
struct metrics_step {
  bool collided = false;
  driving_action ego_action;
  driving_action reference_action;  // the human / reference driver's action in the same state
  double distance_m = 0.0;          // distance travelled during this step, >= 0
  double speed_mps = 0.0;           // ego speed at the end of the step, >= 0
  double leader_speed_mps = 0.0;    // the platoon leader's (master car's) speed then, >= 0
  double reward = 0.0;
  double gap_m = std::numeric_limits<double>::infinity();  // to the car ahead; +infinity = none
  double lane_centre_offset_m = 0.0;                       // signed lateral offset from lane centre
};

struct episode_summary {
  bool collided = false;  // at least one step collided
  std::int64_t timesteps = 0;
  double total_reward = 0.0;
  double distance_m = 0.0;
  double mean_speed_mps = 0.0;
  double speed_std_mps = 0.0;          // population std over the episode's steps
  double mean_leader_speed_mps = 0.0;  // the master car's mean speed over the same steps
  // mean_speed_mps / mean_leader_speed_mps (0 when the leader stood still throughout): the issue's
  // "mean speed within 10% of the master car's" is |speed_ratio - 1| <= 0.1.
  double speed_ratio = 0.0;
  double behaviour_similarity = 0.0;  // mean action_similarity over steps (0 if no steps)
  std::int64_t headway_samples = 0;   // steps with a car ahead and speed >= the headway threshold
  double mean_time_headway_s = std::numeric_limits<double>::infinity();  // +inf if no samples
  double min_time_headway_s = std::numeric_limits<double>::infinity();   // +inf if no samples
  double mean_lane_centre_error_m = 0.0;                                 // mean |offset|
};

// Per-episode accumulator. Throws std::invalid_argument on a negative or non-finite distance or
// speed, a NaN gap or a non-finite reward / offset / action.
class episode_metrics {
 public:
  // Time headway gap / v is sampled only when v >= headway_min_speed_mps (it diverges near rest).
  explicit episode_metrics(double headway_min_speed_mps = 0.5,
                           similarity_form form = similarity_form::paper_steer_throttle_brake);
  void add_step(const metrics_step& s);
  void reset();
  episode_summary summary() const;

 private:
  double headway_min_speed_mps_;
  similarity_form form_;
  bool collided_ = false;
  double total_reward_ = 0.0;
  double distance_m_ = 0.0;
  running_stats speed_;
  running_stats leader_speed_;
  running_stats similarity_;
  running_stats headway_;
  running_stats lane_error_;
};

struct stat_summary {
  std::int64_t count = 0;
  double mean = 0.0;
  double std_dev = 0.0;  // sample std (n - 1) across episodes; 0 when count < 2
  double min = 0.0;      // 0 when count == 0
  double max = 0.0;      // 0 when count == 0
};

struct aggregate_summary {
  std::int64_t episodes = 0;
  std::int64_t collided_episodes = 0;
  double collision_rate = 0.0;  // collided_episodes / episodes (0 when no episodes)
  stat_summary timesteps;
  stat_summary total_reward;
  stat_summary distance_m;
  stat_summary mean_speed_mps;
  stat_summary speed_std_mps;
  stat_summary mean_leader_speed_mps;
  stat_summary speed_ratio;
  stat_summary behaviour_similarity;
  // Over episodes that have headway samples only.
  stat_summary mean_time_headway_s;
  stat_summary min_time_headway_s;
  stat_summary mean_lane_centre_error_m;
};

// Aggregate of episode summaries.
class episode_aggregate {
 public:
  void add_episode(const episode_summary& e);
  aggregate_summary summary() const;

 private:
  std::int64_t collided_ = 0;
  running_stats timesteps_, total_reward_, distance_, mean_speed_, speed_std_, leader_speed_, speed_ratio_,
      similarity_;
  running_stats mean_headway_, min_headway_, lane_error_;
};

}  // namespace cpsdrive::sim
