// The monitor's decoding (host/monitor/telemetry_log.hpp) on logs of two origins: the hosted firmware
// on the emulated board (the ECU's real telemetry path: ecu_app -> UART model), and known records
// through the firmware's encoder, clean and damaged on purpose (damaged_log.hpp). The damaged log's
// test fails when the decoder accepts a damaged record, loses a good one or miscounts a kind.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "../../firmware/board/ecu_test_rig.hpp"
#include "cpsdrive/board/ecu_board.hpp"
#include "cpsdrive/board/hosted_ecu.hpp"
#include "cpsdrive/host/monitor/telemetry_log.hpp"
#include "damaged_log.hpp"

namespace fw = cpsdrive::fw;
namespace mon = cpsdrive::host::monitor;
using namespace cpsdrive::test::monitor;

namespace {

std::span<const std::uint8_t> view(const bytes& b) {
  return {b.data(), b.size()};
}

void check_records(const std::vector<fw::telemetry_record>& got,
                   const std::vector<fw::telemetry_record>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    INFO("record " << i << " step " << want[i].step);
    CHECK(same_record(got[i], want[i]));
  }
}

}  // namespace

TEST_CASE("a telemetry log of the hosted firmware decodes to one record per revolution", "[monitor]") {
  using namespace cpsdrive::board;
  using namespace cpsdrive::board::test;
  ecu_board board(ecu_board_options{weights()});
  hosted_ecu ecu(board);
  ecu.run_until(10 * ms);
  board.qei().set_velocity(4 * 1024.0);   // 4 revolutions per second
  board.imu().set_sample(0.0, 0.0, 0.1);  // turning left at 0.1 rad/s
  board.bus().refresh();
  ecu.run_until(10 * ms + 2010 * ms);
  const std::vector<std::uint8_t> uart = board.uart().transmitted_bytes();

  const mon::telemetry_log log = mon::decode_telemetry(uart);
  CHECK(log.counts.bytes == uart.size());
  CHECK(log.counts.bad() == 0);
  CHECK(log.counts.records_v1 == 0);
  REQUIRE(log.records.size() == 8);
  CHECK(log.counts.records == 8);
  for (std::size_t i = 0; i < log.records.size(); ++i) {
    const fw::telemetry_record& r = log.records[i];
    CHECK(r.version == fw::telemetry_version);
    CHECK(r.revolutions == i + 1);
    CHECK(std::abs(r.position_mm - static_cast<std::int32_t>(static_cast<double>(i + 1) * 1947.787)) < 5);
    CHECK(r.speed_mmps >= 7608);  // 40 or 41 ticks per 10 ms capture period (telemetry test of the board)
    CHECK(r.speed_mmps <= 7798);
    CHECK((r.leds & 0x7F) == 0x08);  // waiting for the host
    CHECK(r.ecu_state == 1);         // WAIT_HOST
  }
  // The run's figures: the distance between the first and the last record, 1.75 s apart.
  CHECK(log.stats.records == 8);
  CHECK(log.stats.distance_m ==
        Approx((log.records.back().position_mm - log.records.front().position_mm) / 1000.0).margin(1e-9));
  CHECK(log.stats.duration_s ==
        Approx((log.records.back().uptime_ms - log.records.front().uptime_ms) / 1000.0).margin(1e-9));
  CHECK(log.stats.duration_s == Approx(1.75).margin(0.01));
  REQUIRE(log.stats.max_speed_mps);
  CHECK(*log.stats.max_speed_mps == Approx(7.79).margin(0.2));
  // Turning left from heading 0: the dead-reckoned track bends to +y.
  REQUIRE(log.track.size() == 8);
  CHECK(log.track.front().x_m == 0.0);
  CHECK(log.track.back().x_m > 13.0);
  CHECK(log.track.back().y_m > 0.1);
}

TEST_CASE("records from the firmware encoder decode with their exact values", "[monitor]") {
  std::vector<fw::telemetry_record> want;
  bytes log;
  for (std::uint32_t k = 0; k < 30; ++k) {
    want.push_back(known_record(k));
    const bytes f = encode(want.back());
    log.insert(log.end(), f.begin(), f.end());
  }
  const mon::telemetry_log whole = mon::decode_telemetry(view(log));
  CHECK(whole.counts.bad() == 0);
  CHECK(whole.counts.bytes == log.size());
  check_records(whole.records, want);
  CHECK(whole.stats.first_step == 100u);
  CHECK(whole.stats.last_step == 100u + 12u * 29u);
  CHECK(whole.stats.overrides == 6);
  CHECK(whole.stats.distance_m == Approx(29 * 1.948).margin(1e-9));
  CHECK(whole.stats.duration_s == Approx(29 * 0.25).margin(1e-9));
  REQUIRE(whole.stats.max_speed_mps);
  CHECK(*whole.stats.max_speed_mps == Approx(7.820).margin(1e-12));
}

