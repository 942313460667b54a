// `cpsdrive drive`: the reference driver (IDM + Stanley + MOBIL) drives the platoon scenario and every
// step is logged as a demonstration CSV (sim/ demonstration_log, docs/sim-reference-driver.md): the
// observation the agent would see, the driver's controls and nearest discrete action, the reward.
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/progress.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/demonstration_log.hpp"
#include "cpsdrive/sim/track.hpp"

namespace cpsdrive::cli {
namespace {

struct drive_options {
  std::string track = "oval";
  std::uint64_t seed = 1;
  std::string weather = "clear";
  int traffic = 6;
  int delay = 0;
  double cut_ins = 0.5;
  int steps = 3000;
  std::string out = "demonstration.csv";
  bool quiet = false;
  bool json = false;
};

// Why an episode stopped before its steps: the world's terminating events of the last step.
const char* end_reason(const sim::demonstration_summary& s) {
  if (s.collided && s.left_road) return "collision and off road";
  if (s.collided) return "collision";
  if (s.left_road) return "off road";
  return "terminated";
}

int run_drive(const drive_options& o) {
  sim::env_config cfg;
  cfg.world.track_name = o.track;
  if (o.weather == "random") {
    cfg.world.conditions.random_weather = true;
  } else {
    cfg.world.conditions.fixed_weather = *sim::parse_weather(o.weather);
  }
  cfg.world.traffic_cars = o.traffic;
  cfg.world.conditions.actuation_delay_steps = o.delay;
  cfg.world.conditions.sudden_lane_change_per_min = o.cut_ins;
  cfg.world.max_episode_steps = o.steps;

  sim::platoon_env env{cfg};
  sim::reference_driver driver{};
  progress_line progress("drive:", "steps");
  const auto started = std::chrono::steady_clock::now();
  const sim::demonstration_summary s = sim::record_demonstration(
      env, driver, o.seed, o.steps, o.out,
      [&](int done, int total) {
        if (!o.quiet) progress.update(done, total);
      },
      500);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (o.json) {
    print_json({{"command", "drive"},
                {"track", o.track},
                {"seed", o.seed},
                {"weather", o.weather},
                {"conditions", s.conditions},
                {"steps_asked", o.steps},
                {"steps", s.steps},
                {"simulated_seconds", s.steps * 0.02},
                {"distance_m", s.distance_m},
                {"total_reward", s.total_reward},
                {"lane_changes", s.driver_lane_changes},
                {"collided", s.collided},
                {"left_road", s.left_road},
                {"terminated_early", s.terminated},
                {"end_reason", s.terminated ? end_reason(s) : "steps"},
                {"log_path", o.out},
                {"wall_seconds", wall_s},
                {"steps_per_second", wall_s > 0.0 ? s.steps / wall_s : 0.0}});
  } else {
    std::cout << "drive: " << s.steps << " steps (" << s.conditions << "), " << s.distance_m / 1000.0
              << " km, total reward " << s.total_reward << ", lane changes " << s.driver_lane_changes
              << (s.collided ? ", COLLIDED" : ", no collision") << (s.left_road ? ", LEFT THE ROAD" : "")
              << (s.terminated ? std::string(", episode ended early: ") + end_reason(s) : std::string())
              << "; log " << o.out << std::endl;
  }
  // The reference driver failing its one job (a crash, or the road left) is a failed run.
  return s.collided || s.left_road ? exit_failure : exit_ok;
}

command_runner setup_drive(CLI::App& app) {
  auto o = std::make_shared<drive_options>();
  option_set opts(app);
  opts.footer(
      "Lets the reference driver drive one episode and writes it as a demonstration log (CSV, one row\n"
      "per 20 ms step, written atomically). Exit 1 if the car collided or left the road.\n"
      "See docs/sim-reference-driver.md.");
  opts.choice("--track", o->track, sim::builtin_track_names(), "NAME", "built-in track");
  opts.whole_number("--seed", o->seed, "N", "episode seed (traffic, leader profile, random conditions)");
  opts.choice("--weather", o->weather, {"clear", "rain", "fog", "random"}, "W",
              "sky; random = drawn from the seed");
  opts.integer("--traffic", o->traffic, 0, 64, "N", "traffic cars");
  opts.integer("--delay", o->delay, 0, sim::max_actuation_delay_steps, "STEPS",
               "actuation delay in 20 ms steps");
  opts.real("--cut-ins", o->cut_ins, 0.0, 60.0, "PER_MIN", "sudden lane changes per traffic car per minute");
  opts.integer("--steps", o->steps, 1, 100'000'000, "N", "control steps of 20 ms");
  opts.text("--out", o->out, "FILE", "the demonstration log");
  opts.flag("--quiet", o->quiet, "no progress lines (on stderr)");
  opts.flag("--json", o->json, "print the summary as one JSON document on stdout");
  return [o] { return run_drive(*o); };
}

const command_registration registration{
    {"drive", "let the reference driver drive and log a demonstration (CSV)", setup_drive}};

}  // namespace
}  // namespace cpsdrive::cli
