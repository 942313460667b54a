// cpsdrive::cli options that `cpsdrive train` and `cpsdrive eval` share: the network (the accelerator's
// 16-input default or the paper's 12 inputs), the back end (float or the fixed-point kernel), the
// weather list, and the driving task (track, traffic, cut-ins, actuation delay, episode length, the
// observation layout that goes with the network).
#pragma once

#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cpsdrive/host/rl/kernel_networks.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/platoon_env.hpp"

namespace cpsdrive::cli {

namespace rl = cpsdrive::host::rl;

void network_option(option_set& opts, std::string& value);  // --network default16|paper12
void backend_option(option_set& opts, std::string& value);  // --backend float|fixed
rl::kernel_network parse_network(const std::string& name);
rl::backend_kind parse_backend(const std::string& name);

// --weather for a list: "clear,rain,fog" (each at most once, in the order given).
void weather_list_option(option_set& opts, std::string& value);
std::vector<sim::weather> parse_weather_list(const std::string& text);

struct driving_task_options {
  std::string track = "oval";
  int traffic = 6;
  double cut_ins = 0.5;
  int delay = 0;
  int max_steps = 3000;
  sim::action_levels actions{};
  std::string network = "default16";  // set by the command from its --network (the layout follows it)

  void add_options(option_set& opts);
  sim::observation_layout layout() const;
  // The env of one weather ("random" training draws it per episode: see the train command).
  sim::env_config env_config(sim::weather sky) const;
};

}  // namespace cpsdrive::cli
