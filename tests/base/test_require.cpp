// Tests of the argument checks (base/include/cpsdrive/base/require.hpp): messages name the context.
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "cpsdrive/base/require.hpp"

namespace base = cpsdrive::base;

TEST_CASE("arg_check passes a true condition and names context and rule when it throws", "[require]") {
  constexpr base::arg_check world{"cpsdrive::sim world"};
  constexpr base::arg_check idm{"idm_params"};
  CHECK_NOTHROW(world(true, "never built"));
  CHECK_NOTHROW(idm(true, "a", "> 0"));
  CHECK_THROWS_WITH(world(false, "dt must be positive"), "cpsdrive::sim world: dt must be positive");
  CHECK_THROWS_WITH(idm(false, "a", "finite and > 0"), "idm_params.a must be finite and > 0");
  CHECK_THROWS_AS(idm(false, "b", "> 0"), std::invalid_argument);
}
