// Private to sim/src: fast_sin_cos and fast_atan2 (fast_trig.hpp) on two values at once, in the two
// lanes of an SSE2 register, for the paired vehicle substeps (vehicle.cpp). Each lane does exactly
// the operations of the scalar function, in the same order (SSE2's packed arithmetic is the same
// IEEE-754 arithmetic as its scalar arithmetic), so the results are the same bits; a pair that needs
// one of the scalar functions' hand-overs (non-finite, huge or tiny input) is done by them instead.
// Only where SSE2 is available (every x86-64); elsewhere the scalar functions are used.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>

#include "fast_trig.hpp"

namespace cpsdrive::sim::detail {

// mask ? a : b, lane by lane (mask lanes all ones or all zeros).
inline __m128d select_pd(__m128d mask, __m128d a, __m128d b) noexcept {
  return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
}

inline __m128d abs_pd(__m128d x) noexcept {
  return _mm_andnot_pd(_mm_set1_pd(-0.0), x);
}

struct sin_cos_pd {
  __m128d sin;
  __m128d cos;
};

inline sin_cos_pd fast_sin_cos_pd(__m128d x) noexcept {
  const __m128d ax = abs_pd(x);
  const __m128d in_range = _mm_and_pd(_mm_cmple_pd(ax, _mm_set1_pd(fast_trig_max_abs_rad)),
                                      _mm_cmpge_pd(ax, _mm_set1_pd(0x1p-27)));
  if (_mm_movemask_pd(in_range) != 3) {
    double v[2];
    _mm_storeu_pd(v, x);
    const sin_cos_pair lo = fast_sin_cos(v[0]);
    const sin_cos_pair hi = fast_sin_cos(v[1]);
    return {_mm_set_pd(hi.sin, lo.sin), _mm_set_pd(hi.cos, lo.cos)};
  }
  const __m128d shift = _mm_set1_pd(0x1.8p52);
  const __m128d k = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(x, _mm_set1_pd(0x1.45f306dc9c883p+3)), shift), shift);
  const __m128d r = _mm_sub_pd(_mm_sub_pd(_mm_sub_pd(x, _mm_mul_pd(k, _mm_set1_pd(0x1.921fb54400000p-4))),
                                          _mm_mul_pd(k, _mm_set1_pd(0x1.0b4611a600000p-38))),
                               _mm_mul_pd(k, _mm_set1_pd(0x1.3198a2e037073p-73)));
  const __m128d z = _mm_mul_pd(r, r);
  // Same constants and order as fast_sin_cos.
  __m128d sp = _mm_add_pd(_mm_set1_pd(-1.0 / 5040.0), _mm_mul_pd(z, _mm_set1_pd(1.0 / 362880.0)));
  sp = _mm_add_pd(_mm_set1_pd(1.0 / 120.0), _mm_mul_pd(z, sp));
  sp = _mm_add_pd(_mm_set1_pd(-1.0 / 6.0), _mm_mul_pd(z, sp));
  const __m128d sin_r = _mm_add_pd(r, _mm_mul_pd(r, _mm_mul_pd(z, sp)));
  __m128d cp = _mm_add_pd(_mm_set1_pd(-1.0 / 720.0), _mm_mul_pd(z, _mm_set1_pd(1.0 / 40320.0)));
  cp = _mm_add_pd(_mm_set1_pd(1.0 / 24.0), _mm_mul_pd(z, cp));
  cp = _mm_add_pd(_mm_set1_pd(-1.0 / 2.0), _mm_mul_pd(z, cp));
  const __m128d cos_r_minus_1 = _mm_mul_pd(z, cp);
  // k is an integer below 2^21 in magnitude: its low bits through a 32-bit conversion are those of
  // the scalar code's 64-bit one.
  alignas(16) int j[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(j), _mm_cvttpd_epi32(k));
  const auto j0 = static_cast<std::size_t>(j[0] & 63);
  const auto j1 = static_cast<std::size_t>(j[1] & 63);
  const __m128d sj = _mm_set_pd(sin_32nds[j1], sin_32nds[j0]);
  const __m128d cj = _mm_set_pd(sin_32nds[(j1 + 16) & 63], sin_32nds[(j0 + 16) & 63]);
  return {_mm_add_pd(sj, _mm_add_pd(_mm_mul_pd(sj, cos_r_minus_1), _mm_mul_pd(cj, sin_r))),
          _mm_add_pd(cj, _mm_sub_pd(_mm_mul_pd(cj, cos_r_minus_1), _mm_mul_pd(sj, sin_r)))};
}

