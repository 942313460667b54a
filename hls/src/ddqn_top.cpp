// ddqn_top.cpp - the accelerator's top function: interface pragmas and its one static network
// state only; the dispatch is ddqn_execute (cpsdrive/hls/ddqn_execute.hpp), the work is in the
// kernel headers. This file is what Vitis HLS synthesizes
// (hls/vitis/run_hls.tcl) and what the synthesizability check compiles.
#include "cpsdrive/hls/ddqn_top.hpp"

void ddqn_top(uint32_t op, uint32_t batch_size, ddqn_hyper_t lr, ddqn_hyper_t momentum, ddqn_hyper_t gamma,
              ddqn_hyper_t phi, ddqn_hyper_t margin, ddqn_hyper_t margin_weight,
              const ddqn_in_t state[DDQN_MAX_BATCH][DDQN_N_IN],
              const ddqn_in_t next_state[DDQN_MAX_BATCH][DDQN_N_IN], const uint32_t action[DDQN_MAX_BATCH],
              const ddqn_reward_t reward[DDQN_MAX_BATCH], const uint8_t done[DDQN_MAX_BATCH],
              const uint8_t expert[DDQN_MAX_BATCH], int32_t weight_image[DDQN_IMAGE_WORDS],
              uint32_t weight_words, ddqn_q_t q_out[DDQN_N_ACTIONS], uint32_t* action_out,
              uint32_t* status_out, ddqn_loss_t* loss_out, ddqn_loss_t* margin_loss_out, uint32_t* used_out) {
#pragma HLS INTERFACE mode = s_axilite port = return bundle = control
#pragma HLS INTERFACE mode = s_axilite port = op bundle = control
#pragma HLS INTERFACE mode = s_axilite port = batch_size bundle = control
#pragma HLS INTERFACE mode = s_axilite port = lr bundle = control
#pragma HLS INTERFACE mode = s_axilite port = momentum bundle = control
#pragma HLS INTERFACE mode = s_axilite port = gamma bundle = control
#pragma HLS INTERFACE mode = s_axilite port = phi bundle = control
#pragma HLS INTERFACE mode = s_axilite port = margin bundle = control
#pragma HLS INTERFACE mode = s_axilite port = margin_weight bundle = control
#pragma HLS INTERFACE mode = s_axilite port = weight_words bundle = control
#pragma HLS INTERFACE mode = s_axilite port = q_out bundle = control
#pragma HLS INTERFACE mode = s_axilite port = action_out bundle = control
#pragma HLS INTERFACE mode = s_axilite port = status_out bundle = control
#pragma HLS INTERFACE mode = s_axilite port = loss_out bundle = control
#pragma HLS INTERFACE mode = s_axilite port = margin_loss_out bundle = control
#pragma HLS INTERFACE mode = s_axilite port = used_out bundle = control
#pragma HLS INTERFACE mode = bram port = state storage_type = ram_1p
#pragma HLS INTERFACE mode = bram port = next_state storage_type = ram_1p
#pragma HLS INTERFACE mode = bram port = action storage_type = ram_1p
#pragma HLS INTERFACE mode = bram port = reward storage_type = ram_1p
#pragma HLS INTERFACE mode = bram port = done storage_type = ram_1p
#pragma HLS INTERFACE mode = bram port = expert storage_type = ram_1p
#pragma HLS INTERFACE mode = m_axi port = weight_image offset = slave bundle = gmem depth = DDQN_IMAGE_WORDS
#pragma HLS INTERFACE mode = s_axilite port = weight_image bundle = control

  using namespace cpsdrive::hls;

  // The network state persists in the accelerator between calls (BRAM in hardware).
  static ddqn_core<top_config> core;

  const ddqn_call<top_config> call{op, batch_size, lr, momentum, gamma, phi, margin, margin_weight};
  *status_out =
      ddqn_execute<top_config>(core, call, state, next_state, action, reward, done, expert, weight_image,
                               weight_words, q_out, action_out, loss_out, margin_loss_out, used_out);
}
