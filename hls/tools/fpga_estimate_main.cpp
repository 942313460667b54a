// fpga_estimate_main.cpp - prints the analytic FPGA estimate of the default DDQN network
// (hls/tools/include/cpsdrive/hls_tools/fpga_estimate.hpp) as a Markdown table, for the docs, or with --json as
// one JSON document (keys carry their unit: "_cycles", "_us").
// Usage: cpsdrive-hls-estimate [--json]. Exit codes: 0 ok, 2 bad command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "cpsdrive/base/stdout_check.hpp"
#include "cpsdrive/hls_tools/fpga_estimate.hpp"

namespace {

using namespace cpsdrive::hls;
using C = qnet_default_config;
using E = fpga_estimate<C>;

constexpr unsigned batches[] = {1u, 32u, 64u};

void print_table() {
  std::printf("Analytic estimate (not a synthesis report), network %u-%u-%u-%u, reuse %u, %.0f MHz\n\n",
              C::dims[0], C::dims[1], C::dims[2], C::dims[3], C::reuse, fpga_target::clock_mhz);
  std::printf("| quantity | cycles | time |\n| --- | ---: | ---: |\n");
  for (unsigned l = 0; l < C::n_layers; ++l) {
    std::printf("| forward layer %u (%u -> %u) | %u | %.3f us |\n", l, C::dims[l], C::dims[l + 1],
                E::forward_layer_cycles(l), E::cycles_to_us(E::forward_layer_cycles(l)));
  }
  std::printf("| inference (DDQN_OP_INFER) | %u | %.3f us |\n", E::inference_cycles(),
              E::cycles_to_us(E::inference_cycles()));
  for (unsigned b : batches) {
    std::printf("| training step, batch %u | %u | %.1f us |\n", b, E::train_step_cycles(b),
                E::cycles_to_us(E::train_step_cycles(b)));
  }
  std::printf("| soft update | %u | %.1f us |\n\n", E::soft_update_cycles(),
              E::cycles_to_us(E::soft_update_cycles()));
  std::printf("| resource | count |\n| --- | ---: |\n");
  std::printf("| DSP48E2, inference datapath | %u |\n", E::forward_dsp());
  std::printf("| DSP48E2, with training | %u |\n", E::total_dsp());
  std::printf("| BRAM18 | %u |\n", E::total_bram18());
  std::printf("| LUTRAM bits (partitioned weight banks) | %u |\n", E::lutram_bits());
}

void print_json() {
  nlohmann::json layers = nlohmann::json::array();
  for (unsigned l = 0; l < C::n_layers; ++l) {
    layers.push_back({{"layer", l},
                      {"inputs", C::dims[l]},
                      {"outputs", C::dims[l + 1]},
                      {"cycles", E::forward_layer_cycles(l)},
                      {"us", E::cycles_to_us(E::forward_layer_cycles(l))}});
  }
  nlohmann::json training = nlohmann::json::array();
  for (unsigned b : batches) {
    training.push_back({{"batch", b},
                        {"cycles", E::train_step_cycles(b)},
                        {"us", E::cycles_to_us(E::train_step_cycles(b))}});
  }
  const nlohmann::json doc = {{"tool", "cpsdrive-hls-estimate"},
                              {"analytic", true},  // a model, not a synthesis report
                              {"network", {C::dims[0], C::dims[1], C::dims[2], C::dims[3]}},
                              {"reuse", C::reuse},
                              {"clock_mhz", fpga_target::clock_mhz},
                              {"forward_layers", layers},
                              {"inference_cycles", E::inference_cycles()},
                              {"inference_us", E::cycles_to_us(E::inference_cycles())},
                              {"train_steps", training},
                              {"soft_update_cycles", E::soft_update_cycles()},
                              {"soft_update_us", E::cycles_to_us(E::soft_update_cycles())},
                              {"dsp_inference", E::forward_dsp()},
                              {"dsp_total", E::total_dsp()},
                              {"bram18", E::total_bram18()},
                              {"lutram_bits", E::lutram_bits()}};
  std::printf("%s\n", doc.dump(2).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Analytic FPGA estimate (cycles, time, DSP, BRAM) of the default DDQN network.",
               "cpsdrive-hls-estimate"};
  app.footer("Exit codes: 0 ok, 2 bad command line.");
  bool json = false;
  app.add_flag("--json", json, "one JSON document on stdout instead of the Markdown tables")
      ->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  app.allow_extras();  // named below (CLI11 lists extras in reverse order)
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "cpsdrive-hls-estimate: %s (see cpsdrive-hls-estimate --help)\n", e.what());
    return 2;
  }
  if (!app.remaining().empty()) {
    const std::string first = app.remaining().front();  // remaining() returns a copy
    std::fprintf(stderr, "cpsdrive-hls-estimate: %s '%s' (see cpsdrive-hls-estimate --help)\n",
                 first.size() > 1 && first[0] == '-' ? "unknown option" : "unexpected argument",
                 first.c_str());
    return 2;
  }
  if (json) {
    print_json();
  } else {
    print_table();
  }
  return cpsdrive::base::exit_code_after_stdout(0, "cpsdrive-hls-estimate");
}
