// cpsdrive/hls/native_fixed_io.hpp - text output for cpsdrive's native fixed-point type.
//
// Role: x.to_string(radix, sign) and `std::cout << x` for native_fixed, kept out of
// native_fixed.hpp so that the synthesizable kernel headers never pull in <string> or <ostream>
// (the synthesizability check rejects both). Test benches and host tools include this header.
//   * to_string() is ap_fixed's: radix 2 by default ("0b011" for fixed<8, 4>(3)), 8, 10 or 16;
//     decimal is '-' for a negative signed value, the integer part, and when the value has a
//     fraction '.' and every fraction digit (exact: fixed<8, 4>(-1.0625).to_string(10) ==
//     "-1.0625"); the other radixes are described at native_fixed_to_string.
//   * operator<< prints to_double() with the stream's own flags and precision; ap_fixed
//     prints its decimal string cut to the stream's precision, which differs in the last
//     digit's rounding for long fractions (documented in docs/hls-kernel.md).
#pragma once

#include <ostream>
#include <string>

#include "cpsdrive/hls/native_fixed.hpp"

namespace cpsdrive::hls {

namespace detail {

__extension__ typedef unsigned __int128 text_u128;

// Bit k of the number ap_fixed formats: the value in LSBs, as a two's-complement number of
// unbounded width (negative k: the zeros below the LSB of a W < I type).
struct text_bits {
  text_u128 v;    // the low 128 bits
  bool negative;  // the bits above 128 (sign extension)
  bool at(int k) const { return k < 0 ? false : k >= 128 ? negative : ((v >> k) & 1u) != 0; }
  // Bits lo .. lo + n - 1 as a number (n <= 128).
  text_u128 field(int lo, int n) const {
    text_u128 r = 0;
    for (int j = n - 1; j >= 0; --j) r = (r << 1) | (at(lo + j) ? 1u : 0u);
    return r;
  }
};

inline std::string decimal_digits(text_u128 m) {
  if (m == 0) return "0";
  std::string d;
  while (m != 0) {
    d.insert(d.begin(), static_cast<char>('0' + static_cast<int>(m % 10)));
    m /= 10;
  }
  return d;
}

// An unsigned number: bits lo .. lo + width - 1 of b, in radix 2^shift, as ap_private prints it:
// the prefix and no leading zeros, except one '0' when the digits cover fewer bits than the width
// and (up to 64 bits) the top digit's high bit is set, so that the text never reads as negative.
// Above 64 bits ap_private uses other code, which ap_fixed's text shows: upper-case digits, a zero
// without prefix, and the extra '0' whatever the top digit.
inline std::string power_of_two_digits(const text_bits& b, int lo, int width, int shift, const char* prefix) {
  const bool wide = width > 64;
  const char* digit_chars = wide ? "0123456789ABCDEF" : "0123456789abcdef";
  int top = width - 1;
  while (top >= 0 && !b.at(lo + top)) --top;
  if (top < 0) return wide ? std::string("0") : std::string(prefix) + "0";
  const int n_digits = top / shift + 1;
  // Digit d is bits lo + d*shift .. , cut at the width (the top digit may be partial).
  const auto digit = [&](int d) {
    const int first = d * shift;
    const int n = first + shift <= width ? shift : width - first;
    return static_cast<int>(b.field(lo + first, n));
  };
  std::string out(prefix);
  const bool high_bit = (digit(n_digits - 1) >> (shift - 1)) == 1;
  if (n_digits * shift < width && (wide || high_bit)) out += '0';
  for (int d = n_digits - 1; d >= 0; --d) out += digit_chars[digit(d)];
  return out;
}

}  // namespace detail

// ap_fixed's to_string(radix, sign), radix 2, 8, 10 or 16 (anything else is refused by
// to_string; see native_fixed.hpp). The number printed is the value widened by one bit, as
// ap_fixed does: with `sign` (the default for signed types; radix 2 never has it) a negative
// value is '-' and its magnitude, otherwise its two's-complement bits. Radix 2/8/16: the prefix
// 0b/0o/0x, the integer part's I + 1 bits as above ("0" when I <= 0), then '.' and the fraction
// bits in groups of 1/3/4 from the binary point (a last partial group padded with zeros on the
// right) and, for radix 16, C99's "p0". Radix 10: the integer part and every fraction digit, exact.
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
std::string native_fixed_to_string(const native_fixed<W, I, Q, O, N, S>& x, int radix, bool sign, void*) {
  using detail::text_u128;
  constexpr int frac = W - I;
  static_assert(frac < 124, "native_fixed to_string: more than 123 fraction bits not supported");
  if (radix == 2) sign = false;
  const bool neg = sign && x.raw() < 0;
  // The magnitude, or the two's-complement bits (sign-extended to 128 and beyond).
  const text_u128 raw_bits = static_cast<text_u128>(x.raw());
  const detail::text_bits b{neg ? static_cast<text_u128>(0) - raw_bits : raw_bits, !neg && x.raw() < 0};
  std::string out = neg ? "-" : "";
  const int shift = radix == 16 ? 4 : radix == 8 ? 3 : 1;
  const char* prefix = radix == 16 ? "0x" : radix == 8 ? "0o" : radix == 2 ? "0b" : "";
  // The integer part: bits frac .. W of the widened value (exactly the value's integer bits,
  // also when W < I, where ap_fixed drops some).
  if constexpr (I <= 0) {
    out += prefix;
    out += '0';
  } else if (radix == 10) {
    if constexpr (frac >= 0) {
      out += detail::decimal_digits(b.field(frac, I + 1 < 128 ? I + 1 : 128));
    } else {
      // value = bits 0 .. W of the raw word times 2^-frac: double a decimal string -frac times.
      std::string dec = detail::decimal_digits(b.field(0, W + 1 < 128 ? W + 1 : 128));
      for (int k = 0; k < -frac; ++k) {
        int carry = 0;
        for (auto it = dec.rbegin(); it != dec.rend(); ++it) {
          const int d = (*it - '0') * 2 + carry;
          *it = static_cast<char>('0' + d % 10);
          carry = d / 10;
        }
        if (carry) dec.insert(dec.begin(), static_cast<char>('0' + carry));
      }
      out += dec;
    }
  } else {
    out += detail::power_of_two_digits(b, frac, I + 1, shift, prefix);
  }
  if constexpr (frac > 0) {
    text_u128 fp = b.field(0, frac);
    if (fp == 0) return out;
    out += '.';
    if (radix == 10) {
      // fp < 2^frac <= 2^123: fp * 10 < 2^127 fits, each step gives one exact digit.
      while (fp != 0) {
        fp *= 10;
        out += static_cast<char>('0' + static_cast<int>(fp >> frac));
        fp &= (static_cast<text_u128>(1) << frac) - 1;
      }
    } else {
      for (int i = frac - 1; i >= 0; i -= shift) {
        const int lo = i - shift + 1;
        int digit = 0;
        for (int k = i; k >= lo; --k) digit = (digit << 1) | (k >= 0 && b.at(k) ? 1 : 0);
        out += "0123456789abcdef"[digit];
      }
      if (radix == 16) out += "p0";
    }
  }
  return out;
}

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
std::ostream& operator<<(std::ostream& os, const native_fixed<W, I, Q, O, N, S>& x) {
  return os << x.to_double();
}

}  // namespace cpsdrive::hls
