// cpsdrive/hls/fixed.hpp - the fixed-point type the HLS kernel is written in.
//
// Role: one switch between cpsdrive's native bit-accurate type (default, no Xilinx headers
// needed) and Xilinx's real ap_fixed (define CPSDRIVE_USE_AP_FIXED and put ap_fixed.h on
// the include path; CMake does this when CPSDRIVE_AP_FIXED_INCLUDE_DIR is set).
// Kernel code names types as `fixed<W, I, AP_RND_CONV, AP_SAT>` (or ufixed, ap_int,
// ap_uint) and reads or writes raw words only through to_raw_bits()/from_raw_bits(), so it
// compiles unchanged on both.
// Zero is always written T(0): a default-constructed ap_fixed is uninitialised (the native
// type's is 0, but kernel code must not rely on it).
// Never depends on anything outside hls/.
#pragma once

#include <stdint.h>

#ifdef CPSDRIVE_USE_AP_FIXED
// Once inlined (-O2 and up) GCC's flow analysis flags reads of uninitialised words inside
// Xilinx's own code (ap_private's default constructor normalises its indeterminate value,
// the double constructor's temporaries), even from a system include. Those warnings are
// about ap_fixed, not about the kernel, so they are silenced for code in this header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <ap_fixed.h>
#pragma GCC diagnostic pop

namespace cpsdrive::hls {

// Xilinx declares the modes at global scope; re-declare them here so that code spelling
// cpsdrive::hls::AP_SAT (as it must for the native type) compiles in both modes.
using ::ap_o_mode;
using ::ap_q_mode;
using ::AP_RND;
using ::AP_RND_CONV;
using ::AP_RND_INF;
using ::AP_RND_MIN_INF;
using ::AP_RND_ZERO;
using ::AP_SAT;
using ::AP_SAT_SYM;
using ::AP_SAT_ZERO;
using ::AP_TRN;
using ::AP_TRN_ZERO;
using ::AP_WRAP;
using ::AP_WRAP_SM;

template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using fixed = ::ap_fixed<W, I, Q, O, N>;
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
using ufixed = ::ap_ufixed<W, I, Q, O, N>;
// The native header spells these in cpsdrive::hls as well.
using ::ap_fixed;
using ::ap_int;
using ::ap_ufixed;
using ::ap_uint;

// Two's-complement bits of x, sign-extended to 64 bits (W <= 64).
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
inline int64_t to_raw_bits(const ::ap_fixed<W, I, Q, O, N>& x) {
  static_assert(W <= 64, "raw access is limited to 64-bit words");
  return x.range(W - 1, 0).to_int64() << (64 - W) >> (64 - W);
}

// The value whose two's-complement bits are the low W bits of raw (no quantization).
template <class T>
inline T from_raw_bits(int64_t raw) {
  T x;
  x.range(T::width - 1, 0) = raw;
  return x;
}

}  // namespace cpsdrive::hls

#else
#include "cpsdrive/hls/native_fixed.hpp"
#endif
