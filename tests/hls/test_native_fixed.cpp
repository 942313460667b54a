// native_fixed against values worked by hand from the ap_fixed rules (UG1399, ap_fixed_base.h):
// quantization ties per mode, overflow per mode, round-then-overflow, conversions, result
// types of the arithmetic operators, compound assignment, comparisons, shifts, raw access,
// NaN and infinities. Raw words are checked wherever a double could hide an error.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cpsdrive/hls/native_fixed.hpp"

using namespace cpsdrive::hls;

namespace {

__extension__ typedef __int128 i128;

// fixed<8, 4>: 4 fraction bits, LSB = 1/16, raw range [-128, 127].
template <ap_q_mode Q, ap_o_mode O = AP_WRAP>
using f84 = fixed<8, 4, Q, O>;

template <class T>
long long raw_from(double d) {
  return static_cast<long long>(T(d).raw());
}

// A value given in LSBs of fixed<8, 4>.
double lsbs(double k) {
  return k / 16.0;
}

struct tie_row {
  double in_lsb;
  long long trn, trn_zero, rnd, rnd_zero, rnd_min_inf, rnd_inf, rnd_conv;
};

// Worked by hand: TRN floors, TRN_ZERO truncates toward zero, RND rounds half up, RND_ZERO
// rounds half toward zero, RND_MIN_INF half down, RND_INF half away from zero, RND_CONV
// half to even; off-tie values go to the nearest code in every RND mode.
const tie_row kTies[] = {
    {2.5, 2, 2, 3, 2, 2, 3, 2},         {1.5, 1, 1, 2, 1, 1, 2, 2},
    {-2.5, -3, -2, -2, -2, -3, -3, -2}, {-1.5, -2, -1, -1, -1, -2, -2, -2},
    {0.5, 0, 0, 1, 0, 0, 1, 0},         {-0.5, -1, 0, 0, 0, -1, -1, 0},
    {2.25, 2, 2, 2, 2, 2, 2, 2},        {-2.25, -3, -2, -2, -2, -2, -2, -2},
    {2.75, 2, 2, 3, 3, 3, 3, 3},        {-2.75, -3, -2, -3, -3, -3, -3, -3},
};

}  // namespace

TEST_CASE("quantization enumerators and defaults match Xilinx ap_decl.h", "[hls][fixed]") {
  STATIC_REQUIRE(AP_RND == 0);
  STATIC_REQUIRE(AP_RND_ZERO == 1);
  STATIC_REQUIRE(AP_RND_MIN_INF == 2);
  STATIC_REQUIRE(AP_RND_INF == 3);
  STATIC_REQUIRE(AP_RND_CONV == 4);
  STATIC_REQUIRE(AP_TRN == 5);
  STATIC_REQUIRE(AP_TRN_ZERO == 6);
  STATIC_REQUIRE(AP_SAT == 0);
  STATIC_REQUIRE(AP_SAT_ZERO == 1);
  STATIC_REQUIRE(AP_SAT_SYM == 2);
  STATIC_REQUIRE(AP_WRAP == 3);
  STATIC_REQUIRE(AP_WRAP_SM == 4);
  using d = fixed<16, 6>;
  STATIC_REQUIRE(d::width == 16);
  STATIC_REQUIRE(d::iwidth == 6);
  STATIC_REQUIRE(d::qmode == AP_TRN);
  STATIC_REQUIRE(d::omode == AP_WRAP);
  using e = fixed<16, 6, AP_RND_CONV, AP_SAT>;
  STATIC_REQUIRE(e::qmode == AP_RND_CONV);
  STATIC_REQUIRE(e::omode == AP_SAT);
}

TEST_CASE("storage is the smallest integer holding W bits", "[hls][fixed]") {
  STATIC_REQUIRE(sizeof(fixed<8, 4>) == 1);
  STATIC_REQUIRE(sizeof(fixed<9, 4>) == 2);
  STATIC_REQUIRE(sizeof(fixed<16, 6>) == 2);
  STATIC_REQUIRE(sizeof(fixed<28, 4>) == 4);
  STATIC_REQUIRE(sizeof(fixed<40, 12>) == 8);
  STATIC_REQUIRE(sizeof(fixed<64, 31>) == 8);
  STATIC_REQUIRE(sizeof(fixed<88, 36>) == 16);
}

