// ddqn_csim_tb.cpp - the Vitis-style C-simulation test bench of the DDQN accelerator.
//
// Drives the top function ddqn_top() exactly as the firmware will (load a weight image,
// infer, train, soft-update, train with DQfD's large-margin loss on demonstrations) and
// compares every result with the float golden model. Prints a
// short report with the worst mismatches and returns 0 only if every check passes, so
// `csim_design` in Vitis HLS and CTest judge it the same way.
//
// Options (--help lists them): --states N (default 10000)  --seed S  --perturb-golden INDEX:DELTA
// (adds DELTA to golden Q-value INDEX, to prove the comparison bites)  --dump FILE (every
// Q-value's raw bits and the trained weight image, one hex word a line: a native build and an
// ap_fixed build of the same kernel must write identical files)  --quiet  --json (the figures
// and checks as one JSON document on stdout; the human report then goes to stderr).
// Exit codes: 0 every check passed, 1 a check failed, 2 bad command line.
// Parsing (CLI11) and JSON (nlohmann) are header-only and test-bench-only: the kernel never sees
// them, and Vitis' csim compiles this file as C++17.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/base/stdout_check.hpp"
#include "cpsdrive/golden/ddqn_float.hpp"
#include "cpsdrive/golden/error_bound.hpp"
#include "cpsdrive/golden/fixed_bridge.hpp"
#include "cpsdrive/hls/ddqn_top.hpp"
#include "cpsdrive/hls_tools/fpga_estimate.hpp"

namespace {

using namespace cpsdrive;
using C = hls::top_config;
using golden_net = golden::qnet_float<float>;

struct options {
  unsigned n_states = 10000;
  std::uint64_t seed = 2025;
  long perturb_index = -1;
  double perturb_delta = 0.0;
  bool quiet = false;
  bool json = false;
  std::string dump_path;
};

constexpr const char* program = "cpsdrive-hls-csim";

// A decimal whole number in [min, max] (CLI11 2.1 alone would read "0x10" as 16 and wrap "-5").
CLI::Validator whole_number(std::uint64_t min, std::uint64_t max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& text) -> std::string {
        if (text.empty() || text.size() > 19 || text.find_first_not_of("0123456789") != std::string::npos)
          return "value '" + text + "' is not a whole number";
        const std::uint64_t v = std::stoull(text);
        if (v < min || v > max) return "value " + text + " not in range " + range;
        return {};
      },
      max == UINT64_MAX ? "" : range, "whole_number");
}

// An unknown option or a stray argument, named (CLI11's own message lists them in reverse order).
std::string extras_message(const std::vector<std::string>& extras) {
  const std::string& first = extras.front();
  if (first.size() > 1 && first[0] == '-') return "unknown option '" + first.substr(0, first.find('=')) + "'";
  return "unexpected argument '" + first + "'";
}

// "INDEX:DELTA" -> index >= 0 and a finite delta, or false.
bool parse_perturbation(const std::string& text, long& index, double& delta) {
  const auto colon = text.find(':');
  if (colon == std::string::npos || colon == 0 || colon > 9) return false;
  const std::string head = text.substr(0, colon), tail = text.substr(colon + 1);
  if (head.find_first_not_of("0123456789") != std::string::npos || tail.empty()) return false;
  char* end = nullptr;
  delta = std::strtod(tail.c_str(), &end);
  if (*end != '\0' || !std::isfinite(delta)) return false;
  index = std::stol(head);
  return true;
}

