// The analytic FPGA estimate: formulas on a hand-worked configuration, and the default
// network's latency goal (<= 1 us per inference at 200 MHz).
#include <catch2/catch.hpp>

#include "cpsdrive/hls_tools/fpga_estimate.hpp"

using namespace cpsdrive::hls;

namespace {
struct hand_config : qnet_default_config {
  static constexpr unsigned n_layers = 2;
  static constexpr unsigned dims[n_layers + 1] = {4, 8, 2};
  static constexpr unsigned reuse = 2;
  static constexpr unsigned max_batch = 8;
};
}  // namespace

TEST_CASE("DSP48E2 slices per multiplier follow the 27x18 operand split", "[hls][estimate]") {
  CHECK(dsp_per_mult(16, 24) == 1u);
  CHECK(dsp_per_mult(18, 27) == 1u);
  CHECK(dsp_per_mult(32, 16) == 2u);
  CHECK(dsp_per_mult(32, 24) == 4u);  // 32 > 27 and 24 > 18: 2 x 2 pieces
  CHECK(dsp_per_mult(32, 32) == 4u);
}

TEST_CASE("estimate formulas on a hand-worked 4-8-2 network with reuse 2", "[hls][estimate]") {
  using E = fpga_estimate<hand_config>;
  // Layer 0: n_mult = 2, depth = 1 + 3 + ceil(log2 2) + 2 + 1 = 8, (8 - 1) * 2 + 8 = 22.
  CHECK(E::forward_layer_cycles(0) == 22u);
  // Layer 1: n_in 8 -> n_mult 4, depth = 1 + 3 + 2 + 2 + 1 = 9, (2 - 1) * 2 + 9 = 11.
  CHECK(E::forward_layer_cycles(1) == 11u);
  // Inference: 4 (handshake) + 4 (state) + 33 + argmax (1 trip, depth 2) + 2 (Q out) = 45.
  CHECK(E::inference_cycles() == 45u);
  // DSP: layer 0 uses 2 multipliers, layer 1 uses 4; 16 x 24 bits is one slice each.
  CHECK(E::forward_dsp() == 6u);
}

TEST_CASE("default network: estimated inference latency <= 1 us at 200 MHz", "[hls][estimate]") {
  using E = fpga_estimate<qnet_default_config>;
  INFO("inference " << E::inference_cycles() << " cycles, " << E::cycles_to_us(E::inference_cycles())
                    << " us");
  CHECK(fpga_target::clock_mhz == 200.0);
  CHECK(E::inference_cycles() <= 200u);
  CHECK(E::cycles_to_us(E::inference_cycles()) <= 1.0);
  CHECK(E::forward_dsp() == 16u + 32u + 32u);
  CHECK(E::train_step_cycles(64) > E::train_step_cycles(32));
}
