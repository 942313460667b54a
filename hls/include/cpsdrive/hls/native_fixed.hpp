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
//     +-max under AP_SAT_SYM. +-inf behave as in ap_fixed for |I| < 1026: saturate under the SAT
//     modes, 0 under AP_SAT_ZERO and AP_WRAP (2^1024 wraps to 0);
//   * doubles below 2^-1022 (subnormals) are converted exactly; ap_fixed misreads them;
//   * to_int()/to_int64() of a negative value with I <= 0 is 0 (truncation toward zero);
//     ap_fixed returns -1 for I == 0 and reads an uninitialised word for I < 0;
//   * AP_WRAP_SM and N > 0 are not modelled (rejected at compile time);
//   * a string literal does not construct a value (ap_fixed parses it): refused at
//     compile time instead of silently converting the pointer to bool;
//   * |I| >= 1026 conversions from / to double and float give IEEE values (ap_fixed's
//     give garbage there);
//   * division by zero gives 0 (undefined in ap_fixed); to_string with a radix other than
//     2, 8, 10, 16 gives "" (ap_fixed asserts), and for W < I it prints the exact value.
// ufixed / ap_ufixed (S = false), ap_int / ap_uint (<W, W>), C-integer operands at their
// own widths, / & | ^ ~, x[i], x.range(hi, lo), to_uint / to_int64 and mixed-signedness
// comparisons (which follow ap_private's C-like rules) were checked by
// tests/hls/ap_fixed_diff; the text output lives in native_fixed_io.hpp.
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

// S = false is the unsigned ap_ufixed (the signedness comes last so that the common,
// signed type is spelled with ap_fixed's five parameters).
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0, bool S = true>
class native_fixed;

template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using fixed = native_fixed<W, I, Q, O, N, true>;
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using ufixed = native_fixed<W, I, Q, O, N, false>;
// ap_fixed's spellings, so kernel code written for Xilinx's types compiles unchanged.
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using ap_fixed = native_fixed<W, I, Q, O, N, true>;
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using ap_ufixed = native_fixed<W, I, Q, O, N, false>;
// Integers are fixed-point values with no fraction bits: ap_int<W> / ap_uint<W> have the
// same values, result types (* + - / & | ^), shifts and conversions as ap_fixed<W, W> /
// ap_ufixed<W, W>, which is how ap_fixed itself reads an ap_int operand.
template <int W>
using ap_int = native_fixed<W, W, AP_TRN, AP_WRAP, 0, true>;
template <int W>
using ap_uint = native_fixed<W, W, AP_TRN, AP_WRAP, 0, false>;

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

// The low w bits of v as a w-bit number: two's complement (S) or unsigned (!S, which
// needs w < bits_of<T>).
template <bool S, class T>
constexpr T wrap_w(T v, int w) {
  if constexpr (S) {
    return wrap_to(v, w);
  } else {
    typedef typename unsigned_of<T>::type U;
    return static_cast<T>(static_cast<U>(v) & ((static_cast<U>(1) << w) - 1));
  }
}