// Parses the command line; exits 0 after --help, 2 with a message naming the option on a bad one.
options parse(int argc, char** argv) {
  options o;
  std::string perturb;
  CLI::App app{
      "C-simulation test bench of the DDQN accelerator: drives ddqn_top() as the firmware will "
      "and compares every result with the float golden model.",
      program};
  app.footer("Exit codes: 0 every check passed, 1 a check failed, 2 bad command line.");
  app.add_option("--states", o.n_states, "random states of the forward-pass comparison")
      ->type_name("N")
      ->check(whole_number(1, 100000000))
      ->capture_default_str();
  app.add_option("--seed", o.seed, "weights and states seed")
      ->type_name("S")
      ->check(whole_number(0, UINT64_MAX))
      ->capture_default_str();
  app.add_option("--perturb-golden", perturb,
                 "add DELTA to golden Q-value INDEX (proves the comparison bites)")
      ->type_name("INDEX:DELTA")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            long i = 0;
            double d = 0.0;
            return parse_perturbation(text, i, d) ? "" : "expected INDEX:DELTA, got '" + text + "'";
          },
          "", "perturbation"));
  app.add_option("--dump", o.dump_path,
                 "write every Q-value's raw bits and the trained image, one hex word a line")
      ->type_name("FILE");
  app.add_flag("--quiet", o.quiet, "print only failed checks");
  app.add_flag("--json", o.json, "figures and checks as one JSON document on stdout (report on stderr)");
  for (CLI::Option* opt : app.get_options()) opt->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  app.allow_extras();  // reported by extras_message
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::exit(app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", program, e.what(), program);
    std::exit(2);
  }
  if (!app.remaining().empty()) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", program, extras_message(app.remaining()).c_str(),
                 program);
    std::exit(2);
  }
  if (!perturb.empty()) parse_perturbation(perturb, o.perturb_index, o.perturb_delta);
  // An index past the last Q-value would perturb nothing and let the run pass: refuse it.
  const long q_values = static_cast<long>(o.n_states) * DDQN_N_ACTIONS;
  if (o.perturb_index >= q_values) {
    std::fprintf(stderr,
                 "%s: --perturb-golden: index %ld is past the last Q-value (%u states x %u actions = %ld)\n",
                 program, o.perturb_index, o.n_states, DDQN_N_ACTIONS, q_values);
    std::exit(2);
  }
  return o;
}

// The accelerator as the firmware sees it: buffers plus one call per operation.
struct accelerator {
  ddqn_in_t state[DDQN_MAX_BATCH][DDQN_N_IN] = {};
  ddqn_in_t next_state[DDQN_MAX_BATCH][DDQN_N_IN] = {};
  std::uint32_t action[DDQN_MAX_BATCH] = {};
  ddqn_reward_t reward[DDQN_MAX_BATCH] = {};
  std::uint8_t done[DDQN_MAX_BATCH] = {};
  std::uint8_t expert[DDQN_MAX_BATCH] = {};
  std::vector<std::int32_t> image = std::vector<std::int32_t>(DDQN_IMAGE_WORDS);
  ddqn_q_t q[DDQN_N_ACTIONS] = {};
  std::uint32_t greedy = 0, status = 0, used = 0;
  ddqn_loss_t loss = 0, margin_loss = 0;
  // The large-margin registers, as the firmware leaves them between calls (weight 0 = off).
  double margin = 0, margin_weight = 0;

  void run(std::uint32_t op, std::uint32_t batch_size = 0, double lr = 0, double mu = 0, double gamma = 0,
           double phi = 0, std::uint32_t words = DDQN_IMAGE_WORDS) {
    ddqn_top(op, batch_size, lr, mu, gamma, phi, margin, margin_weight, state, next_state, action, reward,
             done, expert, image.data(), words, q, &greedy, &status, &loss, &margin_loss, &used);
  }
};

// The human report goes to `text` (stdout, or stderr under --json); every check is also kept for
// the JSON document.
struct check_log {
  int failures = 0;
  bool quiet = false;
  std::FILE* text = stdout;
  nlohmann::json checks = nlohmann::json::array();
  void check(bool ok, const char* what, const std::string& detail) {
    if (!ok) ++failures;
    if (!ok || !quiet) std::fprintf(text, "  [%s] %-44s %s\n", ok ? "PASS" : "FAIL", what, detail.c_str());
    checks.push_back({{"name", what}, {"pass", ok}, {"detail", detail}});
  }
};

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

// The relative L2 difference of two updates (trained - start) of the online weights, the fixed
// one read back from the accelerator's stored image, and the largest single weight difference.
struct update_diff {
  double relative = 0, worst = 0;
};
update_diff compare_updates(const golden::qnet_float_params<double>& start,
                            const golden::qnet_float_params<double>& fixed_w,
                            const golden::qnet_float_params<float>& float_w) {
  double diff2 = 0.0, step2 = 0.0;
  update_diff d;
  for (std::size_t l = 0; l < fixed_w.n_layers(); ++l) {
    const Eigen::MatrixXd dw_fx = fixed_w.w[l] - start.w[l], dw_fl = float_w.w[l].cast<double>() - start.w[l];
    const Eigen::VectorXd db_fx = fixed_w.b[l] - start.b[l], db_fl = float_w.b[l].cast<double>() - start.b[l];
    diff2 += (dw_fx - dw_fl).squaredNorm() + (db_fx - db_fl).squaredNorm();
    step2 += dw_fl.squaredNorm() + db_fl.squaredNorm();
    d.worst =
        std::max({d.worst, (dw_fx - dw_fl).cwiseAbs().maxCoeff(), (db_fx - db_fl).cwiseAbs().maxCoeff()});
  }
  d.relative = std::sqrt(diff2 / step2);
  return d;
}

