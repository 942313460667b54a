// cpsdrive-rl-cartpole: the trainer's algorithm check. Trains Double DQN on CartPole-v1 for each seed,
// evaluates the greedy policy every --eval-interval env steps on 100 held-out episodes, and prints per
// seed the first evaluation that reached the bar (mean >= 475), that checkpoint's return on 100 further
// episodes that took no part in choosing it, the final policy's evaluation and the env steps per second
// (learning included, evaluation excluded). Exit 0 when every seed reached the bar.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpsdrive/base/stdout_check.hpp"
#include "cpsdrive/host/rl/cartpole.hpp"
#include "cpsdrive/host/rl/float_backend.hpp"
#include "cpsdrive/host/rl/trainer.hpp"

namespace rl = cpsdrive::host::rl;

namespace {

struct options {
  std::vector<std::uint64_t> seeds{0, 1, 2};
  std::uint64_t total_timesteps = 100000;
  std::uint64_t eval_interval = 5000;
  unsigned eval_episodes = 100;
  double bar = 475.0;
  std::vector<unsigned> hidden{256, 256};
  bool print_config = false;
  double lr_end_fraction = 1.0;
  bool prioritized = false;
  unsigned n_step = 1;
  bool cleanrl = false;  // --preset cleanrl: CleanRL dqn.py's CartPole defaults, for the speed comparison
};

// A non-empty comma-separated list of non-negative integers (the option named in the error).
std::vector<std::uint64_t> parse_list(const std::string& option, const char* s) {
  const auto bad = [&] {
    return std::invalid_argument(option + ": value '" + s + "' is not a comma-separated list of integers");
  };
  std::vector<std::uint64_t> v;
  for (const char* p = s; *p != '\0';) {
    char* end = nullptr;
    if (*p < '0' || *p > '9') throw bad();
    v.push_back(std::strtoull(p, &end, 10));
    if (*end != ',' && *end != '\0') throw bad();
    p = *end == ',' ? end + 1 : end;
  }
  if (v.empty()) throw bad();
  return v;
}

// One positive integer (the option named in the error).
std::uint64_t single(const std::string& option, const char* v) {
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v, &end, 10);
  if (end == v || *end != '\0' || n == 0 || v[0] == '-') {
    throw std::invalid_argument(option + ": value '" + v + "' is not a positive integer");
  }
  return n;
}

[[noreturn]] void usage(int code) {
  std::fprintf(
      code == 0 ? stdout : stderr,
      "usage: cpsdrive-rl-cartpole [--preset rlzoo|cleanrl] [--seeds 0,1,2] [--total-timesteps "
      "100000] [--eval-interval 5000]\n"
      "                            [--eval-episodes 100] [--hidden 256,256] [--lr-end-fraction 1]\n"
      "                            [--prioritized] [--n-step 1]\n"
      "                            [--print-config]\n"
      "--preset cleanrl also sets --hidden 120,84 and --total-timesteps 500000; later options override.\n");
  std::exit(code);
}

}  // namespace