TEST_CASE("ties and off-tie values round as each quantization mode defines", "[hls][fixed][quantization]") {
  for (const tie_row& t : kTies) {
    const double d = lsbs(t.in_lsb);
    INFO("input " << t.in_lsb << " LSB");
    CHECK(raw_from<f84<AP_TRN>>(d) == t.trn);
    CHECK(raw_from<f84<AP_TRN_ZERO>>(d) == t.trn_zero);
    CHECK(raw_from<f84<AP_RND>>(d) == t.rnd);
    CHECK(raw_from<f84<AP_RND_ZERO>>(d) == t.rnd_zero);
    CHECK(raw_from<f84<AP_RND_MIN_INF>>(d) == t.rnd_min_inf);
    CHECK(raw_from<f84<AP_RND_INF>>(d) == t.rnd_inf);
    CHECK(raw_from<f84<AP_RND_CONV>>(d) == t.rnd_conv);
  }
}

TEST_CASE("a double is rounded once from its exact value, not from a pre-rounded one",
          "[hls][fixed][quantization]") {
  // Just above the 2.5-LSB tie: every RND mode must round up, even the tie-down ones.
  const double above = std::nextafter(lsbs(2.5), 1.0);
  CHECK(raw_from<f84<AP_RND_ZERO>>(above) == 3);
  CHECK(raw_from<f84<AP_RND_MIN_INF>>(above) == 3);
  CHECK(raw_from<f84<AP_RND_CONV>>(above) == 3);
  const double below = std::nextafter(lsbs(-2.5), 1.0);  // -2.5 LSB + tiny: nearest is -2
  CHECK(raw_from<f84<AP_RND_INF>>(below) == -2);
  CHECK(raw_from<f84<AP_RND_MIN_INF>>(below) == -2);
  CHECK(raw_from<f84<AP_TRN>>(below) == -3);
  CHECK(raw_from<f84<AP_TRN_ZERO>>(below) == -2);
  // A float is widened exactly and then rounded once.
  CHECK(f84<AP_RND_CONV>(0.09375f).raw() == 2);  // 1.5 LSB -> even
  CHECK(fixed<16, 8>(1.5f).raw() == 384);
}

TEST_CASE("overflow: SAT clamps, SAT_ZERO zeroes, SAT_SYM clamps symmetrically, WRAP keeps the low bits",
          "[hls][fixed][overflow]") {
  // fixed<8,4> spans [-8, 7.9375].
  CHECK(raw_from<f84<AP_TRN, AP_SAT>>(9.0) == 127);
  CHECK(raw_from<f84<AP_TRN, AP_SAT>>(-9.0) == -128);
  CHECK(raw_from<f84<AP_TRN, AP_SAT>>(1e30) == 127);
  CHECK(raw_from<f84<AP_TRN, AP_SAT_ZERO>>(9.0) == 0);
  CHECK(raw_from<f84<AP_TRN, AP_SAT_ZERO>>(-9.0) == 0);
  CHECK(raw_from<f84<AP_TRN, AP_SAT_ZERO>>(7.9375) == 127);  // in range: untouched
  CHECK(raw_from<f84<AP_TRN, AP_SAT_SYM>>(9.0) == 127);
  CHECK(raw_from<f84<AP_TRN, AP_SAT_SYM>>(-9.0) == -127);
  CHECK(raw_from<f84<AP_TRN, AP_SAT_SYM>>(-8.0) == -127);  // -8 is representable, but not symmetric
  CHECK(raw_from<f84<AP_TRN, AP_SAT_SYM>>(-7.9375) == -127);
  // 9 * 16 = 144 wraps to 144 - 256 = -112 (-7.0); -144 wraps to +112 (7.0).
  CHECK(raw_from<f84<AP_TRN, AP_WRAP>>(9.0) == -112);
  CHECK(raw_from<f84<AP_TRN, AP_WRAP>>(-9.0) == 112);
  CHECK(f84<AP_TRN, AP_WRAP>(9.0).to_double() == -7.0);
}

