// The linear schedule of epsilon (and of PER's beta).
#include <catch2/catch.hpp>

#include "cpsdrive/host/rl/epsilon_schedule.hpp"

namespace rl = cpsdrive::host::rl;

TEST_CASE("epsilon falls linearly over the exploration fraction then stays at its end", "[rl]") {
  // RL-Zoo's CartPole: 1 -> 0.04 over 0.16 of 100,000 steps = 16,000 steps.
  const auto eps = rl::epsilon_schedule::over_fraction(1.0, 0.04, 0.16, 100000);
  CHECK(eps(0) == 1.0);
  CHECK(eps(8000) == Approx(0.52));
  CHECK(eps(15999) == Approx(1.0 - 0.96 * 15999.0 / 16000.0));
  CHECK(eps(16000) == 0.04);
  CHECK(eps(99999) == 0.04);
  const auto instant = rl::epsilon_schedule::over_fraction(1.0, 0.1, 0.0, 100);
  CHECK(instant(0) == 1.0);
  CHECK(instant(1) == 0.1);
}
