// Tests of the shared seeded stream (base/include/cpsdrive/base/splitmix64.hpp) and its normal draw
// (normal_draw.hpp): reference outputs, the unit and integer draws, the stream's position per draw.
#include <cmath>
#include <cstdint>
#include <numbers>

#include <catch2/catch.hpp>

#include "cpsdrive/base/normal_draw.hpp"
#include "cpsdrive/base/splitmix64.hpp"

namespace base = cpsdrive::base;

TEST_CASE("SplitMix64 from seed 0 gives the reference outputs", "[rng]") {
  base::splitmix64 rng(0);
  CHECK(rng.next() == 0xE220A8397B1DCDAFULL);
  CHECK(rng.next() == 0x6E789E6AA1B965F4ULL);
  CHECK(rng.next() == 0x06C45D188009454FULL);
  CHECK(rng.next() == 0xF88BB8A8724C81ECULL);
  CHECK(rng.state() == 4 * base::splitmix64::golden_gamma);
  static_assert(base::splitmix64(0).next() == 0xE220A8397B1DCDAFULL, "usable at compile time");
}

TEST_CASE("SplitMix64 unit draws are the top 53 bits times 2^-53, at least 0 and below 1", "[rng]") {
  base::splitmix64 rng(0);
  const double u = rng.next_unit();
  CHECK(u == static_cast<double>(0xE220A8397B1DCDAFULL >> 11) * 0x1.0p-53);
  CHECK(u == Approx(0.8833108082).epsilon(1e-9));
  base::splitmix64 many(42);
  for (int i = 0; i < 10000; ++i) {
    const double x = many.next_uniform(-2.0, 3.0);
    REQUIRE(x >= -2.0);
    REQUIRE(x < 3.0);
  }
  // Streams of neighbouring ids are unrelated.
  CHECK(base::splitmix64_stream(7, 0).next() != base::splitmix64_stream(7, 1).next());
  CHECK(base::splitmix64_stream(7, 0).next() != base::splitmix64_stream(8, 0).next());
}

TEST_CASE("next_below is floor(unit * n): one step per call, always below n", "[rng]") {
  base::splitmix64 a(9), b(9);
  for (int i = 0; i < 1000; ++i) {
    const std::uint32_t k = a.next_below(7);
    REQUIRE(k < 7);
    REQUIRE(k == static_cast<std::uint32_t>(b.next_unit() * 7));
  }
  CHECK(a.state() == 9 + 1000 * base::splitmix64::golden_gamma);
}

TEST_CASE("a normal draw takes exactly two uniforms, u1 = 1 - unit first", "[rng]") {
  base::splitmix64 rng(5), ref(5);
  const double z = base::next_standard_normal(rng);
  const double u1 = 1.0 - ref.next_unit();
  const double u2 = ref.next_unit();
  CHECK(z == std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2));
  CHECK(rng.state() == ref.state());
  CHECK(base::box_muller(1.0, 0.3) == 0.0);                                    // ln 1 = 0
  CHECK(base::box_muller(std::exp(-0.5), 0.0) == Approx(1.0).epsilon(1e-15));  // sqrt(1) cos 0
}

TEST_CASE("normal draws have mean 0 and variance 1", "[rng]") {
  base::splitmix64 rng(2024);
  constexpr int n = 200000;
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = base::next_standard_normal(rng);
    REQUIRE(std::isfinite(z));
    sum += z;
    sum_sq += z * z;
  }
  const double mean = sum / n;
  CHECK(std::abs(mean) < 0.01);                             // 4.5 standard errors
  CHECK(std::abs(sum_sq / n - mean * mean - 1.0) < 0.015);  // about 4.7 standard errors
}