TEST_CASE("rounding happens first and may carry into overflow", "[hls][fixed][overflow]") {
  const double just_below_max = lsbs(127.5);  // 7.96875: rounds up to 128 LSB, one past max
  CHECK(raw_from<f84<AP_RND, AP_SAT>>(just_below_max) == 127);
  CHECK(raw_from<f84<AP_RND, AP_WRAP>>(just_below_max) == -128);
  CHECK(raw_from<f84<AP_RND, AP_SAT_ZERO>>(just_below_max) == 0);
  CHECK(raw_from<f84<AP_TRN, AP_SAT>>(just_below_max) == 127);  // truncation stays in range
  CHECK(raw_from<f84<AP_RND_CONV, AP_SAT>>(just_below_max) == 127);
  // -8.03125 = -128.5 LSB: RND rounds the tie up to -128, which is in range.
  CHECK(raw_from<f84<AP_RND, AP_SAT>>(lsbs(-128.5)) == -128);
  CHECK(raw_from<f84<AP_RND_INF, AP_SAT>>(lsbs(-128.5)) == -128);  // -129 saturates back
  CHECK(raw_from<f84<AP_RND_INF, AP_WRAP>>(lsbs(-128.5)) == 127);  // -129 wraps to +127
}

TEST_CASE("negative values, negative I and I greater than W", "[hls][fixed]") {
  CHECK(fixed<16, 8>(-3.25).raw() == -832);
  CHECK(fixed<16, 8>(-3.25).to_double() == -3.25);
  // fixed<8,-2>: LSB 2^-10, range [-0.125, 0.125).
  CHECK(fixed<8, -2>(0.01).raw() == 10);  // 10.24 LSB truncated
  CHECK(fixed<8, -2, AP_TRN, AP_SAT>(0.2).to_double() == 127.0 / 1024.0);
  // fixed<8,12>: LSB 16, range [-2048, 2032].
  CHECK(fixed<8, 12>(1000).to_double() == 992.0);  // 62.5 LSB truncated
  CHECK(fixed<8, 12, AP_RND>(1000).to_double() == 1008.0);
  CHECK(fixed<8, 12, AP_RND_CONV>(1000).to_double() == 992.0);
  // A 1-bit type holds {-1, 0}; its symmetric floor is -1 as in ap_fixed (min | 1).
  CHECK(fixed<1, 1, AP_TRN, AP_SAT>(3.0).raw() == 0);
  CHECK(fixed<1, 1, AP_TRN, AP_SAT>(-3.0).raw() == -1);
  CHECK(fixed<1, 1, AP_TRN, AP_SAT_SYM>(-3.0).raw() == -1);
}

TEST_CASE("conversions from C integers are exact before quantization", "[hls][fixed][conversion]") {
  CHECK(fixed<8, 4>(5).raw() == 80);
  CHECK(fixed<8, 4>(-8).raw() == -128);
  CHECK(fixed<8, 4>(8).raw() == -128);                 // 128 wraps
  CHECK(fixed<8, 4, AP_TRN, AP_SAT>(8).raw() == 127);  // or saturates
  CHECK(fixed<8, 4, AP_TRN, AP_SAT>(-1000).raw() == -128);
  CHECK(fixed<8, 10, AP_RND>(6).raw() == 2);    // LSB 4: 1.5 LSB rounds up
  CHECK(fixed<8, 10, AP_TRN>(-6).raw() == -2);  // -1.5 LSB floors to -2
  CHECK(fixed<64, 64>(std::numeric_limits<long long>::min()).raw() == std::numeric_limits<long long>::min());
  CHECK(fixed<40, 20>(123456L).to_double() == 123456.0);
  CHECK(fixed<66, 66>(18446744073709551615ULL).to_double() == 18446744073709551615.0);
}

TEST_CASE("conversion between fixed types quantizes once with the destination's modes",
          "[hls][fixed][conversion]") {
  const fixed<16, 8> src(2.53125);  // 40.5 LSB of fixed<8,4>
  CHECK(f84<AP_RND_CONV>(src).raw() == 40);
  CHECK(f84<AP_RND>(src).raw() == 41);
  CHECK(f84<AP_TRN>(src).raw() == 40);
  f84<AP_RND_INF, AP_SAT> dst;
  dst = fixed<16, 8>(-100.0);
  CHECK(dst.raw() == -128);
  dst = -src;
  CHECK(dst.raw() == -41);
  // Widening is exact.
  const fixed<32, 12> wide(f84<AP_TRN>(-7.9375));
  CHECK(wide.to_double() == -7.9375);
}

