// Tests of the evaluation metrics (sim/include/cpsdrive/sim/metrics.hpp, docs/sim-reward-metrics.md).
// Every expected value is worked by hand in the comment next to it.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "cpsdrive/sim/metrics.hpp"

using namespace cpsdrive::sim;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

metrics_step step(double speed_mps, double distance_m, double reward, driving_action ego, driving_action ref,
                  double gap_m, double offset_m, bool collided = false) {
  metrics_step s;
  s.collided = collided;
  s.ego_action = ego;
  s.reference_action = ref;
  s.distance_m = distance_m;
  s.speed_mps = speed_mps;
  s.reward = reward;
  s.gap_m = gap_m;
  s.lane_centre_offset_m = offset_m;
  return s;
}

// The hand-made episode of the docs: four 0.5 s steps. Actions are (steer, throttle, brake).
//   speed   10, 12, 14, 16 m/s      distance 5, 6, 7, 8 m       reward 1, 0.5, -0.5, 2
//   ego/ref identical | opposite extremes | steer 0.5 vs 0 | identical
//   gap     20, 24, none, 8 m       offset 0.1, -0.3, 0, 0.2 m
episode_summary hand_episode(similarity_form form = similarity_form::paper_steer_throttle_brake) {
  episode_metrics m(0.5, form);
  m.add_step(step(10.0, 5.0, 1.0, {0.2, 0.4, 0.0}, {0.2, 0.4, 0.0}, 20.0, 0.1));
  m.add_step(step(12.0, 6.0, 0.5, {1.0, 1.0, 0.0}, {-1.0, 0.0, 1.0}, 24.0, -0.3));
  m.add_step(step(14.0, 7.0, -0.5, {0.5, 0.0, 0.0}, {0.0, 0.0, 0.0}, inf, 0.0));
  m.add_step(step(16.0, 8.0, 2.0, {-0.3, 0.0, 0.6}, {-0.3, 0.0, 0.6}, 8.0, 0.2));
  return m.summary();
}

episode_summary episode_with(double total_reward, bool collided) {
  episode_metrics m;
  m.add_step(step(10.0, 1.0, total_reward, {}, {}, inf, 0.0, collided));
  return m.summary();
}

}  // namespace

TEST_CASE("identical actions are fully similar and opposite extremes not at all", "[metrics][similarity]") {
  // Eq. 16 on (steer, throttle, brake): 1 - (|d steer| / 2 + |d throttle| + |d brake|) / 3.
  CHECK(action_similarity({0.3, 0.7, 0.1}, {0.3, 0.7, 0.1}) == 1.0);
  // full left, full throttle against full right, full brake: (2/2 + 1 + 1) / 3 = 1 -> 0
  CHECK(action_similarity({1.0, 1.0, 0.0}, {-1.0, 0.0, 1.0}) == 0.0);
  CHECK(action_similarity({-1.0, 0.0, 1.0}, {1.0, 1.0, 0.0}) == 0.0);
  // out-of-range actions are clamped (steer to [-1, 1], pedals to [0, 1]): (3, 2, -1) acts as (1, 1, 0)
  CHECK(action_similarity({3.0, 2.0, -1.0}, {-1.0, 0.0, 1.0}) == 0.0);
}

TEST_CASE("behaviour similarity of hand-computed middle cases", "[metrics][similarity]") {
  // steer only, opposite: 1 - (2/2) / 3 = 2/3
  CHECK(action_similarity({1.0, 0.3, 0.0}, {-1.0, 0.3, 0.0}) == Approx(2.0 / 3.0).margin(1e-12));
  // steer 0.5 against 0: 1 - (0.5/2) / 3 = 1 - 0.25/3 = 11/12 = 0.9166667
  CHECK(action_similarity({0.5, 0.0, 0.0}, {0.0, 0.0, 0.0}) == Approx(11.0 / 12.0).margin(1e-12));
  // throttle 0.8 against brake 0.5: 1 - (0 + 0.8 + 0.5) / 3 = 1 - 1.3/3 = 0.5666667
  CHECK(action_similarity({0.0, 0.8, 0.0}, {0.0, 0.0, 0.5}) == Approx(1.0 - 1.3 / 3.0).margin(1e-12));
  // every channel part-way: steer 0.2 vs -0.2 (0.4/2 = 0.2), throttle 0.5 vs 0.2 (0.3), brake 0 vs 0.1
  // (0.1): 1 - 0.6 / 3 = 0.8
  CHECK(action_similarity({0.2, 0.5, 0.0}, {-0.2, 0.2, 0.1}) == Approx(0.8).margin(1e-12));
}

