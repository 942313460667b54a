// cpsdrive/hls/native_fixed_io.hpp - text output for cpsdrive's native fixed-point type.
//
// Role: x.to_string(10) and `std::cout << x` for native_fixed, kept out of native_fixed.hpp
// so that the synthesizable kernel headers never pull in <string> or <ostream> (the
// synthesizability check rejects both). Test benches and host tools include this header.
//   * to_string(10) is ap_fixed's decimal form: '-' for a negative signed value, the integer
//     part, and when the value has a fraction '.' and every fraction digit (exact, e.g.
//     fixed<8, 4>(-1.0625).to_string(10) == "-1.0625"). Other radixes are not provided
//     (ap_fixed's binary / octal / hex forms carry prefixes and paddings of their own).
//   * operator<< prints to_double() with the stream's own flags and precision; ap_fixed
//     prints its decimal string cut to the stream's precision, which differs in the last
//     digit's rounding for long fractions (documented in docs/hls-kernel.md).
#pragma once

#include <ostream>
#include <string>

#include "cpsdrive/hls/native_fixed.hpp"

namespace cpsdrive::hls {

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
std::string native_fixed_to_string(const native_fixed<W, I, Q, O, N, S>& x, int radix, void*) {
  // radix 10 only (see above); any other value is treated as 10.
  (void)radix;
  __extension__ typedef unsigned __int128 u128;
  const bool neg = x.raw() < 0;
  // |raw| as an unsigned number of LSBs (W <= 128 bits, so it fits).
  u128 mag = neg ? static_cast<u128>(0) - static_cast<u128>(x.raw()) : static_cast<u128>(x.raw());
  constexpr int frac = W - I;
  std::string out = neg ? "-" : "";
  // Integer part and fraction (as a numerator over 2^frac) of |x|.
  std::string int_digits;
  if constexpr (frac <= 0) {
    // |x| = mag * 2^-frac, possibly beyond 128 bits: multiply a decimal digit string by 2.
    std::string dec;
    u128 m = mag;
    if (m == 0) dec = "0";
    while (m != 0) {
      dec.insert(dec.begin(), static_cast<char>('0' + static_cast<int>(m % 10)));
      m /= 10;
    }
    for (int k = 0; k < -frac; ++k) {
      int carry = 0;
      for (auto it = dec.rbegin(); it != dec.rend(); ++it) {
        const int d = (*it - '0') * 2 + carry;
        *it = static_cast<char>('0' + d % 10);
        carry = d / 10;
      }
      if (carry) dec.insert(dec.begin(), static_cast<char>('0' + carry));
    }
    return out + dec;
  }
  static_assert(W - I < 124, "native_fixed_to_string: more than 123 fraction bits not supported");
  u128 ip = mag >> (frac > 0 ? frac : 0);
  u128 fp = mag & ((static_cast<u128>(1) << (frac > 0 ? frac : 0)) - 1);
  if (ip == 0) int_digits = "0";
  while (ip != 0) {
    int_digits.insert(int_digits.begin(), static_cast<char>('0' + static_cast<int>(ip % 10)));
    ip /= 10;
  }
  out += int_digits;
  if (fp != 0) {
    out += '.';
    // fp < 2^frac <= 2^123: fp * 10 < 2^127 fits, each step gives one exact digit.
    while (fp != 0) {
      fp *= 10;
      out += static_cast<char>('0' + static_cast<int>(fp >> (frac > 0 ? frac : 0)));
      fp &= (static_cast<u128>(1) << (frac > 0 ? frac : 0)) - 1;
    }
  }
  return out;
}

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N, bool S>
std::ostream& operator<<(std::ostream& os, const native_fixed<W, I, Q, O, N, S>& x) {
  return os << x.to_double();
}

}  // namespace cpsdrive::hls