TEST_CASE("to_int truncates toward zero; to_double and to_float are exact or round to nearest",
          "[hls][fixed][conversion]") {
  CHECK(fixed<16, 8>(-3.75).to_int() == -3);
  CHECK(fixed<16, 8>(3.75).to_int() == 3);
  CHECK(fixed<16, 8>(-0.5).to_int() == 0);
  CHECK(fixed<16, 8>(-128.0).to_int() == -128);
  CHECK(fixed<16, 8>(-3.75).to_int64() == -3);
  CHECK(fixed<48, 40>(-549755813887.5).to_int64() == -549755813887LL);
  CHECK(fixed<8, 12>(-2048).to_int() == -2048);
  CHECK(fixed<8, 0>(-0.25).to_int() == 0);  // ap_fixed returns -1 here (see header)
  CHECK(fixed<16, 8>(-3.25).to_float() == -3.25f);
  // 1 + 2^-30 needs 31 bits: to_float rounds to nearest (down to 1), to_double is exact.
  const auto x = fixed<32, 2>::from_raw((int64_t(1) << 30) + 1);
  CHECK(x.to_float() == 1.0f);
  CHECK(x.to_double() == 1.0 + std::ldexp(1.0, -30));
  CHECK(static_cast<int>(fixed<16, 8>(7.9)) == 7);
  CHECK(static_cast<double>(fixed<16, 8>(7.5)) == 7.5);
}

TEST_CASE("product and sum have ap_fixed's result types and are exact", "[hls][fixed][arithmetic]") {
  using a_t = fixed<16, 3>;
  using b_t = fixed<16, 6, AP_RND_CONV, AP_SAT>;
  using c_t = fixed<24, 10>;
  STATIC_REQUIRE(decltype(a_t() * b_t())::width == 32);
  STATIC_REQUIRE(decltype(a_t() * b_t())::iwidth == 9);
  STATIC_REQUIRE(decltype(a_t() * b_t())::qmode == AP_TRN);  // result modes are the defaults
  STATIC_REQUIRE(decltype(a_t() * b_t())::omode == AP_WRAP);
  // sum: I = max(3, 10) + 1 = 11, F = max(13, 14) = 14, W = 25
  STATIC_REQUIRE(decltype(a_t() + c_t())::width == 25);
  STATIC_REQUIRE(decltype(a_t() + c_t())::iwidth == 11);
  STATIC_REQUIRE(decltype(a_t() - c_t())::width == 25);
  STATIC_REQUIRE(decltype(-a_t())::width == 17);
  STATIC_REQUIRE(decltype(-a_t())::iwidth == 4);
  STATIC_REQUIRE(decltype(fixed<48, 20>() + fixed<40, 10>() * fixed<24, 4>())::width == 71);

  CHECK((a_t(1.5) * b_t(-2.25)).to_double() == -3.375);
  const auto s = a_t::lsb() + c_t::lsb();  // 2^-13 + 2^-14, exact in 14 fraction bits
  CHECK(s.raw() == 3);
  CHECK((a_t(-4.0) - c_t(511.99993896484375)).to_double() == -515.99993896484375);
  // -(-max) does not overflow: the result is one bit wider.
  CHECK((-a_t::min_value()).to_double() == 4.0);
}

TEST_CASE("products wider than 64 bits are exact (128-bit path)", "[hls][fixed][arithmetic]") {
  const auto a = fixed<64, 32>::max_value();
  const auto b = fixed<24, 4>::min_value();
  const auto p = a * b;
  STATIC_REQUIRE(decltype(p)::width == 88);
  CHECK(p.raw() == static_cast<i128>(INT64_MAX) * -(i128(1) << 23));
  const auto q = fixed<64, 0>::min_value() * fixed<64, 0>::min_value();  // (-1/2)^2 = 1/4
  STATIC_REQUIRE(decltype(q)::width == 128);
  CHECK(q.raw() == i128(1) << 126);
  CHECK(q.to_double() == 0.25);
  fixed<48, 20, AP_RND_CONV, AP_SAT> acc = 0.0;
  acc += fixed<40, 10>(3.0) * fixed<24, 4>(-2.5);  // 48-bit acc + 64-bit product -> 71-bit sum
  CHECK(acc.to_double() == -7.5);
}

