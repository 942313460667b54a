// `cpsdrive train`: Double DQN (or plain DQN) on the platoon task through either back end, the paper's
// Algorithm 1 (host/rl trainer over the platoon vector env). Writes into --out: the accelerator's
// weight image (weights.img), the back end's whole state (backend.state), one row per finished
// episode (episodes.csv), the progress samples (progress.csv) and a summary (train.json). See
// docs/training.md.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/rl_options.hpp"
#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/base/read_file.hpp"
#include "cpsdrive/host/rl/byte_io.hpp"
#include "cpsdrive/host/rl/demonstrations.hpp"
#include "cpsdrive/host/rl/driving_evaluation.hpp"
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
  std::uint64_t steps = 10'000'000;
  std::size_t envs = 8;
  std::size_t threads = 1;
  std::uint64_t seed = 0;
  double lr = 1e-4;
  double lr_end_fraction = 0.1;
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
  double eps_fraction = 0.05;
  bool per = false;
  std::string loss = "huber";
  double clip = 10.0;
  std::string demos;
  std::uint64_t pretrain_steps = 0;
  double demo_fraction = 0.25;
  double reward_scale = 0.01;
  double margin = 0.8;
  double margin_weight = 1.0;
  std::uint64_t eval_every = 250'000;  // validation every N env steps (0 = none: the last network is kept)
  int eval_episodes = 20;              // per weather
  int eval_q_episodes = 2;             // per weather, for the overestimation measure
  std::uint64_t eval_seed_base = 2'000'000;
  int final_candidates = 5;            // the best periodic validations kept for the final selection
  int final_episodes = 100;            // per weather, in the final selection
  std::uint64_t checkpoint_every = 0;  // env steps (0 = only when interrupted)
  std::string resume;
  std::string config;
  std::string out = "train-out";
  bool quiet = false;
  bool json = false;
};

// The settings that do not change what is trained (where it goes, how it is shown, how it is run):
// left out of the resume check, so a run may be resumed into another folder or with more threads.
const std::vector<std::string> presentation_settings{"out",   "quiet", "json", "threads", "checkpoint-every",
                                                     "resume"};

// The final selection's seeds: eval_seed_base + this onwards, apart from the periodic validation's.
constexpr std::uint64_t final_seed_offset = 500'000;

// Set by SIGINT / SIGTERM; the trainer reads it once per step.
std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) {
  interrupted.store(true, std::memory_order_relaxed);
}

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
  t.eval_interval = c.eval_every;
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

// Validation: fewer collisions first, then the closer behaviour (the issue's two bars).
struct validation_score {
  double collision_rate = 2.0;  // worse than any real one
  double behaviour_similarity = 0.0;
  bool better_than(const validation_score& o) const {
    return collision_rate < o.collision_rate ||
           (collision_rate == o.collision_rate && behaviour_similarity > o.behaviour_similarity);
  }
};

// A network kept for the final selection: its periodic validation, its weights.
struct candidate {
  validation_score score;
  std::uint64_t env_steps = 0;
  std::string metrics;  // JSON of its periodic validation
  std::vector<std::int32_t> image;
};

// What the command itself accumulates (logs, the best networks so far): carried in the checkpoint.
struct run_logs {
  std::string settings;  // effective_config without presentation_settings: a resume must match it
  std::ostringstream episodes_csv, progress_csv, validation_csv;
  std::uint64_t episode = 0;
  std::vector<candidate> candidates;  // the best few periodic validations, best first

  // Keeps `c` if it is among the `keep` best (an equal score keeps the earlier network).
  bool offer(candidate c, std::size_t keep) {
    auto at = std::find_if(candidates.begin(), candidates.end(),
                           [&](const candidate& k) { return c.score.better_than(k.score); });
    if (static_cast<std::size_t>(at - candidates.begin()) >= keep) return false;
    const bool first = at == candidates.begin();
    candidates.insert(at, std::move(c));
    if (candidates.size() > keep) candidates.pop_back();
    return first;
  }