// Converts the exact value v * 2^-sh (sh counted in destination LSBs: sh > 0 drops sh
// fraction bits) into a W-bit raw word, quantizing once with Q and then handling overflow
// with O, which is the order ap_fixed applies them in (rounding can carry into overflow).
// T is int64_t or int128_t and must be at least W bits wide.
template <int W, bool S, ap_q_mode Q, ap_o_mode O, class T>
constexpr T quantize(T v, int sh) {
  typedef typename unsigned_of<T>::type U;
  constexpr int NB = bits_of<T>;
  static_assert(W + (S ? 0 : 1) <= NB, "quantize: word too narrow");
  constexpr T maxv = static_cast<T>((static_cast<U>(1) << (S ? W - 1 : W)) - 1);
  constexpr T minv = S ? static_cast<T>(-maxv - 1) : static_cast<T>(0);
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
    return wrap_w<S>(q, W);
  } else {
    if (over) return O == AP_SAT_ZERO ? static_cast<T>(0) : maxv;
    if (under) {
      if constexpr (!S) return static_cast<T>(0);  // every unsigned saturation floor is 0
      if constexpr (O == AP_SAT) return minv;
      if constexpr (O == AP_SAT_SYM) return symv;
      return static_cast<T>(0);
    }
    // The symmetric range excludes the most negative code, which only a negative source
    // can reach; ap_fixed maps it to -max as well.
    if constexpr (O == AP_SAT_SYM && S) {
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
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
struct is_native_fixed<native_fixed<W, I, Q, O, N, S>> {
  static constexpr bool value = true;
};

}  // namespace detail

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
class native_fixed {
  static_assert(W >= 1, "native_fixed: width W must be at least 1");
  static_assert(W + (S ? 0 : 1) <= detail::kMaxWidth,
                "native_fixed: width W exceeds 128 bits, the widest exact intermediate supported");
  static_assert(O != AP_WRAP_SM, "native_fixed: AP_WRAP_SM (sign-magnitude wrap) is not supported");
  static_assert(N == 0, "native_fixed: N (saturation bits for AP_WRAP) must be 0; N > 0 is not supported");

 public:
  static constexpr int width = W;
  static constexpr int iwidth = I;
  static constexpr ap_q_mode qmode = Q;
  static constexpr ap_o_mode omode = O;
  static constexpr bool is_signed = S;

  // An unsigned value is kept, non-negative, in a signed word one bit wider: raw() is
  // always the value in LSBs, so the arithmetic below never needs to know the signedness.
  typedef typename detail::raw_of<W + (S ? 0 : 1)>::type raw_t;
  typedef typename detail::calc_of<W + (S ? 0 : 1)>::type calc_t;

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
  // ap_fixed parses a string here; a pointer must not silently become a bool (which would
  // make `fixed<16, 6> x = "0.5";` hold 1.0). Write the value as a double instead.
  native_fixed(const char*) = delete;

  // A double is exactly m * 2^e with a 53-bit m, so it is quantized once, like ap_fixed.
  native_fixed(double d) : raw_(from_double(d)) {}
  // float -> double is exact, so this is still a single rounding.
  native_fixed(float f) : raw_(from_double(static_cast<double>(f))) {}

  template <int W2, int I2, ap_q_mode Q2, ap_o_mode O2, int N2, bool S2>
  constexpr native_fixed(const native_fixed<W2, I2, Q2, O2, N2, S2>& o) : raw_(from_fixed(o)) {}

  template <int W2, int I2, ap_q_mode Q2, ap_o_mode O2, int N2, bool S2>
  constexpr native_fixed& operator=(const native_fixed<W2, I2, Q2, O2, N2, S2>& o) {
    raw_ = from_fixed(o);
    return *this;
  }

  // The value in LSBs: two's-complement bits sign-extended to the storage word (signed),
  // or the non-negative W-bit number (unsigned).
  constexpr raw_t raw() const { return raw_; }

  // The value whose bits are the low W bits of r (no quantization).
  static constexpr native_fixed from_raw(int64_t r) {
    static_assert(W <= 64, "native_fixed::from_raw: raw access is limited to 64-bit words");
    return native_fixed(detail::raw_tag{},
                        static_cast<raw_t>(detail::wrap_w<S>(static_cast<detail::int128_t>(r), W)));
  }

  static constexpr native_fixed max_value() {
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(kMax));
  }
  static constexpr native_fixed min_value() {
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(S ? -kMax - 1 : 0));
  }
  // The weight of one LSB, 2^-(W-I). A signed 1-bit type has no positive code: it gives 0.
  static constexpr native_fixed lsb() {
    return native_fixed(detail::raw_tag{}, static_cast<raw_t>(W >= 2 || !S ? 1 : 0));
  }

  // Bit i of the W-bit word (0 = LSB), as ap_fixed's x[i] reads it; i must be < W.
  constexpr bool get_bit(int i) const {
    return ((static_cast<typename detail::unsigned_of<calc_t>::type>(static_cast<calc_t>(raw_)) >> i) & 1U) != 0;
  }
  constexpr void set_bit(int i, bool b) {
    typedef typename detail::unsigned_of<calc_t>::type U;
    const U m = static_cast<U>(1) << i;
    const U r = static_cast<U>(static_cast<calc_t>(raw_));
    raw_ = static_cast<raw_t>(detail::wrap_w<S>(static_cast<calc_t>(b ? (r | m) : (r & ~m)), W));
  }
  // Bits hi..lo (hi >= lo, hi < W, at most 64 bits) as an unsigned number, like
  // ap_fixed's x.range(hi, lo).to_uint64().
  constexpr uint64_t get_range(int hi, int lo) const {
    typedef typename detail::unsigned_of<calc_t>::type U;
    const int n = hi - lo + 1;
    const U r = static_cast<U>(static_cast<calc_t>(raw_)) >> lo;
    return static_cast<uint64_t>(n >= 64 ? r : (r & ((static_cast<U>(1) << n) - 1)));
  }
  // Replaces bits hi..lo with the low (hi - lo + 1) bits of v: x.range(hi, lo) = v.
  constexpr void set_range(int hi, int lo, uint64_t v) {
    typedef typename detail::unsigned_of<calc_t>::type U;
    const int n = hi - lo + 1;
    const U m = (n >= detail::bits_of<U> ? ~static_cast<U>(0) : ((static_cast<U>(1) << n) - 1)) << lo;
    const U r = static_cast<U>(static_cast<calc_t>(raw_));
    raw_ = static_cast<raw_t>(
        detail::wrap_w<S>(static_cast<calc_t>((r & ~m) | ((static_cast<U>(v) << lo) & m)), W));
  }

  // Proxies so that x[i], x[i] = b, x.range(hi, lo) and x.range(hi, lo) = v read as in
  // ap_fixed (a read proxy converts to bool / the unsigned field).
  class bit_ref {
   public:
    constexpr bit_ref(native_fixed* p, int i) : p_(p), i_(i) {}
    constexpr operator bool() const { return p_->get_bit(i_); }
    constexpr bool to_bool() const { return p_->get_bit(i_); }
    constexpr bit_ref& operator=(bool b) {
      p_->set_bit(i_, b);
      return *this;
    }
    constexpr bit_ref& operator=(const bit_ref& o) { return *this = static_cast<bool>(o); }

   private:
    native_fixed* p_;
    int i_;
  };
  class range_ref {
   public:
    constexpr range_ref(native_fixed* p, int hi, int lo) : p_(p), hi_(hi), lo_(lo) {}
    constexpr uint64_t to_uint64() const { return p_->get_range(hi_, lo_); }
    constexpr int64_t to_int64() const { return static_cast<int64_t>(to_uint64()); }
    constexpr unsigned to_uint() const { return static_cast<unsigned>(to_uint64()); }
    constexpr int to_int() const { return static_cast<int>(to_uint()); }
    constexpr int length() const { return hi_ - lo_ + 1; }
    constexpr operator uint64_t() const { return to_uint64(); }
    constexpr range_ref& operator=(uint64_t v) {
      p_->set_range(hi_, lo_, v);
      return *this;
    }
    constexpr range_ref& operator=(const range_ref& o) { return *this = o.to_uint64(); }

   private:
    native_fixed* p_;
    int hi_;
    int lo_;
  };
  constexpr bit_ref operator[](int i) { return bit_ref(this, i); }
  constexpr bool operator[](int i) const { return get_bit(i); }
  constexpr range_ref range(int hi, int lo) { return range_ref(this, hi, lo); }
  constexpr range_ref range() { return range_ref(this, W - 1, 0); }
  constexpr uint64_t range(int hi, int lo) const { return get_range(hi, lo); }
  constexpr uint64_t range() const { return get_range(W - 1, 0); }
  static constexpr int length() { return W; }

  double to_double() const { return ldexp(static_cast<double>(raw_), -kFrac); }
  float to_float() const { return ldexpf(static_cast<float>(raw_), -kFrac); }
  // Truncation toward zero, keeping the low 32 / 64 bits (what ap_fixed's to_int does).
  constexpr int to_int() const { return static_cast<int>(static_cast<uint32_t>(trunc_low64())); }
  constexpr int64_t to_int64() const { return static_cast<int64_t>(trunc_low64()); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(trunc_low64()); }
  constexpr uint64_t to_uint64() const { return trunc_low64(); }
  constexpr long to_long() const { return static_cast<long>(to_int64()); }
  constexpr unsigned long to_ulong() const { return static_cast<unsigned long>(trunc_low64()); }
  constexpr bool is_neg() const { return raw_ < 0; }
  // True for a signed type's most negative code (-2^(W-1) LSBs).
  constexpr bool is_min_code() const { return S && static_cast<calc_t>(raw_) == -kMax - 1; }
  // ap_fixed's to_string(radix = 2, sign = S): "0b0101.1", "-0x1.8p0", "-1.25" (radix 10,
  // exact, every fraction digit). Needs cpsdrive/hls/native_fixed_io.hpp (which brings <string>;
  // the kernel never includes it). A radix other than 2, 8, 10 and 16 (ap_fixed asserts) gives "".
  template <class D = void>
  auto to_string(int radix = 2, bool sign = S) const {
    using text = decltype(native_fixed_to_string(*this, radix, sign, static_cast<D*>(nullptr)));
    if (radix != 2 && radix != 8 && radix != 10 && radix != 16) return text();
    return native_fixed_to_string(*this, radix, sign, static_cast<D*>(nullptr));
  }

  explicit operator double() const { return to_double(); }
  explicit operator float() const { return to_float(); }
  explicit constexpr operator int() const { return to_int(); }
  explicit constexpr operator unsigned() const { return to_uint(); }
  explicit constexpr operator unsigned long() const { return to_ulong(); }
  explicit constexpr operator unsigned long long() const { return to_uint64(); }
  explicit constexpr operator long() const { return static_cast<long>(to_int64()); }
  explicit constexpr operator long long() const { return static_cast<long long>(to_int64()); }
  explicit constexpr operator bool() const { return raw_ != 0; }

  constexpr native_fixed operator+() const { return *this; }
  constexpr bool operator!() const { return raw_ == 0; }
  // The complemented bits, in this width with the default modes (ap_fixed's operator~).
  constexpr native_fixed<W, I, AP_TRN, AP_WRAP, 0, S> operator~() const {
    return native_fixed<W, I, AP_TRN, AP_WRAP, 0, S>(
        detail::raw_tag{},
        static_cast<raw_t>(detail::wrap_w<S>(static_cast<calc_t>(~static_cast<calc_t>(raw_)), W)));
  }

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
  template <class Sh>
  constexpr native_fixed& operator<<=(Sh sh) {
    *this = *this << sh;
    return *this;
  }
  template <class Sh>
  constexpr native_fixed& operator>>=(Sh sh) {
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
  template <class R>
  constexpr native_fixed& operator/=(const R& r) {
    *this = *this / r;
    return *this;
  }
  template <class R>
  constexpr native_fixed& operator&=(const R& r) {
    *this = *this & r;
    return *this;
  }
  template <class R>
  constexpr native_fixed& operator|=(const R& r) {
    *this = *this | r;
    return *this;
  }
  template <class R>
  constexpr native_fixed& operator^=(const R& r) {
    *this = *this ^ r;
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
      return S && O == AP_WRAP && W == detail::bits_of<raw_t> && W <= 64 && R::width <= W &&
             (R::width - R::iwidth) <= kFrac && kFrac - (R::width - R::iwidth) < W;
    } else {
      return false;  // a C integer operand takes the general path
    }
  }
  static constexpr calc_t kMax =
      static_cast<calc_t>((static_cast<typename detail::unsigned_of<calc_t>::type>(1) << (W - 1)) - 1);

  static constexpr raw_t from_int(int64_t v) {
    return static_cast<raw_t>(detail::quantize<W, S, Q, O, calc_t>(static_cast<calc_t>(v), -kFrac));
  }
  static constexpr raw_t from_uint(uint64_t v) {
    if (v <= static_cast<uint64_t>(INT64_MAX)) return from_int(static_cast<int64_t>(v));
    return static_cast<raw_t>(
        detail::quantize<W, S, Q, O, detail::int128_t>(static_cast<detail::int128_t>(v), -kFrac));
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
    return static_cast<raw_t>(detail::quantize<W, S, Q, O, calc_t>(m, sh));
  }

  template <int W2, int I2, ap_q_mode Q2, ap_o_mode O2, int N2, bool S2>
  static constexpr raw_t from_fixed(const native_fixed<W2, I2, Q2, O2, N2, S2>& o) {
    typedef typename detail::calc_of<detail::imax(W + !S, W2 + !S2)>::type C;
    return static_cast<raw_t>(detail::quantize<W, S, Q, O, C>(static_cast<C>(o.raw()), (W2 - I2) - kFrac));
  }

  constexpr native_fixed shift_left(unsigned int sh) const {
    if (sh >= static_cast<unsigned int>(W)) return native_fixed();
    return native_fixed(
        detail::raw_tag{},
        static_cast<raw_t>(detail::wrap_w<S>(detail::shl(static_cast<calc_t>(raw_), static_cast<int>(sh)), W)));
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
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
constexpr int64_t to_raw_bits(const native_fixed<W, I, Q, O, N, S>& x) {
  static_assert(W <= 64, "to_raw_bits: raw access is limited to 64-bit words");
  // The low W bits sign-extended, as fixed.hpp's ap_fixed version reads them.
  return detail::wrap_to<int64_t>(static_cast<int64_t>(x.raw()), W);
}

template <class T>
constexpr T from_raw_bits(int64_t raw) {
  return T::from_raw(raw);
}

// ---------------------------------------------------------------------------------------
// Arithmetic. Result types are ap_fixed's (ap_fixed_base::RType). With Ie = I + 1 for an
// unsigned operand mixed with a signed one (else Ie = I), F = W - I, S = S1 || S2:
//   a * b        : <W1 + W2, I1 + I2, S>
//   a + b        : <max(Ie1, Ie2) + 1 + max(F1, F2), max(Ie1, Ie2) + 1, S>
//   a - b        : the same width, always signed
//   a / b        : <S2 + W1 + max(F2, 0), S2 + I1 + F2, S>, the quotient truncated toward 0
//   a & | ^ b    : <max(Ie1, Ie2) + max(F1, F2), max(Ie1, Ie2), S>, on the aligned bits
//   -a           : <W + 1, I + 1>, signed;  ~a : <W, I, S>
// with the default AP_TRN / AP_WRAP modes; every result except the quotient is exact.

namespace detail {

template <int W1, int I1, bool S1, int W2, int I2, bool S2>
struct rtype {
  static constexpr bool mixed = S1 != S2;
  static constexpr int ie1 = I1 + ((mixed && !S1) ? 1 : 0);
  static constexpr int ie2 = I2 + ((mixed && !S2) ? 1 : 0);
  static constexpr int f1 = W1 - I1;
  static constexpr int f2 = W2 - I2;
  static constexpr int frac = imax(f1, f2);
  static constexpr int iw = imax(ie1, ie2);
  static constexpr bool s = S1 || S2;
  typedef native_fixed<W1 + W2, I1 + I2, AP_TRN, AP_WRAP, 0, s> mult;
  typedef native_fixed<iw + 1 + frac, iw + 1, AP_TRN, AP_WRAP, 0, s> plus;
  typedef native_fixed<iw + 1 + frac, iw + 1, AP_TRN, AP_WRAP, 0, true> minus;
  typedef native_fixed<(S2 ? 1 : 0) + W1 + imax(f2, 0), (S2 ? 1 : 0) + I1 + f2, AP_TRN, AP_WRAP, 0, s> div;
  typedef native_fixed<iw + frac, iw, AP_TRN, AP_WRAP, 0, s> logic;
};

template <class R>
inline constexpr int word_bits = R::width + (R::is_signed ? 0 : 1);

// The two raw words on a common binary point, in a word of at least Bits bits.
template <int Bits, class A, class B>
struct aligned {
  static_assert(Bits <= kMaxWidth, "native_fixed: aligning these operands needs more than 128 bits");
  typedef typename calc_of<Bits>::type C;
  static constexpr int frac = imax(A::width - A::iwidth, B::width - B::iwidth);
  C a;
  C b;
  constexpr aligned(const A& x, const B& y)
      : a(shl(static_cast<C>(x.raw()), frac - (A::width - A::iwidth))),
        b(shl(static_cast<C>(y.raw()), frac - (B::width - B::iwidth))) {}
};

template <class R, class C>
constexpr R make_wrapped(C v) {
  return R(raw_tag{}, static_cast<typename R::raw_t>(wrap_w<R::is_signed>(static_cast<typename R::calc_t>(v),
                                                                           R::width)));
}

}  // namespace detail

#define CPSDRIVE_NF_T1 int W1, int I1, ap_q_mode Q1, ap_o_mode O1, int N1, bool S1
#define CPSDRIVE_NF_T2 int W2, int I2, ap_q_mode Q2, ap_o_mode O2, int N2, bool S2
#define CPSDRIVE_NF_A native_fixed<W1, I1, Q1, O1, N1, S1>
#define CPSDRIVE_NF_B native_fixed<W2, I2, Q2, O2, N2, S2>
#define CPSDRIVE_NF_RT detail::rtype<W1, I1, S1, W2, I2, S2>

template <CPSDRIVE_NF_T1, CPSDRIVE_NF_T2>
constexpr typename CPSDRIVE_NF_RT::mult operator*(const CPSDRIVE_NF_A& a, const CPSDRIVE_NF_B& b) {
  typedef typename CPSDRIVE_NF_RT::mult R;
  static_assert(detail::word_bits<R> <= detail::kMaxWidth, "native_fixed: product wider than 128 bits");
  // A product of at most 32 bits is formed in 32-bit arithmetic (it cannot overflow), so
  // 16 x 16-bit dot products become packed multiply-adds.
  typedef typename detail::select<(detail::word_bits<R> <= 32), int32_t, typename R::calc_t>::type C;
  // The exact product fits R's W bits (signed or unsigned), so it never overflows C.
  return R(detail::raw_tag{},
           static_cast<typename R::raw_t>(static_cast<C>(a.raw()) * static_cast<C>(b.raw())));
}

template <CPSDRIVE_NF_T1, CPSDRIVE_NF_T2>
constexpr typename CPSDRIVE_NF_RT::plus operator+(const CPSDRIVE_NF_A& a, const CPSDRIVE_NF_B& b) {
  typedef typename CPSDRIVE_NF_RT::plus R;
  const detail::aligned<detail::word_bits<R>, CPSDRIVE_NF_A, CPSDRIVE_NF_B> t(a, b);
  return R(detail::raw_tag{}, static_cast<typename R::raw_t>(t.a + t.b));
}

template <CPSDRIVE_NF_T1, CPSDRIVE_NF_T2>
constexpr typename CPSDRIVE_NF_RT::minus operator-(const CPSDRIVE_NF_A& a, const CPSDRIVE_NF_B& b) {
  typedef typename CPSDRIVE_NF_RT::minus R;
  const detail::aligned<detail::word_bits<R>, CPSDRIVE_NF_A, CPSDRIVE_NF_B> t(a, b);
  return R(detail::raw_tag{}, static_cast<typename R::raw_t>(t.a - t.b));
}

// ap_fixed shifts the dividend's raw word left by max(F2, 0) and divides the raw words as
// integers, truncating toward zero. Division by zero is undefined in ap_fixed; here it
// gives 0.
template <CPSDRIVE_NF_T1, CPSDRIVE_NF_T2>
constexpr typename CPSDRIVE_NF_RT::div operator/(const CPSDRIVE_NF_A& a, const CPSDRIVE_NF_B& b) {
  typedef typename CPSDRIVE_NF_RT::div R;
  constexpr int f2p = detail::imax(W2 - I2, 0);
  constexpr int bits = detail::imax(W1 + f2p + 1, W2 + 1) + 1;
  static_assert(bits <= detail::kMaxWidth, "native_fixed: dividend wider than 128 bits");
  typedef typename detail::calc_of<bits>::type C;
  const C d = static_cast<C>(b.raw());
  if (d == 0) return R(detail::raw_tag{}, static_cast<typename R::raw_t>(0));
  const C n = detail::shl(static_cast<C>(a.raw()), f2p);
  // ap_fixed divides in a word of max(W1 + max(F2, 0) + (S2 && !S1), W2 + (S1 && !S2)) bits,
  // so the one quotient that needs a bit more (most negative / -1 LSB) wraps there.
  constexpr int qbits = detail::imax(W1 + f2p + ((S2 && !S1) ? 1 : 0), W2 + ((S1 && !S2) ? 1 : 0));
  return detail::make_wrapped<R>(detail::wrap_w<S1 || S2>(static_cast<C>(n / d), qbits));
}

#define CPSDRIVE_NATIVE_FIXED_LOGIC(OP)                                                              \
  template <CPSDRIVE_NF_T1, CPSDRIVE_NF_T2>                                                          \
  constexpr typename CPSDRIVE_NF_RT::logic operator OP(const CPSDRIVE_NF_A& a, const CPSDRIVE_NF_B& b) { \
    typedef typename CPSDRIVE_NF_RT::logic R;                                                        \
    const detail::aligned<detail::word_bits<R>, CPSDRIVE_NF_A, CPSDRIVE_NF_B> t(a, b);               \
    return detail::make_wrapped<R>(t.a OP t.b);                                                      \
  }
CPSDRIVE_NATIVE_FIXED_LOGIC(&)
CPSDRIVE_NATIVE_FIXED_LOGIC(|)
CPSDRIVE_NATIVE_FIXED_LOGIC(^)
#undef CPSDRIVE_NATIVE_FIXED_LOGIC

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
constexpr native_fixed<W + 1, I + 1> operator-(const native_fixed<W, I, Q, O, N, S>& a) {
  typedef native_fixed<W + 1, I + 1> R;
  return R(detail::raw_tag{}, static_cast<typename R::raw_t>(-static_cast<typename R::calc_t>(a.raw())));
}

namespace detail {

// ap_fixed compares a OP b by converting the operand with fewer fraction bits to the
// other's (b keeping its own width and I, a gaining one integer bit), then compares the
// two words with ap_private's rules, which for mixed signedness follow C's: unless both
// words are narrower than 32 bits, an ordering (< <= > >=) is unsigned when the unsigned
// word is at least as wide as the signed one (a negative value then compares above every
// unsigned one), and == compares both words zero-/sign-extended to max(wa, wb, 32) bits.
// And the conversion of b keeps b's modes: under AP_SAT_SYM, b's most negative code
// (reachable only by raw access or a raw shift) reads as -max, one LSB of the wider type
// above it. Returns -1 / 0 / +1 for a < b, a == b, a > b after those rules (cmp_eq
// separately, since == is not the negation of < and > there).
template <class A, class B>
struct cmp_rules {
  static constexpr int f1 = A::width - A::iwidth;
  static constexpr int f2 = B::width - B::iwidth;
  static constexpr int wa = f1 >= f2 ? A::width : imax(A::width + f2 - f1 + 1, 1);
  static constexpr int wb = f1 > f2 ? imax(B::width + f1 - f2, 1) : B::width;
  static constexpr bool mixed = A::is_signed != B::is_signed;
  static constexpr bool unsigned_order =
      mixed && !(wa < 32 && wb < 32) && (A::is_signed ? wb >= wa : wa >= wb);
  static constexpr int eq_bits = imax(imax(wa, wb), 32);
  static constexpr bool wrap_eq = mixed && (A::is_signed ? wb : wa) >= eq_bits && eq_bits < 128;
  typedef aligned<imax(A::iwidth + !A::is_signed, B::iwidth + !B::is_signed) + imax(f1, f2), A, B> al;
  typedef typename al::C C;
  static constexpr al align(const A& a, const B& b) {
    al t(a, b);
    if constexpr (B::omode == AP_SAT_SYM && B::is_signed && f1 > f2) {
      if (b.is_min_code()) t.b = static_cast<C>(t.b + 1);
    }
    return t;
  }
  static constexpr int order(const A& a, const B& b) {
    const al t = align(a, b);
    if constexpr (unsigned_order) {
      if (A::is_signed && t.a < 0) return 1;
      if (B::is_signed && t.b < 0) return -1;
    }
    return t.a < t.b ? -1 : (t.a > t.b ? 1 : 0);
  }
  static constexpr bool equal(const A& a, const B& b) {
    const al t = align(a, b);
    if (t.a == t.b) return true;
    if constexpr (wrap_eq) {
      typedef typename unsigned_of<C>::type U;
      return static_cast<U>(static_cast<U>(t.a) - static_cast<U>(t.b)) ==
             (A::is_signed ? static_cast<U>(0) - (static_cast<U>(1) << eq_bits) : (static_cast<U>(1) << eq_bits));
    }
    return false;
  }
};

}  // namespace detail

#define CPSDRIVE_NATIVE_FIXED_CMP(OP, EXPR)                                     \
  template <CPSDRIVE_NF_T1, CPSDRIVE_NF_T2>                                     \
  constexpr bool operator OP(const CPSDRIVE_NF_A& a, const CPSDRIVE_NF_B& b) {  \
    typedef detail::cmp_rules<CPSDRIVE_NF_A, CPSDRIVE_NF_B> R;                  \
    return EXPR;                                                                \
  }
CPSDRIVE_NATIVE_FIXED_CMP(==, R::equal(a, b))
CPSDRIVE_NATIVE_FIXED_CMP(!=, !R::equal(a, b))
CPSDRIVE_NATIVE_FIXED_CMP(<, R::order(a, b) < 0)
CPSDRIVE_NATIVE_FIXED_CMP(<=, R::order(a, b) <= 0)
CPSDRIVE_NATIVE_FIXED_CMP(>, R::order(a, b) > 0)
CPSDRIVE_NATIVE_FIXED_CMP(>=, R::order(a, b) >= 0)
#undef CPSDRIVE_NATIVE_FIXED_CMP

#undef CPSDRIVE_NF_T1
#undef CPSDRIVE_NF_T2
#undef CPSDRIVE_NF_A
#undef CPSDRIVE_NF_B
#undef CPSDRIVE_NF_RT

// Mixed with C integers: ap_fixed reads each as ap_fixed<BITS, BITS, SIGNED> of its own
// width: bool <1, 1, unsigned>, char <8, 8, signed as plain char is>, (un)signed char
// <8, 8>, (unsigned) short <16, 16>, (unsigned) int <32, 32>, (unsigned) long and long
// long <64, 64>. Mixed with double only the comparisons exist, and (as in ap_fixed) they
// compare to_double().
#define CPSDRIVE_NATIVE_FIXED_INT_BIN(OP, CTYPE, BITS, SG)                                     \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>                             \
  constexpr auto operator OP(const native_fixed<W, I, Q, O, N, S>& a, CTYPE b) {               \
    return a OP native_fixed<BITS, BITS, AP_TRN, AP_WRAP, 0, SG>(b);                           \
  }                                                                                            \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>                             \
  constexpr auto operator OP(CTYPE a, const native_fixed<W, I, Q, O, N, S>& b) {               \
    return native_fixed<BITS, BITS, AP_TRN, AP_WRAP, 0, SG>(a) OP b;                           \
  }
// ap_fixed declares `c / x` with the result type of `x / c` (its macro reuses one RType
// for both operand orders): the quotient <S + BITS + max(F, 0), S + BITS + F> is
// converted (AP_TRN, AP_WRAP) into <W + SG, I + SG>. Reproduced here bit for bit.
#define CPSDRIVE_NATIVE_FIXED_INT_DIV(CTYPE, BITS, SG)                                             \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>                                 \
  constexpr auto operator/(const native_fixed<W, I, Q, O, N, S>& a, CTYPE b) {                     \
    return a / native_fixed<BITS, BITS, AP_TRN, AP_WRAP, 0, SG>(b);                                \
  }                                                                                                \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>                                 \
  constexpr auto operator/(CTYPE a, const native_fixed<W, I, Q, O, N, S>& b) {                     \
    typedef typename detail::rtype<W, I, S, BITS, BITS, SG>::div R;                                \
    return R(native_fixed<BITS, BITS, AP_TRN, AP_WRAP, 0, SG>(a) / b);                             \
  }
#define CPSDRIVE_NATIVE_FIXED_INT_OPS(CTYPE, BITS, SG) \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(*, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(+, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(-, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_DIV(CTYPE, BITS, SG)       \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(&, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(|, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(^, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(==, CTYPE, BITS, SG)   \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(!=, CTYPE, BITS, SG)   \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(<, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(<=, CTYPE, BITS, SG)   \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(>, CTYPE, BITS, SG)    \
  CPSDRIVE_NATIVE_FIXED_INT_BIN(>=, CTYPE, BITS, SG)
CPSDRIVE_NATIVE_FIXED_INT_OPS(bool, 1, false)
CPSDRIVE_NATIVE_FIXED_INT_OPS(char, 8, (static_cast<char>(-1) < 0))
CPSDRIVE_NATIVE_FIXED_INT_OPS(signed char, 8, true)
CPSDRIVE_NATIVE_FIXED_INT_OPS(unsigned char, 8, false)
CPSDRIVE_NATIVE_FIXED_INT_OPS(short, 16, true)
CPSDRIVE_NATIVE_FIXED_INT_OPS(unsigned short, 16, false)
CPSDRIVE_NATIVE_FIXED_INT_OPS(int, 32, true)
CPSDRIVE_NATIVE_FIXED_INT_OPS(unsigned int, 32, false)
CPSDRIVE_NATIVE_FIXED_INT_OPS(long, 64, true)
CPSDRIVE_NATIVE_FIXED_INT_OPS(unsigned long, 64, false)
CPSDRIVE_NATIVE_FIXED_INT_OPS(long long, 64, true)
CPSDRIVE_NATIVE_FIXED_INT_OPS(unsigned long long, 64, false)
#undef CPSDRIVE_NATIVE_FIXED_INT_OPS
#undef CPSDRIVE_NATIVE_FIXED_INT_BIN
#undef CPSDRIVE_NATIVE_FIXED_INT_DIV

#define CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(OP)                                         \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>                   \
  inline bool operator OP(const native_fixed<W, I, Q, O, N, S>& a, double b) {       \
    return a.to_double() OP b;                                                       \
  }                                                                                  \
  template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>                   \
  inline bool operator OP(double a, const native_fixed<W, I, Q, O, N, S>& b) {       \
    return a OP b.to_double();                                                       \
  }
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(==)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(!=)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(<)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(<=)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(>)
CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP(>=)
#undef CPSDRIVE_NATIVE_FIXED_DOUBLE_CMP

}  // namespace cpsdrive::hls
