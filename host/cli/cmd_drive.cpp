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
                {"terminated_early", s.terminated},
                {"log_path", o.out},
                {"wall_seconds", wall_s},
                {"steps_per_second", wall_s > 0.0 ? s.steps / wall_s : 0.0}});
  } else {
    std::cout << "drive: " << s.steps << " steps (" << s.conditions << "), " << s.distance_m / 1000.0
              << " km, total reward " << s.total_reward << ", lane changes " << s.driver_lane_changes
              << (s.collided ? ", COLLIDED" : ", no collision")
              << (s.terminated ? ", episode ended early" : "") << "; log " << o.out << std::endl;
  }
  return s.collided ? exit_failure : exit_ok;
}

command_runner setup_drive(CLI::App& app) {
  auto o = std::make_shared<drive_options>();
  app.footer(
      "Lets the reference driver drive one episode and writes it as a demonstration log (CSV, one row\n"
      "per 20 ms step, written atomically). Exit 1 if the car collided. See docs/sim-reference-driver.md.");
  app.add_option("--track", o->track, "built-in track")
      ->type_name("NAME")
      ->check(one_of(sim::builtin_track_names()))
      ->capture_default_str();
  app.add_option("--seed", o->seed, "episode seed (traffic, leader profile, random conditions)")
      ->type_name("N")
      ->check(whole_number())
      ->capture_default_str();
  app.add_option("--weather", o->weather, "sky; random = drawn from the seed")
      ->type_name("W")
      ->check(one_of({"clear", "rain", "fog", "random"}))
      ->capture_default_str();
  app.add_option("--traffic", o->traffic, "traffic cars")
      ->type_name("N")
      ->check(integer_in(0, 64))
      ->capture_default_str();
  app.add_option("--delay", o->delay, "actuation delay in 20 ms steps")
      ->type_name("STEPS")
      ->check(integer_in(0, sim::max_actuation_delay_steps))
      ->capture_default_str();
  app.add_option("--cut-ins", o->cut_ins, "sudden lane changes per traffic car per minute")
      ->type_name("PER_MIN")
      ->check(real_in(0.0, 60.0))
      ->capture_default_str();
  app.add_option("--steps", o->steps, "control steps of 20 ms")
      ->type_name("N")
      ->check(integer_in(1, 100'000'000))
      ->capture_default_str();
  app.add_option("--out", o->out, "the demonstration log")
      ->type_name("FILE")
      ->check(not_empty())
      ->capture_default_str();
  app.add_flag("--quiet", o->quiet, "no progress lines (on stderr)");
  app.add_flag("--json", o->json, "print the summary as one JSON document on stdout");
  return [o] { return run_drive(*o); };
}

const command_registration registration{
    {"drive", "let the reference driver drive and log a demonstration (CSV)", setup_drive}};

}  // namespace
}  // namespace cpsdrive::cli
