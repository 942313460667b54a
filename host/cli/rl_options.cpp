#include "cli/rl_options.hpp"

#include <algorithm>

namespace cpsdrive::cli {

void network_option(option_set& opts, std::string& value) {
  opts.choice("--network", value, {"default16", "paper12"}, "NET",
              "default16: the accelerator's 16 inputs; paper12: the paper's nine beams, speed, brake, gear");
}

void backend_option(option_set& opts, std::string& value) {
  opts.choice("--backend", value, {"float", "fixed"}, "B",
              "float: Eigen; fixed: the hls kernel in C-simulation (the FPGA's arithmetic)");
}

rl::kernel_network parse_network(const std::string& name) {
  return name == "paper12" ? rl::kernel_network::paper_12 : rl::kernel_network::default_16;
}

rl::backend_kind parse_backend(const std::string& name) {
  return name == "fixed" ? rl::backend_kind::fixed_kernel : rl::backend_kind::float_eigen;
}

namespace {
// "clear,rain" -> {"clear", "rain"} (an empty item stays, so the check can name it).
std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

std::string weather_list_problem(const std::string& text) {
  std::vector<std::string> seen;
  for (const std::string& item : split_commas(text)) {
    if (!sim::parse_weather(item)) {
      std::string why = "expected a comma-separated list of clear, rain, fog; got '";
      why += item;
      why += "'";
      return why;
    }
    if (std::find(seen.begin(), seen.end(), item) != seen.end()) {
      std::string why = "'";
      why += item;
      why += "' is listed twice";
      return why;
    }
    seen.push_back(item);
  }
  return {};
}
}  // namespace

void weather_list_option(option_set& opts, std::string& value) {
  opts.checked_text("--weather", value, "LIST", "comma-separated weathers, e.g. clear,rain,fog",
                    weather_list_problem);
}

// Only called on text weather_list_problem accepted.
std::vector<sim::weather> parse_weather_list(const std::string& text) {
  std::vector<sim::weather> out;
  for (const std::string& item : split_commas(text)) out.push_back(*sim::parse_weather(item));
  return out;
}

void driving_task_options::add_options(option_set& opts) {
  opts.choice("--track", track, sim::builtin_track_names(), "NAME", "built-in track");
  opts.integer("--traffic", traffic, 0, 64, "N", "traffic cars");
  opts.real("--cut-ins", cut_ins, 0.0, 60.0, "PER_MIN", "sudden lane changes per traffic car per minute");
  opts.integer("--delay", delay, 0, sim::max_actuation_delay_steps, "STEPS",
               "actuation delay in 20 ms steps");
  opts.integer("--max-steps", max_steps, 1, 10'000'000, "N",
               "episode length limit in 20 ms steps (truncation)");
  // The nine actions' levels: training and evaluation of one policy must use the same ones.
  opts.real("--steer-level", actions.steer, 0.001, 1.0, "S", "steer of the left and right actions");
  opts.real("--hold-throttle", actions.hold_throttle, 0.0, 1.0, "T", "throttle of the hold actions");
  opts.real("--accel-throttle", actions.accel_throttle, 0.0, 1.0, "T", "throttle of the accelerate actions");
  opts.real("--brake-level", actions.brake, 0.001, 1.0, "B", "brake of the brake actions");
}

sim::observation_layout driving_task_options::layout() const {
  return network == "paper12" ? sim::observation_layout::paper_12 : sim::observation_layout::default_16;
}

sim::env_config driving_task_options::env_config(sim::weather sky) const {
  sim::env_config c;
  c.world.track_name = track;
  c.world.traffic_cars = traffic;
  c.world.conditions.fixed_weather = sky;
  c.world.conditions.sudden_lane_change_per_min = cut_ins;
  c.world.conditions.actuation_delay_steps = delay;
  c.world.max_episode_steps = max_steps;
  c.layout = layout();
  c.actions = actions;
  return c;
}

}  // namespace cpsdrive::cli
