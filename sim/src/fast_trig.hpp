// Private to sim/src: sine, cosine and atan2 for the simulator's inner loops (vehicle substeps, range
// beams, boxes, track poses). Why not <cmath>: glibc's sin/cos/atan2 cost 40-80 cycles a call here,
// much of it saving and restoring the rounding mode, and the substeps call them twenty times per control
// step. These are built from +, -, *, / only (no FMA: the build is ISO C++, so GCC does not contract),
// so they give the same bits on every IEEE-754 platform and library version, which <cmath> does not
// promise. Accuracy: within about 2 ulp of the true value for |x| <= 1e5 rad (checked against
// <cmath> in tests/sim/test_fast_trig.cpp); outside that range, and for non-finite input, they hand
// over to <cmath>.
//
// Method. sin/cos: x = k pi/32 + r with |r| <= pi/64 (Cody-Waite: pi/32 split in three parts, the first
// two with 33 significant bits so that k times them is exact for |k| < 2^20, i.e. |x| up to 1e5), the
// Taylor series of sin r (to r^9) and cos r - 1 (to r^8), whose first omitted terms are below 1e-19
// relative on that range, and the angle sum with a 64-entry table of sin(j pi/32).
// atan2: the ratio a = min/max of |y|, |x| lies in [0, 1]; with c = round(32a)/32, atan a = atan c +
// atan t, t = (a - c) / (1 + a c), |t| <= 1/64, and the Taylor series of atan t to t^9 (first omitted
// term below 1e-19 relative). The 33 values atan(i/32) and the parts of pi/2 are correctly rounded
// constants (computed with 300-bit arithmetic, mpmath).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace cpsdrive::sim::detail {

inline constexpr double fast_trig_max_abs_rad = 1e5;

struct sin_cos_pair {
  double sin;
  double cos;
};

// sin(j pi / 32), j = 0..63, correctly rounded (cos(j pi / 32) is entry j + 16 mod 64).
inline constexpr double sin_32nds[64] = {
    0x0.0p+0,
    0x1.917a6bc29b42cp-4,
    0x1.8f8b83c69a60bp-3,
    0x1.294062ed59f06p-2,
    0x1.87de2a6aea963p-2,
    0x1.e2b5d3806f63bp-2,
    0x1.1c73b39ae68c8p-1,
    0x1.44cf325091dd6p-1,
    0x1.6a09e667f3bcdp-1,
    0x1.8bc806b151741p-1,
    0x1.a9b66290ea1a3p-1,
    0x1.c38b2f180bdb1p-1,
    0x1.d906bcf328d46p-1,
    0x1.e9f4156c62ddap-1,
    0x1.f6297cff75cb0p-1,
    0x1.fd88da3d12526p-1,
    0x1.0000000000000p+0,
    0x1.fd88da3d12526p-1,
    0x1.f6297cff75cb0p-1,
    0x1.e9f4156c62ddap-1,
    0x1.d906bcf328d46p-1,
    0x1.c38b2f180bdb1p-1,
    0x1.a9b66290ea1a3p-1,
    0x1.8bc806b151741p-1,
    0x1.6a09e667f3bcdp-1,
    0x1.44cf325091dd6p-1,
    0x1.1c73b39ae68c8p-1,
    0x1.e2b5d3806f63bp-2,
    0x1.87de2a6aea963p-2,
    0x1.294062ed59f06p-2,
    0x1.8f8b83c69a60bp-3,
    0x1.917a6bc29b42cp-4,
    0x0.0p+0,
    -0x1.917a6bc29b42cp-4,
    -0x1.8f8b83c69a60bp-3,
    -0x1.294062ed59f06p-2,
    -0x1.87de2a6aea963p-2,
    -0x1.e2b5d3806f63bp-2,
    -0x1.1c73b39ae68c8p-1,
    -0x1.44cf325091dd6p-1,
    -0x1.6a09e667f3bcdp-1,
    -0x1.8bc806b151741p-1,
    -0x1.a9b66290ea1a3p-1,
    -0x1.c38b2f180bdb1p-1,
    -0x1.d906bcf328d46p-1,
    -0x1.e9f4156c62ddap-1,
    -0x1.f6297cff75cb0p-1,
    -0x1.fd88da3d12526p-1,
    -0x1.0000000000000p+0,
    -0x1.fd88da3d12526p-1,
    -0x1.f6297cff75cb0p-1,
    -0x1.e9f4156c62ddap-1,
    -0x1.d906bcf328d46p-1,
    -0x1.c38b2f180bdb1p-1,
    -0x1.a9b66290ea1a3p-1,
    -0x1.8bc806b151741p-1,
    -0x1.6a09e667f3bcdp-1,
    -0x1.44cf325091dd6p-1,
    -0x1.1c73b39ae68c8p-1,
    -0x1.e2b5d3806f63bp-2,
    -0x1.87de2a6aea963p-2,
    -0x1.294062ed59f06p-2,
    -0x1.8f8b83c69a60bp-3,
    -0x1.917a6bc29b42cp-4,
};