TEST_CASE("compound assignment rounds the exact result once into the left operand's type",
          "[hls][fixed][arithmetic]") {
  // acc = 1 LSB, x = 0.5 LSB: the exact sum 1.5 LSB rounds (to even) to 2 LSB. Rounding x
  // into acc's type first would have made it 0 and left acc at 1 LSB.
  f84<AP_RND_CONV> acc(lsbs(1));
  const fixed<8, 2> x(lsbs(0.5));
  acc += x;
  CHECK(acc.raw() == 2);
  acc -= x;  // 1.5 LSB again
  CHECK(acc.raw() == 2);
  acc *= fixed<8, 2>(0.75);  // 1.5 LSB
  CHECK(acc.raw() == 2);
  f84<AP_TRN, AP_SAT> sat(7.0);
  sat += 1;  // exact 8.0 saturates once
  CHECK(sat.raw() == 127);
  sat *= -2;
  CHECK(sat.raw() == -128);
  f84<AP_TRN> w(7.0);
  w += 1;  // wraps
  CHECK(w.raw() == -128);
  ++w;
  CHECK(w.to_double() == -7.0);
}

TEST_CASE("comparisons are exact across widths and binary points", "[hls][fixed][comparison]") {
  CHECK(fixed<8, 4>(1.5) == fixed<16, 2>(1.5));
  CHECK(fixed<8, 4>(-8.0) < fixed<16, 14>(-7.75));
  CHECK(fixed<8, -2>(0.1) < fixed<8, 12>(16));
  CHECK(fixed<8, 12>(-16) < fixed<8, -2>(-0.1));
  CHECK(fixed<16, 8>::lsb() != fixed<24, 8>::lsb());
  CHECK(fixed<16, 8>::lsb() > fixed<24, 8>::lsb());
  CHECK(fixed<24, 8>::lsb() <= fixed<16, 8>::lsb());
  CHECK(fixed<64, 0>::min_value() >= fixed<8, 8>(-1) * fixed<8, 1>(0.5));  // -1/2 vs -1/2
  CHECK(fixed<16, 6>(0.5) > 0);
  CHECK(0 > fixed<16, 6>(-0.5));
  CHECK(fixed<16, 6>(3.0) == 3);
  CHECK(fixed<16, 6>(3.0) != 4LL);
  CHECK(fixed<16, 6>(0.25) < 0.3);
  CHECK(0.25 <= fixed<16, 6>(0.25));
}

TEST_CASE("shifts keep the type and move raw bits without quantizing or saturating", "[hls][fixed][shift]") {
  const f84<AP_TRN, AP_SAT> a(1.5);  // raw 24
  STATIC_REQUIRE(decltype(a << 2u)::width == 8);
  CHECK((a << 2u).to_double() == 6.0);
  CHECK((a << 3u).to_double() == -4.0);  // 192 wraps to -64, even under AP_SAT
  CHECK((a << 8u).raw() == 0);
  CHECK((a << -1).raw() == 12);  // a negative count shifts the other way
  const fixed<8, 4> b(-1.5);     // raw -24
  CHECK((b >> 1).to_double() == -0.75);
  CHECK((b >> 5).raw() == -1);   // arithmetic: floor(-24 / 32)
  CHECK((b >> 8u).raw() == -1);  // all bits shifted out: sign fill
  CHECK((fixed<8, 4>(1.5) >> 9).raw() == 0);
  CHECK((b >> -2).raw() == -96);
  fixed<8, 4> c(0.75);
  c <<= 1;
  CHECK(c.to_double() == 1.5);
  c >>= 3u;
  CHECK(c.raw() == 3);
}

TEST_CASE("raw bits round-trip and from_raw_bits keeps only the low W bits", "[hls][fixed][raw]") {
  CHECK(to_raw_bits(fixed<12, 4>(-3.5)) == -896);
  CHECK(from_raw_bits<fixed<12, 4>>(0xFFF).raw() == -1);
  CHECK(from_raw_bits<fixed<8, 4>>(0x1234).to_double() == 3.25);  // 0x34 = 52
  CHECK(to_raw_bits(from_raw_bits<fixed<64, 10>>(INT64_MIN)) == INT64_MIN);
  for (int64_t r = -2048; r < 2048; ++r) {
    const auto v = from_raw_bits<fixed<12, 4, AP_RND_CONV, AP_SAT>>(r);
    REQUIRE(to_raw_bits(v) == r);
    REQUIRE(v.to_double() == static_cast<double>(r) / 256.0);
  }
  CHECK(fixed<8, 4>::max_value().to_double() == 7.9375);
  CHECK(fixed<8, 4>::min_value().to_double() == -8.0);
  CHECK(fixed<8, 4>::lsb().to_double() == 0.0625);
  CHECK(fixed<8, 4>().raw() == 0);  // default-constructed is zero
}

