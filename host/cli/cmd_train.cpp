// `cpsdrive train`: Double DQN (or plain DQN) on the platoon task through either back end, the paper's
// Algorithm 1 (host/rl trainer over the platoon vector env). Writes into --out: the accelerator's
// weight image (weights.img), the back end's whole state (backend.state), one row per finished
// episode (episodes.csv), the progress samples (progress.csv) and a summary (train.json). See
// docs/training.md.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/rl_options.hpp"
#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/host/rl/demonstrations.hpp"
#include "cpsdrive/host/rl/kernel_networks.hpp"
#include "cpsdrive/host/rl/platoon_vector_env.hpp"
#include "cpsdrive/host/rl/trainer.hpp"
#include "cpsdrive/host/rl/weight_image_io.hpp"

namespace cpsdrive::cli {
namespace {

struct train_cli {
  std::string backend = "float";
  std::string algo = "ddqn";
  std::string weather = "random";
  driving_task_options task;
  std::uint64_t steps = 2'000'000;
  std::size_t envs = 8;
  std::size_t threads = 1;
  std::uint64_t seed = 0;
  double lr = 5e-4;
  double lr_end_fraction = 1.0;
  std::size_t batch = 64;
  std::size_t buffer = 200'000;
  std::uint64_t learning_starts = 20'000;
  std::uint64_t train_freq = 4;
  int gradient_steps = 1;
  double gamma = 0.99;
  int n_step = 3;
  double tau = 0.005;
  std::uint64_t target_interval = 1;
  std::string target_clock = "gradient";
  double eps_start = 1.0;
  double eps_end = 0.02;
  double eps_fraction = 0.2;
  bool per = false;
  std::string loss = "huber";
  double clip = 10.0;
  std::string demos;
  std::uint64_t pretrain_steps = 0;
  double demo_fraction = 0.25;
  double reward_scale = 0.01;
  double margin = 0.8;
  double margin_weight = 1.0;
  std::string out = "train-out";
  bool quiet = false;
  bool json = false;
};

rl::trainer_config trainer_config_of(const train_cli& c, rl::backend_kind backend) {
  rl::trainer_config t;
  t.total_timesteps = c.steps;
  t.learning_starts = c.learning_starts;
  t.train_frequency = c.train_freq;
  t.gradient_steps = static_cast<unsigned>(c.gradient_steps);
  t.batch_size = c.batch;
  t.buffer_size = c.buffer;
  t.gamma = c.gamma;
  t.n_step = static_cast<unsigned>(c.n_step);
  t.target_update_interval = c.target_interval;
  t.target_update_clock =
      c.target_clock == "env" ? rl::target_clock::env_steps : rl::target_clock::gradient_steps;
  t.tau = c.tau;
  t.exploration_initial_eps = c.eps_start;
  t.exploration_final_eps = c.eps_end;
  t.exploration_fraction = c.eps_fraction;
  t.prioritized = c.per;
  t.train.target = c.algo == "dqn" ? rl::td_target::dqn : rl::td_target::double_dqn;
  t.train.loss = c.loss == "mse" ? rl::td_loss::mse : rl::td_loss::huber;
  t.train.learning_rate = static_cast<float>(c.lr);
  t.train.max_grad_norm = static_cast<float>(c.clip);
  t.learning_rate_end_fraction = c.lr_end_fraction;
  t.seed = c.seed;
  t.reward_scale = c.reward_scale;
  t.pretrain_steps = c.demos.empty() ? 0 : c.pretrain_steps;
  t.demo_fraction = c.demos.empty() ? 0.0 : c.demo_fraction;
  t.train.margin = static_cast<float>(c.margin);
  t.train.margin_weight = c.demos.empty() ? 0.0f : static_cast<float>(c.margin_weight);
  t.progress_interval = std::max<std::uint64_t>(c.envs, c.steps / 200);
  if (backend == rl::backend_kind::fixed_kernel) {
    // What the kernel fixes (fixed_backend.hpp refuses anything else, by name).
    if (t.train.target != rl::td_target::double_dqn)
      throw usage_error("--backend fixed computes Double DQN only");
    if (t.train.loss != rl::td_loss::huber)
      throw usage_error("--backend fixed has the Huber loss (fixed at synthesis)");
    if (t.n_step > 1) {
      // Truncated episodes give n-step returns with gamma^k, k < n: the kernel takes one discount.
      throw usage_error("--backend fixed takes one discount per batch: use --n-step 1");
    }
    if (c.batch > 64) throw usage_error("--backend fixed takes batches of at most 64");
    t.train.max_grad_norm = 0.0f;  // the kernel does not clip
  }
  return t;
}

std::string describe_progress(const rl::train_progress& p, std::uint64_t total) {
  std::ostringstream s;
  const double eta =
      p.steps_per_second > 0 ? static_cast<double>(total - p.env_steps) / p.steps_per_second : 0.0;
  s << "train: " << p.env_steps << "/" << total << " steps (" << (total ? 100 * p.env_steps / total : 100)
    << "%), " << static_cast<long long>(p.steps_per_second) << " steps/s, ETA "
    << static_cast<long long>(std::round(eta)) << " s, epsilon " << std::fixed << std::setprecision(3)
    << p.epsilon << ", return " << std::setprecision(1) << p.recent_mean_return
    << " (last 100 episodes), episodes " << p.episodes << ", loss " << std::setprecision(4) << p.td_loss
    << ", mean Q " << std::setprecision(2) << p.q_mean;
  return s.str();
}

int run_train(train_cli& c) {
  rl::network_options net;
  net.network = parse_network(c.task.network);
  net.backend = parse_backend(c.backend);
  net.seed = c.seed;
  net.adam = true;
  const rl::trainer_config tc = trainer_config_of(c, net.backend);
  sim::env_config env_config = c.task.env_config(sim::weather::clear);
  if (c.weather == "random") {
    env_config.world.conditions.random_weather = true;
  } else {
    env_config.world.conditions.fixed_weather = *sim::parse_weather(c.weather);
  }

  // Refuse an unusable output folder before hours of training, not after.
  const std::filesystem::path out(c.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out))
    throw std::runtime_error("--out '" + c.out + "': cannot create the folder");

