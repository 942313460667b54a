// The simulator's own sine, cosine and atan2 (sim/src/fast_trig.hpp) against <cmath>: within a few
// ulp over the range the simulator uses, exact where the construction makes them exact, and the
// same as <cmath> for the special values they hand over.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "fast_trig.hpp"

namespace {

using cpsdrive::sim::detail::fast_atan2;
using cpsdrive::sim::detail::fast_sin_cos;

// Error allowed: 4 ulp of the larger of the value and 1e-3, plus what the argument reduction of a
// large |x| loses (the reduced argument is exact to about 2^-100 |x|... bounded here by 1e-19 |x|).
double allowed(double value, double x) {
  return 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(value), 1e-3) + 1e-19 * std::abs(x);
}

// A fixed pseudo-random sweep (no std:: distributions: the same values everywhere).
double sweep(std::uint64_t& state, double lo, double hi) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
}

}  // namespace

TEST_CASE("fast_sin_cos agrees with <cmath> within a few ulp", "[sim][fast_trig]") {
  std::uint64_t state = 1;
  int checked = 0;
  for (const double range : {1.0, 4.0, 100.0, 1e5}) {
    for (int k = 0; k < 20000; ++k) {
      const double x = sweep(state, -range, range);
      const auto sc = fast_sin_cos(x);
      INFO("x = " << x);
      REQUIRE(std::abs(sc.sin - std::sin(x)) <= allowed(std::sin(x), x));
      REQUIRE(std::abs(sc.cos - std::cos(x)) <= allowed(std::cos(x), x));
      ++checked;
    }
  }
  CHECK(checked == 80000);
}

TEST_CASE("fast_sin_cos: exact values and hand-overs", "[sim][fast_trig]") {
  CHECK(fast_sin_cos(0.0).sin == 0.0);
  CHECK(fast_sin_cos(0.0).cos == 1.0);
  CHECK(std::signbit(fast_sin_cos(-0.0).sin));
  // Quadrants: sin(pi/2) and cos(pi) round to exactly 1 and -1.
  CHECK(fast_sin_cos(0x1.921fb54442d18p+0).sin == 1.0);
  CHECK(fast_sin_cos(0x1.921fb54442d18p+1).cos == -1.0);
  // Beyond the fast range and non-finite input: <cmath>'s answer.
  CHECK(fast_sin_cos(3e7).sin == std::sin(3e7));
  CHECK(std::isnan(fast_sin_cos(std::numeric_limits<double>::quiet_NaN()).sin));
  CHECK(std::isnan(fast_sin_cos(std::numeric_limits<double>::infinity()).cos));
}

TEST_CASE("fast_atan2 agrees with <cmath> in all quadrants", "[sim][fast_trig]") {
  std::uint64_t state = 2;
  for (const double scale : {1e-3, 1.0, 30.0, 1e6}) {
    for (int k = 0; k < 20000; ++k) {
      const double y = sweep(state, -scale, scale);
      const double x = sweep(state, -scale, scale);
      INFO("y = " << y << ", x = " << x);
      REQUIRE(std::abs(fast_atan2(y, x) - std::atan2(y, x)) <= allowed(std::atan2(y, x), 0.0));
    }
  }
  // The slip angles of the vehicle model: small y over a positive x.
  for (int k = 0; k < 20000; ++k) {
    const double y = sweep(state, -2.0, 2.0);
    const double x = sweep(state, 1.5, 60.0);
    REQUIRE(std::abs(fast_atan2(y, x) - std::atan2(y, x)) <= allowed(std::atan2(y, x), 0.0));
  }
}

TEST_CASE("fast_atan2: exact values, signs and hand-overs", "[sim][fast_trig]") {
  CHECK(fast_atan2(1.0, 1.0) == 0x1.921fb54442d18p-1);  // pi/4, from the table
  CHECK(fast_atan2(0.0, 5.0) == 0.0);
  CHECK(std::signbit(fast_atan2(-0.0, 5.0)));
  CHECK(fast_atan2(0.0, -5.0) == std::atan2(0.0, -5.0));    // pi
  CHECK(fast_atan2(-0.0, -5.0) == std::atan2(-0.0, -5.0));  // -pi
  CHECK(fast_atan2(3.0, 0.0) == std::atan2(3.0, 0.0));      // pi/2
  CHECK(fast_atan2(-3.0, -0.0) == std::atan2(-3.0, -0.0));  // -pi/2
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(fast_atan2(0.0, 0.0) == std::atan2(0.0, 0.0));
  CHECK(fast_atan2(0.0, -0.0) == std::atan2(0.0, -0.0));
  CHECK(fast_atan2(inf, -inf) == std::atan2(inf, -inf));
  CHECK(std::isnan(fast_atan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
}
