// cpsdrive/hls/adder_tree.hpp - exact sum of N values as a balanced binary adder tree.
//
// Role: the reduction of an unrolled multiply-accumulate. Each level's sum is carried in the
// exact (one bit wider) result type, so the total is exact and identical to any other
// summation order; in hardware this is the adder tree behind N parallel multipliers, depth
// ceil(log2 N), and in C-simulation it has no serial dependency chain. Template recursion
// only (resolved at compile time). Never depends on anything outside hls/.
#pragma once

namespace cpsdrive::hls {

template <unsigned N, class T>
constexpr auto tree_sum(const T v[N]) {
  static_assert(N >= 1, "tree_sum of no values");
  if constexpr (N == 1) {
    return v[0];
  } else {
    constexpr unsigned half = N / 2;
    return tree_sum<half>(v) + tree_sum<N - half>(v + half);
  }
}

// Exact dot product sum_i a[i] * b[i]: N parallel full-precision multipliers feeding the
// adder tree above (the products are formed at the leaves, so no product array is needed).
template <unsigned N, class A, class B>
constexpr auto tree_dot(const A a[N], const B b[N]) {
  static_assert(N >= 1, "tree_dot of no values");
  if constexpr (N == 1) {
    return a[0] * b[0];
  } else {
    constexpr unsigned half = N / 2;
    return tree_dot<half>(a, b) + tree_dot<N - half>(a + half, b + half);
  }
}

}  // namespace cpsdrive::hls
