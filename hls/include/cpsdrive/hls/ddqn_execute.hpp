// cpsdrive/hls/ddqn_execute.hpp - one accelerator operation on a given network state.
//
// Role: the body of the top function, with the network state (the accelerator's BRAM) as an
// argument: ddqn_top (hls/src/ddqn_top.cpp) calls it with its one static core, as the FPGA
// runs it, and the host's fixed-point training back end calls it with a core of its own, so
// that training on the host takes exactly the path the hardware takes, operation by operation.
// Never depends on anything outside hls/.
#pragma once

#include <stdint.h>

#include "cpsdrive/hls/ddqn_status.hpp"
#include "cpsdrive/hls/ddqn_train.hpp"
#include "cpsdrive/hls/weight_image.hpp"

namespace cpsdrive::hls {

// The scalar and buffer arguments of one operation, as ddqn_top receives them.
template <class C>
struct ddqn_call {
  typedef typename C::hyper_t hyper_t;
  uint32_t op;
  uint32_t batch_size;
  hyper_t lr, momentum, gamma, phi;
  // DQfD's large-margin loss on the expert transitions of a TRAIN batch; margin_weight 0 (the
  // default, for callers that predate it) is the plain Double-DQN step, bit for bit.
  hyper_t margin = hyper_t(0);
  hyper_t margin_weight = hyper_t(0);
};

// Runs `call.op` on `core`; returns the status (ddqn_status). Outputs that the operation does
// not produce are left as they were. `expert` flags the demonstrations of a TRAIN batch.
template <class C>
uint32_t ddqn_execute(ddqn_core<C>& core, const ddqn_call<C>& call,
                      const typename C::in_t state[C::max_batch][C::dims[0]],
                      const typename C::in_t next_state[C::max_batch][C::dims[0]],
                      const uint32_t action[C::max_batch], const typename C::reward_t reward[C::max_batch],
                      const uint8_t done[C::max_batch], const uint8_t expert[C::max_batch],
                      int32_t weight_image[weight_image_words<C>()], uint32_t weight_words,
                      typename C::q_t q_out[C::dims[C::n_layers]], uint32_t* action_out,
                      typename C::loss_t* loss_out, typename C::loss_t* margin_loss_out, uint32_t* used_out) {
  constexpr unsigned n_actions = C::dims[C::n_layers];
  uint32_t status = DDQN_ST_OK;
  switch (call.op) {
    case DDQN_OP_INFER: {
      typename C::q_t q[n_actions];
      const uint32_t a = qnet_infer<C>(core.online, state[0], q);
    CopyOut:
      for (unsigned k = 0; k < n_actions; ++k) q_out[k] = q[k];
      *action_out = a;
      break;
    }
    case DDQN_OP_TRAIN: {
      const ddqn_hyper<C> h{call.lr, call.momentum, call.gamma};
      const ddqn_margin<C> m{call.margin, call.margin_weight};
      const ddqn_train_report<C> rep =
          ddqn_train_step<C>(core, state, next_state, action, reward, done, expert, call.batch_size, h, m);
      status = rep.status;
      *loss_out = rep.loss;
      *margin_loss_out = rep.margin_loss;
      *used_out = rep.n_used;
      break;
    }
    case DDQN_OP_SOFT_UPDATE:
      ddqn_soft_update(core, call.phi);
      break;
    case DDQN_OP_LOAD_WEIGHTS:
      status = load_weight_image<C>(core, weight_image, weight_words);
      break;
    case DDQN_OP_STORE_WEIGHTS:
      if (weight_words != weight_image_words<C>()) {
        status = DDQN_ST_BAD_LENGTH;
      } else {
        (void)store_weight_image<C>(core.online_master, weight_image);
      }
      break;
    case DDQN_OP_SYNC_TARGET:
      ddqn_soft_update(core, typename C::hyper_t(0));
      break;
    default:
      status = DDQN_ST_BAD_OP;
      break;
  }
  return status;
}

// Without demonstrations: no expert flags and no margin output (the interface before the margin
// term). With no transition flagged the margin never applies, so the step is the plain one
// whatever call.margin_weight holds.
template <class C>
uint32_t ddqn_execute(ddqn_core<C>& core, const ddqn_call<C>& call,
                      const typename C::in_t state[C::max_batch][C::dims[0]],
                      const typename C::in_t next_state[C::max_batch][C::dims[0]],
                      const uint32_t action[C::max_batch], const typename C::reward_t reward[C::max_batch],
                      const uint8_t done[C::max_batch], int32_t weight_image[weight_image_words<C>()],
                      uint32_t weight_words, typename C::q_t q_out[C::dims[C::n_layers]],
                      uint32_t* action_out, typename C::loss_t* loss_out, uint32_t* used_out) {
  const uint8_t no_expert[C::max_batch] = {};
  typename C::loss_t margin_loss = typename C::loss_t(0);
  return ddqn_execute<C>(core, call, state, next_state, action, reward, done, no_expert, weight_image,
                         weight_words, q_out, action_out, loss_out, &margin_loss, used_out);
}

}  // namespace cpsdrive::hls
