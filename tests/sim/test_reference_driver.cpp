// Tests of the reference driver (sim/include/cpsdrive/sim/reference_driver.hpp) and its
// demonstration logs (demonstration_log.hpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "cpsdrive/sim/demonstration_log.hpp"
#include "cpsdrive/sim/reference_driver.hpp"

using namespace cpsdrive::sim;

namespace {

vehicle_controls command_for_test(double throttle, double brake, double steer) {
  vehicle_controls c{};
  c.throttle = throttle;
  c.brake = brake;
  c.steer = steer;
  return c;
}

struct lap_run {
  int steps = 0;
  double laps = 0.0;
  bool collision = false;
  bool off_road = false;
  double min_gap_m = 1e9;
  double max_offset_error_m = 0.0;  // outside lane changes
  int traffic_lane_changes = 0;
  int traffic_sudden_changes = 0;
  int driver_lane_changes = 0;
  int cut_ins = 0;
};

// Drives the reference driver until `laps` laps (of the ego's odometer) or a crash.
lap_run drive_laps(const std::string& track_name, weather sky, std::uint64_t seed, double laps) {
  env_config cfg{};
  cfg.world.track_name = track_name;
  cfg.world.conditions.fixed_weather = sky;
  cfg.world.conditions.sudden_lane_change_per_min = 1.0;  // twice the default: more cut-ins to survive
  cfg.world.max_episode_steps = 1'000'000;
  platoon_env env{cfg};
  env.reset(seed);
  reference_driver driver{};
  driver.reset(env.sim_world());
  const world& w = env.sim_world();
  const double lap_m = w.road().length_m();
  lap_run run{};
  while (w.state().ego.odometer_m < laps * lap_m) {
    const step_result r = env.step_controls(driver.act(w));
    ++run.steps;
    run.collision = run.collision || r.info.collision;
    run.off_road = run.off_road || r.info.off_road;
    if (r.terminated || run.steps > 200'000) break;
    if (std::isfinite(r.info.gap_m)) run.min_gap_m = std::min(run.min_gap_m, r.info.gap_m);
    if (!driver.changing_lanes() && r.info.lane == driver.target_lane()) {
      const double centre = w.road().lane_center_offset_m(driver.target_lane());
      run.max_offset_error_m =
          std::max(run.max_offset_error_m, std::abs(w.state().ego_projection.offset_m - centre));
    }
  }
  run.laps = w.state().ego.odometer_m / lap_m;
  for (const traffic_car& t : w.state().traffic) {
    run.traffic_lane_changes += t.lane_changes;
    run.traffic_sudden_changes += t.sudden_lane_changes;
  }
  run.driver_lane_changes = driver.lane_changes();
  run.cut_ins = w.state().platoon_lane_cut_ins;
  return run;
}

}  // namespace

TEST_CASE("reference driver completes 10 laps without collision in each weather on both tracks",
          "[sim][driver]") {
  for (const std::string track_name : {"oval", "road"}) {
    for (weather sky : {weather::clear, weather::rain, weather::fog}) {
      const lap_run run = drive_laps(track_name, sky, 11, 10.0);
      INFO(track_name << " " << weather_name(sky) << ": " << run.steps << " steps, " << run.laps
                      << " laps, min gap " << run.min_gap_m << " m, max lane offset error "
                      << run.max_offset_error_m << " m, traffic lane changes " << run.traffic_lane_changes
                      << " (sudden " << run.traffic_sudden_changes << "), driver lane changes "
                      << run.driver_lane_changes << ", cut-ins into the platoon lane " << run.cut_ins);
      CHECK_FALSE(run.collision);
      CHECK_FALSE(run.off_road);
      CHECK(run.laps >= 10.0);
      CHECK(run.min_gap_m > 2.0);
      CHECK(run.max_offset_error_m < 0.5);
      // The conditions were really there: traffic changed lanes, some of them suddenly.
      CHECK(run.traffic_lane_changes > 10);
      CHECK(run.traffic_sudden_changes > 5);
      CHECK(run.cut_ins > 0);
    }
  }
}

TEST_CASE("nearest_action maps continuous controls onto the nine DDQN actions", "[sim][driver]") {
  for (int a = 0; a < env_action_count; ++a) CHECK(nearest_action(action_to_controls(a)) == a);
  CHECK(nearest_action(command_for_test(0.6, 0.0, 0.0)) == 1 * 3 + 2);
  CHECK(nearest_action(command_for_test(0.0, 0.4, -0.9)) == 2 * 3 + 0);
  CHECK(nearest_action(command_for_test(0.3, 0.0, 0.05)) == 1 * 3 + 1);  // within half the steer level
  CHECK(nearest_action(command_for_test(0.3, 0.0, 0.07)) == 0 * 3 + 1);  // beyond it: left
  // The thresholds follow the levels: with steer 0.25 the same 0.07 is straight.
  const action_levels coarse{0.25, 0.5, 0.2, 0.8};
  for (int a = 0; a < env_action_count; ++a)
    CHECK(nearest_action(action_to_controls(a, coarse), coarse) == a);
  CHECK(nearest_action(command_for_test(0.3, 0.0, 0.07), coarse) == 1 * 3 + 1);
  CHECK(nearest_action(command_for_test(0.55, 0.0, 0.0), coarse) == 1 * 3 + 2);  // above (0.2 + 0.8) / 2
  // throttle 0.2, brake 0.7, steer -0.4: the three channels of Eq. 16, and accel() = 0.2 - 0.7
  const driving_action d = to_driving_action(command_for_test(0.2, 0.7, -0.4));
  CHECK(d.steer == -0.4);
  CHECK(d.throttle == 0.2);
  CHECK(d.brake == 0.7);
  CHECK(d.accel() == Approx(-0.5));
  // out of range: clamped per channel
  const driving_action big = to_driving_action(command_for_test(1.5, -0.2, 2.0));
  CHECK(big.steer == 1.0);
  CHECK(big.throttle == 1.0);
  CHECK(big.brake == 0.0);
}

TEST_CASE("reference driver stays in the platoon lane behind a leader on a free road", "[sim][driver]") {
  // v0 45 m/s against a leader at about 36: without the platoon-lane bias MOBIL would overtake.
  env_config cfg{};
  cfg.world.traffic_cars = 0;
  cfg.world.leader_gap_m = 150.0;
  platoon_env env{cfg};
  env.reset(3);
  reference_driver driver{};
  driver.reset(env.sim_world());
  int max_lane = 0;
  bool back = false;
  for (int k = 0; k < 3000 && !back; ++k) {
    const step_result r = env.step_controls(driver.act(env.sim_world()));
    REQUIRE_FALSE(r.terminated);
    max_lane = std::max(max_lane, r.info.lane);
    back = max_lane > 0 && r.info.lane == 0 && !driver.changing_lanes();
  }
  CHECK(max_lane == 0);
  CHECK(driver.lane_changes() == 0);
}

TEST_CASE("demonstration log: header, one row per step, deterministic, atomic", "[sim][driver]") {
  const auto dir =
      std::filesystem::temp_directory_path() / ("cpsdrive-demo-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  env_config cfg{};
  platoon_env env{cfg};
  reference_driver driver{};
  int progress_calls = 0;
  const demonstration_summary s = record_demonstration(
      env, driver, 5, 300, dir / "a.csv", [&](int, int) { ++progress_calls; }, 100);
  CHECK(s.steps == 300);
  CHECK_FALSE(s.collided);
  CHECK(s.distance_m > 300 * 0.02 * 25.0);
  CHECK(progress_calls == 3);
  CHECK(s.conditions.rfind("clear", 0) == 0);
  std::ifstream in(dir / "a.csv");
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line == demonstration_csv_header());
  const auto columns = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  while (std::getline(in, line)) {
    CHECK(std::count(line.begin(), line.end(), ',') == columns);
    CHECK(line.rfind(std::to_string(rows) + ",", 0) == 0);
    ++rows;
  }
  CHECK(rows == 300);
  // Same seed, same file.
  reference_driver driver2{};
  record_demonstration(env, driver2, 5, 300, dir / "b.csv");
  std::ifstream a(dir / "a.csv"), b(dir / "b.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  CHECK(sa.str() == sb.str());
  // A missing folder: an error naming the path, and nothing left behind.
  const auto bad = dir / "no-such-folder" / "c.csv";
  CHECK_THROWS_WITH(record_demonstration(env, driver, 5, 10, bad), Catch::Contains("no-such-folder"));
  CHECK_FALSE(std::filesystem::exists(bad));
  CHECK_THROWS_AS(record_demonstration(env, driver, 5, 0, dir / "d.csv"), std::invalid_argument);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  CHECK(files == 2);  // a.csv and b.csv: no temp files
  std::filesystem::remove_all(dir);
}
