// cpsdrive::fw the IMU driver (portable): checks the part's id, sets the output data rate and
// block data update, reads whole samples (never two samples mixed), and from its ISR keeps the
// newest sample for the control loop. Values are integers in the part's units (imu_regs.h):
// mm/s^2 for the accelerations, mrad/s for the yaw rate.
//
// Concurrency: one task context and imu_isr. A read of the block is a sequence of register reads
// whose first one latches the rest, so the task side reads with interrupts off (the ISR reading
// in between would re-latch). Freestanding: C headers only, static storage.
#pragma once

#include <stdbool.h>
#include <stdint.h>

#include "cpsdrive/fw/drivers/imu_regs.h"

namespace cpsdrive::fw {

enum imu_odr : uint8_t {
  imu_odr_12_5_hz = 0,
  imu_odr_25_hz = 1,
  imu_odr_50_hz = 2,
  imu_odr_100_hz = 3,
  imu_odr_200_hz = 4,
  imu_odr_400_hz = 5,
  imu_odr_800_hz = 6,
  imu_odr_1600_hz = 7
};

struct imu_sample {
  int32_t accel_long_mm_s2;  // + forward
  int32_t accel_lat_mm_s2;   // + left
  int32_t yaw_rate_mrad_s;   // + left turn
  uint32_t seq;              // the part's sample number (SAMPLE_COUNT): 1 for the first
};

struct imu_stats {
  uint32_t interrupts;  // imu_isr calls
  uint32_t samples;     // new samples read (by the ISR or imu_read)
  uint32_t missed;      // samples the part produced that were never read (seq gaps)
  uint32_t overruns;    // STATUS.OVR seen
};

struct imu {
  uint32_t base;  // fw::board::imu_base on the ECU board
  uint32_t last_seq;
  imu_sample latest;  // the ISR's newest sample
  bool have_latest;
  imu_stats stats;
};

// false (registers untouched) when WHO_AM_I is not imu_who_am_i_value or odr is out of range.
// Otherwise: power-down, clears OVR, then measures at `odr` with block data update, and with the
// data-ready interrupt when `interrupt` (the processor's interrupts are the application's business).
bool imu_init(imu* m, uint32_t base, imu_odr odr, bool interrupt);

// Reads the newest sample as one block; true when it is one this driver had not read before.
bool imu_read(imu* m, imu_sample* out);

// The data-ready interrupt: reads the new sample into m->latest.
void imu_isr(imu* m);

// The ISR's newest sample (copied with interrupts off); false before the first one.
bool imu_latest(const imu* m, imu_sample* out);

void imu_get_stats(const imu* m, imu_stats* out);

}  // namespace cpsdrive::fw
