// cpsdrive/hls/native_fixed.hpp - cpsdrive's own bit-accurate model of Xilinx ap_fixed.
//
// Role: the fixed-point type the HLS kernel is compiled against when Vitis HLS is not
// installed (cpsdrive/hls/fixed.hpp picks it by default). native_fixed<W, I, Q, O, N>
// reproduces ap_fixed<W, I, Q, O, N> bit for bit: the same result types for *, +, -,
// unary -, the same quantization (all seven modes) and overflow handling (AP_WRAP,
// AP_SAT, AP_SAT_ZERO, AP_SAT_SYM), the same raw-bit shifts and the same conversions.
// It was checked against Xilinx's public HLS_arbitrary_Precision_Types headers by a
// differential test (see tests/hls/test_native_fixed.cpp for the hand-worked cases).
//
// Deliberate differences from ap_fixed (all in corners ap_fixed leaves undefined or gets
// wrong; none is reachable by a finite value in range):
//   * a default-constructed value is 0 (ap_fixed leaves it uninitialised);
//   * NaN converts to 0. ap_fixed reads a NaN as +-1.m * 2^1024, so it gives 0 under
//     AP_WRAP / AP_SAT_ZERO but the max (or min, by the NaN's sign bit) under AP_SAT and
//     +-max under AP_SAT_SYM. +-inf behave exactly as in ap_fixed: saturate under the SAT
//     modes, 0 under AP_SAT_ZERO and AP_WRAP (2^1024 wraps to 0);
//   * doubles below 2^-1022 (subnormals) are converted exactly; ap_fixed misreads them;
//   * to_int()/to_int64() of a negative value with I <= 0 is 0 (truncation toward zero);
//     ap_fixed returns -1 for I == 0 and reads an uninitialised word for I < 0;
//   * AP_WRAP_SM and N > 0 are not modelled (rejected at compile time); only the signed
//     ap_fixed is modelled, there is no ap_ufixed counterpart.
// Intermediate results may be up to 128 bits wide (e.g. a 64-bit by 64-bit product); a
// stored value of more than 64 bits lives in an __int128 and cannot be accessed raw.
//
// Synthesizable subset only: no heap, exceptions, RTTI, virtuals, STL or recursion.
// Never depends on anything outside hls/ (only the C headers <stdint.h> and <math.h>).
#pragma once

#include <math.h>
#include <stdint.h>

