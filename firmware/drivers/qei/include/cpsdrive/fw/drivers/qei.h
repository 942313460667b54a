// cpsdrive::fw the quadrature encoder interface driver (portable): configures the decoder and its
// capture period, reads position and velocity, keeps the odometry (wrap-safe distance in mm from
// COUNT differences) and, from its ISR, reports every wheel revolution the index marks.
//
// Units (qei_regs.h): a tick is one quadrature edge; the driver's counts are COUNT's (ticks in
// x4, ticks / 2 in x2, ticks / 4 in x1). Speeds come out in counts per capture period and in mm/s.
//
// Concurrency: one task context and qei_isr. The odometry is updated from both (the capture
// interrupt updates it every period, so it never misses a 2^31-count wrap however rarely the
// task asks); the task side touches it only with interrupts off. Freestanding: C headers only,
// static storage (the application owns the qei object).
#pragma once

#include <stdbool.h>
#include <stdint.h>

#include "cpsdrive/fw/drivers/qei_regs.h"
#include "cpsdrive/fw/drivers/qei_units.h"

namespace cpsdrive::fw {

enum qei_mode : uint8_t { qei_mode_x4 = 0, qei_mode_x2 = 1, qei_mode_x1 = 2 };

// Called by qei_isr once per revolution the index reported, in order: revolutions is INDEX_COUNT
// after that revolution, direction +1 (forward) or -1 (backward). Runs in interrupt context.
typedef void (*qei_revolution_fn)(void* user, int32_t revolutions, int32_t direction);

struct qei_config {
  uint32_t base;                    // fw::board::qei_base on the ECU board
  qei_mode mode;                    // x4 for the full resolution
  uint32_t ticks_per_rev;           // edges per revolution, 4 x lines (the vehicle's encoder: 1024)
  uint32_t circumference_um;        // the wheel's rolling circumference (2 pi 0.31 m = 1947787 um)
  uint32_t period_cycles;           // capture period in CPU cycles; must divide fw::board::cpu_hz
  qei_revolution_fn on_revolution;  // may be null
  void* user;
};

struct qei_stats {
  uint32_t interrupts;    // qei_isr calls
  uint32_t index_events;  // revolutions reported (forward and backward)
  uint32_t captures;      // capture periods seen by the ISR
  uint32_t phase_errors;  // STATUS.PHE seen (each is one or more illegal A/B transitions)
};

struct qei {
  qei_config cfg;
  qei_geometry geo;             // counts_per_rev of the mode, the circumference
  uint32_t periods_per_second;  // cpu_hz / period_cycles
  int32_t revolutions;          // INDEX_COUNT as the ISR last reported it
  int32_t velocity;             // VELOCITY at the last capture the ISR saw (counts per period)
  uint32_t odo_count;           // COUNT at the last odometry update
  qei_distance odo;             // distance since init / qei_odometry_reset
  qei_stats stats;
};

// Stops the decoder, clears its counts and flags, programs the capture period, then enables it in
// cfg->mode with the index, capture and phase-error interrupts on (the processor's interrupts are
// the application's business). false, with the registers untouched, for a mode other than x4, x2
// or x1, ticks_per_rev not a multiple of 4, a geometry qei_geometry_valid refuses, or a period of 0
// or one that does not divide cpu_hz.
bool qei_init(qei* q, const qei_config* cfg);

// COUNT: the signed position in counts (wraps at 2^32).
int32_t qei_read_count(const qei* q);

// VELOCITY: the count change over the last complete capture period.
int32_t qei_velocity_counts(const qei* q);
// The same in mm/s, rounded toward zero.
int32_t qei_velocity_mm_s(const qei* q);

// The wheel's angle since the last index line, 0 .. counts_per_rev - 1 (COUNT - INDEX_LATCH
// modulo one revolution; before the first index, relative to the position at init).
uint32_t qei_wheel_angle_counts(const qei* q);

// Odometry: adds the (wrap-safe, int32) COUNT difference since the last update.
void qei_odometry_update(qei* q);
// Updates, then returns the distance since init in mm (rounded toward minus infinity: backward
// motion counts negative).
int64_t qei_distance_mm(qei* q);
// Zeroes the distance and takes the current COUNT as its base.
void qei_odometry_reset(qei* q);

// The interrupt handler: index (reports each revolution to on_revolution), capture (latches
// VELOCITY, updates the odometry) and phase error (counted); clears what it handled.
void qei_isr(qei* q);

void qei_get_stats(const qei* q, qei_stats* out);

}  // namespace cpsdrive::fw
