// cpsdrive::fw wheel arithmetic of the encoder driver: encoder counts to millimetres, exactly and
// with 32-bit divisions only (the soft MCU has a 32-bit divider; a 64-bit division would pull
// libgcc's __divdi3 into the image). Freestanding: C headers only.
//
// A distance is kept as an integer number of millimetres plus the exact remainder, so summing
// count differences (odometry) loses nothing however often it is done: after N revolutions the
// total is floor(N * circumference) whatever the step sizes were.
#pragma once

#include <stdbool.h>
#include <stdint.h>

namespace cpsdrive::fw {

struct qei_geometry {
  uint32_t counts_per_rev;    // counts of COUNT per wheel revolution in the configured mode
  uint32_t circumference_um;  // the wheel's rolling circumference in micrometres
};

// Limits of the arithmetic: 1 <= counts_per_rev <= 65536, circumference_um >= 1 and
// (circumference_um / 1000) * counts_per_rev < 2^32 (e.g. 65 m at 65536 counts).
bool qei_geometry_valid(const qei_geometry* g);

// counts * circumference_um / counts_per_rev micrometres = mm + rem / (1000 * counts_per_rev) mm,
// with 0 <= rem < 1000 * counts_per_rev (mm rounded toward minus infinity).
struct qei_distance {
  int64_t mm;
  uint32_t rem;
};

qei_distance qei_counts_to_mm(const qei_geometry* g, int32_t counts);

// acc += counts (exact: the remainders carry).
void qei_distance_add(qei_distance* acc, const qei_geometry* g, int32_t counts);

// A speed in counts per second as mm/s, rounded toward zero and saturated to int32.
int32_t qei_counts_per_s_to_mm_s(const qei_geometry* g, int64_t counts_per_s);

}  // namespace cpsdrive::fw