  // Demonstrations into their own buffer (read and checked before any training starts).
  std::unique_ptr<rl::replay_buffer> demo_buffer;
  rl::trainer_config tc_run = tc;
  if (!c.demos.empty()) {
    const rl::demonstration_set set = rl::read_demonstrations(c.demos);
    demo_buffer = std::make_unique<rl::replay_buffer>(
        rl::replay_config{set.transitions(), rl::network_inputs(net.network), false, 0.6, 1e-6, c.seed + 7});
    rl::fill_demonstration_buffer(set, env_config.actions, static_cast<float>(c.gamma),
                                  static_cast<float>(c.reward_scale), *demo_buffer);
    tc_run.demonstrations = demo_buffer.get();
    if (!c.quiet) {
      std::cerr << "train: " << set.transitions() << " demonstration steps from " << c.demos << ", "
                << tc.pretrain_steps << " pre-training steps" << std::endl;
    }
  }
  std::unique_ptr<rl::q_backend> backend = rl::make_network(net);
  rl::platoon_vector_env env(env_config, c.envs, c.threads);
  std::ostringstream episodes_csv, progress_csv;
  episodes_csv << "episode,env_steps,seed,total_reward,steps,collision,off_road,truncated,mean_speed_mps\n";
  progress_csv
      << "env_steps,gradient_steps,episodes,epsilon,recent_mean_return,steps_per_second,td_loss,q_mean\n";
  std::uint64_t episode = 0;
  rl::train_progress last;
  rl::trainer_hooks hooks;
  hooks.on_progress = [&](const rl::train_progress& p) {
    last = p;
    for (const rl::platoon_episode_record& e : env.take_finished()) {
      episodes_csv << ++episode << "," << p.env_steps << "," << e.seed << "," << e.total_reward << ","
                   << e.steps << "," << e.collision << "," << e.off_road << "," << e.truncated << ","
                   << e.mean_speed_mps << "\n";
    }
    progress_csv << p.env_steps << "," << p.gradient_steps << "," << p.episodes << "," << p.epsilon << ","
                 << p.recent_mean_return << "," << p.steps_per_second << "," << p.td_loss << "," << p.q_mean
                 << "\n";
    if (!c.quiet) std::cerr << describe_progress(p, c.steps) << std::endl;
  };
  const auto started = std::chrono::steady_clock::now();
  last = rl::train_dqn(*backend, env, tc_run, hooks);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  double conversion_error = 0;
  const std::vector<std::int32_t> image = rl::network_weight_image(*backend, net, &conversion_error);
  rl::write_weight_image_file(out / "weights.img", image);
  base::write_file_atomically(out / "backend.state", backend->serialize(), "train backend state");
  base::write_file_atomically(out / "episodes.csv", episodes_csv.str(), "train episodes.csv");
  base::write_file_atomically(out / "progress.csv", progress_csv.str(), "train progress.csv");
  const nlohmann::json summary{
      {"command", "train"},
      {"network", c.task.network},
      {"backend", c.backend},
      {"algo", c.algo},
      {"weather", c.weather},
      {"env_steps", last.env_steps},
      {"gradient_steps", last.gradient_steps},
      {"episodes", last.episodes},
      {"recent_mean_return", last.recent_mean_return},
      {"wall_seconds", wall_s},
      {"steps_per_second", wall_s > 0 ? static_cast<double>(last.env_steps) / wall_s : 0.0},
      {"weight_conversion_max_error", conversion_error},
      {"weights", (out / "weights.img").string()},
      {"config", tc.describe()}};
  base::write_file_atomically(out / "train.json", summary.dump(2) + "\n", "train train.json");
  if (c.json) {
    print_json(summary);
  } else {
    std::cout << "train: " << last.env_steps << " steps in " << std::fixed << std::setprecision(1) << wall_s
              << " s (" << static_cast<long long>(summary["steps_per_second"].get<double>()) << " steps/s), "
              << last.episodes << " episodes, recent return " << last.recent_mean_return << "; weights "
              << (out / "weights.img").string() << " (float to kernel conversion max error "
              << std::setprecision(7) << conversion_error << ")" << std::endl;
  }
  return exit_ok;
}

command_runner setup_train(CLI::App& app) {
  auto c = std::make_shared<train_cli>();
  option_set opts(app);
  opts.footer(
      "Trains the driving controller (Double DQN by default) on the platoon task and writes into --out:\n"
      "weights.img (the accelerator's weight image), backend.state, episodes.csv, progress.csv, train.json.\n"
      "See docs/training.md.");
  network_option(opts, c->task.network);
  backend_option(opts, c->backend);
  opts.choice("--algo", c->algo, {"ddqn", "dqn"}, "A",
              "ddqn: Double DQN target (Eqs. 11-12); dqn: max over the target net");
  opts.choice("--weather", c->weather, {"random", "clear", "rain", "fog"}, "W", "random: drawn per episode");
  c->task.add_options(opts);
  opts.whole_number("--steps", c->steps, "N", "environment steps in total (over all envs)");
  opts.integer("--envs", c->envs, 1, 1024, "N", "environments stepped together");
  opts.integer("--threads", c->threads, 1, 64, "N",
               "threads stepping the environments (same results for any count)");
  opts.whole_number("--seed", c->seed, "N", "seed of everything: envs, exploration, replay, initial weights");
  opts.real("--lr", c->lr, 1e-7, 1.0, "LR",
            "learning rate (Adam for float, SGD with momentum 0.9 for fixed)");
  opts.real("--lr-end-fraction", c->lr_end_fraction, 0.0, 1.0, "F",
            "the learning rate falls linearly to F x --lr");
  opts.integer("--batch", c->batch, 1, 4096, "N", "minibatch size");
  opts.integer("--buffer", c->buffer, 1, 100'000'000, "N", "replay buffer capacity (transitions)");
  opts.whole_number("--learning-starts", c->learning_starts, "N",
                    "env steps of random actions before learning");
  opts.whole_number("--train-freq", c->train_freq, "N", "env steps between training rounds");
  opts.integer("--gradient-steps", c->gradient_steps, 1, 100000, "N", "minibatch updates per training round");
  opts.real("--gamma", c->gamma, 0.0, 1.0, "G", "discount");
  opts.integer("--n-step", c->n_step, 1, 100, "N", "n-step returns");
  opts.real("--tau", c->tau, 1e-6, 1.0, "T",
            "target update: target <- T online + (1 - T) target (1 = hard copy)");
  opts.whole_number("--target-interval", c->target_interval, "N",
                    "target update every N steps of --target-clock");
  opts.choice("--target-clock", c->target_clock, {"gradient", "env"}, "C",
              "count gradient steps or env steps");
  opts.real("--eps-start", c->eps_start, 0.0, 1.0, "E", "initial exploration epsilon");
  opts.real("--eps-end", c->eps_end, 0.0, 1.0, "E", "final exploration epsilon");
  opts.real("--eps-fraction", c->eps_fraction, 0.0, 1.0, "F", "fraction of --steps over which epsilon falls");
  opts.flag("--per", c->per, "prioritized replay (proportional)");
  opts.choice("--loss", c->loss, {"huber", "mse"}, "L", "TD loss");
  opts.real("--clip", c->clip, 0.0, 1e9, "NORM", "clip the gradient's global norm (0 = off; float only)");
  opts.real("--reward-scale", c->reward_scale, 1e-6, 1e3, "S",
            "the learner's rewards are the env's x S: Q-values of a few units fit the kernel's formats");
  opts.text("--demos", c->demos, "FILE",
            "demonstrations (cpsdrive record): DQfD pre-training and a share of each batch");
  opts.whole_number("--pretrain-steps", c->pretrain_steps, "N",
                    "gradient steps on the demonstrations alone first");
  opts.real("--demo-fraction", c->demo_fraction, 0.0, 0.99, "F",
            "share of each minibatch from the demonstrations");
  opts.real("--margin", c->margin, 0.0, 1.99, "M", "DQfD's margin l(a_E, a) for a != a_E");
  opts.real("--margin-weight", c->margin_weight, 0.0, 1.99, "L",
            "weight of the large-margin loss (0 = TD only)");
  opts.text("--out", c->out, "DIR", "output folder, created if missing");
  opts.flag("--quiet", c->quiet, "no progress lines (on stderr)");
  opts.flag("--json", c->json, "print the summary as one JSON document on stdout");
  return [c] { return run_train(*c); };
}

const command_registration registration{
    {"train", "train the DDQN driving controller (float or fixed-point back end)", setup_train}};

}  // namespace
}  // namespace cpsdrive::cli
