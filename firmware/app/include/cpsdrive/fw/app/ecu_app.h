// cpsdrive::fw the ECU firmware's application: ecu_core (the control logic) wired to the board's
// drivers. Boot (ecu_app_init), the main loop's body (ecu_app_poll: never blocks, the caller sleeps in
// wait-for-interrupt between calls) and the external interrupt handler (ecu_app_irq, which the rv32
// trap entry or the hosted board calls). One instance, static storage (ecu_app_instance).
//
// Time: the 1 ms timer tick counts milliseconds (no 64-bit division anywhere); the free-running timer
// counter times the accelerator. The watchdog is kicked only by the main loop and only when the tick
// has advanced since the last kick, so a loop stuck anywhere (a driver spinning, an interrupt storm)
// lets it expire: its first stage is reported, its second resets the board, and the next boot reports
// WATCHDOG_RESET. The reset switch restarts the application: every driver and the control logic are
// initialised again, the network reloaded. On each wheel revolution (the encoder's index interrupt) a
// telemetry record goes out on the UART. Freestanding.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/app/ecu_core.h"
#include "cpsdrive/fw/drivers/ddqn_accel.h"
#include "cpsdrive/fw/drivers/gpio.h"
#include "cpsdrive/fw/drivers/imu.h"
#include "cpsdrive/fw/drivers/intc.h"
#include "cpsdrive/fw/drivers/qei.h"
#include "cpsdrive/fw/drivers/sja1000.h"
#include "cpsdrive/fw/drivers/timer.h"
#include "cpsdrive/fw/drivers/uart16550.h"
#include "cpsdrive/fw/drivers/wdt.h"

namespace cpsdrive::fw {

inline constexpr uint32_t ecu_uart_baud = 115200;
inline constexpr uint32_t ecu_encoder_ticks_per_rev = 1024;      // the vehicle's encoder (DBC comment)
inline constexpr uint32_t ecu_wheel_circumference_um = 1947787;  // 2 pi 0.31 m
inline constexpr uint32_t ecu_accel_timeout_cycles = 100000;     // 1 ms: the kernel needs 1.4 us
inline constexpr uint32_t ecu_bus_off_recovery_ms = 100;

struct ecu_app_stats {
  uint32_t boots;  // ecu_app_init calls since power-on (the reset switch adds one)
  uint32_t loops;  // ecu_app_poll calls
  uint32_t kicks;
  uint32_t watchdog_first_stage;
  uint32_t telemetry_records, telemetry_dropped;
  uint32_t bus_off_recoveries;
};

struct ecu_app {
  intc ic;
  timer tm;
  wdt wd;
  gpio io;
  uart16550 uart;
  sja1000 can;
  qei enc;
  imu motion;
  ddqn_accel accel;
  ecu_core core;
  bool network_ok;
  uint32_t revolutions_pending;  // set by the index interrupt; read with interrupts off (the
                                 // critical section is a compiler barrier)
  uint32_t kicked_at_ms;
  uint32_t polled_at_ms;
  uint32_t last_imu_seq;
  int32_t heading_urad;  // integrated yaw rate, wrapped to +-pi
  uint8_t leds;
  bool bus_off_reported;
  uint32_t bus_off_since_ms;
  ecu_app_stats stats;
};

ecu_app* ecu_app_instance(void);
// Boots the application: drivers, the network into the accelerator, the watchdog, interrupts on.
void ecu_app_init(ecu_app* a);
// One pass of the main loop: received frames, ticks, the CAN controller's state, telemetry, LEDs,
// the watchdog, the reset switch.
void ecu_app_poll(ecu_app* a);
// Sleeps (wait for interrupt) unless work is pending; the main loop is
// `for (;;) { ecu_app_poll(a); ecu_app_idle(a); }`.
void ecu_app_idle(ecu_app* a);
// The external interrupt: the interrupt controller's dispatch.
void ecu_app_irq(ecu_app* a);
// Milliseconds since boot (the timer tick).
inline uint32_t ecu_app_now_ms(const ecu_app* a) {
  return a->tm.ticks;
}

}  // namespace cpsdrive::fw
