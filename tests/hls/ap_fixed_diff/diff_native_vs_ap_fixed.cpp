// Differential test: cpsdrive's native fixed-point type against Xilinx's ap_fixed on the
// API added after the first differential campaign (division, & | ^ ~, bit and range access,
// to_string(radix, sign) for radix 2/8/10/16 / to_uint / to_int64, C-integer operands at their own widths (bool, char,
// short, unsigned ...), unsigned types, and the AP_SAT_SYM comparison corner).
// Built only when CMake is given -DCPSDRIVE_AP_FIXED_INCLUDE_DIR (the Xilinx headers are
// not part of this repository); see docs/hls-kernel.md. Every case compares result types
// (width, integer bits, signedness) at compile time and raw bits or strings at run time.
// Exit status 0 only if no case disagrees.
#include <ap_fixed.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include "cpsdrive/hls/native_fixed.hpp"
#include "cpsdrive/hls/native_fixed_io.hpp"

namespace nf = cpsdrive::hls;

namespace {

long long g_cases = 0;
long long g_fail = 0;
std::mt19937_64 g_rng(20261217);

const char* g_ctx = "";
std::map<std::string, long long> g_fail_by;

template <class F>
void report(bool ok, const char* what, F detail) {
  ++g_cases;
  if (ok) return;
  ++g_fail;
  ++g_fail_by[std::string(g_ctx) + " " + what];
  if (g_fail_by[std::string(g_ctx) + " " + what] <= 2) std::printf("MISMATCH %s %s: %s\n", g_ctx, what, std::string(detail()).c_str());
}

template <class T>
struct ap_of;
template <int W, int I, nf::ap_q_mode Q, nf::ap_o_mode O, int N>
struct ap_of<nf::native_fixed<W, I, Q, O, N, true>> {
  typedef ::ap_fixed<W, I, static_cast<::ap_q_mode>(Q), static_cast<::ap_o_mode>(O), N> type;
};
template <int W, int I, nf::ap_q_mode Q, nf::ap_o_mode O, int N>
struct ap_of<nf::native_fixed<W, I, Q, O, N, false>> {
  typedef ::ap_ufixed<W, I, static_cast<::ap_q_mode>(Q), static_cast<::ap_o_mode>(O), N> type;
};

template <int W, int I, bool S, ::ap_q_mode Q, ::ap_o_mode O, int N>
constexpr bool ap_signed(const ap_fixed_base<W, I, S, Q, O, N>*) {
  return S;
}

template <class A>
uint64_t ap_bits(const A& a, int hi, int lo) {
  A t = a;
  return t.range(hi, lo).to_uint64();
}

// Same type shape and same W bits.
template <class NR, class AR>
void same(const char* what, const NR& n, const AR& a) {
  static_assert(NR::width == AR::width, "result width differs from ap_fixed's");
  static_assert(NR::iwidth == AR::iwidth, "result integer bits differ from ap_fixed's");
  static_assert(NR::is_signed == ap_signed(static_cast<const AR*>(nullptr)), "result signedness differs");
  static_assert(NR::width <= 128, "compare words of at most 128 bits");
  constexpr int lo_hi = NR::width > 64 ? 63 : NR::width - 1;
  uint64_t nb = n.range(lo_hi, 0);
  uint64_t ab = ap_bits(a, lo_hi, 0);
  if constexpr (NR::width > 64) {
    if (n.range(NR::width - 1, 64) != ap_bits(a, NR::width - 1, 64)) nb = ~ab;
  }
  report(nb == ab, what, [&] { return "native " + std::to_string(nb) + " ap " + std::to_string(ab); });
}

void same_val(const char* what, long long n, long long a) {
  report(n == a, what, [&] { return "native " + std::to_string(n) + " ap " + std::to_string(a); });
}

template <class T>
uint64_t random_bits() {
  const uint64_t r = g_rng();
  switch (r % 8) {
    case 0: return 0;
    case 1: return 1;
    case 2: return ~0ULL;                            // -1 LSB / all ones
    case 3: return 1ULL << (T::width - 1);           // most negative / top bit
    case 4: return (1ULL << (T::width - 1)) - 1;     // max signed
    default: return g_rng();
  }
}

template <class T>
std::pair<T, typename ap_of<T>::type> random_pair() {
  typedef typename ap_of<T>::type A;
  const uint64_t bits = random_bits<T>();
  T n = T::from_raw(static_cast<int64_t>(bits));
  A a;
  a.range(A::width - 1, 0) = static_cast<unsigned long long>(bits);
  return {n, a};
}

template <class T1, class T2>
void binary_ops(int count) {
  for (int k = 0; k < count; ++k) {
    auto [n1, a1] = random_pair<T1>();
    auto [n2, a2] = random_pair<T2>();
    same("a*b", n1 * n2, a1 * a2);
    same("a+b", n1 + n2, a1 + a2);
    same("a-b", n1 - n2, a1 - a2);
    same("a&b", n1 & n2, a1 & a2);
    same("a|b", n1 | n2, a1 | a2);
    same("a^b", n1 ^ n2, a1 ^ a2);
    if (n2.raw() != 0) same("a/b", n1 / n2, a1 / a2);
    same_val("a<b", n1 < n2, a1 < a2);
    same_val("a==b", n1 == n2, a1 == a2);
    same_val("a>=b", n1 >= n2, a1 >= a2);
    same_val("b<a", n2 < n1, a2 < a1);
    // Compound assignment back into the left type (quantized with its modes).
    if (n2.raw() != 0) {
      T1 c = n1;
      typename ap_of<T1>::type d = a1;
      c /= n2;
      d /= a2;
      same("a/=b", c, d);
    }
    T1 e = n1;
    typename ap_of<T1>::type f = a1;
    e &= n2;
    f &= a2;
    same("a&=b", e, f);
  }
}

template <class T>
void unary_and_access(int count) {
  typedef typename ap_of<T>::type A;
  for (int k = 0; k < count; ++k) {
    auto [n, a] = random_pair<T>();
    same("~a", ~n, ~a);
    same("-a", -n, -a);
    same_val("!a", !n, !a);
    // A negative value with I <= 0 is a documented deviation (ap_fixed gives -1 or
    // reads an uninitialised word; native truncates toward zero, giving 0).
    if (T::iwidth > 0 || (T::iwidth == 0 && !n.is_neg())) {
      same_val("to_int", n.to_int(), a.to_int());
      same_val("to_uint", static_cast<long long>(n.to_uint()), static_cast<long long>(a.to_uint()));
      same_val("to_int64", n.to_int64(), a.to_int64());
    }
    // ap_fixed's to_string drops integer bits when W < I (F < 0): a documented deviation.
    if (T::width >= T::iwidth) {
      for (const int radix : {2, 8, 10, 16}) {
        for (const bool sign : {false, true}) {
          const std::string ns = n.to_string(radix, sign);
          const std::string as = a.to_string(static_cast<unsigned char>(radix), sign);
          report(ns == as, "to_string(radix, sign)", [&] { return ns + " vs " + as; });
        }
      }
      const std::string nd = n.to_string();
      const std::string ad = a.to_string();
      report(nd == ad, "to_string()", [&] { return nd + " vs " + ad; });
    }
    const int lo = static_cast<int>(g_rng() % T::width);
    const int hi = lo + static_cast<int>(g_rng() % (T::width - lo));
    A ac = a;
    same_val("range(hi,lo)", static_cast<long long>(std::as_const(n).range(hi, lo)),
             static_cast<long long>(ac.range(hi, lo).to_uint64()));
    same_val("[i]", std::as_const(n)[lo], static_cast<bool>(ac[lo]));
    const uint64_t v = g_rng();
    T nw = n;
    A aw = a;
    nw.range(hi, lo) = v;
    aw.range(hi, lo) = static_cast<unsigned long long>(v);
    same("range(hi,lo)=v", nw, aw);
    const bool b = (g_rng() & 1) != 0;
    nw[hi] = b;
    aw[hi] = b;
    same("[i]=b", nw, aw);
    // Conversion from a double into this (possibly unsigned) type with its modes.
    const double d = std::ldexp(static_cast<double>(static_cast<int64_t>(g_rng())), -60 + static_cast<int>(g_rng() % 40));
    same("T(double)", T(d), A(d));
  }
}

// C integers of every width as operands, with the raw shift that exposes the result type.
template <class T, class C>
void int_ops(int count) {
  for (int k = 0; k < count; ++k) {
    auto [n, a] = random_pair<T>();
    C c = static_cast<C>(g_rng());
    same("a*c", n * c, a * c);
    same("c*a", c * n, c * a);
    same("a+c", n + c, a + c);
    same("c-a", c - n, c - a);
    same("a&c", n & c, a & c);
    same("c|a", c | n, c | a);
    same("a^c", n ^ c, a ^ c);
    same("(a*c)<<12", (n * c) << 12, (a * c) << 12);
    if (c != 0) same("a/c", n / c, a / c);
    if (n.raw() != 0) same("c/a", c / n, c / a);
    same_val("a<c", n < c, a < c);
    same_val("c==a", c == n, c == a);
    T m = n;
    typename ap_of<T>::type b = a;
    m += c;
    b += c;
    same("a+=c", m, b);
  }
}

// ap_fixed widens the right operand keeping its modes: an AP_SAT_SYM operand holding its
// most negative code compares as -max when the left operand has more fraction bits.
template <class T1, class T2>
void sat_sym_compare(int count) {
  typedef typename ap_of<T2>::type A2;
  for (int k = 0; k < count; ++k) {
    auto [n1, a1] = random_pair<T1>();
    T2 n2 = T2::from_raw(static_cast<int64_t>(1ULL << (T2::width - 1)));
    A2 a2;
    a2.range(A2::width - 1, 0) = 1ULL << (T2::width - 1);
    if (k % 2) std::tie(n2, a2) = random_pair<T2>();
    same_val("sym a<b", n1 < n2, a1 < a2);
    same_val("sym a==b", n1 == n2, a1 == a2);
    same_val("sym a>b", n1 > n2, a1 > a2);
    same_val("sym b<a", n2 < n1, a2 < a1);
    same_val("sym b==a", n2 == n1, a2 == a1);
  }
}

}  // namespace