TEST_CASE("NaN converts to 0; infinities saturate, or become 0 under SAT_ZERO and WRAP",
          "[hls][fixed][nonfinite]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(raw_from<f84<AP_TRN, AP_WRAP>>(nan) == 0);
  CHECK(raw_from<f84<AP_TRN, AP_SAT>>(nan) == 0);  // ap_fixed gives max here (see header)
  CHECK(raw_from<f84<AP_RND, AP_SAT_SYM>>(-nan) == 0);
  CHECK(fixed<16, 6, AP_RND_CONV, AP_SAT>(std::numeric_limits<float>::quiet_NaN()).raw() == 0);
  CHECK(raw_from<f84<AP_TRN, AP_SAT>>(inf) == 127);
  CHECK(raw_from<f84<AP_TRN, AP_SAT>>(-inf) == -128);
  CHECK(raw_from<f84<AP_RND_CONV, AP_SAT_SYM>>(-inf) == -127);
  CHECK(raw_from<f84<AP_TRN, AP_SAT_ZERO>>(inf) == 0);
  CHECK(raw_from<f84<AP_TRN, AP_WRAP>>(inf) == 0);
  CHECK(raw_from<f84<AP_TRN, AP_WRAP>>(-inf) == 0);
  CHECK(fixed<16, 6, AP_RND_CONV, AP_SAT>(std::numeric_limits<float>::infinity()).raw() == 32767);
}

TEST_CASE("+= into a word-wide wrapping accumulator equals the general acc = acc + x, wrap included",
          "[hls][fixed][compound]") {
  // fixed<32, 9> and fixed<64, 31> take the word-addition fast path of operator+=; the
  // expression `acc + x` assigned back goes through the general quantizer. Both must agree,
  // also when the sum leaves the range and wraps.
  using w16 = fixed<16, 3, AP_RND_CONV, AP_SAT>;
  using a16 = fixed<16, 6, AP_RND_CONV, AP_SAT>;
  using acc32 = fixed<32, 9>;
  using d32 = fixed<32, 12, AP_RND_CONV, AP_SAT>;
  using acc64 = fixed<64, 31>;
  const double ws[] = {-4.0, -1.2345, -0.0001, 0.0, 0.5, 3.99987};
  const double xs[] = {-32.0, -7.25, -0.001, 0.0, 1.0, 31.999};
  const double starts[] = {0.0, 255.99, -256.0, -100.5, 12.125};
  for (double s : starts) {
    for (double w : ws) {
      for (double x : xs) {
        acc32 fast = s, general = s;
        fast += w16(w) * a16(x);
        general = general + w16(w) * a16(x);
        REQUIRE(fast.raw() == general.raw());
        acc64 fast64 = s, general64 = s;
        fast64 += w16(w) * d32(x * 60.0);
        general64 = general64 + w16(w) * d32(x * 60.0);
        REQUIRE(fast64.raw() == general64.raw());
      }
    }
  }
  // A concrete wrap: 255.99... + 4 * 1 leaves +-256 and comes back from the bottom.
  acc32 near_top = acc32::max_value();
  near_top += w16(1.0) * a16(4.0);
  CHECK(near_top.to_double() == Approx(-256.0 + 4.0 - std::ldexp(1.0, -23)));
}

// ---------------------------------------------------------------------------------------
// The four deviations found against ap_fixed (issue 9, item 9) and the API added with them.
// Expected values worked by hand from ap_fixed_base.h's rules.

#include <sstream>
#include <type_traits>

#include "cpsdrive/hls/native_fixed_io.hpp"

// A string literal used to convert to bool (giving 1.0); it is now refused at compile time.
static_assert(!std::is_constructible_v<fixed<16, 6>, const char*>,
              "fixed<16, 6> x = \"0.5\" must not compile");
static_assert(!std::is_convertible_v<const char*, fixed<16, 6>>, "no implicit const char* conversion");

