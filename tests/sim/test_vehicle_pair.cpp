// vehicle_control_step_pair (two cars' substeps side by side, SSE2 lanes where available) gives the
// same bits as two vehicle_control_step calls, over driving, braking, standstill, slides and odd input.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <limits>

#include "cpsdrive/sim/vehicle.hpp"

namespace {

using namespace cpsdrive::sim;

bool same_bits(const vehicle_state& a, const vehicle_state& b) {
  const double da[] = {a.x_m,
                       a.y_m,
                       a.yaw_rad,
                       a.vx_mps,
                       a.vy_mps,
                       a.yaw_rate_radps,
                       a.engine_rpm,
                       a.steer_rad,
                       a.wheel_rotation_rad,
                       a.odometer_m,
                       a.accel_long_mps2,
                       a.accel_lat_mps2};
  const double db[] = {b.x_m,
                       b.y_m,
                       b.yaw_rad,
                       b.vx_mps,
                       b.vy_mps,
                       b.yaw_rate_radps,
                       b.engine_rpm,
                       b.steer_rad,
                       b.wheel_rotation_rad,
                       b.odometer_m,
                       b.accel_long_mps2,
                       b.accel_lat_mps2};
  return std::memcmp(da, db, sizeof da) == 0 && a.gear == b.gear;
}

double draw(std::uint64_t& state, double lo, double hi) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return lo + (hi - lo) * static_cast<double>(state >> 11) * 0x1.0p-53;
}

}  // namespace

TEST_CASE("paired vehicle steps equal two single steps, bit for bit", "[sim][vehicle][determinism]") {
  vehicle_params pa{};
  vehicle_params pb{};
  pb.mass_kg = 1650.0;  // the two cars need not share parameters
  pb.cornering_stiffness_front_npr = 110000.0;
  std::uint64_t rng = 3;
  int compared = 0;
  for (const road_surface& surface : {dry_road, wet_road}) {
    vehicle_state a{};
    vehicle_state b{};
    a.vx_mps = 25.0;
    a.gear = 4;
    b.vx_mps = 0.5;   // starts in the kinematic blend
    b.yaw_rad = 1e4;  // a heading wound up over many laps
    for (int k = 0; k < 3000; ++k) {
      vehicle_controls ca{};
      vehicle_controls cb{};
      ca.throttle = draw(rng, -0.2, 1.2);  // out-of-range pedals are clamped alike
      ca.brake = k % 97 < 10 ? 1.0 : 0.0;
      ca.steer = draw(rng, -1.0, 1.0) * (k % 300 < 40 ? 1.0 : 0.05);  // now and then a hard slide
      cb.throttle = k % 500 < 250 ? 0.8 : 0.0;
      cb.brake = k % 500 >= 450 ? 0.6 : 0.0;
      cb.steer = draw(rng, -0.1, 0.1);
      if (k % 700 == 0) cb.steer = std::numeric_limits<double>::quiet_NaN();  // NaN -> 0
      if (k % 1000 > 800) {
        cb.shifting = gear_mode::manual;
        cb.gear_request = 2;
      }
      const vehicle_state single_a = vehicle_control_step(pa, surface, a, ca);
      const vehicle_state single_b = vehicle_control_step(pb, surface, b, cb);
      vehicle_control_step_pair(pa, a, ca, pb, b, cb, surface);
      INFO("step " << k << ", surface " << surface.name);
      REQUIRE(same_bits(a, single_a));
      REQUIRE(same_bits(b, single_b));
      ++compared;
    }
  }
  CHECK(compared == 6000);
}
