// cpsdrive::fw the safety monitor (safety_monitor.h).
#include "cpsdrive/fw/app/safety_monitor.h"

#include <string.h>

namespace cpsdrive::fw {
namespace {

int32_t abs32(int32_t v) {
  return v < 0 ? -v : v;
}

// action = 3 * steer index + longitudinal index (steer 0 left, 1 straight, 2 right; 0 brake).
uint8_t with_brake(uint8_t action) {
  return static_cast<uint8_t>((action / 3) * 3);
}
uint8_t with_steer(uint8_t action, uint8_t steer_index) {
  return static_cast<uint8_t>(steer_index * 3 + action % 3);
}

}  // namespace

void safety_monitor_init(safety_monitor* m, const safety_config* config) {
  memset(m, 0, sizeof *m);  // in place: a value-initialised temporary would be a large stack frame
  m->config = *config;
  safety_monitor_restart(m);
}

void safety_monitor_restart(safety_monitor* m) {
  m->have_prev = false;
  m->prev_let_through = false;
}

int32_t safety_required_gap_cm(const safety_config* c, int32_t v_ant, int32_t a_ant, int32_t v_post,
                               int32_t a_post) {
  const int32_t r = c->response_delay_ms;  // <= 600 ms (safety_config)
  // |a| is bounded at 50 m/s^2, beyond any car's: a finite difference across a jump in the speed
  // signal (a new car ahead) must not overflow the products below.
  const int32_t abs_a_ant = abs32(a_ant) > 5000 ? 5000 : abs32(a_ant);
  // v_ant + |a_ant| R in 0.001 cm/s (v <= 10000 cm/s, |a| R <= 5000 * 600: within 32 bits), so the
  // closing speed is not truncated before it is squared.
  const int32_t reach_milli = v_ant * 1000 + abs_a_ant * r;
  int32_t first = 0;
  if (reach_milli < v_post * 1000) {
    int32_t d = abs_a_ant - (abs32(a_post) > 5000 ? 5000 : abs32(a_post));
    if (d >= 0 && d < c->min_decel_difference_cms2) d = c->min_decel_difference_cms2;
    if (d < 0 && d > -c->min_decel_difference_cms2) d = -c->min_decel_difference_cms2;
    const uint32_t abs_d = static_cast<uint32_t>(abs32(d));
    // closing^2 / (2 D): with closing in mm/s, (mm/s)^2 / (200 cm/s^2) is cm; a closing speed below
    // 65.5 m/s keeps the square within 32 bits, above it cm/s resolution is plenty.
    const uint32_t closing_mm = static_cast<uint32_t>((v_post * 1000 - reach_milli + 50) / 100);
    uint32_t q = 0;
    if (closing_mm <= 65535u) {
      q = closing_mm * closing_mm / (200u * abs_d);
    } else {
      const uint32_t closing_cm = closing_mm / 10;
      q = closing_cm * closing_cm / (2u * abs_d);
    }
    first = d > 0 ? static_cast<int32_t>(q) : -static_cast<int32_t>(q);
  }
  // |a_ant| R^2 / 2 in cm: a (cm/s^2) * R^2 (ms^2) / 2e6.
  const int32_t second =
      static_cast<int32_t>(static_cast<uint32_t>(abs_a_ant) * static_cast<uint32_t>(r * r) / 2000000u);
  const int32_t p = first - second;
  return p > 0 ? p : 0;
}

safety_decision safety_monitor_check(safety_monitor* m, const sensor_step* s, uint8_t policy_action,
                                     int32_t dt_ms) {
  const safety_config& c = m->config;
  safety_decision d{};
  d.policy_action = policy_action;
  d.applied_action = policy_action;
  d.gap_cm = -1;
  d.required_gap_cm = c.min_gap_cm;
  d.ttc_ms = -1;
  const int32_t v_post = s->ego.speed;                   // raw 0.01 m/s = cm/s
  const int32_t a_post = s->encoder_imu.accel_long * 5;  // raw 0.05 m/s^2 = 5 cm/s^2
  if (s->gap.gap != gap_no_vehicle_raw) {
    d.gap_cm = static_cast<int32_t>(s->gap.gap) * 5;  // raw 0.05 m = 5 cm
    const int32_t v_ant = v_post + s->gap.rel_speed;
    // Eq. 9: the car ahead's acceleration as the finite difference of its speed over the step.
    int32_t a_ant = 0;
    if (m->have_prev && dt_ms > 0) a_ant = (v_ant - m->prev_ahead_speed_cms) * 1000 / dt_ms;
    m->prev_ahead_speed_cms = v_ant;
    m->have_prev = true;
    const int32_t eq7 = safety_required_gap_cm(&c, v_ant < 0 ? 0 : v_ant, a_ant, v_post, a_post);
    if (eq7 > d.required_gap_cm) d.required_gap_cm = eq7;
    if (d.gap_cm < d.required_gap_cm) d.reasons |= safety_reason_gap;
    const int32_t closing = v_post - v_ant;
    if (closing > 0) {
      d.ttc_ms =
          static_cast<int32_t>(static_cast<uint32_t>(d.gap_cm) * 1000u / static_cast<uint32_t>(closing));
      if (d.ttc_ms < c.ttc_min_ms) d.reasons |= safety_reason_ttc;
    }
  } else {
    m->have_prev = false;  // a new car ahead starts a new finite difference
  }
  uint8_t applied = policy_action;
  if (d.reasons & (safety_reason_gap | safety_reason_ttc)) applied = with_brake(applied);
  // Lane edge: + offset = left of the centre, + heading = nose left. Steer back unless already
  // heading back towards the centre.
  const int32_t lat = s->ego.lateral_offset;
  const int32_t heading = s->ego.heading_error;
  if (lat > c.lane_edge_milli && heading >= 0) {
    d.reasons |= safety_reason_lane_edge;
    applied = with_steer(applied, 2);  // right
  } else if (lat < -c.lane_edge_milli && heading <= 0) {
    d.reasons |= safety_reason_lane_edge;
    applied = with_steer(applied, 0);  // left
  }
  d.applied_action = applied;

  safety_stats& st = m->stats;
  ++st.steps;
  if (d.reasons) {
    ++st.overrides;
    if (d.reasons & safety_reason_gap) ++st.gap;
    if (d.reasons & safety_reason_ttc) ++st.ttc;
    if (d.reasons & safety_reason_lane_edge) ++st.lane_edge;
    if (m->prev_let_through) ++st.unsafe_outcomes;
  }
  m->prev_let_through = d.reasons == 0;
  m->log[m->log_next % safety_log_size] = d;
  ++m->log_next;
  return d;
}

}  // namespace cpsdrive::fw