namespace cpsdrive::hls {

// Same enumerators in the same order as Xilinx's ap_decl.h, so the integral values match.
enum ap_q_mode { AP_RND, AP_RND_ZERO, AP_RND_MIN_INF, AP_RND_INF, AP_RND_CONV, AP_TRN, AP_TRN_ZERO };
enum ap_o_mode { AP_SAT, AP_SAT_ZERO, AP_SAT_SYM, AP_WRAP, AP_WRAP_SM };

template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
class native_fixed;

template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using fixed = native_fixed<W, I, Q, O, N>;

namespace detail {

__extension__ typedef __int128 int128_t;
__extension__ typedef unsigned __int128 uint128_t;

// Every exact intermediate (a product, an aligned sum) must fit one __int128.
inline constexpr int kMaxWidth = 128;

template <bool C, class A, class B>
struct select {
  typedef A type;
};
template <class A, class B>
struct select<false, A, B> {
  typedef B type;
};

// Smallest word holding W bits: keeps arrays of weights dense and loops vectorizable.
template <int W>
struct raw_of {
  typedef typename select<
      (W <= 8), int8_t,
      typename select<(W <= 16), int16_t,
                      typename select<(W <= 32), int32_t,
                                      typename select<(W <= 64), int64_t, int128_t>::type>::type>::type>::type
      type;
};

// Word for arithmetic on values of up to W bits: 64-bit whenever it suffices, because
// __int128 arithmetic costs several instructions where int64_t costs one.
template <int W>
struct calc_of {
  typedef typename select<(W <= 64), int64_t, int128_t>::type type;
};

template <class T>
struct unsigned_of;
template <>
struct unsigned_of<int64_t> {
  typedef uint64_t type;
};
template <>
struct unsigned_of<int128_t> {
  typedef uint128_t type;
};

template <class T>
inline constexpr int bits_of = static_cast<int>(sizeof(T) * 8);

constexpr int imax(int a, int b) {
  return a > b ? a : b;
}

// Left shift through the unsigned type: shifting a negative signed value is what the
// sanitizers flag, the bit pattern is the same. Requires 0 <= s < bits_of<T>.
template <class T>
constexpr T shl(T v, int s) {
  typedef typename unsigned_of<T>::type U;
  return static_cast<T>(static_cast<U>(v) << s);
}

// The low w bits of v read as a w-bit two's-complement number (what wrapping keeps).
template <class T>
constexpr T wrap_to(T v, int w) {
  const int s = bits_of<T> - w;
  return static_cast<T>(shl(v, s) >> s);
}

// Converts the exact value v * 2^-sh (sh counted in destination LSBs: sh > 0 drops sh
// fraction bits) into a W-bit raw word, quantizing once with Q and then handling overflow
// with O, which is the order ap_fixed applies them in (rounding can carry into overflow).
// T is int64_t or int128_t and must be at least W bits wide.
template <int W, ap_q_mode Q, ap_o_mode O, class T>
constexpr T quantize(T v, int sh) {
  typedef typename unsigned_of<T>::type U;
  constexpr int NB = bits_of<T>;
  constexpr T maxv = static_cast<T>((static_cast<U>(1) << (W - 1)) - 1);
  constexpr T minv = static_cast<T>(-maxv - 1);
  // ap_fixed's symmetric floor is min | 1: -max, except for W == 1 where it is min itself.
  constexpr T symv = static_cast<T>(minv | 1);
  T q = 0;
  bool over = false;
  bool under = false;
  if (sh > 0) {
    T fl;
    bool half;
    bool rest;
    if (sh >= NB) {
      // All of v is fraction: the floor is 0 or -1 and a negative v has its half bit set.
      fl = v < 0 ? static_cast<T>(-1) : static_cast<T>(0);
      half = v < 0;
      rest = sh == NB ? (static_cast<U>(v) << 1) != 0 : v != 0;
    } else {
      fl = static_cast<T>(v >> sh);
      half = ((static_cast<U>(v) >> (sh - 1)) & 1U) != 0;
      rest = sh >= 2 && (static_cast<U>(v) << (NB - sh + 1)) != 0;
    }
    const bool neg = v < 0;
    bool inc = false;
    if constexpr (Q == AP_TRN) {
      inc = false;
    } else if constexpr (Q == AP_TRN_ZERO) {
      inc = neg && (half || rest);
    } else if constexpr (Q == AP_RND) {
      inc = half;
    } else if constexpr (Q == AP_RND_ZERO) {
      inc = half && (neg || rest);
    } else if constexpr (Q == AP_RND_MIN_INF) {
      inc = half && rest;
    } else if constexpr (Q == AP_RND_INF) {
      inc = half && (!neg || rest);
    } else {
      inc = half && ((fl & 1) != 0 || rest);
    }
    // fl <= max(T) / 2 here, so the increment cannot overflow T.
    q = static_cast<T>(fl + static_cast<T>(inc));
    if constexpr (O != AP_WRAP) {
      over = q > maxv;
      under = q < minv;
    }
  } else {
    const int k = -sh;
    if constexpr (O != AP_WRAP) {
      if (v != 0) {
        if (k >= W) {
          over = v > 0;
          under = v < 0;
        } else {
          over = v > static_cast<T>(maxv >> k);
          under = v < static_cast<T>(minv >> k);
        }
      }
    }
    // Keeps the low NB >= W bits of v * 2^k, which is all that wrapping looks at.
    q = k >= NB ? static_cast<T>(0) : shl(v, k);
  }
  if constexpr (O == AP_WRAP) {
    return wrap_to(q, W);
  } else {
    if (over) return O == AP_SAT_ZERO ? static_cast<T>(0) : maxv;
    if (under) {
      if constexpr (O == AP_SAT) return minv;
      if constexpr (O == AP_SAT_SYM) return symv;
      return static_cast<T>(0);
    }
    // The symmetric range excludes the most negative code, which only a negative source
    // can reach; ap_fixed maps it to -max as well.
    if constexpr (O == AP_SAT_SYM) {
      if (q == minv) return symv;
    }
    return q;
  }
}

// Constructor tag for building a value straight from an already-correct raw word.
struct raw_tag {};

template <class T>
struct is_native_fixed {
  static constexpr bool value = false;
};
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct is_native_fixed<native_fixed<W, I, Q, O, N>> {
  static constexpr bool value = true;
};

}  // namespace detail

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
class native_fixed {
  static_assert(W >= 1, "native_fixed: width W must be at least 1");
  static_assert(W <= detail::kMaxWidth,
                "native_fixed: width W exceeds 128 bits, the widest exact intermediate supported");
  static_assert(O != AP_WRAP_SM, "native_fixed: AP_WRAP_SM (sign-magnitude wrap) is not supported");
  static_assert(N == 0, "native_fixed: N (saturation bits for AP_WRAP) must be 0; N > 0 is not supported");