TEST_CASE("the combined steer and accel form of behaviour similarity is still available",
          "[metrics][similarity]") {
  // Before issue 10 the only form: 1 - (|d steer| + |d (throttle - brake)|) / 4.
  constexpr auto old_form = similarity_form::steer_accel;
  CHECK(action_similarity({0.3, 0.7, 0.0}, {0.3, 0.7, 0.0}, old_form) == 1.0);
  // accel +1 against -1, steer opposite: (2 + 2) / 4 = 1 -> 0
  CHECK(action_similarity({1.0, 1.0, 0.0}, {-1.0, 0.0, 1.0}, old_form) == 0.0);
  // one channel opposite, the other identical: 1 - 2/4 = 0.5
  CHECK(action_similarity({1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, old_form) == Approx(0.5).margin(1e-12));
  // 1 - (0.5 + 0) / 4 = 0.875
  CHECK(action_similarity({0.5, 0.0, 0.0}, {0.0, 0.0, 0.0}, old_form) == Approx(0.875).margin(1e-12));
  // Where the forms differ: both pedals at 0.5 against coasting is accel 0 = 0 for the old form (1),
  // but two channels half apart for Eq. 16: 1 - (0.5 + 0.5) / 3 = 2/3.
  CHECK(action_similarity({0.0, 0.5, 0.5}, {0.0, 0.0, 0.0}, old_form) == 1.0);
  CHECK(action_similarity({0.0, 0.5, 0.5}, {0.0, 0.0, 0.0}) == Approx(2.0 / 3.0).margin(1e-12));
}

TEST_CASE("a hand-made episode gives the hand-worked metrics", "[metrics][episode]") {
  const episode_summary e = hand_episode();
  CHECK_FALSE(e.collided);
  CHECK(e.timesteps == 4);
  // 1 + 0.5 - 0.5 + 2 = 3
  CHECK(e.total_reward == Approx(3.0).margin(1e-12));
  // 5 + 6 + 7 + 8 = 26 m
  CHECK(e.distance_m == Approx(26.0).margin(1e-12));
  // mean 13; deviations -3, -1, 1, 3; population variance (9 + 1 + 1 + 9) / 4 = 5; std sqrt(5)
  CHECK(e.mean_speed_mps == Approx(13.0).margin(1e-12));
  CHECK(e.speed_std_mps == Approx(std::sqrt(5.0)).margin(1e-12));
  // similarities 1, 0, 11/12, 1 -> mean (35/12) / 4 = 35/48 = 0.7291667
  CHECK(e.behaviour_similarity == Approx(35.0 / 48.0).margin(1e-12));
  // the combined form gives 1, 0, 0.875, 1 -> 2.875 / 4 = 0.71875 (the figure before issue 10)
  CHECK(hand_episode(similarity_form::steer_accel).behaviour_similarity == Approx(0.71875).margin(1e-12));
  // headways 20/10 = 2, 24/12 = 2, (no car ahead), 8/16 = 0.5 -> mean 4.5/3 = 1.5, min 0.5
  CHECK(e.headway_samples == 3);
  CHECK(e.mean_time_headway_s == Approx(1.5).margin(1e-12));
  CHECK(e.min_time_headway_s == Approx(0.5).margin(1e-12));
  // |0.1| + |-0.3| + 0 + |0.2| = 0.6 -> mean 0.15 m
  CHECK(e.mean_lane_centre_error_m == Approx(0.15).margin(1e-12));
}

TEST_CASE("the speed ratio is the mean speed over the master car's mean speed", "[metrics][episode]") {
  episode_metrics m;
  // ego 30, 34 m/s (mean 32); leader 40, 40 -> ratio 0.8
  for (const double v : {30.0, 34.0}) {
    metrics_step s = step(v, 1.0, 0.0, {}, {}, inf, 0.0);
    s.leader_speed_mps = 40.0;
    m.add_step(s);
  }
  CHECK(m.summary().mean_leader_speed_mps == Approx(40.0).margin(1e-12));
  CHECK(m.summary().speed_ratio == Approx(0.8).margin(1e-12));
  // over episodes: ratios 0.8 and 1.2 -> 1.0; leader means 40 and 20 -> 30
  episode_metrics n;
  metrics_step s = step(24.0, 1.0, 0.0, {}, {}, inf, 0.0);
  s.leader_speed_mps = 20.0;
  n.add_step(s);
  episode_aggregate agg;
  agg.add_episode(m.summary());
  agg.add_episode(n.summary());
  CHECK(agg.summary().speed_ratio.mean == Approx(1.0).margin(1e-12));
  CHECK(agg.summary().mean_leader_speed_mps.mean == Approx(30.0).margin(1e-12));
  // a leader that never moved: no ratio (0), not a division by zero
  CHECK(hand_episode().speed_ratio == 0.0);
}

TEST_CASE("a single colliding step marks the whole episode as collided", "[metrics][episode]") {
  episode_metrics m;
  m.add_step(step(10.0, 1.0, 0.0, {}, {}, inf, 0.0));
  m.add_step(step(10.0, 1.0, -10.0, {}, {}, inf, 0.0, true));
  m.add_step(step(0.0, 0.0, 0.0, {}, {}, inf, 0.0));
  CHECK(m.summary().collided);
  m.reset();
  CHECK_FALSE(m.summary().collided);
  CHECK(m.summary().timesteps == 0);
}

TEST_CASE("time headway is not sampled near standstill or without a car ahead", "[metrics][headway]") {
  episode_metrics m(0.5);
  m.add_step(step(0.2, 0.0, 0.0, {}, {}, 5.0, 0.0));   // 0.2 < 0.5 m/s: skipped
  m.add_step(step(10.0, 1.0, 0.0, {}, {}, inf, 0.0));  // no car ahead: skipped
  episode_summary e = m.summary();
  CHECK(e.headway_samples == 0);
  CHECK(std::isinf(e.mean_time_headway_s));
  CHECK(std::isinf(e.min_time_headway_s));
  m.add_step(step(10.0, 1.0, 0.0, {}, {}, 15.0, 0.0));  // 15 / 10 = 1.5 s
  e = m.summary();
  CHECK(e.headway_samples == 1);
  CHECK(e.mean_time_headway_s == Approx(1.5).margin(1e-12));
}

TEST_CASE("collision rate over four episodes with one crash is 0.25", "[metrics][aggregate]") {
  episode_aggregate agg;
  agg.add_episode(episode_with(1.0, false));
  agg.add_episode(episode_with(2.0, true));
  agg.add_episode(episode_with(3.0, false));
  agg.add_episode(episode_with(6.0, false));
  const aggregate_summary a = agg.summary();
  CHECK(a.episodes == 4);
  CHECK(a.collided_episodes == 1);
  // 1 / 4
  CHECK(a.collision_rate == Approx(0.25).margin(1e-12));
}

TEST_CASE("the aggregate gives mean, sample std, min and max over episodes", "[metrics][aggregate]") {
  episode_aggregate agg;
  for (double r : {1.0, 2.0, 3.0, 6.0}) agg.add_episode(episode_with(r, false));
  const aggregate_summary a = agg.summary();
  // total rewards 1, 2, 3, 6: mean 3; deviations -2, -1, 0, 3; sum of squares 14;
  // sample std sqrt(14 / 3) = 2.1602469; min 1, max 6
  CHECK(a.total_reward.count == 4);
  CHECK(a.total_reward.mean == Approx(3.0).margin(1e-12));
  CHECK(a.total_reward.std_dev == Approx(std::sqrt(14.0 / 3.0)).margin(1e-12));
  CHECK(a.total_reward.min == 1.0);
  CHECK(a.total_reward.max == 6.0);
  // every episode had one step at 10 m/s: timesteps 1 +- 0, mean speed 10 +- 0
  CHECK(a.timesteps.mean == 1.0);
  CHECK(a.timesteps.std_dev == 0.0);
  CHECK(a.mean_speed_mps.mean == 10.0);
  // no episode had a car ahead: headway aggregates are empty
  CHECK(a.mean_time_headway_s.count == 0);
  CHECK(a.collision_rate == 0.0);
}

TEST_CASE("the aggregate of the hand-made episode repeated keeps its values with zero spread",
          "[metrics][aggregate]") {
  episode_aggregate agg;
  agg.add_episode(hand_episode());
  agg.add_episode(hand_episode());
  const aggregate_summary a = agg.summary();
  CHECK(a.behaviour_similarity.mean == Approx(35.0 / 48.0).margin(1e-12));
  CHECK(a.behaviour_similarity.std_dev == Approx(0.0).margin(1e-12));
  CHECK(a.distance_m.mean == Approx(26.0).margin(1e-12));
  CHECK(a.speed_std_mps.mean == Approx(std::sqrt(5.0)).margin(1e-12));
  CHECK(a.mean_time_headway_s.count == 2);
  CHECK(a.min_time_headway_s.min == Approx(0.5).margin(1e-12));
}

TEST_CASE("an empty aggregate reports zeros", "[metrics][aggregate]") {
  const aggregate_summary a = episode_aggregate{}.summary();
  CHECK(a.episodes == 0);
  CHECK(a.collision_rate == 0.0);
  CHECK(a.total_reward.count == 0);
  CHECK(a.total_reward.mean == 0.0);
  CHECK(a.total_reward.min == 0.0);
}

TEST_CASE("Welford's update keeps the speed std exact around a large offset", "[metrics][stats]") {
  // 1e9 + {4, 7, 13, 16}: mean 1e9 + 10; deviations -6, -3, 3, 6; population variance
  // (36 + 9 + 9 + 36) / 4 = 22.5. The naive sum-of-squares formula loses this entirely in doubles.
  running_stats s;
  for (double d : {4.0, 7.0, 13.0, 16.0}) s.add(1e9 + d);
  CHECK(s.mean() == Approx(1e9 + 10.0).margin(1e-6));
  CHECK(s.population_variance() == Approx(22.5).margin(1e-6));
  CHECK(s.sample_variance() == Approx(30.0).margin(1e-6));  // 90 / 3
  CHECK(s.min() == 1e9 + 4.0);
  CHECK(s.max() == 1e9 + 16.0);
  // and a long constant run has exactly zero spread
  running_stats c;
  for (int i = 0; i < 100000; ++i) c.add(35.7632);
  CHECK(c.population_std() == Approx(0.0).margin(1e-9));
}

TEST_CASE("episode_metrics rejects impossible steps", "[metrics]") {
  episode_metrics m;
  CHECK_THROWS_AS(m.add_step(step(-1.0, 0.0, 0.0, {}, {}, inf, 0.0)), std::invalid_argument);
  CHECK_THROWS_AS(m.add_step(step(1.0, -1.0, 0.0, {}, {}, inf, 0.0)), std::invalid_argument);
  CHECK_THROWS_AS(m.add_step(step(1.0, 0.0, std::nan(""), {}, {}, inf, 0.0)), std::invalid_argument);
  CHECK_THROWS_AS(m.add_step(step(1.0, 0.0, 0.0, {0.0, std::nan(""), 0.0}, {}, inf, 0.0)),
                  std::invalid_argument);
  metrics_step backwards_leader = step(1.0, 0.0, 0.0, {}, {}, inf, 0.0);
  backwards_leader.leader_speed_mps = -1.0;
  CHECK_THROWS_AS(m.add_step(backwards_leader), std::invalid_argument);
  CHECK_THROWS_AS(episode_metrics(0.0), std::invalid_argument);
  // a rejected step leaves the accumulator untouched
  CHECK(m.summary().timesteps == 0);
}
