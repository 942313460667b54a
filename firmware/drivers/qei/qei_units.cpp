// cpsdrive::fw encoder counts to millimetres with 32-bit divisions only (qei_units.h).
#include "cpsdrive/fw/drivers/qei_units.h"

namespace cpsdrive::fw {
namespace {

// Floor division with a non-negative remainder (C++ division truncates toward zero).
void floor_divmod(int32_t n, int32_t d, int32_t* q, int32_t* r) {
  *q = n / d;
  *r = n % d;
  if (*r < 0) {
    *r += d;
    *q -= 1;
  }
}

}  // namespace

bool qei_geometry_valid(const qei_geometry* g) {
  if (g->counts_per_rev == 0 || g->counts_per_rev > 65536u || g->circumference_um == 0) return false;
  return g->circumference_um / 1000u <= 0xFFFFFFFFu / g->counts_per_rev;
}

// In units of u = 1 / counts_per_rev micrometre the distance is counts * circumference_um, and
// 1 mm = 1000 * cpr u. With counts = q cpr + r and circumference = 1000 cm + cu (um):
//   counts * circumference = q cm (1000 cpr) + q cu cpr + r cm 1000 + r cu,
// and q = 1000 q1 + q0 so that every product below fits in 32 bits (or is a 64-bit product
// added to the millimetres, which needs no division).
qei_distance qei_counts_to_mm(const qei_geometry* g, int32_t counts) {
  const int32_t cpr = static_cast<int32_t>(g->counts_per_rev);
  const uint32_t ucpr = g->counts_per_rev;
  const uint32_t cm = g->circumference_um / 1000u;
  const uint32_t cu = g->circumference_um % 1000u;
  const uint32_t den = 1000u * ucpr;  // u per mm

  int32_t q, r;
  floor_divmod(counts, cpr, &q, &r);
  int32_t q1, q0;
  floor_divmod(q, 1000, &q1, &q0);

  // Whole revolutions: q cm mm, and q cu um = q1 cu mm + q0 cu um.
  int64_t mm = static_cast<int64_t>(q) * cm + static_cast<int64_t>(q1) * cu;
  const uint32_t q0cu = static_cast<uint32_t>(q0) * cu;  // < 10^6 um
  mm += q0cu / 1000u;
  // The remaining r < cpr counts: r cm / cpr mm, the rest in u.
  const uint32_t a = static_cast<uint32_t>(r) * cm;  // < cpr * cm < 2^32 (qei_geometry_valid)
  mm += a / ucpr;
  // Three terms, each below 1000 cpr: the sum stays below 3000 * 65536 < 2^32.
  uint32_t rem = (q0cu % 1000u) * ucpr + (a % ucpr) * 1000u + static_cast<uint32_t>(r) * cu;
  mm += rem / den;
  rem %= den;
  return {mm, rem};
}

void qei_distance_add(qei_distance* acc, const qei_geometry* g, int32_t counts) {
  const qei_distance d = qei_counts_to_mm(g, counts);
  const uint32_t den = 1000u * g->counts_per_rev;
  acc->mm += d.mm;
  acc->rem += d.rem;  // both < den <= 65536000: no overflow
  if (acc->rem >= den) {
    acc->rem -= den;
    acc->mm += 1;
  }
}

int32_t qei_counts_per_s_to_mm_s(const qei_geometry* g, int64_t counts_per_s) {
  const bool negative = counts_per_s < 0;
  // |counts_per_s| clamped to int32 (no negation of INT64_MIN): beyond it the speed is nonsense.
  int64_t magnitude = negative ? (counts_per_s < -INT32_MAX ? INT32_MAX : -counts_per_s)
                               : (counts_per_s > INT32_MAX ? INT32_MAX : counts_per_s);
  const int64_t mm = qei_counts_to_mm(g, static_cast<int32_t>(magnitude)).mm;  // floor = toward zero here
  const int64_t clamped = mm > INT32_MAX ? INT32_MAX : mm;
  return static_cast<int32_t>(negative ? -clamped : clamped);
}

}  // namespace cpsdrive::fw
