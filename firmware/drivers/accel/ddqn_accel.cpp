// cpsdrive::fw accelerator operations with deadlines (ddqn_accel.h).
#include "cpsdrive/fw/drivers/ddqn_accel.h"

#include "cpsdrive/hls/ddqn_status.hpp"

namespace cpsdrive::fw {
namespace {

// Starts the core with the registers and BRAM already written, then polls ap_done. The elapsed time is
// the difference of two 32-bit counter reads, correct across one wrap (42 s at 100 MHz).
ddqn_accel_result run(ddqn_accel* a, uint32_t timeout_cycles) {
  if (!XDdqn_top_IsIdle(&a->core)) {
    ++a->stats.busy;
    return ddqn_accel_busy;
  }
  const uint32_t t0 = a->now_cycles();
  XDdqn_top_Start(&a->core);
  for (;;) {
    if (XDdqn_top_IsDone(&a->core)) break;
    if (a->now_cycles() - t0 > timeout_cycles) {
      ++a->stats.timeouts;
      return ddqn_accel_timeout;
    }
  }
  const uint32_t dt = a->now_cycles() - t0;
  ++a->stats.runs;
  a->stats.last_cycles = dt;
  if (dt > a->stats.max_cycles) a->stats.max_cycles = dt;
  a->stats.last_status = XDdqn_top_Get_status_out(&a->core);
  if (a->stats.last_status != hls::DDQN_ST_OK) {
    ++a->stats.bad_status;
    return ddqn_accel_bad_status;
  }
  return ddqn_accel_ok;
}

}  // namespace

const char* ddqn_accel_result_name(ddqn_accel_result r) {
  switch (r) {
    case ddqn_accel_ok:
      return "ok";
    case ddqn_accel_busy:
      return "accelerator busy";
    case ddqn_accel_timeout:
      return "accelerator timeout";
    case ddqn_accel_bad_status:
      return "accelerator status not ok";
    case ddqn_accel_bad_action:
      return "accelerator action invalid";
  }
  return "unknown";
}

void ddqn_accel_init(ddqn_accel* a, uint32_t ctrl_base, uint32_t bram_state, uint32_t (*now_cycles)(void)) {
  XDdqn_top_Initialize(&a->core, ctrl_base);
  a->bram_state = bram_state;
  a->now_cycles = now_cycles;
  a->stats = ddqn_accel_stats{};
  XDdqn_top_DisableAutoRestart(&a->core);
  XDdqn_top_InterruptGlobalDisable(&a->core);  // polled: the control step waits for it anyway
}

ddqn_accel_result ddqn_accel_load_weights(ddqn_accel* a, uint32_t image_addr, uint32_t words,
                                          uint32_t timeout_cycles) {
  XDdqn_top_Set_op(&a->core, hls::DDQN_OP_LOAD_WEIGHTS);
  XDdqn_top_Set_weight_image(&a->core, image_addr);
  XDdqn_top_Set_weight_words(&a->core, words);
  return run(a, timeout_cycles);
}

ddqn_accel_result ddqn_accel_infer(ddqn_accel* a, const int16_t obs[ddqn_accel_inputs],
                                   uint32_t timeout_cycles, uint32_t* action, int32_t* q) {
  // state[0][*]: 16-bit elements, two per 32-bit BRAM word (fewer bus transactions than 16-bit stores).
  for (uint32_t i = 0; i < ddqn_accel_inputs; i += 2) {
    const uint32_t word =
        static_cast<uint16_t>(obs[i]) | (static_cast<uint32_t>(static_cast<uint16_t>(obs[i + 1])) << 16);
    hal::write32(a->bram_state + 2 * i, word);
  }
  XDdqn_top_Set_op(&a->core, hls::DDQN_OP_INFER);
  const ddqn_accel_result r = run(a, timeout_cycles);
  if (r != ddqn_accel_ok) return r;
  const uint32_t act = XDdqn_top_Get_action_out(&a->core);
  if (!XDdqn_top_Get_action_out_vld(&a->core) || act >= ddqn_accel_actions) {
    ++a->stats.bad_action;
    return ddqn_accel_bad_action;
  }
  if (q) XDdqn_top_Read_q_out_Words(&a->core, 0, reinterpret_cast<uint32_t*>(q), ddqn_accel_actions);
  *action = act;
  return ddqn_accel_ok;
}

}  // namespace cpsdrive::fw
