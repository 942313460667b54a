// cpsdrive::fw the ECU application on the board's drivers (ecu_app.h).
#include "cpsdrive/fw/app/ecu_app.h"

#include "cpsdrive/fw/app/telemetry.h"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

#include <string.h>

namespace cpsdrive::fw {
namespace {

constinit ecu_app g_app{};

uint32_t now_cycles() {
  return timer_now_cycles(&g_app.tm);
}

// ---------------------------------------------------------------- ports of the control logic
bool port_send(void* ctx, const can_frame* f) {
  return sja1000_send(&static_cast<ecu_app*>(ctx)->can, f);
}

uint32_t port_now_ms(void* ctx) {
  return ecu_app_now_ms(static_cast<ecu_app*>(ctx));
}

ecu_infer_result port_infer(void* ctx, const int16_t obs[observation_elements], uint32_t* action,
                            uint32_t* cycles) {
  ecu_app* a = static_cast<ecu_app*>(ctx);
  const ddqn_accel_result r = ddqn_accel_infer(&a->accel, obs, ecu_accel_timeout_cycles, action, nullptr);
  *cycles = a->accel.stats.last_cycles;
  switch (r) {
    case ddqn_accel_ok:
      return ecu_infer_ok;
    case ddqn_accel_timeout:
    case ddqn_accel_busy:
      return ecu_infer_timeout;
    case ddqn_accel_bad_action:
      return ecu_infer_bad_action;
    case ddqn_accel_bad_status:
      break;
  }
  return ecu_infer_error;
}

// ---------------------------------------------------------------- interrupt handlers (intc lines)
void on_can(void* ctx) {
  sja1000_isr(&static_cast<ecu_app*>(ctx)->can);
}
void on_timer(void* ctx) {
  timer_isr(&static_cast<ecu_app*>(ctx)->tm);
}
void on_uart(void* ctx) {
  uart16550_isr(&static_cast<ecu_app*>(ctx)->uart);
}
void on_qei(void* ctx) {
  qei_isr(&static_cast<ecu_app*>(ctx)->enc);
}
void on_gpio(void* ctx) {
  gpio_isr(&static_cast<ecu_app*>(ctx)->io);
}
void on_wdt(void* ctx) {
  ecu_app* a = static_cast<ecu_app*>(ctx);
  const uint32_t before = a->wd.first_stage_count;
  wdt_isr(&a->wd);
  // A call without WDS is the controller's latch of a level that the kick has since cleared.
  if (a->wd.first_stage_count == before) return;
  ++a->stats.watchdog_first_stage;
  // WDS stays set until the main loop kicks: the level would re-enter this handler forever, so the
  // line is masked here and unmasked by the kick.
  intc_disable(&a->ic, board::irq_wdt);
}
void on_imu(void* ctx) {
  imu_isr(&static_cast<ecu_app*>(ctx)->motion);
}
void on_revolution(void* user, int32_t revolutions, int32_t direction) {
  (void)revolutions;
  (void)direction;
  ++static_cast<ecu_app*>(user)->revolutions_pending;
}

// The weight image's length from its own header (word 2 = parameter count): the kernel checks the
// rest (magic, layout, checksum) and refuses a bad image with a status.
uint32_t image_words_in_flash() {
  const uint32_t params = hal::read32(board::weights_flash_base + 8);
  const uint32_t max_words = board::weights_flash_size / 4;
  return params < max_words - 4 ? params + 4 : max_words;
}

void send_telemetry(ecu_app* a) {
  const ecu_step_report& r = a->core.report;
  telemetry_record t{};
  t.ecu_state = static_cast<uint8_t>(a->core.state);
  t.action = r.applied_action;
  t.source = static_cast<uint8_t>(r.source);
  t.step = r.step;
  t.uptime_ms = ecu_app_now_ms(a);
  t.position_mm = static_cast<int32_t>(qei_distance_mm(&a->enc));
  t.heading_mrad = a->heading_urad / 1000;
  // The wheel's angle in 0.01 degree: counts * 36000 / counts per revolution (4096 at x4).
  t.wheel_angle_cdeg =
      static_cast<uint16_t>(qei_wheel_angle_counts(&a->enc) * 36000u / a->enc.geo.counts_per_rev);
  t.steer_milli = r.steer_milli;
  t.revolutions = static_cast<uint16_t>(a->enc.revolutions);
  const uint32_t ov = a->core.safety.stats.overrides;
  t.overrides = static_cast<uint16_t>(ov > 65535u ? 65535u : ov);
  t.leds = a->leds;  // the byte the GPIO shows now (ecu_app_poll drives it once per pass)
  // The encoder interface's velocity capture (counts over the last 10 ms period) in mm/s.
  t.speed_mmps = qei_velocity_mm_s(&a->enc);
  uint8_t frame[telemetry_frame_max];
  const size_t n = telemetry_encode(&t, frame, sizeof frame);
  if (uart16550_write(&a->uart, frame, n) == n) {
    ++a->stats.telemetry_records;
  } else {
    ++a->stats.telemetry_dropped;  // the UART is behind: a record is dropped whole, never cut
  }
}

// Heading: the IMU's yaw rate integrated over its sample period (100 Hz: 10 ms), in micro-radians.
void integrate_heading(ecu_app* a) {
  imu_sample s{};
  if (!imu_latest(&a->motion, &s) || s.seq == a->last_imu_seq) return;
  const uint32_t samples = s.seq - a->last_imu_seq;  // a missed sample counts at the latest rate
  a->last_imu_seq = s.seq;
  a->heading_urad += s.yaw_rate_mrad_s * 10 * static_cast<int32_t>(samples > 10 ? 10 : samples);
  constexpr int32_t pi_urad = 3141593;
  while (a->heading_urad > pi_urad) a->heading_urad -= 2 * pi_urad;
  while (a->heading_urad < -pi_urad) a->heading_urad += 2 * pi_urad;
}

}  // namespace

ecu_app* ecu_app_instance(void) {
  return &g_app;
}

void ecu_app_init(ecu_app* a) {
  (void)hal::irq_save_disable();
  const ecu_app_stats kept = a->stats;  // counters since power-on survive an application restart
  // memset, not `*a = ecu_app{}`: the compiler may build that value in a 2 KiB temporary on the
  // stack, which is the whole of the soft core's stack (the rv32 test's stack paint caught it).
  memset(a, 0, sizeof *a);
  a->stats = kept;
  ++a->stats.boots;

  intc_init(&a->ic, board::intc_base);
  (void)timer_init(&a->tm, board::timer_base, timer_cycles_per_ms, nullptr, nullptr);
  wdt_init(&a->wd, board::wdt_base);
  gpio_init(&a->io, board::gpio_base);
  const uart16550_config uc{
      {board::uart_base + board::uart_reg_offset, board::uart_reg_shift, 4}, board::uart_hz, ecu_uart_baud};
  (void)uart16550_init(&a->uart, &uc);
  const sja1000_config cc = sja1000_board_config();
  const bool can_ok = sja1000_init(&a->can, &cc);
  const qei_config qc{board::qei_base,
                      qei_mode_x4,
                      ecu_encoder_ticks_per_rev,
                      ecu_wheel_circumference_um,
                      board::cpu_hz / 100,
                      on_revolution,
                      a};
  (void)qei_init(&a->enc, &qc);
  (void)imu_init(&a->motion, board::imu_base, imu_odr_100_hz, true);
  ddqn_accel_init(&a->accel, board::accel_ctrl_base, board::accel_bram_state, now_cycles);
  a->network_ok = ddqn_accel_load_weights(&a->accel, board::weights_flash_base, image_words_in_flash(),
                                          ecu_accel_timeout_cycles * 10) == ddqn_accel_ok;

  intc_attach(&a->ic, board::irq_can, on_can, a);
  intc_attach(&a->ic, board::irq_timer, on_timer, a);
  intc_attach(&a->ic, board::irq_uart, on_uart, a);
  intc_attach(&a->ic, board::irq_qei, on_qei, a);
  intc_attach(&a->ic, board::irq_gpio, on_gpio, a);
  intc_attach(&a->ic, board::irq_wdt, on_wdt, a);
  intc_attach(&a->ic, board::irq_imu, on_imu, a);
  const uint8_t lines[] = {board::irq_can,  board::irq_timer, board::irq_uart, board::irq_qei,
                           board::irq_gpio, board::irq_wdt,   board::irq_imu};
  for (uint8_t line : lines) intc_enable(&a->ic, line);

  const ecu_config config{};
  const ecu_ports ports{a, port_send, port_infer, port_now_ms};
  ecu_core_init(&a->core, &config, &ports, 0);
  ecu_core_boot_done(&a->core, a->network_ok, 0);
  if (wdt_reset_was_watchdog(&a->wd)) ecu_core_raise(&a->core, fault_code::watchdog_reset, 0);
  if (!can_ok) ecu_core_raise(&a->core, fault_code::can_bus_off, 0);
  wdt_start(&a->wd);
  hal::irq_enable();
}

void ecu_app_idle(ecu_app* a) {
  // Interrupts off while deciding to sleep: an interrupt that arrives between the check and the wfi
  // still wakes the core (wfi wakes on a pending interrupt even with interrupts disabled) and is taken
  // at the restore, so no wake-up is lost and the loop reacts at once.
  const uint32_t s = hal::irq_save_disable();
  const bool work = a->revolutions_pending != 0 || a->can.rx_count != 0 ||
                    ecu_app_now_ms(a) != a->polled_at_ms || a->io.presses_pending != 0;
  if (!work) hal::wait_for_interrupt();
  hal::irq_restore(s);
}

void ecu_app_irq(ecu_app* a) {
  intc_dispatch(&a->ic);
}

void ecu_app_poll(ecu_app* a) {
  ++a->stats.loops;
  const uint32_t now = ecu_app_now_ms(a);
  a->polled_at_ms = now;
  can_frame f;
  while (sja1000_receive(&a->can, &f)) ecu_core_on_frame(&a->core, &f, ecu_app_now_ms(a));
  ecu_core_on_tick(&a->core, now);

  // CAN bus-off: report it once, try the recovery sequence after a pause.
  if (sja1000_state(&a->can) == sja1000_bus_off) {
    if (!a->bus_off_reported) {
      a->bus_off_reported = true;
      a->bus_off_since_ms = now;
      ecu_core_raise(&a->core, fault_code::can_bus_off, now);
    } else if (now - a->bus_off_since_ms >= ecu_bus_off_recovery_ms && !a->can.recovering) {
      sja1000_recover(&a->can);
      ++a->stats.bus_off_recoveries;
    }
  } else {
    a->bus_off_reported = false;
  }

  integrate_heading(a);
  const uint32_t s = hal::irq_save_disable();
  const uint32_t revs = a->revolutions_pending;
  a->revolutions_pending = 0;
  hal::irq_restore(s);
  for (uint32_t k = 0; k < revs && k < 4; ++k) send_telemetry(a);  // a burst is capped: the UART is slow

  uint8_t leds = ecu_core_leds(&a->core);
  if (a->bus_off_reported) leds |= 1u << 5;
  if (wdt_reset_was_watchdog(&a->wd)) leds |= 1u << 6;
  if ((now / 500u) & 1u) leds |= 1u << 7;  // alive blink, 1 Hz
  if (leds != a->leds) {
    a->leds = leds;
    gpio_set_leds(&a->io, leds);
  }

  if (now != a->kicked_at_ms) {  // progress: time passed and the loop came round
    a->kicked_at_ms = now;
    wdt_kick(&a->wd);
    intc_enable(&a->ic, board::irq_wdt);
    ++a->stats.kicks;
  }

  if (gpio_take_reset_press(&a->io)) ecu_app_init(a);  // a clean restart of the application
}

}  // namespace cpsdrive::fw
