// cpsdrive::fw the safety monitor: the paper's observer function, which tracks the outcome of every
// action the agent takes and may override an unsafe one before it reaches the actuators.
//
// Per control step it checks the policy's action against the step's sensor values:
// - gap: the gap to the car ahead is below the required distance, max(min_gap, Eq. 7), where Eq. 7
//   (the paper's safe distance between an anterior and a posterior vehicle, with response delay R) is
//   p = (v_ant + |a_ant| R - v_post)^2 / (2 D) - |a_ant| R^2 / 2, D = |a_ant| - |a_post| floored to
//   +-min_decel_difference (the simulator's reading, sim/include/cpsdrive/sim/reward.hpp), the squared
//   term only while closing (v_ant + |a_ant| R < v_post). v_ant = v_post + relative speed; a_ant is
//   Eq. 9's finite difference of v_ant over the step; a_post is the IMU's longitudinal acceleration.
// - time to collision: closing on the car ahead with gap / closing speed below ttc_min.
// - lane edge: the car is beyond lane_edge of the road's half width and not heading back.
// An override keeps the policy's steering and brakes (gap, time to collision), and steers back
// towards the road at the lane edge. Every decision is recorded (the observer's log: a ring of the
// last decisions) and counted by reason; an "unsafe outcome" is a step that is unsafe right after a
// step whose policy action was let through: how often danger arose while the policy was driving (a
// cut-in by another car counts too). Integer arithmetic only (cm, cm/s, cm/s^2, ms), 32-bit. Freestanding.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/app/observation.h"

namespace cpsdrive::fw {

struct safety_config {
  int32_t min_gap_cm = 500;                 // gap always wanted (5 m)
  int32_t ttc_min_ms = 1500;                // brake when a collision is nearer than this
  int32_t response_delay_ms = 60;           // Eq. 7's R: sensing, decision and actuation delay, <= 600
  int32_t min_decel_difference_cms2 = 100;  // Eq. 7's denominator floor (1 m/s^2)
  int32_t lane_edge_milli = 850;            // |lateral offset| / half width beyond which to steer back
};

enum safety_reason : uint8_t {
  safety_reason_none = 0,
  safety_reason_gap = 1u << 0,
  safety_reason_ttc = 1u << 1,
  safety_reason_lane_edge = 1u << 2,
};

struct safety_decision {
  uint8_t policy_action;    // what the accelerator chose
  uint8_t applied_action;   // what goes to the actuators
  uint8_t reasons;          // safety_reason bits; 0 = let through
  int32_t gap_cm;           // -1 when no vehicle ahead
  int32_t required_gap_cm;  // max(min_gap, Eq. 7)
  int32_t ttc_ms;           // -1 when not closing
};

inline constexpr unsigned safety_log_size = 16;

struct safety_stats {
  uint32_t steps, overrides, gap, ttc, lane_edge, unsafe_outcomes;
};

struct safety_monitor {
  safety_config config;
  int32_t prev_ahead_speed_cms;
  bool have_prev;
  bool prev_let_through;  // the previous step's policy action went to the actuators unchanged
  safety_decision log[safety_log_size];
  uint32_t log_next;
  safety_stats stats;
};

void safety_monitor_init(safety_monitor* m, const safety_config* config);
// Forgets the car ahead's history (a new episode, or after a gap in the steps).
void safety_monitor_restart(safety_monitor* m);
// Eq. 7 in cm for the given speeds (cm/s) and accelerations (cm/s^2); never negative.
int32_t safety_required_gap_cm(const safety_config* c, int32_t v_ant, int32_t a_ant, int32_t v_post,
                               int32_t a_post);
// Judges the policy's action for the step and records the decision. dt_ms: time since the previous step.
safety_decision safety_monitor_check(safety_monitor* m, const sensor_step* s, uint8_t policy_action,
                                     int32_t dt_ms);

}  // namespace cpsdrive::fw