  std::string save() const {
    rl::byte_writer w("trainlog", 2);
    w.put_text(settings);
    w.put_text(episodes_csv.str());
    w.put_text(progress_csv.str());
    w.put_text(validation_csv.str());
    w.put(episode);
    w.put(static_cast<std::uint64_t>(candidates.size()));
    for (const candidate& k : candidates) {
      w.put(k.score.collision_rate);
      w.put(k.score.behaviour_similarity);
      w.put(k.env_steps);
      w.put_text(k.metrics);
      w.put_array(k.image.data(), k.image.size());
    }
    return w.finish();
  }
  void restore(const std::string& bytes, const std::string& checkpoint) {
    constexpr std::size_t max_log_bytes = std::size_t{1} << 36;
    rl::byte_reader r(bytes, "trainlog", 2, "checkpoint '" + checkpoint + "' (the command's logs)");
    const std::string saved = r.get_text("settings", max_log_bytes);
    if (saved != settings) {
      throw usage_error("--resume '" + checkpoint +
                        "': written with other settings: " + rl::first_setting_difference(saved, settings));
    }
    episodes_csv.str(r.get_text("episodes.csv", max_log_bytes));
    episodes_csv.seekp(0, std::ios::end);
    progress_csv.str(r.get_text("progress.csv", max_log_bytes));
    progress_csv.seekp(0, std::ios::end);
    validation_csv.str(r.get_text("validation.csv", max_log_bytes));
    validation_csv.seekp(0, std::ios::end);
    episode = r.get<std::uint64_t>("episode count");
    const auto n = r.get<std::uint64_t>("candidate count");
    r.expect(n <= 1000, "an impossible candidate count");
    candidates.clear();
    for (std::uint64_t i = 0; i < n; ++i) {
      candidate k;
      k.score.collision_rate = r.get<double>("candidate collision rate");
      k.score.behaviour_similarity = r.get<double>("candidate behaviour similarity");
      k.env_steps = r.get<std::uint64_t>("candidate step");
      k.metrics = r.get_text("candidate metrics", max_log_bytes);
      k.image = r.get_vector<std::int32_t>(std::size_t{1} << 24, "candidate weights");
      candidates.push_back(std::move(k));
    }
    r.finish();
  }
};