TEST_CASE("small C integer operands have their own widths, as in ap_fixed", "[hls][fixed]") {
  const fixed<16, 6> x(1.25);
  // short is ap_fixed<16, 16>: the product is <32, 22>, so the raw shift wraps in 32 bits.
  auto p = x * static_cast<short>(1000);
  STATIC_REQUIRE(decltype(p)::width == 32);
  STATIC_REQUIRE(decltype(p)::iwidth == 22);
  REQUIRE((p << 12).to_double() == 925696.0);
  // unsigned char is ap_ufixed<8, 8>, bool ap_ufixed<1, 1>, char signed <8, 8> (x86).
  STATIC_REQUIRE(decltype(x * static_cast<unsigned char>(3))::width == 24);
  STATIC_REQUIRE(decltype(x * static_cast<unsigned char>(3))::is_signed);
  STATIC_REQUIRE(decltype(x * true)::width == 17);
  STATIC_REQUIRE(decltype(x + static_cast<unsigned short>(1))::iwidth == 18);  // max(6, 16 + 1) + 1
  STATIC_REQUIRE(decltype(x * 'a')::width == 24);
  REQUIRE((x * static_cast<unsigned char>(3)).to_double() == 3.75);
  REQUIRE((x + static_cast<unsigned>(4000000000U)).to_double() == 4000000001.25);
}

TEST_CASE("an AP_SAT_SYM right operand at its most negative code compares as -max", "[hls][fixed]") {
  // b = fixed<6, 4, SAT_SYM> holding raw -32 (= -8.0), reachable only by raw access / shift.
  typedef fixed<6, 4, AP_TRN, AP_SAT_SYM> sym;
  const sym b = sym::from_raw(-32);
  const fixed<8, 4> a(-7.9375);  // raw -127: below -max (-7.75) of b's type read in 4 fraction bits
  // ap_fixed widens b to <8, 4, SAT_SYM>: raw -128 becomes -127, so a == b there.
  REQUIRE(a == b);
  REQUIRE_FALSE(a > b);
  // With b on the left nothing is converted: the plain values compare.
  REQUIRE(b < a);
}

TEST_CASE("unsigned types, ap_int / ap_uint, and operations with unsigned", "[hls][fixed]") {
  const ufixed<8, 4> u(15.9375);  // max: raw 255
  REQUIRE(u.raw() == 255);
  REQUIRE(ufixed<8, 4>(-1.0).raw() == 0xF0);               // wraps: low 8 bits of -16
  REQUIRE(ufixed<8, 4, AP_TRN, AP_SAT>(-1.0).raw() == 0);  // saturates to 0
  REQUIRE(ufixed<8, 4, AP_TRN, AP_SAT>(100.0).raw() == 255);
  auto s = u + fixed<8, 4>(-1.0);  // <max(4 + 1, 4) + 1 + 4, 6> signed
  STATIC_REQUIRE(decltype(s)::width == 10);
  STATIC_REQUIRE(decltype(s)::is_signed);
  REQUIRE(s.to_double() == 14.9375);
  auto d = u - u;  // always signed
  STATIC_REQUIRE(decltype(d)::is_signed);
  const ap_uint<8> n(200);
  const ap_int<8> m(-3);
  REQUIRE((n * m).to_int() == -600);
  REQUIRE(ap_uint<4>(17).to_uint() == 1U);
  // A signed value compared with a 32-bit unsigned follows C: -1 < 1u is false.
  REQUIRE_FALSE(fixed<16, 6>(-1.0) < 1U);
  REQUIRE(fixed<16, 6>(-1.0) < static_cast<unsigned short>(1));  // both narrower than 32 bits
}

TEST_CASE("division has ap_fixed's result type and truncates toward zero", "[hls][fixed]") {
  const fixed<16, 6> a(5.0);
  const fixed<12, 3> b(-1.5);
  auto q = a / b;  // <1 + 16 + 9, 1 + 6 + 9>
  STATIC_REQUIRE(decltype(q)::width == 26);
  STATIC_REQUIRE(decltype(q)::iwidth == 16);
  // 5 / -1.5 = -3.333..., truncated to 10 fraction bits toward zero: -3413 / 1024.
  REQUIRE(q.raw() == -3413);
  // The one quotient needing a bit more than ap_fixed's 25-bit division word wraps there.
  REQUIRE((fixed<16, 6>::from_raw(-32768) / fixed<12, 3>::from_raw(-1)).raw() == -(1 << 24));
  // c / x has the type of x / c (ap_fixed's macro), here <17, 7>.
  STATIC_REQUIRE(decltype(3 / a)::width == 17);
  STATIC_REQUIRE(decltype(static_cast<short>(3) / a)::width == 17);
  // The quotient itself is formed as <16, 16> / <16, 6>, with no fraction bits: 3 / 5 -> 0.
  REQUIRE((static_cast<short>(3) / a).to_double() == 0.0);
  REQUIRE((static_cast<short>(30) / a).to_double() == 6.0);
  fixed<8, 4> c(7.0);
  c /= 2;
  REQUIRE(c.to_double() == 3.5);
  REQUIRE((a / fixed<4, 2>(0.0)).raw() == 0);  // undefined in ap_fixed; 0 here
}