void random_state(golden::splitmix64& rng, ddqn_in_t out[DDQN_N_IN], golden_net::vector& ref) {
  ref.resize(DDQN_N_IN);
  for (unsigned i = 0; i < DDQN_N_IN; ++i) {
    out[i] = rng.next_uniform(-1.0, 1.0);
    ref[i] = static_cast<float>(out[i].to_double());  // the golden model sees the same input
  }
}

}  // namespace

int main(int argc, char** argv) {
  const options opt = parse(argc, argv);
  check_log log;
  log.quiet = opt.quiet;
  log.text = opt.json ? stderr : stdout;
  std::fprintf(log.text, "cpsdrive DDQN accelerator C-simulation (network %u-%u-%u-%u, seed %llu)\n",
               C::dims[0], C::dims[1], C::dims[2], C::dims[3], static_cast<unsigned long long>(opt.seed));

  // 1. Load a weight image the way the firmware does.
  hls::ddqn_core<C> host{};
  golden::init_core<C>(host, opt.seed);
  accelerator acc;
  hls::store_weight_image<C>(host.online_master, acc.image.data());
  acc.run(hls::DDQN_OP_LOAD_WEIGHTS);
  log.check(acc.status == hls::DDQN_ST_OK, "load weight image", hls::ddqn_status_name(acc.status));
  golden::ddqn_float<float> ref(golden::to_float_params<float>(host.online));
  const double bound = golden::q_error_bound<C>(host.online);

  // Raw results for --dump, streamed into the atomic file as they come (memory stays flat whatever
  // --states is) and committed at the end: the target is untouched until the whole run is written.
  std::unique_ptr<base::atomic_file> dump;
  std::size_t dump_words = 0;
  std::string dump_error;
  const auto dump_word = [&](long long word) {
    if (!dump) return;
    std::fprintf(dump->get(), "%llx\n", static_cast<unsigned long long>(word));
    ++dump_words;
  };
  if (!opt.dump_path.empty()) {
    try {
      dump = std::make_unique<base::atomic_file>(opt.dump_path, "--dump");
    } catch (const std::runtime_error& e) {
      dump_error = e.what();
    }
  }

  // 2. Forward pass against the golden model over many random states.
  golden::splitmix64 rng(opt.seed ^ 0x5EEDu);
  double max_err = 0.0, sum_err = 0.0;
  unsigned agree = 0, worst_state = 0, non_finite = 0;
  golden_net::vector x;
  for (unsigned n = 0; n < opt.n_states; ++n) {
    random_state(rng, acc.state[0], x);
    acc.run(hls::DDQN_OP_INFER);
    golden_net::vector q_ref = ref.online().forward(x);
    for (unsigned k = 0; k < DDQN_N_ACTIONS; ++k) dump_word(hls::to_raw_bits(acc.q[k]));
    for (unsigned k = 0; k < DDQN_N_ACTIONS; ++k) {
      if (static_cast<long>(n * DDQN_N_ACTIONS + k) == opt.perturb_index)
        q_ref[k] += static_cast<float>(opt.perturb_delta);
      const double err = std::fabs(acc.q[k].to_double() - q_ref[k]);
      // A NaN or infinite difference compares false with everything: counted, and it fails the check.
      if (!std::isfinite(err)) {
        ++non_finite;
        continue;
      }
      sum_err += err;
      if (err > max_err) {
        max_err = err;
        worst_state = n;
      }
    }
    agree += (golden::argmax(q_ref) == acc.greedy) ? 1u : 0u;
  }
  const double agreement = static_cast<double>(agree) / opt.n_states;
  log.check(max_err <= bound && non_finite == 0, "forward: max |Q - Q_float|",
            non_finite == 0 ? fmt("%.6f (bound %.4f, worst state %.0f)", max_err, bound, worst_state)
                            : fmt("%.0f differences are NaN or infinite", non_finite));
  std::fprintf(log.text, "         mean |Q - Q_float| %.6f over %u states x %u actions\n",
               sum_err / (opt.n_states * DDQN_N_ACTIONS), opt.n_states, DDQN_N_ACTIONS);
  log.check(agreement >= 0.99, "forward: argmax agreement", fmt("%.4f%% (need >= 99%%)", 100.0 * agreement));

  // 3. One training step and a soft update on a random batch, against the golden model.
  const unsigned batch = 32;
  std::vector<golden::float_transition<float>> fb(batch);
  for (unsigned n = 0; n < batch; ++n) {
    random_state(rng, acc.state[n], fb[n].state);
    random_state(rng, acc.next_state[n], fb[n].next_state);
    acc.action[n] = rng.next_below(DDQN_N_ACTIONS);
    acc.reward[n] = rng.next_uniform(-1.0, 1.0);
    acc.done[n] = rng.next_below(8) == 0 ? 1 : 0;
    fb[n].action = acc.action[n];
    fb[n].reward = static_cast<float>(acc.reward[n].to_double());
    fb[n].done = acc.done[n] != 0;
    // Every third transition is a demonstration (no random draw, so the batch is the one the test
    // bench always drew). The plain step runs with them flagged, a margin set and its weight 0:
    // that must be the plain Double-DQN step bit for bit (--dump files identical to the kernel's
    // before the margin term); section 5 turns the weight on.
    acc.expert[n] = n % 3 == 0 ? 1 : 0;
    fb[n].expert = acc.expert[n] != 0;
  }
  acc.margin = 0.8;
  acc.margin_weight = 0.0;
  const double lr = 0.01, mu = 0.9, gamma = 0.99, phi = 0.9;
  golden::float_hyper<float> fh{static_cast<float>(lr), static_cast<float>(mu), static_cast<float>(gamma),
                                C::huber_loss};
  acc.run(hls::DDQN_OP_TRAIN, batch, lr, mu, gamma);
  log.check(acc.status == hls::DDQN_ST_OK && acc.used == batch, "train: status and transitions used",
            fmt("status %.0f, used %.0f of %.0f", acc.status, acc.used, batch));
  const float ref_loss = ref.train_step(fb, fh).loss;
  // Kept for the JSON document: the operations that follow overwrite acc.used and acc.loss.
  const std::uint32_t train_used = acc.used;
  const double train_loss = acc.loss.to_double();
  log.check(std::fabs(acc.loss.to_double() - ref_loss) <= 1e-3 * std::max(1.0, static_cast<double>(ref_loss)),
            "train: mean TD loss", fmt("%.6f vs float %.6f", acc.loss.to_double(), ref_loss));
  acc.run(hls::DDQN_OP_SOFT_UPDATE, 0, 0, 0, 0, phi);
  ref.soft_update(static_cast<float>(phi));
  // Compare the stepped weights through the image the accelerator stores.
  acc.run(hls::DDQN_OP_STORE_WEIGHTS);
  log.check(acc.status == hls::DDQN_ST_OK, "store weight image", hls::ddqn_status_name(acc.status));
  for (const auto word : acc.image) dump_word(word);
  dump_word(hls::to_raw_bits(acc.loss));
  hls::ddqn_core<C> stepped{};
  hls::load_weight_image<C>(stepped, acc.image.data(), DDQN_IMAGE_WORDS);
  const auto fixed_w = golden::to_float_params<double>(stepped.online_master);
  const auto& float_w = ref.online().weights();
  // The two updates (stepped - start) agree up to the kernel's rounding (typically 0.05% in
  // relative L2 norm) and, now and then, a hidden neuron whose pre-activation lies within the
  // activations' quantization step of 0, so that its ReLU opens in one model and not the
  // other for one sample (over 60 seeds the worst such batch differed by 5.3%). A wrong
  // step (sign, learning rate, target) differs by 100% or more; 15% separates the two.
  const auto start_w = golden::to_float_params<double>(host.online);
  const update_diff plain_diff = compare_updates(start_w, fixed_w, float_w);
  const double rel_update_err = plain_diff.relative, max_w_err = plain_diff.worst;
  log.check(rel_update_err <= 0.15, "train: update vs float update",
            fmt("relative L2 difference %.4f (need <= 0.15), worst weight %.3g", rel_update_err, max_w_err));
  // The accelerator's forward pass on its trained weights, against the float model holding
  // exactly those weights.
  golden_net after(golden::to_float_params<float>(stepped.online));
  golden_net::vector xs;
  random_state(rng, acc.state[0], xs);
  acc.run(hls::DDQN_OP_INFER);
  const golden_net::vector q_after = after.forward(xs);
  double max_after = 0.0;
  for (unsigned k = 0; k < DDQN_N_ACTIONS; ++k)
    max_after = std::max(max_after, std::fabs(acc.q[k].to_double() - q_after[k]));
  log.check(max_after <= golden::q_error_bound<C>(stepped.online), "forward after training step",
            fmt("max |Q - Q_float| %.6f", max_after));

  // 4. Defined behaviour on bad input: the accelerator refuses and keeps its state.
  acc.run(hls::DDQN_OP_COUNT);
  log.check(acc.status == hls::DDQN_ST_BAD_OP, "bad op code refused", hls::ddqn_status_name(acc.status));
  acc.run(hls::DDQN_OP_TRAIN, DDQN_MAX_BATCH + 1, lr, mu, gamma);
  log.check(acc.status == hls::DDQN_ST_BAD_BATCH, "oversized batch refused",
            hls::ddqn_status_name(acc.status));
  hls::store_weight_image<C>(host.online_master, acc.image.data());
  acc.image[10] ^= 0x40;
  acc.run(hls::DDQN_OP_LOAD_WEIGHTS);
  log.check(acc.status == hls::DDQN_ST_BAD_CHECKSUM, "corrupt weight image refused",
            hls::ddqn_status_name(acc.status));
  acc.run(hls::DDQN_OP_LOAD_WEIGHTS, 0, 0, 0, 0, 0, DDQN_IMAGE_WORDS - 1);
  log.check(acc.status == hls::DDQN_ST_BAD_LENGTH, "short weight image refused",
            hls::ddqn_status_name(acc.status));
  acc.run(hls::DDQN_OP_INFER);
  double max_kept = 0.0;
  for (unsigned k = 0; k < DDQN_N_ACTIONS; ++k)
    max_kept = std::max(max_kept, std::fabs(acc.q[k].to_double() - q_after[k]));
  log.check(max_kept <= golden::q_error_bound<C>(stepped.online), "weights kept after refused loads",
            fmt("max |Q - Q_float| %.6f", max_kept));

  // 5. A DQfD step: the same batch, a third of it demonstrations, with the large-margin loss on,
  // from the initial weights again, against the golden model (same checks as the plain step).
  hls::store_weight_image<C>(host.online_master, acc.image.data());
  acc.run(hls::DDQN_OP_LOAD_WEIGHTS);
  log.check(acc.status == hls::DDQN_ST_OK, "margin: reload weight image", hls::ddqn_status_name(acc.status));
  for (unsigned i = 0; i < DDQN_N_IN; ++i) acc.state[0][i] = static_cast<double>(fb[0].state[i]);
  acc.margin = 0.8;
  acc.margin_weight = 0.5;
  golden::ddqn_float<float> ref_m(golden::to_float_params<float>(host.online));
  golden::float_hyper<float> fh_m = fh;
  fh_m.margin = static_cast<float>(ddqn_hyper_t(acc.margin).to_double());
  fh_m.margin_weight = static_cast<float>(ddqn_hyper_t(acc.margin_weight).to_double());
  acc.run(hls::DDQN_OP_TRAIN, batch, lr, mu, gamma);
  log.check(acc.status == hls::DDQN_ST_OK && acc.used == batch, "margin: status and transitions used",
            fmt("status %.0f, used %.0f of %.0f", acc.status, acc.used, batch));
  const golden::float_train_report<float> ref_m_rep = ref_m.train_step(fb, fh_m);
  const double margin_loss = acc.margin_loss.to_double(), margin_total = acc.loss.to_double();
  log.check(
      ref_m_rep.margin_loss > 0.0f && std::fabs(margin_loss - ref_m_rep.margin_loss) <=
                                          1e-3 * std::max(1.0, static_cast<double>(ref_m_rep.margin_loss)),
      "margin: large-margin loss", fmt("%.6f vs float %.6f", margin_loss, ref_m_rep.margin_loss));
  log.check(
      std::fabs(margin_total - ref_m_rep.loss) <= 1e-3 * std::max(1.0, static_cast<double>(ref_m_rep.loss)),
      "margin: total loss", fmt("%.6f vs float %.6f", margin_total, ref_m_rep.loss));
  acc.run(hls::DDQN_OP_STORE_WEIGHTS);
  hls::ddqn_core<C> stepped_m{};
  hls::load_weight_image<C>(stepped_m, acc.image.data(), DDQN_IMAGE_WORDS);
  const update_diff margin_diff = compare_updates(
      start_w, golden::to_float_params<double>(stepped_m.online_master), ref_m.online().weights());
  log.check(margin_diff.relative <= 0.15, "margin: update vs float update",
            fmt("relative L2 difference %.4f (need <= 0.15), worst weight %.3g", margin_diff.relative,
                margin_diff.worst));
  acc.margin_weight = 0.0;

  // 6. The analytic FPGA estimate of this configuration.
  using E = hls::fpga_estimate<C>;
  std::fprintf(
      log.text,
      "  analytic estimate at %.0f MHz (not a synthesis report): inference %u cycles = %.3f us; "
      "train step (batch 32) %u cycles = %.1f us; DSP %u (inference %u); BRAM18 %u; LUTRAM %u kbit\n",
      hls::fpga_target::clock_mhz, E::inference_cycles(), E::cycles_to_us(E::inference_cycles()),
      E::train_step_cycles(32), E::cycles_to_us(E::train_step_cycles(32)), E::total_dsp(), E::forward_dsp(),
      E::total_bram18(), E::lutram_bits() / 1000);

  if (!opt.dump_path.empty()) {
    // base's rule: temp file + rename, a device or FIFO written in place, a directory refused.
    if (dump) {
      try {
        dump->commit();
      } catch (const std::runtime_error& e) {
        dump_error = e.what();
      }
    }
    log.check(
        dump_error.empty(), "raw results written",
        dump_error.empty() ? opt.dump_path + " (" + std::to_string(dump_words) + " words)" : dump_error);
  }

  std::fprintf(log.text, "%s: %d check(s) failed\n", log.failures == 0 ? "PASS" : "FAIL", log.failures);
  if (opt.json) {
    const nlohmann::json doc = {{"tool", program},
                                {"network", {C::dims[0], C::dims[1], C::dims[2], C::dims[3]}},
                                {"seed", opt.seed},
                                {"states", opt.n_states},
                                {"actions", DDQN_N_ACTIONS},
                                {"forward",
                                 {{"max_abs_q_error", max_err},
                                  {"q_error_bound", bound},
                                  {"worst_state", worst_state},
                                  {"mean_abs_q_error", sum_err / (opt.n_states * DDQN_N_ACTIONS)},
                                  {"argmax_agreement", agreement}}},
                                {"train",
                                 {{"batch", batch},
                                  {"transitions_used", train_used},
                                  {"loss", train_loss},
                                  {"float_loss", ref_loss},
                                  {"relative_update_error", rel_update_err},
                                  {"worst_weight_error", max_w_err},
                                  {"after_train_max_abs_q_error", max_after}}},
                                {"margin_train",
                                 {{"margin", fh_m.margin},
                                  {"margin_weight", fh_m.margin_weight},
                                  {"loss", margin_total},
                                  {"float_loss", ref_m_rep.loss},
                                  {"margin_loss", margin_loss},
                                  {"float_margin_loss", ref_m_rep.margin_loss},
                                  {"relative_update_error", margin_diff.relative},
                                  {"worst_weight_error", margin_diff.worst}}},
                                {"estimate",
                                 {{"clock_mhz", hls::fpga_target::clock_mhz},
                                  {"inference_cycles", E::inference_cycles()},
                                  {"inference_us", E::cycles_to_us(E::inference_cycles())},
                                  {"train_step_batch32_cycles", E::train_step_cycles(32)},
                                  {"train_step_batch32_us", E::cycles_to_us(E::train_step_cycles(32))},
                                  {"dsp", E::total_dsp()},
                                  {"dsp_inference", E::forward_dsp()},
                                  {"bram18", E::total_bram18()},
                                  {"lutram_bits", E::lutram_bits()}}},
                                {"checks", log.checks},
                                {"failed_checks", log.failures},
                                {"pass", log.failures == 0}};
    std::printf("%s\n", doc.dump(2).c_str());
  }
  return base::exit_code_after_stdout(log.failures == 0 ? 0 : 1, program);
}
