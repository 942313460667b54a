// cpsdrive::sim policy evaluation (sim/include/cpsdrive/sim/evaluation.hpp).
#include "cpsdrive/sim/evaluation.hpp"

#include <algorithm>
#include <cmath>

namespace cpsdrive::sim {

namespace {

// The lateral error the metrics report: from the centre of the lane the ego is in (the nearest edge
// lane when it is off the road).
double lane_centre_error_m(const world& w) {
  const track& road = w.road();
  const double offset = w.state().ego_projection.offset_m;
  int lane = road.lane_of(offset);
  if (lane == track::off_road_lane) lane = offset > 0.0 ? road.lane_count() - 1 : 0;
  return offset - road.lane_center_offset_m(lane);
}

template <class Act>
evaluated_episode run_episode(platoon_env& env, reference_driver& reference, std::uint64_t seed, Act&& act) {
  evaluated_episode out{};
  out.seed = seed;
  env.reset(seed);
  reference.reset(env.sim_world());
  out.conditions = describe(env.sim_world().state().conditions);
  episode_metrics metrics{};
  double odometer = env.sim_world().state().ego.odometer_m;
  for (;;) {
    const vehicle_controls wanted = reference.act(env.sim_world());
    const vehicle_controls applied = act();
    const step_result r = env.step_controls(applied);
    const world_state& st = env.sim_world().state();
    metrics_step m{};
    m.collided = r.info.collision || r.info.off_road;
    m.ego_action = to_driving_action(applied);
    m.reference_action = to_driving_action(wanted);
    m.distance_m = std::max(0.0, st.ego.odometer_m - odometer);
    odometer = st.ego.odometer_m;
    m.speed_mps = std::max(0.0, st.ego.vx_mps);
    m.leader_speed_mps = std::max(0.0, st.leader.vx_mps);
    m.reward = r.reward;
    m.gap_m = r.info.gap_m;
    m.lane_centre_offset_m = lane_centre_error_m(env.sim_world());
    metrics.add_step(m);
    if (r.info.collision)
      out.end = st.collided_car == 1 ? "leader" : "traffic";
    else if (r.info.off_road)
      out.end = "off-road";
    if (r.terminated || r.truncated) {
      out.terminated = r.terminated;
      break;
    }
  }
  out.summary = metrics.summary();
  return out;
}

template <class Policy>
evaluation_result evaluate_all(platoon_env& env, const Policy& policy, const reference_driver_params& params,
                               std::span<const std::uint64_t> seeds, const evaluation_progress& progress) {
  evaluation_result result{};
  reference_driver reference{params};
  episode_aggregate aggregate{};
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    result.episodes.push_back(evaluate_episode(env, policy, reference, seeds[i]));
    aggregate.add_episode(result.episodes.back().summary);
    if (progress) progress(i + 1, seeds.size());
  }
  result.aggregate = aggregate.summary();
  return result;
}

}  // namespace

evaluated_episode evaluate_episode(platoon_env& env, const controls_policy& policy,
                                   reference_driver& reference, std::uint64_t seed) {
  return run_episode(env, reference, seed, [&] { return policy(env); });
}

evaluated_episode evaluate_episode(platoon_env& env, const discrete_policy& policy,
                                   reference_driver& reference, std::uint64_t seed) {
  return run_episode(env, reference, seed, [&] {
    return action_to_controls(policy(env.current_observation()), env.config().actions);
  });
}

evaluation_result evaluate_policy(platoon_env& env, const discrete_policy& policy,
                                  const reference_driver_params& reference,
                                  std::span<const std::uint64_t> seeds, const evaluation_progress& progress) {
  return evaluate_all(env, policy, reference, seeds, progress);
}

evaluation_result evaluate_policy(platoon_env& env, const controls_policy& policy,
                                  const reference_driver_params& reference,
                                  std::span<const std::uint64_t> seeds, const evaluation_progress& progress) {
  return evaluate_all(env, policy, reference, seeds, progress);
}

}  // namespace cpsdrive::sim