namespace {

rl::trainer_config cartpole_config(std::uint64_t seed, std::uint64_t total, bool cleanrl) {
  rl::trainer_config c;  // the defaults are RL-Zoo's tuned CartPole-v1 DQN, with Double DQN
  if (cleanrl) {
    // CleanRL's dqn.py defaults: plain DQN, squared loss (its mse_loss is e^2, ours e^2 / 2: lr doubled
    // to take the same steps), no clipping, one batch of 128 every 10 env steps.
    c.learning_starts = 10000;
    c.train_frequency = 10;
    c.gradient_steps = 1;
    c.batch_size = 128;
    c.buffer_size = 10000;
    c.target_update_interval = 500;
    c.exploration_final_eps = 0.05;
    c.exploration_fraction = 0.5;
    c.train = rl::train_options{rl::td_target::dqn, rl::td_loss::mse, 2 * 2.5e-4f, 0.0f};
  }
  c.total_timesteps = total;
  c.seed = seed;
  c.progress_interval = 0;
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  options o;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> const char* {
        if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value");
        return argv[++i];
      };
      if (a == "--seeds") {
        o.seeds = parse_list(a, value());
      } else if (a == "--total-timesteps") {
        o.total_timesteps = single(a, value());
      } else if (a == "--eval-interval") {
        o.eval_interval = single(a, value());
      } else if (a == "--eval-episodes") {
        o.eval_episodes = static_cast<unsigned>(single(a, value()));
        if (o.eval_episodes == 0) throw std::invalid_argument(a + ": must be > 0");
      } else if (a == "--hidden") {
        o.hidden.clear();
        for (const auto h : parse_list(a, value())) o.hidden.push_back(static_cast<unsigned>(h));
      } else if (a == "--preset") {
        const std::string v = value();
        if (v != "rlzoo" && v != "cleanrl")
          throw std::invalid_argument("--preset: unknown value '" + v + "' (one of: rlzoo, cleanrl)");
        o.cleanrl = v == "cleanrl";
        if (o.cleanrl) {
          o.hidden = {120, 84};
          o.total_timesteps = 500000;
        }
      } else if (a == "--lr-end-fraction") {
        const char* v = value();
        char* end = nullptr;
        o.lr_end_fraction = std::strtod(v, &end);
        if (end == v || *end != '\0' || !(o.lr_end_fraction >= 0)) {
          throw std::invalid_argument(a + ": value '" + v + "' is not a number >= 0");
        }
      } else if (a == "--prioritized") {
        o.prioritized = true;
      } else if (a == "--n-step") {
        o.n_step = static_cast<unsigned>(single(a, value()));
      } else if (a == "--print-config") {
        o.print_config = true;
      } else if (a == "--help" || a == "-h") {
        usage(0);
      } else {
        throw std::invalid_argument("unknown option '" + a + "'");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cpsdrive-rl-cartpole: %s\n", e.what());
    usage(2);
  }

  std::printf(
      "seed  first_eval_>=%.0f_at  eval_mean@first  its_test_mean  its_test_std  final_eval_mean  "
      "final_eval_std  env_steps/s\n",
      o.bar);
  int passed = 0;
  for (const std::uint64_t seed : o.seeds) {
    rl::float_backend_config bc;
    bc.hidden = o.hidden;
    bc.seed = 1000 + seed;
    rl::float_backend backend(bc);
    rl::cartpole_vector_env env(1);
    rl::cartpole_vector_env eval_env(o.eval_episodes);
    std::vector<std::uint64_t> eval_seeds(o.eval_episodes);
    std::vector<std::uint64_t> test_seeds(o.eval_episodes);
    for (unsigned i = 0; i < o.eval_episodes; ++i) {
      eval_seeds[i] = 1'000'000 + seed * 10'000 + i;  // held out from training: the periodic evaluations
      test_seeds[i] = 2'000'000 + seed * 10'000 + i;  // used once, on the checkpoint the evaluations chose
    }
    rl::trainer_config c = cartpole_config(seed, o.total_timesteps, o.cleanrl);
    c.eval_interval = o.eval_interval;
    c.learning_rate_end_fraction = o.lr_end_fraction;
    c.prioritized = o.prioritized;
    c.n_step = o.n_step;
    if (o.print_config && seed == o.seeds.front()) std::printf("%s", c.describe().c_str());
    std::uint64_t first_at = 0;
    std::string first_state;  // the back end's state at the first evaluation at the bar
    double first_mean = 0;
    double eval_secs = 0;
    rl::trainer_hooks hooks;
    hooks.on_eval = [&](const rl::train_progress& p) {
      const auto t0 = std::chrono::steady_clock::now();
      const rl::eval_result r = rl::evaluate_greedy(backend, eval_env, eval_seeds);
      eval_secs += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr,
                   "seed %llu step %llu: eval mean %.1f std %.1f, recent train return %.1f, eps %.3f\n",
                   static_cast<unsigned long long>(seed), static_cast<unsigned long long>(p.env_steps),
                   r.mean_return, r.std_return, p.recent_mean_return, p.epsilon);
      if (first_at == 0 && r.mean_return >= o.bar) {
        first_at = p.env_steps;
        first_mean = r.mean_return;
        first_state = backend.serialize();
      }
      return false;
    };
    const auto t0 = std::chrono::steady_clock::now();
    const rl::train_progress p = rl::train_dqn(backend, env, c, hooks);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - eval_secs;
    const rl::eval_result final_eval = rl::evaluate_greedy(backend, eval_env, eval_seeds);
    double test_mean = 0, test_std = 0;
    if (first_at != 0) {
      ++passed;
      // The chosen checkpoint on episodes that played no part in choosing it (no selection bias).
      rl::float_backend chosen(bc);
      chosen.deserialize(first_state);
      const rl::eval_result t = rl::evaluate_greedy(chosen, eval_env, test_seeds);
      test_mean = t.mean_return;
      test_std = t.std_return;
    }
    std::printf("%4llu  %19s  %15.1f  %13.1f  %12.1f  %15.1f  %14.1f  %11.0f\n",
                static_cast<unsigned long long>(seed),
                first_at == 0 ? "never" : std::to_string(first_at).c_str(), first_mean, test_mean, test_std,
                final_eval.mean_return, final_eval.std_return, static_cast<double>(p.env_steps) / secs);
    std::fflush(stdout);
  }
  std::printf("%d of %zu seeds reached a greedy eval mean >= %.0f within %llu env steps\n", passed,
              o.seeds.size(), o.bar, static_cast<unsigned long long>(o.total_timesteps));
  return cpsdrive::base::exit_code_after_stdout(passed == static_cast<int>(o.seeds.size()) ? 0 : 1,
                                                "cpsdrive-rl-cartpole");
}