TEST_CASE("bitwise operators work on the aligned raw bits", "[hls][fixed]") {
  const fixed<8, 4> a(1.5);    // 0001.1000
  const fixed<8, 2> b(-0.75);  // 11.010000 -> aligned to 6 fraction bits
  auto r = a & b;              // <max(4, 2) + max(4, 6), 4> = <10, 4>
  STATIC_REQUIRE(decltype(r)::width == 10);
  // a aligned: 96 (0b0001100000), b: -48 (0b1111010000); & = 0b0001000000 = 64 -> 1.0
  REQUIRE(r.to_double() == 1.0);
  REQUIRE((a | b).to_double() == -0.25);  // 0b1111110000 = -16 -> -0.25
  REQUIRE((a ^ b).to_double() == -1.25);  // 0b1110110000 = -80
  REQUIRE((~a).raw() == ~24);
  REQUIRE((~ufixed<4, 4>(5)).raw() == 10);
  REQUIRE(!fixed<8, 4>(0.0));
}

TEST_CASE("bit and range access read and write the W-bit word", "[hls][fixed]") {
  fixed<8, 4> x(-1.5);  // raw -24 = 0b11101000
  REQUIRE(std::as_const(x).range(7, 0) == 0xE8U);
  REQUIRE(x.range(3, 0).to_uint64() == 8U);
  REQUIRE(x[3]);
  REQUIRE_FALSE(x[0]);
  x[0] = true;
  REQUIRE(x.raw() == -23);
  x.range(7, 4) = 0x3;
  REQUIRE(x.raw() == 0x39);
  x.range() = 0xFFFF;  // only the low 8 bits are kept
  REQUIRE(x.raw() == -1);
  REQUIRE(fixed<8, 4>::length() == 8);
}

TEST_CASE("to_uint, to_int64, to_string in every radix and operator<<", "[hls][fixed]") {
  REQUIRE(fixed<40, 38>(-3.75).to_int64() == -3);
  REQUIRE(fixed<16, 6>(-1.0).to_uint() == 0xFFFFFFFFU);
  REQUIRE(fixed<8, 4>(-1.0625).to_string(10) == "-1.0625");
  REQUIRE(fixed<8, 4>(3.0).to_string(10) == "3");
  // ap_fixed's default radix is 2; the integer part has I + 1 bits, and a '0' goes in front when
  // the top digit's high bit would otherwise read as a sign.
  REQUIRE(fixed<8, 4>(3.0).to_string() == "0b011");
  REQUIRE(fixed<8, 4>(-1.0625).to_string() == "0b11110.1111");  // radix 2: always the raw bits
  REQUIRE(fixed<8, 4>(-1.0625).to_string(16) == "-0x1.1p0");    // signed: '-' and the magnitude
  REQUIRE(fixed<8, 4>(-1.0625).to_string(16, false) == "0x1e.fp0");
  REQUIRE(fixed<8, 4>(-1.0625).to_string(8, false) == "0o36.74");  // 3-bit groups, last one padded
  REQUIRE(fixed<8, 4>(0.0).to_string(16) == "0x0");
  REQUIRE(fixed<5, 0>(0.25).to_string(2) == "0b0.01000");
  REQUIRE(ufixed<8, 8>(255).to_string(16) == "0x0ff");
  REQUIRE(fixed<8, 4>(1.0).to_string(7).empty());  // not a radix ap_fixed has
  REQUIRE(fixed<8, 0>(0.00390625).to_string(10) == "0.00390625");
  REQUIRE(fixed<4, 10>(-64.0).to_string(10) == "-64");
  REQUIRE(ufixed<8, 8>(255).to_string(10) == "255");
  std::ostringstream os;
  os << fixed<8, 4>(2.25);
  REQUIRE(os.str() == "2.25");
}