int run_train(train_cli& c, const CLI::App& app) {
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
  std::string resume_bytes;
  if (!c.resume.empty()) resume_bytes = base::read_file(c.resume, "--resume '" + c.resume + "'");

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
  run_logs logs;
  logs.settings = effective_config(app, presentation_settings);
  logs.episodes_csv
      << "episode,env_steps,seed,total_reward,steps,collision,off_road,truncated,mean_speed_mps\n";
  logs.progress_csv
      << "env_steps,gradient_steps,episodes,epsilon,recent_mean_return,steps_per_second,td_loss,q_mean\n";
  logs.validation_csv << "env_steps,collision_rate,behaviour_similarity,speed_ratio,speed_std,total_reward,"
                         "timesteps,mean_predicted_q,mean_discounted_return,overestimation,collision_clear,"
                         "collision_rain,collision_fog\n";
  logs.validation_csv << std::setprecision(9);

  const std::vector<sim::weather> skies{sim::weather::clear, sim::weather::rain, sim::weather::fog};
  const rl::env_of_weather env_of = [&c](sim::weather sky) { return c.task.env_config(sky); };
  rl::trainer_hooks hooks;
  hooks.on_progress = [&](const rl::train_progress& p) {
    for (const rl::platoon_episode_record& e : env.take_finished()) {
      logs.episodes_csv << ++logs.episode << "," << p.env_steps << "," << e.seed << "," << e.total_reward
                        << "," << e.steps << "," << e.collision << "," << e.off_road << "," << e.truncated
                        << "," << e.mean_speed_mps << "\n";
    }
    logs.progress_csv << p.env_steps << "," << p.gradient_steps << "," << p.episodes << "," << p.epsilon
                      << "," << p.recent_mean_return << "," << p.steps_per_second << "," << p.td_loss << ","
                      << p.q_mean << "\n";
    if (!c.quiet) std::cerr << describe_progress(p, c.steps) << std::endl;
  };
  hooks.on_eval = [&](const rl::train_progress& p) {
    // The greedy network on validation seeds (neither the training's nor eval's): the best is kept.
    const rl::weathers_evaluation v = rl::evaluate_weathers(env_of, skies, c.eval_episodes, c.eval_seed_base,
                                                            rl::greedy_driving_policy(*backend));
    const rl::q_accuracy q = rl::measure_q_accuracy(*backend, env_of, skies, c.eval_q_episodes,
                                                    c.eval_seed_base, c.gamma, c.reward_scale);
    const sim::aggregate_summary& a = v.all;
    logs.validation_csv << p.env_steps << "," << a.collision_rate << "," << a.behaviour_similarity.mean << ","
                        << a.speed_ratio.mean << "," << a.speed_std_mps.mean << "," << a.total_reward.mean
                        << "," << a.timesteps.mean << "," << q.mean_predicted_q << ","
                        << q.mean_discounted_return << "," << q.overestimation() << ","
                        << v.per_weather[0].collision_rate << "," << v.per_weather[1].collision_rate << ","
                        << v.per_weather[2].collision_rate << "\n";
    const validation_score score{a.collision_rate, a.behaviour_similarity.mean};
    const bool best = logs.offer({score, p.env_steps,
                                  nlohmann::json{{"env_steps", p.env_steps},
                                                 {"collision_rate", a.collision_rate},
                                                 {"behaviour_similarity", a.behaviour_similarity.mean},
                                                 {"speed_ratio", a.speed_ratio.mean},
                                                 {"total_reward", a.total_reward.mean},
                                                 {"overestimation", q.overestimation()}}
                                      .dump(),
                                  rl::network_weight_image(*backend, net)},
                                 static_cast<std::size_t>(c.final_candidates));
    if (!c.quiet) {
      std::cerr << "validate: " << p.env_steps << " steps: collision rate " << std::fixed
                << std::setprecision(3) << a.collision_rate << ", behaviour similarity "
                << a.behaviour_similarity.mean << ", speed " << a.speed_ratio.mean
                << " x the master's, overestimation " << std::setprecision(2) << q.overestimation()
                << (best ? " (best so far)" : "") << std::endl;
    }
    return false;
  };

  rl::dqn_trainer trainer(*backend, env, tc_run, hooks);
  if (!c.resume.empty()) {
    logs.restore(trainer.restore_checkpoint(resume_bytes), c.resume);
    if (!c.quiet) {
      std::cerr << "train: resumed from " << c.resume << " at " << trainer.progress().env_steps << " steps"
                << std::endl;
    }
  }
  const auto write_checkpoint = [&] {
    base::write_file_atomically(out / "checkpoint.bin", trainer.save_checkpoint(logs.save()),
                                "train checkpoint");
  };

  // Ctrl-C (or a scheduler's SIGTERM) ends the run at the next step with a checkpoint to resume from.
  interrupted.store(false);
  const auto old_int = std::signal(SIGINT, on_interrupt);
  const auto old_term = std::signal(SIGTERM, on_interrupt);
  const auto started = std::chrono::steady_clock::now();
  while (!trainer.finished() && !interrupted.load()) {
    const std::uint64_t at = trainer.progress().env_steps;
    const std::uint64_t until = c.checkpoint_every > 0 ? (at / c.checkpoint_every + 1) * c.checkpoint_every
                                                       : std::numeric_limits<std::uint64_t>::max();
    trainer.run(until, &interrupted);
    if (c.checkpoint_every > 0 && !trainer.finished() && !interrupted.load()) write_checkpoint();
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  const rl::train_progress last = trainer.progress();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (interrupted.load()) {
    write_checkpoint();
    std::cerr << "train: interrupted at " << last.env_steps << " steps; resume with --resume "
              << (out / "checkpoint.bin").string() << std::endl;
    return 130;  // 128 + SIGINT, as a shell reports an interrupted command
  }

  double conversion_error = 0;
  const std::vector<std::int32_t> final_image = rl::network_weight_image(*backend, net, &conversion_error);
  // The final selection: the best few periodic validations again, on more (and other) seeds; the best
  // of them is weights.img. Without validation, the last network.
  const bool validated = !logs.candidates.empty();
  nlohmann::json selection = nlohmann::json::array();
  std::size_t chosen = 0;
  if (validated) {
    validation_score best_final;
    for (std::size_t k = 0; k < logs.candidates.size(); ++k) {
      const candidate& cand = logs.candidates[k];
      const std::unique_ptr<rl::q_backend> network = rl::network_from_image(
          net, cand.image, "candidate at " + std::to_string(cand.env_steps) + " steps");
      const rl::weathers_evaluation v =
          rl::evaluate_weathers(env_of, skies, c.final_episodes, c.eval_seed_base + final_seed_offset,
                                rl::greedy_driving_policy(*network));
      const validation_score score{v.all.collision_rate, v.all.behaviour_similarity.mean};
      if (score.better_than(best_final)) {
        best_final = score;
        chosen = k;
      }
      selection.push_back({{"env_steps", cand.env_steps},
                           {"validation", nlohmann::json::parse(cand.metrics)},
                           {"final_collision_rate", v.all.collision_rate},
                           {"final_behaviour_similarity", v.all.behaviour_similarity.mean},
                           {"final_speed_ratio", v.all.speed_ratio.mean},
                           {"final_total_reward", v.all.total_reward.mean}});
      if (!c.quiet) {
        std::cerr << "select: the network of " << cand.env_steps << " steps on " << c.final_episodes
                  << " episodes per weather: collision rate " << std::fixed << std::setprecision(3)
                  << v.all.collision_rate << ", behaviour similarity " << v.all.behaviour_similarity.mean
                  << std::endl;
      }
    }
    selection[chosen]["chosen"] = true;
  }
  rl::write_weight_image_file(out / "weights.img", validated ? logs.candidates[chosen].image : final_image);
  rl::write_weight_image_file(out / "last.img", final_image);
  base::write_file_atomically(out / "backend.state", backend->serialize(), "train backend state");
  base::write_file_atomically(out / "episodes.csv", logs.episodes_csv.str(), "train episodes.csv");
  base::write_file_atomically(out / "progress.csv", logs.progress_csv.str(), "train progress.csv");
  base::write_file_atomically(out / "validation.csv", logs.validation_csv.str(), "train validation.csv");
  base::write_file_atomically(out / "config.toml", effective_config(app, {"out", "resume", "quiet", "json"}),
                              "train config.toml");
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
      {"weights_are", validated ? "best validated" : "last"},
      {"best_validation", validated ? selection[chosen] : nlohmann::json()},
      {"selection", selection},
      {"reward_scale", c.reward_scale},
      {"gamma", c.gamma},
      {"action_levels",
       {{"steer", c.task.actions.steer},
        {"brake", c.task.actions.brake},
        {"hold_throttle", c.task.actions.hold_throttle},
        {"accel_throttle", c.task.actions.accel_throttle}}},
      {"config", tc.describe()}};
  base::write_file_atomically(out / "train.json", summary.dump(2) + "\n", "train train.json");
  if (c.json) {
    print_json(summary);
  } else {
    std::cout << "train: " << last.env_steps << " steps in " << std::fixed << std::setprecision(1) << wall_s
              << " s (" << static_cast<long long>(summary["steps_per_second"].get<double>()) << " steps/s), "
              << last.episodes << " episodes, recent return " << last.recent_mean_return << "; weights "
              << (out / "weights.img").string() << " ("
              << (validated ? "the best validation, at " + std::to_string(logs.candidates[chosen].env_steps) +
                                  " steps"
                            : std::string("the last network"))
              << "; float to kernel conversion max error " << std::setprecision(7) << conversion_error << ")"
              << std::endl;
  }
  return exit_ok;
}