int main() {
  const int n = 400;
  using nf::AP_RND;
  using nf::AP_RND_CONV;
  using nf::AP_SAT;
  using nf::AP_SAT_SYM;
  using nf::AP_TRN;
  using nf::AP_WRAP;
  g_ctx = "binary_ops<nf::fixed<16, 6>, nf::fixed<12, 3>>";
  binary_ops<nf::fixed<16, 6>, nf::fixed<12, 3>>(n);
  g_ctx = "binary_ops<nf::fixed<8, 4>, nf::ufixed<8, 2>>";
  binary_ops<nf::fixed<8, 4>, nf::ufixed<8, 2>>(n);
  g_ctx = "binary_ops<nf::ufixed<8, 2>, nf::fixed<8, 4>>";
  binary_ops<nf::ufixed<8, 2>, nf::fixed<8, 4>>(n);
  g_ctx = "binary_ops<nf::ufixed<10, 5>, nf::ufixed<7, 7>>";
  binary_ops<nf::ufixed<10, 5>, nf::ufixed<7, 7>>(n);
  g_ctx = "binary_ops<nf::fixed<20, -2>, nf::fixed<9, 12>>";
  binary_ops<nf::fixed<20, -2>, nf::fixed<9, 12>>(n);
  g_ctx = "binary_ops<nf::ufixed<6, 8>, nf::fixed<11, 0>>";
  binary_ops<nf::ufixed<6, 8>, nf::fixed<11, 0>>(n);
  g_ctx = "binary_ops<nf::fixed<18, 8, AP_RND_CONV, AP_SAT>, nf::fixed<18, 8, AP_RND_CONV, AP_SAT>>";
  binary_ops<nf::fixed<18, 8, AP_RND_CONV, AP_SAT>, nf::fixed<18, 8, AP_RND_CONV, AP_SAT>>(n);
  g_ctx = "binary_ops<nf::ap_int<24>, nf::ap_uint<16>>";
  binary_ops<nf::ap_int<24>, nf::ap_uint<16>>(n);
  g_ctx = "binary_ops<nf::fixed<36, 30>, nf::ufixed<34, 34>>";
  binary_ops<nf::fixed<30, 30>, nf::ufixed<34, 34>>(n);
  g_ctx = "binary_ops<nf::ufixed<32, 32>, nf::fixed<24, 24>>";
  binary_ops<nf::ufixed<32, 32>, nf::fixed<24, 24>>(n);
  g_ctx = "binary_ops<nf::fixed<1, 1>, nf::ufixed<1, 1>>";
  binary_ops<nf::fixed<1, 1>, nf::ufixed<1, 1>>(n);
  g_ctx = "unary_and_access<nf::fixed<16, 6>>";
  unary_and_access<nf::fixed<16, 6>>(n);
  g_ctx = "unary_and_access<nf::fixed<8, -3>>";
  unary_and_access<nf::fixed<8, -3>>(n);
  g_ctx = "unary_and_access<nf::fixed<12, 15>>";
  unary_and_access<nf::fixed<12, 15>>(n);
  g_ctx = "unary_and_access<nf::ufixed<12, 5, AP_RND, AP_SAT>>";
  unary_and_access<nf::ufixed<12, 5, AP_RND, AP_SAT>>(n);
  g_ctx = "unary_and_access<nf::ufixed<9, 0, AP_RND_CONV, AP_SAT_SYM>>";
  unary_and_access<nf::ufixed<9, 0, AP_RND_CONV, AP_SAT_SYM>>(n);
  g_ctx = "unary_and_access<nf::fixed<32, 16, AP_RND_CONV, AP_SAT_SYM>>";
  unary_and_access<nf::fixed<32, 16, AP_RND_CONV, AP_SAT_SYM>>(n);
  g_ctx = "unary_and_access<nf::ufixed<40, 20>>";
  unary_and_access<nf::ufixed<40, 20>>(n);
  g_ctx = "unary_and_access<nf::fixed<1, 1>>";
  unary_and_access<nf::fixed<1, 1>>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, short>";
  int_ops<nf::fixed<16, 6>, short>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, unsigned short>";
  int_ops<nf::fixed<16, 6>, unsigned short>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, char>";
  int_ops<nf::fixed<16, 6>, char>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, signed char>";
  int_ops<nf::fixed<16, 6>, signed char>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, unsigned char>";
  int_ops<nf::fixed<16, 6>, unsigned char>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, bool>";
  int_ops<nf::fixed<16, 6>, bool>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, unsigned>";
  int_ops<nf::fixed<16, 6>, unsigned>(n);
  g_ctx = "int_ops<nf::fixed<16, 6>, int>";
  int_ops<nf::fixed<16, 6>, int>(n);
  g_ctx = "int_ops<nf::ufixed<12, 4>, short>";
  int_ops<nf::ufixed<12, 4>, short>(n);
  g_ctx = "int_ops<nf::ufixed<12, 4>, unsigned char>";
  int_ops<nf::ufixed<12, 4>, unsigned char>(n);
  g_ctx = "int_ops<nf::ufixed<12, 4>, bool>";
  int_ops<nf::ufixed<12, 4>, bool>(n);
  g_ctx = "int_ops<nf::ufixed<12, 4>, unsigned>";
  int_ops<nf::ufixed<12, 4>, unsigned>(n);
  g_ctx = "int_ops<nf::fixed<40, 20>, unsigned>";
  int_ops<nf::fixed<40, 20>, unsigned>(n);
  g_ctx = "int_ops<nf::fixed<33, 33>, unsigned long>";
  int_ops<nf::fixed<20, 20>, unsigned long>(n);
  g_ctx = "sat_sym_compare<nf::fixed<8, 4>, nf::fixed<6, 4, AP_TRN, AP_SAT_SYM>>";
  sat_sym_compare<nf::fixed<8, 4>, nf::fixed<6, 4, AP_TRN, AP_SAT_SYM>>(n);
  g_ctx = "sat_sym_compare<nf::fixed<12, 2>, nf::fixed<10, 6, AP_RND, AP_SAT_SYM>>";
  sat_sym_compare<nf::fixed<12, 2>, nf::fixed<10, 6, AP_RND, AP_SAT_SYM>>(n);
  g_ctx = "sat_sym_compare<nf::fixed<6, 4, AP_TRN, AP_SAT_SYM>, nf::fixed<8, 4>>";
  sat_sym_compare<nf::fixed<6, 4, AP_TRN, AP_SAT_SYM>, nf::fixed<8, 4>>(n);
  for (const auto& [k, v] : g_fail_by) std::printf("  %lld disagreements: %s\n", v, k.c_str());
  std::printf("native_fixed vs ap_fixed (new API): %lld cases, %lld disagreements\n", g_cases, g_fail);
  return g_fail == 0 ? 0 : 1;
}
