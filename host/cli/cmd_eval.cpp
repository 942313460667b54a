// `cpsdrive eval`: a DDQN policy (a weight image, or an untrained network) driven greedily over N
// episodes per weather, measured by the paper's metrics beside the reference driver on the same seeds
// (sim/ evaluate_policy; docs/training.md).
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/progress.hpp"
#include "cli/rl_options.hpp"
#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/host/rl/driving_evaluation.hpp"
#include "cpsdrive/host/rl/kernel_networks.hpp"
#include "cpsdrive/sim/evaluation.hpp"
#include "cpsdrive/sim/metrics.hpp"

namespace cpsdrive::cli {
namespace {

struct eval_options {
  std::string weights;
  // "ddqn": the network's greedy policy; "reference-discrete": the reference driver's controls
  // rounded to the nearest of the nine actions, driven in closed loop (the best a nine-action copy of
  // the reference driver can score: the ceiling of behaviour similarity for any DDQN here).
  std::string policy = "ddqn";
  std::uint64_t untrained_seed = 0;
  bool untrained = false;
  std::string backend = "float";
  int episodes = 100;
  std::string weathers = "clear,rain,fog";
  std::uint64_t seed_base = 1'000'000;  // far from the training seeds (0, 1, 2, ... per env stream)
  driving_task_options task;
  bool no_reference = false;
  int q_episodes = 20;         // per weather, for the overestimation measure
  double gamma = 0.99;         // its discount (the training's)
  double reward_scale = 0.01;  // the training's: Q-values are in its scaled units
  std::string csv;
  std::string config;  // a [train] config.toml: the run's task, network, gamma and reward scale
  bool quiet = false;
  bool json = false;
};

// The keys of one metrics object in --json (the names, units in the names).
nlohmann::json metrics_json(const sim::aggregate_summary& a) {
  // Means (the paper's metrics) and, with "_sd", their standard deviation across episodes.
  return {{"episodes", a.episodes},
          {"behaviour_similarity_sd", a.behaviour_similarity.std_dev},
          {"distance_m_sd", a.distance_m.std_dev},
          {"speed_std_sd", a.speed_std_mps.std_dev},
          {"total_reward_sd", a.total_reward.std_dev},
          {"timesteps_sd", a.timesteps.std_dev},
          {"mean_speed_mps_sd", a.mean_speed_mps.std_dev},
          {"collision_rate", a.collision_rate},
          {"behaviour_similarity", a.behaviour_similarity.mean},
          {"distance_m", a.distance_m.mean},
          {"speed_std", a.speed_std_mps.mean},
          {"total_reward", a.total_reward.mean},
          {"timesteps", a.timesteps.mean},
          {"mean_speed_mps", a.mean_speed_mps.mean},
          {"mean_leader_speed_mps", a.mean_leader_speed_mps.mean},
          {"speed_ratio", a.speed_ratio.mean},
          {"speed_ratio_sd", a.speed_ratio.std_dev},
          {"mean_time_headway_s", a.mean_time_headway_s.mean},
          {"mean_lane_centre_error_m", a.mean_lane_centre_error_m.mean}};
}

struct policy_results : rl::weathers_evaluation {
  std::string label;  // the table's column heading
};

// {"truncated": n, "leader": n, "traffic": n, "off-road": n}: every key, zero counts included.
nlohmann::json ends_json(const std::map<std::string, int>& counts) {
  nlohmann::json j = {{"truncated", 0}, {"leader", 0}, {"traffic", 0}, {"off-road", 0}};
  for (const auto& [end, n] : counts) j[end] = n;
  return j;
}

rl::env_of_weather env_of(const eval_options& o) {
  return [&o](sim::weather sky) { return o.task.env_config(sky); };
}

template <class Policy>
policy_results evaluate(const eval_options& o, const std::vector<sim::weather>& skies, const Policy& policy,
                        const std::string& who) {
  progress_line progress("eval (" + who + "):", "episodes");
  policy_results out;
  static_cast<rl::weathers_evaluation&>(out) = rl::evaluate_weathers(
      env_of(o), skies, o.episodes, o.seed_base, policy, [&](std::int64_t done, std::int64_t total) {
        if (!o.quiet) progress.update(done, total);
      });
  out.label = who;
  return out;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

void print_table(const std::vector<sim::weather>& skies, const policy_results& agent,
                 const policy_results* ref) {
  struct row {
    const char* name;
    double sim::aggregate_summary::*plain = nullptr;
    sim::stat_summary sim::aggregate_summary::*stat = nullptr;
    int digits;
  };
  const std::vector<row> rows{
      {"collision rate", &sim::aggregate_summary::collision_rate, nullptr, 3},
      {"behaviour similarity", nullptr, &sim::aggregate_summary::behaviour_similarity, 3},
      {"distance (m)", nullptr, &sim::aggregate_summary::distance_m, 0},
      {"mean speed (m/s)", nullptr, &sim::aggregate_summary::mean_speed_mps, 2},
      {"master car (m/s)", nullptr, &sim::aggregate_summary::mean_leader_speed_mps, 2},
      {"speed / master's", nullptr, &sim::aggregate_summary::speed_ratio, 3},
      {"speed std (m/s)", nullptr, &sim::aggregate_summary::speed_std_mps, 3},
      {"total reward", nullptr, &sim::aggregate_summary::total_reward, 1},
      {"timesteps", nullptr, &sim::aggregate_summary::timesteps, 0}};
  const auto value = [](const sim::aggregate_summary& a, const row& r) {
    return r.plain ? a.*(r.plain) : (a.*(r.stat)).mean;
  };
  // Columns as wide as their longest heading ("clear DDQN", "rain ref-discrete") plus a space.
  const int w = static_cast<int>(agent.label.size()) + 7;
  std::cout << std::left << std::setw(22) << "metric";
  for (const sim::weather sky : skies) {
    const std::string n(sim::weather_name(sky));
    std::cout << std::right << std::setw(w) << n + " " + agent.label << (ref ? std::setw(10) : std::setw(0))
              << (ref ? n + " ref" : "");
  }
  std::cout << std::right << std::setw(w) << "all " + agent.label << (ref ? std::setw(10) : std::setw(0))
            << (ref ? "all ref" : "") << "\n";
  for (const row& r : rows) {
    std::cout << std::left << std::setw(22) << r.name << std::right;
    for (std::size_t k = 0; k < skies.size(); ++k) {
      std::cout << std::setw(w) << fixed(value(agent.per_weather[k], r), r.digits);
      if (ref) std::cout << std::setw(10) << fixed(value(ref->per_weather[k], r), r.digits);
    }
    std::cout << std::setw(w) << fixed(value(agent.all, r), r.digits);
    if (ref) std::cout << std::setw(10) << fixed(value(ref->all, r), r.digits);
    std::cout << "\n";
  }
  std::cout << "episodes per weather: " << agent.per_weather.front().episodes << std::endl;
}

std::string episodes_csv(const policy_results& agent, const policy_results* ref) {
  std::ostringstream s;
  s << "policy,seed,conditions,collided,timesteps,total_reward,distance_m,mean_speed_mps,speed_std_mps,"
       "behaviour_similarity,speed_ratio,end\n";
  s << std::setprecision(9);
  const auto rows = [&](const policy_results& p, const char* who) {
    for (const sim::evaluated_episode& e : p.episodes) {
      const sim::episode_summary& m = e.summary;
      s << who << "," << e.seed << ",\"" << e.conditions << "\"," << (m.collided ? 1 : 0) << ","
        << m.timesteps << "," << m.total_reward << "," << m.distance_m << "," << m.mean_speed_mps << ","
        << m.speed_std_mps << "," << m.behaviour_similarity << "," << m.speed_ratio << "," << e.end << "\n";
    }
  };
  rows(agent, agent.label == "DDQN" ? "ddqn" : agent.label.c_str());
  if (ref) rows(*ref, "reference");
  return s.str();
}

// The reference driver rounded to the nine actions: its own instance, reset at every episode's start.
policy_results evaluate_discrete_reference(const eval_options& o, const std::vector<sim::weather>& skies) {
  sim::reference_driver driver{};
  const sim::controls_policy rounded = [&](const sim::platoon_env& e) {
    if (e.sim_world().state().step == 0) driver.reset(e.sim_world());
    const int a = sim::nearest_action(driver.act(e.sim_world()), o.task.actions);
    return sim::action_to_controls(a, o.task.actions);
  };
  return evaluate(o, skies, rounded, "ref-discrete");
}

int run_eval(const eval_options& o) {
  const bool network_policy = o.policy == "ddqn";
  if (network_policy && o.weights.empty() == !o.untrained)
    throw usage_error("give exactly one of --weights FILE and --untrained");
  if (!network_policy && (!o.weights.empty() || o.untrained))
    throw usage_error("--policy " + o.policy + " takes no network (--weights, --untrained)");
  const std::vector<sim::weather> skies = parse_weather_list(o.weathers);
  rl::network_options net;
  net.network = parse_network(o.task.network);
  net.backend = parse_backend(o.backend);
  net.seed = o.untrained_seed;
  std::unique_ptr<rl::q_backend> backend;
  if (network_policy)
    backend = o.untrained ? rl::make_network(net)
                          : rl::network_from_image(net, rl::read_network_image(net.network, o.weights),
                                                   "weight image '" + o.weights + "'");

  const auto started = std::chrono::steady_clock::now();
  policy_results agent;
  if (network_policy) {
    agent = evaluate(o, skies, rl::greedy_driving_policy(*backend), "DDQN");
  } else {
    agent = evaluate_discrete_reference(o, skies);
  }
  std::unique_ptr<policy_results> ref;
  if (!o.no_reference) {
    // The reference driver as the driver: its own instance, reset at every episode's first step.
    sim::reference_driver driver{};
    const sim::controls_policy reference = [&](const sim::platoon_env& e) {
      if (e.sim_world().state().step == 0) driver.reset(e.sim_world());
      return driver.act(e.sim_world());
    };
    ref = std::make_unique<policy_results>(evaluate(o, skies, reference, "reference"));
  }
  const rl::q_accuracy qa = backend && o.q_episodes > 0
                                ? rl::measure_q_accuracy(*backend, env_of(o), skies, o.q_episodes,
                                                         o.seed_base, o.gamma, o.reward_scale)
                                : rl::q_accuracy{};
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!o.csv.empty()) base::write_file_atomically(o.csv, episodes_csv(agent, ref.get()), "eval --csv");

  if (o.json) {
    nlohmann::json doc = metrics_json(agent.all);
    doc["command"] = "eval";
    doc["policy"] = o.policy;
    doc["weights"] = !network_policy ? ""
                     : o.untrained   ? "untrained:" + std::to_string(o.untrained_seed)
                                     : o.weights;
    doc["network"] = o.task.network;
    doc["backend"] = o.backend;
    doc["seed_base"] = o.seed_base;
    doc["wall_seconds"] = wall_s;
    doc["mean_predicted_q"] = qa.mean_predicted_q;
    doc["mean_discounted_return"] = qa.mean_discounted_return;
    doc["overestimation"] = qa.mean_predicted_q - qa.mean_discounted_return;
    doc["q_samples"] = qa.samples;
    doc["ends"] = ends_json(agent.ends);
    for (std::size_t k = 0; k < skies.size(); ++k) {
      doc[std::string(sim::weather_name(skies[k]))] = metrics_json(agent.per_weather[k]);
      doc[std::string(sim::weather_name(skies[k]))]["ends"] = ends_json(agent.ends_per_weather[k]);
    }
    if (ref) {
      nlohmann::json r = metrics_json(ref->all);
      r["ends"] = ends_json(ref->ends);
      for (std::size_t k = 0; k < skies.size(); ++k) {
        r[std::string(sim::weather_name(skies[k]))] = metrics_json(ref->per_weather[k]);
        r[std::string(sim::weather_name(skies[k]))]["ends"] = ends_json(ref->ends_per_weather[k]);
      }
      doc["reference"] = r;
    }
    print_json(doc);
  } else {
    print_table(skies, agent, ref.get());
    if (qa.samples > 0) {
      std::cout << "predicted Q " << fixed(qa.mean_predicted_q, 2) << " vs discounted return "
                << fixed(qa.mean_discounted_return, 2) << ": overestimation "
                << fixed(qa.mean_predicted_q - qa.mean_discounted_return, 2) << " (" << qa.samples
                << " steps)" << std::endl;
    }
  }
  return exit_ok;
}

command_runner setup_eval(CLI::App& app) {
  auto o = std::make_shared<eval_options>();
  option_set opts(app);
  opts.footer(
      "Drives the policy greedily (argmax Q) for N episodes per weather on seeds SEED_BASE, SEED_BASE+1, "
      "...\n"
      "and the reference driver on the same seeds; prints the paper's metrics side by side.\n"
      "See docs/training.md.");
  opts.choice("--policy", o->policy, {"ddqn", "reference-discrete"}, "P",
              "ddqn: the network's greedy policy; reference-discrete: the reference driver rounded to the "
              "nine actions (the ceiling of a nine-action imitation)");
  opts.text("--weights", o->weights, "FILE",
            "the accelerator's weight image (cpsdrive train writes weights.img)");
  opts.flag("--untrained", o->untrained, "an untrained network (from --init-seed) instead of --weights");
  opts.whole_number("--init-seed", o->untrained_seed, "N", "the untrained network's initial weights");
  network_option(opts, o->task.network);
  backend_option(opts, o->backend);
  opts.integer("--episodes", o->episodes, 1, 1'000'000, "N", "episodes per weather");
  weather_list_option(opts, o->weathers);
  opts.whole_number("--seed-base", o->seed_base, "N",
                    "first episode seed (keep it away from the training seeds)");
  o->task.add_options(opts);
  opts.flag("--no-reference", o->no_reference, "do not evaluate the reference driver beside the policy");
  opts.integer("--q-episodes", o->q_episodes, 0, 1'000'000, "N",
               "episodes per weather for predicted Q against the realized discounted return (0 = skip)");
  opts.real("--gamma", o->gamma, 0.0, 0.9999, "G", "discount of that return (the training's)");
  opts.real("--reward-scale", o->reward_scale, 1e-6, 1e3, "S",
            "the training's reward scale (Q is divided by it)");
  opts.text("--csv", o->csv, "FILE", "also write one row per episode (atomically)");
  opts.config_file(o->config, "train",
                   {"network", "backend", "track", "traffic", "cut-ins", "delay", "max-steps", "steer-level",
                    "hold-throttle", "accel-throttle", "brake-level", "gamma", "reward-scale"});
  opts.flag("--quiet", o->quiet, "no progress lines (on stderr)");
  opts.flag("--json", o->json, "print the metrics as one JSON document on stdout");
  return [o] { return run_eval(*o); };
}

const command_registration registration{
    {"eval", "evaluate a DDQN policy by the paper's metrics beside the reference driver", setup_eval}};

}  // namespace
}  // namespace cpsdrive::cli
