// `cpsdrive record`: the reference driver's conventional driving as demonstrations for training (the
// paper's ten hours: 1.8M steps at 50 Hz), episodes in turn in each weather, labelled with the nearest
// discrete actions, written atomically (host/rl demonstrations.hpp; docs/training.md).
#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/progress.hpp"
#include "cli/rl_options.hpp"
#include "cpsdrive/host/rl/demonstrations.hpp"

namespace cpsdrive::cli {
namespace {

struct record_cli {
  std::uint64_t steps = 1'800'000;
  std::string weathers = "clear,rain,fog";
  std::uint64_t seed = 0;
  driving_task_options task;
  std::string out = "demonstrations.bin";
  bool quiet = false;
  bool json = false;
};

int run_record(const record_cli& c) {
  if (c.steps == 0) throw usage_error("--steps: must be at least 1");
  rl::record_options o;
  o.steps = c.steps;
  o.skies = parse_weather_list(c.weathers);
  o.seed = c.seed;
  progress_line progress("record:", "steps");
  const auto started = std::chrono::steady_clock::now();
  const rl::demonstration_set set = rl::record_demonstrations(
      c.task.env_config(o.skies.front()), o, [&](std::uint64_t done, std::uint64_t total) {
        if (!c.quiet) progress.update(static_cast<std::int64_t>(done), static_cast<std::int64_t>(total));
      });
  rl::write_demonstrations(c.out, set);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::size_t terminated = 0;
  for (const rl::demonstration_episode& e : set.episodes) terminated += e.terminated ? 1 : 0;
  if (c.json) {
    print_json({{"command", "record"},
                {"out", c.out},
                {"transitions", set.transitions()},
                {"episodes", set.episodes.size()},
                {"terminated_episodes", terminated},
                {"hours", static_cast<double>(set.transitions()) * 0.02 / 3600.0},
                {"wall_seconds", wall_s}});
  } else {
    std::cout << "record: " << set.transitions() << " steps ("
              << static_cast<double>(set.transitions()) * 0.02 / 3600.0 << " h) in " << set.episodes.size()
              << " episodes, " << terminated << " ended by a collision or leaving the road, written to "
              << c.out << std::endl;
  }
  return exit_ok;
}

command_runner setup_record(CLI::App& app) {
  auto c = std::make_shared<record_cli>();
  option_set opts(app);
  opts.footer(
      "Records the reference driver as demonstrations for `cpsdrive train --demos FILE`: episodes in turn "
      "in\n"
      "each weather, every step labelled with the nearest of the nine actions. See docs/training.md.");
  opts.whole_number("--steps", c->steps, "N", "steps to record (1800000 = ten hours at 50 Hz)");
  weather_list_option(opts, c->weathers);
  opts.whole_number("--seed", c->seed, "N", "seed of the episodes' seeds");
  c->task.add_options(opts);
  opts.text("--out", c->out, "FILE", "the demonstrations file (written atomically)");
  opts.flag("--quiet", c->quiet, "no progress lines (on stderr)");
  opts.flag("--json", c->json, "print the summary as one JSON document on stdout");
  return [c] { return run_record(*c); };
}

const command_registration registration{
    {"record", "record the reference driver as demonstrations for training", setup_record}};

}  // namespace
}  // namespace cpsdrive::cli
