// Tests of the one angle convention (base/include/cpsdrive/base/angle.hpp): (-pi, pi].
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "cpsdrive/base/angle.hpp"

namespace base = cpsdrive::base;
constexpr double pi = std::numbers::pi;

TEST_CASE("wrap_pi maps every angle above -pi and up to +pi with -pi itself mapped to +pi", "[angle]") {
  CHECK(base::wrap_pi(0.0) == 0.0);
  CHECK(base::wrap_pi(pi) == pi);
  CHECK(base::wrap_pi(-pi) == pi);
  CHECK(base::wrap_pi(3.0 * pi) == pi);
  CHECK(base::wrap_pi(-3.0 * pi) == pi);
  CHECK(base::wrap_pi(2.0 * pi) == 0.0);
  CHECK(base::wrap_pi(0.5 * pi + 2.0 * pi) == Approx(0.5 * pi).epsilon(1e-15));
  CHECK(base::wrap_pi(-0.5 * pi - 4.0 * pi) == Approx(-0.5 * pi).epsilon(1e-15));
  for (int i = -2000; i <= 2000; ++i) {
    const double a = 0.0137 * i * i - 3.1 * i;
    const double w = base::wrap_pi(a);
    REQUIRE(w > -pi);
    REQUIRE(w <= pi);
    REQUIRE(std::cos(w) == Approx(std::cos(a)).margin(1e-9));
    REQUIRE(std::sin(w) == Approx(std::sin(a)).margin(1e-9));
  }
}
