// cpsdrive::sim demonstration logs (sim/include/cpsdrive/sim/demonstration_log.hpp).
#include "cpsdrive/sim/demonstration_log.hpp"

#include <cstdio>
#include <stdexcept>

#include "cpsdrive/base/atomic_file.hpp"

namespace cpsdrive::sim {

std::string demonstration_csv_header() {
  std::string h = "step,time_s";
  for (std::size_t i = 0; i < observation_size; ++i) h += ",obs" + std::to_string(i);
  h += ",steer,throttle,brake,action,reward,speed_mps,gap_m,lane,offset_m,s_m,collision,off_road";
  return h;
}

demonstration_summary record_demonstration(platoon_env& env, reference_driver& driver, std::uint64_t seed,
                                           int steps, const std::filesystem::path& csv_path,
                                           const demonstration_progress& progress, int progress_every) {
  if (steps <= 0) throw std::invalid_argument("cpsdrive::sim record_demonstration: steps must be > 0");
  base::atomic_file out(csv_path, "cpsdrive::sim demonstration log");
  std::FILE* f = out.get();
  std::fprintf(f, "%s\n", demonstration_csv_header().c_str());

  demonstration_summary summary{};
  observation obs = env.reset(seed);
  driver.reset(env.sim_world());
  summary.conditions = describe(env.sim_world().state().conditions);
  for (int k = 0; k < steps; ++k) {
    const vehicle_controls c = driver.act(env.sim_world());
    const step_result r = env.step_controls(c);
    const world_state& st = env.sim_world().state();
    // Row k: the observation the driver acted on, what it did, and what followed.
    std::fprintf(f, "%d,%.2f", k, st.time_s - control_step_s);
    for (float v : obs) std::fprintf(f, ",%.7g", static_cast<double>(v));
    std::fprintf(f, ",%.6g,%.6g,%.6g,%d,%.9g,%.6g,%.6g,%d,%.6g,%.3f,%d,%d\n", c.steer, c.throttle, c.brake,
                 nearest_action(c, env.config().actions), r.reward, r.info.speed_mps, r.info.gap_m,
                 r.info.lane, st.ego_projection.offset_m, st.ego_projection.s_m, r.info.collision ? 1 : 0,
                 r.info.off_road ? 1 : 0);
    obs = r.obs;
    ++summary.steps;
    summary.total_reward += r.reward;
    summary.collided = summary.collided || r.info.collision;
    summary.left_road = summary.left_road || r.info.off_road;
    if (progress && progress_every > 0 && summary.steps % progress_every == 0) progress(summary.steps, steps);
    if (r.terminated || r.truncated) {
      summary.terminated = r.terminated;
      break;
    }
  }
  summary.distance_m = env.sim_world().state().ego.odometer_m;
  summary.driver_lane_changes = driver.lane_changes();
  out.commit();
  return summary;
}

}  // namespace cpsdrive::sim
