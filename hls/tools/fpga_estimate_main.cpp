// fpga_estimate_main.cpp - prints the analytic FPGA estimate of the default DDQN network
// (hls/tools/include/cpsdrive/hls_tools/fpga_estimate.hpp) as a Markdown table, for the docs.
// Usage: cpsdrive-hls-estimate        (no options)
#include <cstdio>
#include <initializer_list>

#include "cpsdrive/hls_tools/fpga_estimate.hpp"

int main(int argc, char** argv) {
  using namespace cpsdrive::hls;
  if (argc > 1) {
    std::fprintf(stderr, "cpsdrive-hls-estimate: takes no arguments (got '%s')\n", argv[1]);
    return 2;
  }
  using C = qnet_default_config;
  using E = fpga_estimate<C>;
  std::printf("Analytic estimate (not a synthesis report), network %u-%u-%u-%u, reuse %u, %.0f MHz\n\n",
              C::dims[0], C::dims[1], C::dims[2], C::dims[3], C::reuse, fpga_target::clock_mhz);
  std::printf("| quantity | cycles | time |\n| --- | ---: | ---: |\n");
  for (unsigned l = 0; l < C::n_layers; ++l) {
    std::printf("| forward layer %u (%u -> %u) | %u | %.3f us |\n", l, C::dims[l], C::dims[l + 1],
                E::forward_layer_cycles(l), E::cycles_to_us(E::forward_layer_cycles(l)));
  }
  std::printf("| inference (DDQN_OP_INFER) | %u | %.3f us |\n", E::inference_cycles(),
              E::cycles_to_us(E::inference_cycles()));
  for (unsigned b : {1u, 32u, 64u}) {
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
  return 0;
}
