// The encoder driver's wheel arithmetic against 64-bit reference arithmetic: counts to mm (floor,
// exact remainder), exact accumulation of many differences, speeds rounded toward zero.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>

#include "cpsdrive/fw/drivers/qei_units.h"

namespace fw = cpsdrive::fw;

namespace {

std::int64_t floor_div(std::int64_t n, std::int64_t d) {
  std::int64_t q = n / d;
  if (n % d != 0 && (n < 0) != (d < 0)) --q;
  return q;
}

}  // namespace

TEST_CASE("qei units geometry limits", "[qei][units]") {
  fw::qei_geometry g{1024, 1947787};
  CHECK(fw::qei_geometry_valid(&g));
  g = {0, 1947787};
  CHECK_FALSE(fw::qei_geometry_valid(&g));
  g = {65537, 1000};
  CHECK_FALSE(fw::qei_geometry_valid(&g));
  g = {1024, 0};
  CHECK_FALSE(fw::qei_geometry_valid(&g));
  g = {65536, 65535999};  // 65535 mm * 65536 < 2^32
  CHECK(fw::qei_geometry_valid(&g));
  g = {65536, 65537000};
  CHECK_FALSE(fw::qei_geometry_valid(&g));
}

TEST_CASE("qei units counts to mm equal the exact floor with its remainder", "[qei][units]") {
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::uint32_t> cpr_dist(1, 65536);
  std::uniform_int_distribution<std::int32_t> counts_dist(INT32_MIN, INT32_MAX);
  for (int i = 0; i < 20000; ++i) {
    const std::uint32_t cpr = cpr_dist(rng);
    // Circumferences up to the limit (and below 2^31 so the reference product fits in int64).
    const std::uint32_t max_mm = std::min<std::uint32_t>(0xFFFFFFFFu / cpr, 2000000u);
    const std::uint32_t circ = std::uniform_int_distribution<std::uint32_t>(1, max_mm * 1000u + 999u)(rng);
    const fw::qei_geometry g{cpr, circ};
    REQUIRE(fw::qei_geometry_valid(&g));
    const std::int32_t counts = (i % 3 == 0) ? counts_dist(rng) : counts_dist(rng) % 5000;
    const std::int64_t num = static_cast<std::int64_t>(counts) * circ;
    const std::int64_t den = 1000 * static_cast<std::int64_t>(cpr);
    const fw::qei_distance d = fw::qei_counts_to_mm(&g, counts);
    INFO("cpr " << cpr << " circ " << circ << " counts " << counts);
    REQUIRE(d.mm == floor_div(num, den));
    REQUIRE(static_cast<std::int64_t>(d.rem) == num - floor_div(num, den) * den);
  }
}

TEST_CASE("qei units summed differences lose nothing", "[qei][units]") {
  const fw::qei_geometry g{1024, 1947787};  // the vehicle's wheel, r = 0.31 m
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int32_t> step(-300, 700);
  fw::qei_distance acc{0, 0};
  std::int64_t total = 0;
  for (int i = 0; i < 100000; ++i) {
    const std::int32_t d = step(rng);
    fw::qei_distance_add(&acc, &g, d);
    total += d;
  }
  const std::int64_t num = total * 1947787;
  CHECK(acc.mm == floor_div(num, 1024000));
  CHECK(static_cast<std::int64_t>(acc.rem) == num - floor_div(num, 1024000) * 1024000);
  // N whole revolutions in steps of one count: N circumferences.
  fw::qei_distance revs{0, 0};
  for (int i = 0; i < 7 * 1024; ++i) fw::qei_distance_add(&revs, &g, 1);
  CHECK(revs.mm == 7 * 1947787 / 1000);
}

TEST_CASE("qei units speed in mm per second rounds toward zero and saturates", "[qei][units]") {
  const fw::qei_geometry g{1024, 1947787};
  CHECK(fw::qei_counts_per_s_to_mm_s(&g, 12800) == 24347);  // 12.5 rev/s * 1947.787 mm
  CHECK(fw::qei_counts_per_s_to_mm_s(&g, -12800) == -24347);
  CHECK(fw::qei_counts_per_s_to_mm_s(&g, 1) == 1);  // 1.902 mm/s
  CHECK(fw::qei_counts_per_s_to_mm_s(&g, -1) == -1);
  CHECK(fw::qei_counts_per_s_to_mm_s(&g, 0) == 0);
  const fw::qei_geometry huge{1, 4000000000u};  // 4 km per count
  CHECK(fw::qei_counts_per_s_to_mm_s(&huge, 1000000) == INT32_MAX);
  CHECK(fw::qei_counts_per_s_to_mm_s(&huge, -1000000) == -INT32_MAX);
  CHECK(fw::qei_counts_per_s_to_mm_s(&g, INT64_MIN) < 0);
}