inline sin_cos_pair fast_sin_cos(double x) noexcept {
  if (!(std::abs(x) <= fast_trig_max_abs_rad)) return {std::sin(x), std::cos(x)};
  if (std::abs(x) < 0x1p-27) return {x, 1.0};  // sin x = x, cos x = 1 to double precision (keeps -0)
  constexpr double thirty_two_over_pi = 0x1.45f306dc9c883p+3;
  constexpr double q1 = 0x1.921fb54400000p-4;  // pi/32 = q1 + q2 + q3 (pi/2's parts over 16: exact)
  constexpr double q2 = 0x1.0b4611a600000p-38;
  constexpr double q3 = 0x1.3198a2e037073p-73;
  constexpr double round_shift = 0x1.8p52;  // adding and subtracting it rounds to an integer
  const double k = (x * thirty_two_over_pi + round_shift) - round_shift;
  const double r = ((x - k * q1) - k * q2) - k * q3;  // |r| <= pi/64
  const double z = r * r;
  constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0, s9 = 1.0 / 362880.0;
  constexpr double c2 = -1.0 / 2.0, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0;
  const double sin_r = r + r * (z * (s3 + z * (s5 + z * (s7 + z * s9))));
  const double cos_r_minus_1 = z * (c2 + z * (c4 + z * (c6 + z * c8)));
  const auto j = static_cast<std::size_t>(static_cast<std::int64_t>(k) & 63);
  const double sj = sin_32nds[j];
  const double cj = sin_32nds[(j + 16) & 63];
  // sin(a + r) = sin a + (sin a (cos r - 1) + cos a sin r), and likewise for cos: the small
  // corrections are added last, so the table value keeps its precision.
  return {sj + (sj * cos_r_minus_1 + cj * sin_r), cj + (cj * cos_r_minus_1 - sj * sin_r)};
}

// fast_sin_cos's cosine as a function object, for base's normal draw (base::box_muller).
struct fast_cosine {
  double operator()(double x) const noexcept { return fast_sin_cos(x).cos; }
};

// atan(i / 32), i = 0..32, correctly rounded.
inline constexpr double atan_32nds[33] = {
    0x0.0p+0,
    0x1.ffd55bba97625p-6,
    0x1.ff55bb72cfdeap-5,
    0x1.7ee182602f10fp-4,
    0x1.fd5ba9aac2f6ep-4,
    0x1.3d6eee8c6626cp-3,
    0x1.7b97b4bce5b02p-3,
    0x1.b90d7529260a2p-3,
    0x1.f5b75f92c80ddp-3,
    0x1.18bf5a30bf178p-2,
    0x1.362773707ebccp-2,
    0x1.530ad9951cd4ap-2,
    0x1.6f61941e4def1p-2,
    0x1.8b24d394a1b25p-2,
    0x1.a64eec3cc23fdp-2,
    0x1.c0db4c94ec9f0p-2,
    0x1.dac670561bb4fp-2,
    0x1.f40dd0b541418p-2,
    0x1.0657e94db30d0p-1,
    0x1.1255d9bfbd2a9p-1,
    0x1.1e00babdefeb4p-1,
    0x1.2958e59308e31p-1,
    0x1.345f01cce37bbp-1,
    0x1.3f13fb89e96f4p-1,
    0x1.4978fa3269ee1p-1,
    0x1.538f57b89061fp-1,
    0x1.5d58987169b18p-1,
    0x1.66d663923e087p-1,
    0x1.700a7c5784634p-1,
    0x1.78f6bbd5d315ep-1,
    0x1.819d0b7158a4dp-1,
    0x1.89ff5ff57f1f8p-1,
    0x1.921fb54442d18p-1,
};

inline double fast_atan2(double y, double x) noexcept {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  constexpr double huge = 0x1.fffffffffffffp+1023;
  if (!(ax <= huge && ay <= huge) || (ax == 0.0 && ay == 0.0)) return std::atan2(y, x);  // NaN, inf, 0/0
  constexpr double pi = 0x1.921fb54442d18p+1;
  constexpr double pi_2 = 0x1.921fb54442d18p+0;
  const bool swap = ay > ax;
  const double a = swap ? ax / ay : ay / ax;  // [0, 1]
  const int i = static_cast<int>(a * 32.0 + 0.5);
  const double c = static_cast<double>(i) * 0.03125;
  const double t = i == 0 ? a : (a - c) / (1.0 + a * c);
  const double z = t * t;
  constexpr double a3 = -1.0 / 3.0, a5 = 1.0 / 5.0, a7 = -1.0 / 7.0, a9 = 1.0 / 9.0;
  const double poly = a3 + z * (a5 + z * (a7 + z * a9));
  double angle = atan_32nds[i] + (t + t * (z * poly));
  if (swap) angle = pi_2 - angle;
  if (std::signbit(x)) angle = pi - angle;
  return std::copysign(angle, y);
}

}  // namespace cpsdrive::sim::detail