inline __m128d fast_atan2_pd(__m128d y, __m128d x) noexcept {
  const __m128d ax = abs_pd(x);
  const __m128d ay = abs_pd(y);
  const __m128d huge = _mm_set1_pd(0x1.fffffffffffffp+1023);
  const __m128d zero = _mm_setzero_pd();
  const __m128d ok = _mm_andnot_pd(_mm_and_pd(_mm_cmpeq_pd(ax, zero), _mm_cmpeq_pd(ay, zero)),
                                   _mm_and_pd(_mm_cmple_pd(ax, huge), _mm_cmple_pd(ay, huge)));
  if (_mm_movemask_pd(ok) != 3) {
    double vy[2];
    double vx[2];
    _mm_storeu_pd(vy, y);
    _mm_storeu_pd(vx, x);
    return _mm_set_pd(fast_atan2(vy[1], vx[1]), fast_atan2(vy[0], vx[0]));
  }
  const __m128d swap = _mm_cmpgt_pd(ay, ax);
  const __m128d a = _mm_div_pd(select_pd(swap, ax, ay), select_pd(swap, ay, ax));  // [0, 1]
  const __m128i i = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(a, _mm_set1_pd(32.0)), _mm_set1_pd(0.5)));
  const __m128d c = _mm_mul_pd(_mm_cvtepi32_pd(i), _mm_set1_pd(0.03125));
  const __m128d i_zero =
      _mm_castsi128_pd(_mm_shuffle_epi32(_mm_cmpeq_epi32(i, _mm_setzero_si128()), _MM_SHUFFLE(1, 1, 0, 0)));
  const __m128d t =
      select_pd(i_zero, a, _mm_div_pd(_mm_sub_pd(a, c), _mm_add_pd(_mm_set1_pd(1.0), _mm_mul_pd(a, c))));
  const __m128d z = _mm_mul_pd(t, t);
  __m128d poly = _mm_add_pd(_mm_set1_pd(-1.0 / 7.0), _mm_mul_pd(z, _mm_set1_pd(1.0 / 9.0)));
  poly = _mm_add_pd(_mm_set1_pd(1.0 / 5.0), _mm_mul_pd(z, poly));
  poly = _mm_add_pd(_mm_set1_pd(-1.0 / 3.0), _mm_mul_pd(z, poly));
  alignas(16) int idx[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(idx), i);
  const __m128d table = _mm_set_pd(atan_32nds[idx[1]], atan_32nds[idx[0]]);
  __m128d angle = _mm_add_pd(table, _mm_add_pd(t, _mm_mul_pd(t, _mm_mul_pd(z, poly))));
  angle = select_pd(swap, _mm_sub_pd(_mm_set1_pd(0x1.921fb54442d18p+0), angle), angle);
  const __m128d sign_x =
      _mm_castsi128_pd(_mm_srai_epi32(_mm_shuffle_epi32(_mm_castpd_si128(x), _MM_SHUFFLE(3, 3, 1, 1)), 31));
  angle = select_pd(sign_x, _mm_sub_pd(_mm_set1_pd(0x1.921fb54442d18p+1), angle), angle);
  // copysign(angle, y): angle is >= 0 here.
  const __m128d sign_bit = _mm_set1_pd(-0.0);
  return _mm_or_pd(_mm_andnot_pd(sign_bit, angle), _mm_and_pd(sign_bit, y));
}

}  // namespace cpsdrive::sim::detail

#endif  // __SSE2__