command_runner setup_train(CLI::App& app) {
  auto c = std::make_shared<train_cli>();
  option_set opts(app);
  opts.footer(
      "Trains the driving controller (Double DQN by default) on the platoon task and writes into --out:\n"
      "weights.img (the accelerator's weight image: the best validated network), last.img (the last one),\n"
      "backend.state, episodes.csv, progress.csv, validation.csv, config.toml, train.json.\n"
      "Ctrl-C stops at the next step and writes DIR/checkpoint.bin; --resume continues bit-identically.\n"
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
            "learning rate (Adam for float; SGD with momentum 0.9 for fixed, which needs about --lr 0.01)");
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
  opts.whole_number(
      "--eval-every", c->eval_every, "N",
      "validate the greedy network every N env steps and keep the best as weights.img (0 = off)");
  opts.integer("--eval-episodes", c->eval_episodes, 1, 100000, "N", "validation episodes per weather");
  opts.integer("--eval-q-episodes", c->eval_q_episodes, 0, 100000, "N",
               "validation episodes per weather for the overestimation measure");
  opts.whole_number("--eval-seed-base", c->eval_seed_base, "N", "first validation seed");
  opts.integer(
      "--select-candidates", c->final_candidates, 1, 100, "N",
      "the best N validated networks are validated again at the end; the best of them is weights.img");
  opts.integer("--select-episodes", c->final_episodes, 1, 100000, "N",
               "episodes per weather of that final validation (its own seeds)");
  opts.whole_number("--checkpoint-every", c->checkpoint_every, "N",
                    "write DIR/checkpoint.bin every N env steps (0 = only when interrupted)");
  opts.text("--resume", c->resume, "FILE", "continue the run of this checkpoint (the same settings)");
  opts.config_file(c->config);
  opts.text("--out", c->out, "DIR", "output folder, created if missing");
  opts.flag("--quiet", c->quiet, "no progress lines (on stderr)");
  opts.flag("--json", c->json, "print the summary as one JSON document on stdout");
  return [c, &app] { return run_train(*c, app); };
}

const command_registration registration{
    {"train", "train the DDQN driving controller (float or fixed-point back end)", setup_train}};

}  // namespace
}  // namespace cpsdrive::cli
