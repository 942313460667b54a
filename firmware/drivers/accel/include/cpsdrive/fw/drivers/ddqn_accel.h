// cpsdrive::fw the firmware's operations on the DDQN accelerator: load the network from the weight
// store, run one inference on an observation. Each call writes the inputs (BRAM and registers),
// starts the core and polls ap_done against a deadline measured on a caller-given cycle counter, so a
// hung or slow accelerator is reported (timeout) instead of hanging the control loop; the status the
// kernel reports (hls/include/cpsdrive/hls/ddqn_status.hpp) and the action's range are checked.
// Freestanding, static storage, no floating point.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/drivers/xddqn_top.h"

namespace cpsdrive::fw {

inline constexpr uint32_t ddqn_accel_inputs = 16;  // observation elements (in_t raw bits)
inline constexpr uint32_t ddqn_accel_actions = 9;  // Q-values / discrete actions

enum ddqn_accel_result : uint8_t {
  ddqn_accel_ok = 0,
  ddqn_accel_busy,        // the core was not idle (a previous run never finished)
  ddqn_accel_timeout,     // no ap_done before the deadline
  ddqn_accel_bad_status,  // the kernel refused the operation (see last_status)
  ddqn_accel_bad_action,  // action_out not valid or outside 0..8
};
const char* ddqn_accel_result_name(ddqn_accel_result r);

struct ddqn_accel_stats {
  uint32_t runs, timeouts, busy, bad_status, bad_action;
  uint32_t last_cycles;  // ap_start to ap_done seen, of the last successful run
  uint32_t max_cycles;
  uint32_t last_status;  // the kernel's status of the last completed run
};

struct ddqn_accel {
  XDdqn_top core;
  uint32_t bram_state;           // bus address of the state BRAM window
  uint32_t (*now_cycles)(void);  // a free-running cycle counter (the board timer)
  ddqn_accel_stats stats;
};

void ddqn_accel_init(ddqn_accel* a, uint32_t ctrl_base, uint32_t bram_state, uint32_t (*now_cycles)(void));
// DDQN_OP_LOAD_WEIGHTS from the image at bus address image_addr (words 32-bit words).
ddqn_accel_result ddqn_accel_load_weights(ddqn_accel* a, uint32_t image_addr, uint32_t words,
                                          uint32_t timeout_cycles);
// DDQN_OP_INFER on obs (in_t raw bits, fixed<16,6>); q (may be null) receives the Q-values' raw bits
// (q_t = fixed<32,12>).
ddqn_accel_result ddqn_accel_infer(ddqn_accel* a, const int16_t obs[ddqn_accel_inputs],
                                   uint32_t timeout_cycles, uint32_t* action, int32_t* q);

}  // namespace cpsdrive::fw