 public:
  static constexpr int width = W;
  static constexpr int iwidth = I;
  static constexpr ap_q_mode qmode = Q;
  static constexpr ap_o_mode omode = O;

  typedef typename detail::raw_of<W>::type raw_t;
  typedef typename detail::calc_of<W>::type calc_t;

  constexpr native_fixed() : raw_(0) {}
  constexpr native_fixed(detail::raw_tag, raw_t r) : raw_(r) {}

  // ap_fixed reads a C integer as an ap_fixed<bits, bits> and converts from there.
  constexpr native_fixed(signed char v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(unsigned char v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(char v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(bool v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(short v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(unsigned short v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(int v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(unsigned int v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(long v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(long long v) : raw_(from_int(static_cast<int64_t>(v))) {}
  constexpr native_fixed(unsigned long v) : raw_(from_uint(static_cast<uint64_t>(v))) {}
  constexpr native_fixed(unsigned long long v) : raw_(from_uint(static_cast<uint64_t>(v))) {}

  // A double is exactly m * 2^e with a 53-bit m, so it is quantized once, like ap_fixed.
  native_fixed(double d) : raw_(from_double(d)) {}
  // float -> double is exact, so this is still a single rounding.
  native_fixed(float f) : raw_(from_double(static_cast<double>(f))) {}

  template <int W2, int I2, ap_q_mode Q2, ap_o_mode O2, int N2>
  constexpr native_fixed(const native_fixed<W2, I2, Q2, O2, N2>& o) : raw_(from_fixed(o)) {}

  template <int W2, int I2, ap_q_mode Q2, ap_o_mode O2, int N2>
  constexpr native_fixed& operator=(const native_fixed<W2, I2, Q2, O2, N2>& o) {
    raw_ = from_fixed(o);
    return *this;
  }

  // Two's-complement bits, sign-extended to the storage word.
  constexpr raw_t raw() const { return raw_; }

  // The value whose two's-complement bits are the low W bits of r (no quantization).
  static constexpr native_fixed from_raw(int64_t r) {
    static_assert(W <= 64, "native_fixed::from_raw: raw access is limited to 64-bit words");
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(detail::wrap_to<int64_t>(r, W)));
  }

  static constexpr native_fixed max_value() {
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(kMax));
  }
  static constexpr native_fixed min_value() {
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(-kMax - 1));
  }
  // The weight of one LSB, 2^-(W-I). A 1-bit type has no positive code, so it gives 0.
  static constexpr native_fixed lsb() {
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(W >= 2 ? 1 : 0));
  }

  double to_double() const { return ldexp(static_cast<double>(raw_), -kFrac); }
  float to_float() const { return ldexpf(static_cast<float>(raw_), -kFrac); }
  // Truncation toward zero, keeping the low 32 / 64 bits (what ap_fixed's to_int does).
  constexpr int to_int() const { return static_cast<int>(static_cast<uint32_t>(trunc_low64())); }
  constexpr int64_t to_int64() const { return static_cast<int64_t>(trunc_low64()); }

  explicit operator double() const { return to_double(); }
  explicit operator float() const { return to_float(); }
  explicit constexpr operator int() const { return to_int(); }
  explicit constexpr operator long() const { return static_cast<long>(to_int64()); }
  explicit constexpr operator long long() const { return static_cast<long long>(to_int64()); }
  explicit constexpr operator bool() const { return raw_ != 0; }

  constexpr native_fixed operator+() const { return *this; }

  // Raw-bit shifts that keep the type, as ap_fixed's operator<< / operator>>: bits
  // shifted past the word are lost and nothing is quantized or saturated.
  constexpr native_fixed operator<<(unsigned int sh) const { return shift_left(sh); }
  constexpr native_fixed operator>>(unsigned int sh) const { return shift_right(sh); }
  constexpr native_fixed operator<<(int sh) const {
    return sh < 0 ? shift_right(0U - static_cast<unsigned int>(sh))
                  : shift_left(static_cast<unsigned int>(sh));
  }
  constexpr native_fixed operator>>(int sh) const {
    return sh < 0 ? shift_left(0U - static_cast<unsigned int>(sh))
                  : shift_right(static_cast<unsigned int>(sh));
  }
  // ap_fixed narrows wider shift counts to (unsigned) int first.
  constexpr native_fixed operator<<(long sh) const { return *this << static_cast<int>(sh); }
  constexpr native_fixed operator>>(long sh) const { return *this >> static_cast<int>(sh); }
  constexpr native_fixed operator<<(long long sh) const { return *this << static_cast<int>(sh); }
  constexpr native_fixed operator>>(long long sh) const { return *this >> static_cast<int>(sh); }
  constexpr native_fixed operator<<(unsigned long sh) const { return *this << static_cast<unsigned int>(sh); }
  constexpr native_fixed operator>>(unsigned long sh) const { return *this >> static_cast<unsigned int>(sh); }
  constexpr native_fixed operator<<(unsigned long long sh) const {
    return *this << static_cast<unsigned int>(sh);
  }
  constexpr native_fixed operator>>(unsigned long long sh) const {
    return *this >> static_cast<unsigned int>(sh);
  }
  template <class S>
  constexpr native_fixed& operator<<=(S sh) {
    *this = *this << sh;
    return *this;
  }
  template <class S>
  constexpr native_fixed& operator>>=(S sh) {
    *this = *this >> sh;
    return *this;
  }

  // Compound assignment: the exact result of the binary operator, quantized once into
  // this type (ap_fixed does `*this = *this op rhs`).
  template <class R>
  constexpr native_fixed& operator+=(const R& r) {
    if constexpr (wraps_in_word<R>()) {
      // Same result as below, computed in this word's own (unsigned) arithmetic: with no
      // fraction bits to round and wrapping into exactly the word, ap_fixed's result is the
      // sum modulo 2^W. This is what lets a multiply-accumulate loop vectorize.
      typedef typename detail::unsigned_of<calc_t>::type U;
      const U rhs = static_cast<U>(static_cast<calc_t>(r.raw())) << (kFrac - (R::width - R::iwidth));
      raw_ = static_cast<raw_t>(static_cast<U>(static_cast<U>(static_cast<calc_t>(raw_)) + rhs));
    } else {
      *this = *this + r;
    }
    return *this;
  }
  template <class R>
  constexpr native_fixed& operator-=(const R& r) {
    *this = *this - r;
    return *this;
  }
  template <class R>
  constexpr native_fixed& operator*=(const R& r) {
    *this = *this * r;
    return *this;
  }

  constexpr native_fixed& operator++() { return *this += 1; }
  constexpr native_fixed& operator--() { return *this -= 1; }
  constexpr native_fixed operator++(int) {
    const native_fixed old = *this;
    *this += 1;
    return old;
  }
  constexpr native_fixed operator--(int) {
    const native_fixed old = *this;
    *this -= 1;
    return old;
  }

 private:
  static constexpr int kFrac = W - I;

  // True when `*this += r` may be computed as a plain W-bit addition: this type wraps, W is
  // a whole machine word, and r's value is an integer multiple of this type's LSB that fits
  // the word after alignment.
  template <class R>
  static constexpr bool wraps_in_word() {
    if constexpr (detail::is_native_fixed<R>::value) {
      return O == AP_WRAP && W == detail::bits_of<raw_t> && W <= 64 && R::width <= W &&
             (R::width - R::iwidth) <= kFrac && kFrac - (R::width - R::iwidth) < W;
    } else {
      return false;  // a C integer operand takes the general path
    }
  }
  static constexpr calc_t kMax =
      static_cast<calc_t>((static_cast<typename detail::unsigned_of<calc_t>::type>(1) << (W - 1)) - 1);

  static constexpr raw_t from_int(int64_t v) {
    return static_cast<raw_t>(detail::quantize<W, Q, O, calc_t>(static_cast<calc_t>(v), -kFrac));
  }
  static constexpr raw_t from_uint(uint64_t v) {
    if (v <= static_cast<uint64_t>(INT64_MAX)) return from_int(static_cast<int64_t>(v));
    return static_cast<raw_t>(
        detail::quantize<W, Q, O, detail::int128_t>(static_cast<detail::int128_t>(v), -kFrac));
  }

  static raw_t from_double(double d) {
    if (isnan(d) || d == 0.0) return 0;
    calc_t m;
    int sh;
    if (isinf(d)) {
      // Any value beyond every range: saturates, or wraps to 0 (as 2^1024 does in ap_fixed).
      m = d > 0 ? 1 : -1;
      sh = -(kFrac + 4096);
    } else {
      int e = 0;
      const double f = frexp(d, &e);  // d = f * 2^e, 0.5 <= |f| < 1
      m = static_cast<calc_t>(static_cast<int64_t>(ldexp(f, 53)));
      sh = 53 - e - kFrac;
    }
    return static_cast<raw_t>(detail::quantize<W, Q, O, calc_t>(m, sh));
  }

  template <int W2, int I2, ap_q_mode Q2, ap_o_mode O2, int N2>
  static constexpr raw_t from_fixed(const native_fixed<W2, I2, Q2, O2, N2>& o) {
    typedef typename detail::calc_of<detail::imax(W, W2)>::type C;
    return static_cast<raw_t>(detail::quantize<W, Q, O, C>(static_cast<C>(o.raw()), (W2 - I2) - kFrac));
  }

  constexpr native_fixed shift_left(unsigned int sh) const {
    if (sh >= static_cast<unsigned int>(W)) return native_fixed();
    return native_fixed(
        detail::raw_tag{},
        static_cast<raw_t>(detail::wrap_to(detail::shl(static_cast<calc_t>(raw_), static_cast<int>(sh)), W)));
  }
  constexpr native_fixed shift_right(unsigned int sh) const {
    if (sh >= static_cast<unsigned int>(W))
      return native_fixed(detail::raw_tag{}, static_cast<raw_t>(raw_ < 0 ? -1 : 0));
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(static_cast<calc_t>(raw_) >> sh));
  }

  constexpr uint64_t trunc_low64() const {
    typedef typename detail::unsigned_of<calc_t>::type U;
    const calc_t r = raw_;
    if constexpr (kFrac <= 0) {
      if (-kFrac >= 64) return 0;  // an integer multiple of 2^64: the low 64 bits are 0
      return static_cast<uint64_t>(static_cast<U>(r) << (-kFrac));
    } else if constexpr (kFrac >= detail::bits_of<calc_t>) {
      return 0;  // |value| < 1
    } else {
      calc_t q = static_cast<calc_t>(r >> kFrac);
      if (r < 0 && (static_cast<U>(r) << (detail::bits_of<calc_t> - kFrac)) != 0)
        q = static_cast<calc_t>(q + 1);
      return static_cast<uint64_t>(static_cast<U>(q));
    }
  }

  raw_t raw_;
};

// Raw access used by kernel code; fixed.hpp defines the same pair for the real ap_fixed.
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
constexpr int64_t to_raw_bits(const native_fixed<W, I, Q, O, N>& x) {
  static_assert(W <= 64, "to_raw_bits: raw access is limited to 64-bit words");
  return static_cast<int64_t>(x.raw());
}

template <class T>
constexpr T from_raw_bits(int64_t raw) {
  return T::from_raw(raw);
}

// ---------------------------------------------------------------------------------------
// Arithmetic. Result types are ap_fixed's (ap_fixed_base::RType, signed operands):
//   a * b : <W1 + W2, I1 + I2>
//   a + b, a - b : <max(I1, I2) + 1 + max(F1, F2), max(I1, I2) + 1>, F = W - I
//   -a : <W + 1, I + 1>
// with the default AP_TRN / AP_WRAP modes; every result is exact.

template <int W1, int I1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, ap_q_mode Q2, ap_o_mode O2,
          int N2>
constexpr native_fixed<W1 + W2, I1 + I2> operator*(const native_fixed<W1, I1, Q1, O1, N1>& a,
                                                   const native_fixed<W2, I2, Q2, O2, N2>& b) {
  static_assert(W1 + W2 <= detail::kMaxWidth, "native_fixed: product wider than 128 bits");
  typedef native_fixed<W1 + W2, I1 + I2> R;
  // A product of at most 32 bits is formed in 32-bit arithmetic (|a b| < 2^30 cannot
  // overflow), so 16 x 16-bit dot products become packed multiply-adds.
  typedef typename detail::select<(W1 + W2 <= 32), int32_t, typename R::calc_t>::type C;
  // |a * b| < 2^(W1 + W2 - 2): the signed product never overflows C.
  return R(detail::raw_tag{},
           static_cast<typename R::raw_t>(static_cast<C>(a.raw()) * static_cast<C>(b.raw())));
}

namespace detail {

template <int W1, int I1, int W2, int I2>
struct sum_type {
  static constexpr int frac = imax(W1 - I1, W2 - I2);
  static constexpr int iw = imax(I1, I2) + 1;
  static constexpr int w = iw + frac;
  typedef native_fixed<w, iw> type;
};

// The two raw words on a common binary point, in a word wide enough for both.
template <int Bits, int W1, int I1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, ap_q_mode Q2,
          ap_o_mode O2, int N2>
struct aligned {
  static_assert(Bits <= kMaxWidth, "native_fixed: aligning these operands needs more than 128 bits");
  typedef typename calc_of<Bits>::type C;
  static constexpr int frac = imax(W1 - I1, W2 - I2);
  C a;
  C b;
  constexpr aligned(const native_fixed<W1, I1, Q1, O1, N1>& x, const native_fixed<W2, I2, Q2, O2, N2>& y)
      : a(shl(static_cast<C>(x.raw()), frac - (W1 - I1))),
        b(shl(static_cast<C>(y.raw()), frac - (W2 - I2))) {}
};

}  // namespace detail

template <int W1, int I1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, ap_q_mode Q2, ap_o_mode O2,
          int N2>
constexpr typename detail::sum_type<W1, I1, W2, I2>::type operator+(
    const native_fixed<W1, I1, Q1, O1, N1>& a, const native_fixed<W2, I2, Q2, O2, N2>& b) {
  typedef typename detail::sum_type<W1, I1, W2, I2>::type R;
  const detail::aligned<R::width, W1, I1, Q1, O1, N1, W2, I2, Q2, O2, N2> t(a, b);
  return R(detail::raw_tag{}, static_cast<typename R::raw_t>(t.a + t.b));
}

template <int W1, int I1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, ap_q_mode Q2, ap_o_mode O2,
          int N2>
constexpr typename detail::sum_type<W1, I1, W2, I2>::type operator-(
    const native_fixed<W1, I1, Q1, O1, N1>& a, const native_fixed<W2, I2, Q2, O2, N2>& b) {
  typedef typename detail::sum_type<W1, I1, W2, I2>::type R;
  const detail::aligned<R::width, W1, I1, Q1, O1, N1, W2, I2, Q2, O2, N2> t(a, b);
  return R(detail::raw_tag{}, static_cast<typename R::raw_t>(t.a - t.b));
}

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
constexpr native_fixed<W + 1, I + 1> operator-(const native_fixed<W, I, Q, O, N>& a) {
  typedef native_fixed<W + 1, I + 1> R;
  return R(detail::raw_tag{}, static_cast<typename R::raw_t>(-static_cast<typename R::calc_t>(a.raw())));
}

// Exact comparisons between any two widths and binary points.
#define CPSDRIVE_NATIVE_FIXED_CMP(OP)                                                                        \
  template <int W1, int I1, ap_q_mode Q1, ap_o_mode O1, int N1, int W2, int I2, ap_q_mode Q2, ap_o_mode O2,  \
            int N2>                                                                                          \
  constexpr bool operator OP(const native_fixed<W1, I1, Q1, O1, N1>& a,                                      \
                             const native_fixed<W2, I2, Q2, O2, N2>& b) {                                    \
    const detail::aligned<detail::imax(I1, I2) + detail::imax(W1 - I1, W2 - I2), W1, I1, Q1, O1, N1, W2, I2, \
                          Q2, O2, N2>                                                                        \
        t(a, b);                                                                                             \
    return t.a OP t.b;                                                                                       \
  }
CPSDRIVE_NATIVE_FIXED_CMP(==)
CPSDRIVE_NATIVE_FIXED_CMP(!=)
CPSDRIVE_NATIVE_FIXED_CMP(<)
CPSDRIVE_NATIVE_FIXED_CMP(<=)
CPSDRIVE_NATIVE_FIXED_CMP(>)
CPSDRIVE_NATIVE_FIXED_CMP(>=)
#undef CPSDRIVE_NATIVE_FIXED_CMP

// Mixed with signed C integers: ap_fixed reads an int as ap_fixed<32, 32> and a (long)
// long as ap_fixed<64, 64>, so results and comparisons stay exact. (Unsigned operands
// would need an ap_ufixed, which is not modelled; convert them explicitly.) Mixed with double only the
// comparisons exist, and (as in ap_fixed) they compare to_double().
#define CPSDRIVE_NATIVE_FIXED_INT_OPS(CTYPE, BITS)                          \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  constexpr auto operator*(const native_fixed<W, I, Q, O, N>& a, CTYPE b) { \
    return a * native_fixed<BITS, BITS>(b);                                 \
  }                                                                         \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  constexpr auto operator*(CTYPE a, const native_fixed<W, I, Q, O, N>& b) { \
    return native_fixed<BITS, BITS>(a) * b;                                 \
  }                                                                         \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  constexpr auto operator+(const native_fixed<W, I, Q, O, N>& a, CTYPE b) { \
    return a + native_fixed<BITS, BITS>(b);                                 \
  }                                                                         \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  constexpr auto operator+(CTYPE a, const native_fixed<W, I, Q, O, N>& b) { \
    return native_fixed<BITS, BITS>(a) + b;                                 \
  }                                                                         \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  constexpr auto operator-(const native_fixed<W, I, Q, O, N>& a, CTYPE b) { \
    return a - native_fixed<BITS, BITS>(b);                                 \
  }                                                                         \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  constexpr auto operator-(CTYPE a, const native_fixed<W, I, Q, O, N>& b) { \
    return native_fixed<BITS, BITS>(a) - b;                                 \
  }                                                                         \
  CPSDRIVE_NATIVE_FIXED_INT_CMP(==, CTYPE, BITS)                            \
  CPSDRIVE_NATIVE_FIXED_INT_CMP(!=, CTYPE, BITS)                            \
  CPSDRIVE_NATIVE_FIXED_INT_CMP(<, CTYPE, BITS)                             \
  CPSDRIVE_NATIVE_FIXED_INT_CMP(<=, CTYPE, BITS)                            \
  CPSDRIVE_NATIVE_FIXED_INT_CMP(>, CTYPE, BITS)                             \
  CPSDRIVE_NATIVE_FIXED_INT_CMP(>=, CTYPE, BITS)
#define CPSDRIVE_NATIVE_FIXED_INT_CMP(OP, CTYPE, BITS)                        \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                    \
  constexpr bool operator OP(const native_fixed<W, I, Q, O, N>& a, CTYPE b) { \
    return a OP native_fixed<BITS, BITS>(b);                                  \
  }                                                                           \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                    \
  constexpr bool operator OP(CTYPE a, const native_fixed<W, I, Q, O, N>& b) { \
    return native_fixed<BITS, BITS>(a) OP b;                                  \
  }
CPSDRIVE_NATIVE_FIXED_INT_OPS(int, 32)
CPSDRIVE_NATIVE_FIXED_INT_OPS(long, 64)
CPSDRIVE_NATIVE_FIXED_INT_OPS(long long, 64)
#undef CPSDRIVE_NATIVE_FIXED_INT_OPS
#undef CPSDRIVE_NATIVE_FIXED_INT_CMP

#define CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(OP)                                \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  inline bool operator OP(const native_fixed<W, I, Q, O, N>& a, double b) { \
    return a.to_double() OP b;                                              \
  }                                                                         \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>                  \
  inline bool operator OP(double a, const native_fixed<W, I, Q, O, N>& b) { \
    return a OP b.to_double();                                              \
  }
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(==)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(!=)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(<)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(<=)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(>)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(>=)
#undef CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP

}  // namespace cpsdrive::hls
