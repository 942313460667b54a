// cpsdrive/hls/ddqn_top.hpp - the accelerator's top function, as Vitis HLS synthesizes it.
//
// Role: the hardware boundary. Control (ap_ctrl_hs) and the scalar arguments sit in one
// AXI4-Lite register block; the batch buffers are BRAM ports; the weight image moves over an
// AXI4 master port. The network state (online and target weights, momentum) lives in the
// accelerator's own BRAM between calls. Never depends on anything outside hls/.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/ddqn_execute.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "cpsdrive/hls/qnet_config.hpp"
#include "cpsdrive/hls/weight_image.hpp"

namespace cpsdrive::hls {

using top_config = qnet_default_config;
constexpr unsigned top_n_in = top_config::dims[0];
constexpr unsigned top_n_actions = top_config::dims[top_config::n_layers];
constexpr unsigned top_max_batch = top_config::max_batch;
constexpr unsigned top_image_words = weight_image_words<top_config>();

}  // namespace cpsdrive::hls

// The top function and its port types are at global scope, as Vitis HLS' set_top expects.
typedef cpsdrive::hls::top_config::in_t ddqn_in_t;
typedef cpsdrive::hls::top_config::q_t ddqn_q_t;
typedef cpsdrive::hls::top_config::reward_t ddqn_reward_t;
typedef cpsdrive::hls::top_config::hyper_t ddqn_hyper_t;
typedef cpsdrive::hls::top_config::loss_t ddqn_loss_t;
constexpr unsigned DDQN_N_IN = cpsdrive::hls::top_n_in;
constexpr unsigned DDQN_N_ACTIONS = cpsdrive::hls::top_n_actions;
constexpr unsigned DDQN_MAX_BATCH = cpsdrive::hls::top_max_batch;
constexpr unsigned DDQN_IMAGE_WORDS = cpsdrive::hls::top_image_words;

// One call = one operation (ddqn_op). Outputs not produced by an operation are left as they
// were; *status_out is always written. margin / margin_weight and expert[] are DQfD's
// large-margin loss on demonstrations (TRAIN only; margin_weight 0 = off, the plain step).
void ddqn_top(uint32_t op, uint32_t batch_size, ddqn_hyper_t lr, ddqn_hyper_t momentum, ddqn_hyper_t gamma,
              ddqn_hyper_t phi, ddqn_hyper_t margin, ddqn_hyper_t margin_weight,
              const ddqn_in_t state[DDQN_MAX_BATCH][DDQN_N_IN],
              const ddqn_in_t next_state[DDQN_MAX_BATCH][DDQN_N_IN], const uint32_t action[DDQN_MAX_BATCH],
              const ddqn_reward_t reward[DDQN_MAX_BATCH], const uint8_t done[DDQN_MAX_BATCH],
              const uint8_t expert[DDQN_MAX_BATCH], int32_t weight_image[DDQN_IMAGE_WORDS],
              uint32_t weight_words, ddqn_q_t q_out[DDQN_N_ACTIONS], uint32_t* action_out,
              uint32_t* status_out, ddqn_loss_t* loss_out, ddqn_loss_t* margin_loss_out, uint32_t* used_out);
