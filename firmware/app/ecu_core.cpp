// cpsdrive::fw the ECU's control logic (ecu_core.h).
#include "cpsdrive/fw/app/ecu_core.h"

#include "cpsdrive/fw/board_map.h"

#include <string.h>

namespace cpsdrive::fw {
namespace {

enum sensor_bit : uint8_t {
  bit_ego = 1,
  bit_gap = 2,
  bit_beams_a = 4,
  bit_beams_b = 8,
  bit_encoder_imu = 16
};
constexpr uint8_t all_sensors = 0x1F;

// Faults that only describe a frame or a step: active until the next clean step.
constexpr uint32_t transient_faults =
    fault_bit(fault_code::sensor_e2e_crc) | fault_bit(fault_code::sensor_e2e_sequence) |
    fault_bit(fault_code::sensor_step_mismatch) | fault_bit(fault_code::sensor_decode_range) |
    fault_bit(fault_code::deadline_miss);

// How bad an E2E status is, for ECU_STATUS.sensor_e2e_status (the worst of the set).
uint8_t severity(e2e_status s) {
  switch (s) {
    case e2e_status::ok:
      return 0;
    case e2e_status::initial:
      return 1;
    case e2e_status::ok_some_lost:
      return 2;
    case e2e_status::no_new_data:
      return 3;
    case e2e_status::repeated:
      return 4;
    case e2e_status::wrong_sequence:
      return 5;
    case e2e_status::wrong_crc:
      return 6;
  }
  return 6;
}
void note_status(ecu_core* e, e2e_status s) {
  if (severity(s) > severity(static_cast<e2e_status>(e->pending_worst)))
    e->pending_worst = static_cast<uint8_t>(s);
}

uint16_t sat16(uint32_t v) {
  return static_cast<uint16_t>(v > 65535u ? 65535u : v);
}
int16_t clamp16(int32_t v, int32_t lo, int32_t hi) {
  return static_cast<int16_t>(v < lo ? lo : (v > hi ? hi : v));
}

void send_frame(ecu_core* e, const can_frame& f) {
  if (!e->ports.send(e->ports.ctx, &f)) ++e->stats.send_failures;
}

void send_fault_codes(ecu_core* e) {
  fault_codes_raw m{};
  m.active_faults = e->active_faults;
  m.last_fault = static_cast<uint8_t>(e->last_fault);
  m.fault_count = e->fault_count;
  can_frame f{};
  if (encode_fault_codes_raw(m, &f) == codec_status::ok) send_frame(e, f);
  e->faults_changed = false;
}

void raise(ecu_core* e, fault_code code) {
  const uint32_t bit = fault_bit(code);
  if (!(e->active_faults & bit)) e->faults_changed = true;
  e->active_faults |= bit;
  e->last_fault = code;
  if (e->fault_count < 65535u) ++e->fault_count;
  if (bit & transient_faults) e->step_clean = false;
}

void enter_fail_safe(ecu_core* e) {
  e->good_steps = 0;
  if (ecu_state_driving(e->state) || e->state == ecu_state::wait_host) {
    e->state = ecu_state::fail_safe;
    ++e->stats.fail_safe_entries;
    safety_monitor_restart(&e->safety);
  }
}

// Controlled braking in lane: the fail-safe command, from the last known ego state, holding the
// lateral offset of its first command (ecu_fail_safe_steer_milli).
void fail_safe_controls(ecu_core* e, int16_t* steer, int16_t* throttle, int16_t* brake) {
  int16_t s = 0;
  if (e->have_last) {
    const int32_t lat = e->last.ego.lateral_offset;
    if (!e->fail_safe_held) {
      e->fail_safe_lateral = lat;
      e->fail_safe_held = true;
    }
    s = ecu_fail_safe_steer_milli(lat, e->fail_safe_lateral, e->last.ego.heading_error);
  }
  *steer = s;
  *throttle = 0;
  *brake = e->config.fail_safe_brake_milli;
}

void send_actuation(ecu_core* e, uint8_t counter, uint8_t policy_action, actuation_source source,
                    int16_t steer, int16_t throttle, int16_t brake) {
  actuation_raw a{};
  a.alive_counter = counter;
  a.action = policy_action;
  a.steer = steer;
  a.throttle = static_cast<uint16_t>(throttle);
  a.brake = static_cast<uint16_t>(brake);
  a.gear_request = static_cast<uint8_t>(gear_request_auto);
  a.source = static_cast<uint8_t>(source);
  can_frame f{};
  if (encode_actuation_raw(a, &f) == codec_status::ok) {
    send_frame(e, f);
    ++e->stats.actuations;
  } else {
    ++e->stats.send_failures;  // a value out of range: a firmware bug, never sent
  }
}

// now_ms: when the step's last SENSOR frame was handed in.
void run_step(ecu_core* e, uint32_t now_ms) {
  ++e->stats.steps;
  const uint32_t dt = e->have_last ? now_ms - e->last_step_ms : e->config.control_period_ms;
  e->last = e->pending;
  e->have_last = true;
  e->last_step_ms = now_ms;

  int16_t obs[observation_elements];
  observation_from_sensors(&e->pending, obs);
  uint32_t action = 4;  // straight, hold: reported when the accelerator gives nothing
  uint32_t cycles = 0;
  const ecu_infer_result ir = e->ports.infer(e->ports.ctx, obs, &action, &cycles);
  const bool infer_ok = ir == ecu_infer_ok && action < 9;
  if (infer_ok) {
    e->stats.last_inference_cycles = cycles;
    if (cycles > e->stats.max_inference_cycles) e->stats.max_inference_cycles = cycles;
  } else {
    action = 4;
    ++e->stats.accel_failures;
    raise(e, ir == ecu_infer_timeout ? fault_code::accel_timeout : fault_code::accel_bad_action);
    enter_fail_safe(e);
  }
  if (e->state == ecu_state::wait_host) e->state = ecu_state::running;

  ecu_step_report& r = e->report;
  r.step = e->stats.steps;
  r.counter = e->pending_counter;
  r.policy_action = static_cast<uint8_t>(action);
  r.reasons = 0;
  if (ecu_state_driving(e->state)) {
    safety_decision d{};
    d.applied_action = static_cast<uint8_t>(action);
    if (e->config.safety_enabled) {
      d = safety_monitor_check(&e->safety, &e->pending, static_cast<uint8_t>(action),
                               static_cast<int32_t>(dt));
    }
    r.applied_action = d.applied_action;
    r.reasons = d.reasons;
    r.source = d.reasons ? actuation_source::safety_override : actuation_source::policy;
    e->state = d.reasons ? ecu_state::safety_override : ecu_state::running;
    e->fail_safe_held = false;  // the next fail-safe holds the lane the car is in then
    ecu_action_controls(&e->config.actions, r.applied_action, &r.steer_milli, &r.throttle_milli,
                        &r.brake_milli);
  } else {
    r.applied_action = 3;  // straight, brake
    r.source = actuation_source::fail_safe;
    fail_safe_controls(e, &r.steer_milli, &r.throttle_milli, &r.brake_milli);
  }
  send_actuation(e, e->pending_counter, r.policy_action, r.source, r.steer_milli, r.throttle_milli,
                 r.brake_milli);
  if (e->ports.now_ms && e->ports.now_ms(e->ports.ctx) - now_ms > e->config.step_deadline_ms) {
    ++e->stats.deadline_misses;  // the command went out anyway: late is better than none
    raise(e, fault_code::deadline_miss);
  }

  // Recovery: only steps whose frames were all clean and whose inference worked count.
  if (e->step_clean && infer_ok) {
    e->active_faults &= ~transient_faults;
    if (e->state == ecu_state::fail_safe) {
      const bool host_ok =
          !e->host_heard || now_ms - e->host_heartbeat_ms <= e->config.host_heartbeat_timeout_ms;
      if (host_ok && ++e->good_steps >= e->config.recovery_steps) {
        e->state = ecu_state::running;
        e->active_faults = 0;
        e->faults_changed = true;
        ++e->stats.recoveries;
      }
    }
  } else {
    e->good_steps = 0;
  }
  if (e->faults_changed) send_fault_codes(e);
  e->step_clean = true;
}

// A SENSOR frame passed the checked receive: file it in the step being assembled.
void file_sensor(ecu_core* e, uint8_t bit, uint8_t counter, uint32_t now_ms) {
  if (e->pending_have && counter != e->pending_counter) {
    ++e->stats.incomplete_steps;
    raise(e, fault_code::sensor_step_mismatch);
    e->pending_have = 0;
  }
  if (!e->pending_have) e->pending_worst = static_cast<uint8_t>(e2e_status::ok);
  e->pending_counter = counter;
  e->pending_have |= bit;
  if (e->pending_have == all_sensors) {
    e->pending_have = 0;
    if (e->state != ecu_state::boot) run_step(e, now_ms);
  }
}

void note_rejection(ecu_core* e, const rx_result& r) {
  if (r.verdict == rx_verdict::e2e_rejected) {
    note_status(e, r.e2e);
    if (r.e2e == e2e_status::wrong_crc) {
      ++e->stats.e2e_crc;
      raise(e, fault_code::sensor_e2e_crc);
    } else if (r.e2e == e2e_status::repeated) {
      ++e->stats.e2e_repeated;
      raise(e, fault_code::sensor_e2e_sequence);
    } else {
      ++e->stats.e2e_sequence;
      raise(e, fault_code::sensor_e2e_sequence);
    }
  } else {
    ++e->stats.decode_errors;
    raise(e, fault_code::sensor_decode_range);
  }
}

template <class Message>
void take_sensor(ecu_core* e, const can_frame& f, Message* slot, uint8_t bit, uint32_t now_ms) {
  Message m{};
  const rx_result r = receive(&e->rx, f, &m);
  if (r.verdict != rx_verdict::accepted) {
    note_rejection(e, r);
    return;
  }
  if (r.e2e == e2e_status::ok_some_lost) ++e->stats.e2e_some_lost;
  note_status(e, r.e2e);
  e->period_seen |= bit;
  *slot = m;
  file_sensor(e, bit, m.alive_counter, now_ms);
}

void send_periodic(ecu_core* e, uint32_t now_ms) {
  ecu_heartbeat_raw hb{};
  hb.uptime = now_ms - e->boot_ms;
  can_frame f{};
  if (encode_ecu_heartbeat_raw(hb, &f) == codec_status::ok) send_frame(e, f);
  ecu_status_raw st{};
  st.ecu_state = static_cast<uint8_t>(e->state);
  st.sensor_e2e_status = e->pending_worst;
  st.deadline_misses = sat16(e->stats.deadline_misses);
  st.inference_time = sat16(e->stats.last_inference_cycles / (board::cpu_hz / 1000000u));
  st.override_count = sat16(e->safety.stats.overrides);
  if (encode_ecu_status_raw(st, &f) == codec_status::ok) send_frame(e, f);
  send_fault_codes(e);
}

}  // namespace

void ecu_action_controls(const ecu_action_levels* levels, uint8_t action, int16_t* steer, int16_t* throttle,
                         int16_t* brake) {
  const uint8_t s = action / 3, l = action % 3;
  *steer = s == 0 ? levels->steer_milli : (s == 1 ? 0 : static_cast<int16_t>(-levels->steer_milli));
  *throttle = l == 0 ? 0 : (l == 1 ? levels->hold_milli : levels->accel_milli);
  *brake = l == 0 ? levels->brake_milli : 0;
}

int16_t ecu_fail_safe_steer_milli(int32_t lateral_raw, int32_t held_lateral_raw, int32_t heading_raw) {
  const int32_t heading_mrad = heading_raw * 2;
  return clamp16(-((lateral_raw - held_lateral_raw) * 3 / 10 + heading_mrad), -200, 200);
}

void ecu_core_init(ecu_core* e, const ecu_config* config, const ecu_ports* ports, uint32_t now_ms) {
  memset(e, 0, sizeof *e);  // in place: a value-initialised temporary would be a large stack frame
  e->config = *config;
  e->ports = *ports;
  e->state = ecu_state::boot;
  message_rx_init(&e->rx, config->e2e_max_delta);
  safety_monitor_init(&e->safety, &config->safety);
  e->last_fault = fault_code::none;
  e->boot_ms = now_ms;
  e->period_start_ms = now_ms;
  e->next_status_ms = now_ms + config->status_period_ms;
  e->pending_worst = static_cast<uint8_t>(e2e_status::ok);
  e->step_clean = true;
}

void ecu_core_boot_done(ecu_core* e, bool network_loaded, uint32_t now_ms) {
  (void)now_ms;
  if (e->state != ecu_state::boot) return;
  e->state = network_loaded ? ecu_state::wait_host : ecu_state::fault;
  if (!network_loaded) raise(e, fault_code::network_invalid);
  send_fault_codes(e);
}

void ecu_core_raise(ecu_core* e, fault_code code, uint32_t now_ms) {
  (void)now_ms;
  raise(e, code);
  if (code == fault_code::can_bus_off || code == fault_code::host_heartbeat_lost ||
      code == fault_code::sensor_timeout || code == fault_code::accel_timeout) {
    enter_fail_safe(e);
  }
  if (e->faults_changed) send_fault_codes(e);
}

void ecu_core_on_frame(ecu_core* e, const can_frame* frame, uint32_t now_ms) {
  const can_frame& f = *frame;
  switch (f.id) {
    case msg_id_sensor_ego:
      take_sensor(e, f, &e->pending.ego, bit_ego, now_ms);
      break;
    case msg_id_sensor_gap:
      take_sensor(e, f, &e->pending.gap, bit_gap, now_ms);
      break;
    case msg_id_sensor_beams_a:
      take_sensor(e, f, &e->pending.beams_a, bit_beams_a, now_ms);
      break;
    case msg_id_sensor_beams_b:
      take_sensor(e, f, &e->pending.beams_b, bit_beams_b, now_ms);
      break;
    case msg_id_sensor_encoder_imu:
      take_sensor(e, f, &e->pending.encoder_imu, bit_encoder_imu, now_ms);
      break;
    case msg_id_host_heartbeat: {
      host_heartbeat_raw hb{};
      if (receive(&e->rx, f, &hb).verdict == rx_verdict::accepted) {
        e->host_heard = true;
        e->host_heartbeat_ms = now_ms;
        ++e->stats.host_heartbeats;
      }
      break;
    }
    default:
      ++e->stats.other_frames;  // other nodes' frames, our own echoes: not for the ECU
  }
}

void ecu_core_on_tick(ecu_core* e, uint32_t now_ms) {
  // E2E: a control period without a frame of a message widens its receiver's accepted jump.
  while (now_ms - e->period_start_ms >= e->config.control_period_ms) {
    e->period_start_ms += e->config.control_period_ms;
    if (e->state == ecu_state::boot || e->state == ecu_state::wait_host) {
      e->period_seen = 0;
      continue;
    }
    const size_t idx[5] = {message_traits<sensor_ego_raw>::index, message_traits<sensor_gap_raw>::index,
                           message_traits<sensor_beams_a_raw>::index,
                           message_traits<sensor_beams_b_raw>::index,
                           message_traits<sensor_encoder_imu_raw>::index};
    for (unsigned k = 0; k < 5; ++k) {
      if (!(e->period_seen & (1u << k))) (void)e2e_receiver_no_new_data(&e->rx.receivers[idx[k]]);
    }
    e->period_seen = 0;
  }
  if (ecu_state_driving(e->state) && now_ms - e->last_step_ms > e->config.sensor_timeout_ms) {
    raise(e, fault_code::sensor_timeout);
    enter_fail_safe(e);
  }
  if (e->host_heard && now_ms - e->host_heartbeat_ms > e->config.host_heartbeat_timeout_ms &&
      ecu_state_driving(e->state)) {
    raise(e, fault_code::host_heartbeat_lost);
    enter_fail_safe(e);
  }
  if (static_cast<int32_t>(now_ms - e->next_status_ms) >= 0) {
    e->next_status_ms += e->config.status_period_ms;
    send_periodic(e, now_ms);
  } else if (e->faults_changed) {
    send_fault_codes(e);
  }
}

uint8_t ecu_core_leds(const ecu_core* e) {
  uint8_t leds = 0;
  if (ecu_state_driving(e->state)) leds |= 1u << 0;
  if (e->state == ecu_state::safety_override || e->state == ecu_state::fail_safe) leds |= 1u << 1;
  if (e->state == ecu_state::fault) leds |= 1u << 2;
  if (e->state == ecu_state::wait_host) leds |= 1u << 3;
  if (e->active_faults) leds |= 1u << 4;
  return leds;
}

}  // namespace cpsdrive::fw
