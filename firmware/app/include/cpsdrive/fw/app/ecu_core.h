// cpsdrive::fw the ECU's control logic, independent of the drivers: it takes events (a CAN frame
// received, a timer tick, a fault the platform detected) and acts through two ports (send a CAN frame,
// run the accelerator on an observation). ecu_app.h wires it to the board's drivers; tests drive it
// with scripted frame sequences. Freestanding, static storage, integers only.
//
// One control step (docs/firmware.md, "Control step"): the five SENSOR frames of step k, each passed
// through the checked receive (id, length, E2E CRC and alive counter, ranges), are assembled by their
// common alive counter; when all five are in, the observation goes to the accelerator, its action
// through the safety monitor, and the ACTUATION frame with the step's counter goes out. Heartbeat,
// status and fault frames every status period, fault frames also on change.
//
// State machine (ECU_STATUS.ecu_state):
//   BOOT --network loaded--> WAIT_HOST --first complete step--> RUNNING <--> SAFETY_OVERRIDE
//   BOOT --network invalid--> FAULT (stays until reset: fail-safe commands only)
//   RUNNING/SAFETY_OVERRIDE --sensor timeout | accelerator failure | host heartbeat lost | bus-off-->
//   FAIL_SAFE --recovery_steps good steps in a row (frames clean, accelerator answering)--> RUNNING
// In FAIL_SAFE and FAULT every complete step is answered with the fail-safe command, controlled
// braking in lane: fail_safe_brake and a steering law that holds the lateral position the car had when
// the fail-safe began (its lane) and its heading along the road.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "cpsdrive/fw/app/observation.h"
#include "cpsdrive/fw/app/safety_monitor.h"
#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/fw/can_rx.h"

namespace cpsdrive::fw {

// What the nine actions apply, in 0.001 units (the simulator's action_levels defaults; a contract test
// ties the two). action = 3 * steer index (left, straight, right) + longitudinal index (brake, hold,
// accelerate).
struct ecu_action_levels {
  int16_t steer_milli = 120;
  int16_t brake_milli = 200;
  int16_t hold_milli = 150;
  int16_t accel_milli = 500;
};

struct ecu_config {
  ecu_action_levels actions{};
  safety_config safety{};
  bool safety_enabled = true;
  uint32_t control_period_ms = 20;
  uint32_t sensor_timeout_ms = 60;           // no complete step for this long while driving: fail-safe
  uint32_t host_heartbeat_timeout_ms = 300;  // once heard, the host must stay audible
  uint32_t step_deadline_ms = 10;            // last SENSOR frame of a step to its ACTUATION
  uint32_t recovery_steps = 5;               // good steps in a row that end the fail-safe state
  uint32_t status_period_ms = 100;           // heartbeat, status and fault frames
  int16_t fail_safe_brake_milli = 300;
  uint8_t e2e_max_delta = 2;  // alive-counter jump still accepted as "some lost"
};

enum ecu_infer_result : uint8_t {
  ecu_infer_ok = 0,
  ecu_infer_timeout,
  ecu_infer_error,
  ecu_infer_bad_action
};

struct ecu_ports {
  void* ctx;
  bool (*send)(void* ctx, const can_frame* frame);  // false when the frame could not be queued
  // The accelerator: action 0..8 and the time it took in CPU cycles.
  ecu_infer_result (*infer)(void* ctx, const int16_t obs[observation_elements], uint32_t* action,
                            uint32_t* cycles);
  // Milliseconds now, read when the step's ACTUATION is queued, to check the step's deadline against
  // the time its last SENSOR frame was handed in. May be null (then no deadline is checked).
  uint32_t (*now_ms)(void* ctx);
};

struct ecu_stats {
  uint32_t steps;       // complete sensor sets handled
  uint32_t actuations;  // ACTUATION frames queued
  uint32_t send_failures;
  uint32_t incomplete_steps;  // sets abandoned because a frame of a newer step came first
  uint32_t e2e_crc, e2e_repeated, e2e_sequence, e2e_some_lost, decode_errors, other_frames;
  uint32_t deadline_misses;
  uint32_t accel_failures;
  uint32_t fail_safe_entries, recoveries;
  uint32_t host_heartbeats;
  uint32_t last_inference_cycles, max_inference_cycles;
};

// What the last step did (telemetry and tests).
struct ecu_step_report {
  uint32_t step;
  uint8_t counter;
  uint8_t policy_action;
  uint8_t applied_action;
  actuation_source source;
  uint8_t reasons;  // safety_reason bits
  int16_t steer_milli, throttle_milli, brake_milli;
};

struct ecu_core {
  ecu_config config;
  ecu_ports ports;
  ecu_state state;
  message_rx rx;
  // Step assembly.
  sensor_step pending;
  uint8_t pending_have;  // one bit per SENSOR message
  uint8_t pending_counter;
  uint8_t pending_worst;  // worst e2e_status seen in the set (ECU_STATUS)
  uint8_t period_seen;    // SENSOR messages seen in the current control period (E2E no-new-data)
  uint32_t period_start_ms;
  sensor_step last;  // the last complete set
  bool have_last;
  uint32_t last_step_ms;
  // Host liveness.
  bool host_heard;
  uint32_t host_heartbeat_ms;
  // Faults.
  uint32_t active_faults;
  fault_code last_fault;
  uint16_t fault_count;
  bool faults_changed;
  bool step_clean;  // no transient fault since the last complete step
  uint32_t good_steps;
  // The fail-safe's lane: the lateral offset (0.001 of the half width) at its first command.
  bool fail_safe_held;
  int32_t fail_safe_lateral;
  // Periodic frames.
  uint32_t boot_ms;
  uint32_t next_status_ms;
  ecu_step_report report;
  safety_monitor safety;
  ecu_stats stats;
};

// The fail-safe's steering in 0.001 of full lock, from SENSOR_EGO raw values (lateral offset in 0.001
// of the half width, heading error in 0.002 rad): against the drift from the held offset (the one the
// car had when the fail-safe began: the offset is measured from the road's centre, so holding it holds
// the lane) and against the heading error, 0.3 per full offset and 1 per radian, at most 0.2. The host
// applies the same law when the ECU misses a deadline (host/src/hil/actuation.cpp).
int16_t ecu_fail_safe_steer_milli(int32_t lateral_raw, int32_t held_lateral_raw, int32_t heading_raw);

void ecu_core_init(ecu_core* e, const ecu_config* config, const ecu_ports* ports, uint32_t now_ms);
// End of boot: the network was loaded into the accelerator (WAIT_HOST) or not (FAULT).
void ecu_core_boot_done(ecu_core* e, bool network_loaded, uint32_t now_ms);
void ecu_core_on_frame(ecu_core* e, const can_frame* frame, uint32_t now_ms);
// Timeouts and periodic frames; call at least every millisecond or two.
void ecu_core_on_tick(ecu_core* e, uint32_t now_ms);
// A fault the platform detected (CAN bus-off, a watchdog reset before this boot).
void ecu_core_raise(ecu_core* e, fault_code code, uint32_t now_ms);
inline bool ecu_state_driving(ecu_state s) {
  return s == ecu_state::running || s == ecu_state::safety_override;
}
// The LEDs: bit 0 driving, bit 1 safe state (override or fail-safe), bit 2 fault, bit 3 waiting for
// the host, bit 4 a fault is active.
uint8_t ecu_core_leds(const ecu_core* e);
// The actuator command of an action.
void ecu_action_controls(const ecu_action_levels* levels, uint8_t action, int16_t* steer, int16_t* throttle,
                         int16_t* brake);

}  // namespace cpsdrive::fw