TEST_CASE("a damaged log yields every undamaged record exactly and counts each bad frame by kind",
          "[monitor]") {
  const damaged_log d = make_damaged_log();
  // The damage as designed: 7 bad frames of four kinds, 7 records left of 12.
  REQUIRE(d.expected.size() == 7);
  REQUIRE(d.bad_crc == 1);
  REQUIRE(d.bad_cobs == 2);
  REQUIRE(d.bad_length == 3);
  REQUIRE(d.bad_version == 1);

  const mon::telemetry_log log = mon::decode_telemetry(view(d.log));
  check_records(log.records, d.expected);
  CHECK(log.counts.records == 7);
  CHECK(log.counts.records_v1 == 1);
  CHECK(log.counts.bad_crc == 1);
  CHECK(log.counts.bad_cobs == 2);
  CHECK(log.counts.bad_length == 3);
  CHECK(log.counts.bad_version == 1);
  CHECK(log.counts.bad_format == 6);
  CHECK(log.counts.bad() == 7);
  CHECK(log.counts.bytes == d.log.size());
  // The steps of the survivors: R0 R2 R4 R7 R8 R10 R11.
  CHECK(log.stats.first_step == 100u);
  CHECK(log.stats.last_step == 100u + 12u * 11u);
  CHECK(log.stats.overrides == 2);  // R11's counter
  CHECK(log.stats.distance_m == Approx(11 * 1.948).margin(1e-9));
  REQUIRE(log.stats.max_speed_mps);
  CHECK(*log.stats.max_speed_mps == Approx(7.801).margin(1e-12));  // R10: R11 (version 1) has none
}

TEST_CASE("the damaged log fed in chunks of any size decodes as a whole", "[monitor]") {
  const damaged_log d = make_damaged_log();
  const mon::telemetry_log whole = mon::decode_telemetry(view(d.log));
  for (std::size_t chunk = 1; chunk <= 41; ++chunk) {
    INFO("chunk " << chunk);
    mon::telemetry_stream s;
    std::vector<fw::telemetry_record> got;
    for (std::size_t at = 0; at < d.log.size(); at += chunk) {
      const std::size_t n = std::min(chunk, d.log.size() - at);
      s.feed(std::span<const std::uint8_t>(d.log.data() + at, n), got);
    }
    CHECK(s.counts() == whole.counts);
    check_records(got, d.expected);
  }
}

TEST_CASE("a log that starts in the middle of a record resynchronises at the next delimiter", "[monitor]") {
  bytes log;
  for (std::uint32_t k = 0; k < 5; ++k) {
    const bytes f = encode(known_record(k));
    log.insert(log.end(), f.begin(), f.end());
  }
  const bytes tail(log.begin() + 11, log.end());  // the monitor started while R0 was on the wire
  const mon::telemetry_log got = mon::decode_telemetry(view(tail));
  CHECK(got.counts.bad() == 1);
  CHECK(got.counts.bad_crc + got.counts.bad_format == 1);
  REQUIRE(got.records.size() == 4);
  for (std::uint32_t k = 1; k < 5; ++k) CHECK(same_record(got.records[k - 1], known_record(k)));
}

TEST_CASE("dead reckoning steps along the mean heading of two records", "[monitor]") {
  const damaged_log d = make_damaged_log();
  const mon::telemetry_log log = mon::decode_telemetry(view(d.log));
  REQUIRE(log.track.size() == d.expected.size());
  // Recomputed here: headings are small (0 .. 0.44 rad), so their plain mean is the short-arc mean.
  double x = 0.0, y = 0.0;
  CHECK(log.track[0].x_m == 0.0);
  CHECK(log.track[0].y_m == 0.0);
  for (std::size_t i = 1; i < d.expected.size(); ++i) {
    const double dist = (d.expected[i].position_mm - d.expected[i - 1].position_mm) / 1000.0;
    const double theta = (d.expected[i].heading_mrad + d.expected[i - 1].heading_mrad) / 2000.0;
    x += dist * std::cos(theta);
    y += dist * std::sin(theta);
    CHECK(log.track[i].x_m == Approx(x).margin(1e-9));
    CHECK(log.track[i].y_m == Approx(y).margin(1e-9));
  }
}

TEST_CASE("the mean heading of two records takes the short way across plus or minus pi", "[monitor]") {
  constexpr double pi = std::numbers::pi;
  CHECK(mon::mid_heading_rad(0.1, 0.3) == Approx(0.2));
  CHECK(mon::mid_heading_rad(-0.3, 0.1) == Approx(-0.1));
  CHECK(std::abs(mon::mid_heading_rad(pi - 0.1, -pi + 0.1)) == Approx(pi));  // not 0
  CHECK(mon::mid_heading_rad(pi - 0.3, -pi + 0.1) == Approx(pi - 0.1));
  CHECK(mon::mid_heading_rad(-pi + 0.3, pi - 0.1) == Approx(-pi + 0.1));
}

TEST_CASE("an ECU restart between two records adds no step to the track", "[monitor]") {
  mon::run_tracker t;
  fw::telemetry_record a = known_record(3), b = known_record(4), c = known_record(0);
  c.uptime_ms = 100;  // booted again: uptime and odometry from zero
  c.position_mm = 0;
  fw::telemetry_record e = c;
  e.uptime_ms = 350;
  e.position_mm = 1948;
  e.heading_mrad = 0;
  for (const auto* r : {&a, &b, &c, &e}) t.add(*r);
  CHECK(t.stats().restarts == 1);
  CHECK(t.track()[2].x_m == t.track()[1].x_m);
  CHECK(t.track()[2].y_m == t.track()[1].y_m);
  CHECK(t.stats().distance_m == Approx(2 * 1.948));
  CHECK(t.stats().duration_s == Approx(0.5));
}

TEST_CASE("read_telemetry_log reads a file and names a missing one", "[monitor]") {
  const damaged_log d = make_damaged_log();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "cpsdrive-monitor-read-test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "uart.log";
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(d.log.data()), static_cast<std::streamsize>(d.log.size()));
  }
  const mon::telemetry_log log = mon::read_telemetry_log(file);
  check_records(log.records, d.expected);
  CHECK(log.counts.bad() == d.bad());
  CHECK_THROWS_WITH(mon::read_telemetry_log(dir / "missing.log"), Catch::Contains("missing.log"));
  std::filesystem::remove_all(dir);
}
