// The QEI driver running on the encoder model through the hosted processor: odometry after N
// revolutions, wrap safety, the revolution callback from the index interrupt, velocity in counts
// and mm/s, phase errors, the wheel angle, and the configurations init refuses.
#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "cpsdrive/fw/hal/mmio.h"
#include "qei_bench.hpp"

using namespace qei_test;

// The wheel turns at 16 revolutions per second (the vehicle's wheel at 31 m/s, the platoon's speed), so
// five revolutions take 312.5 ms. A reading is taken 10 us away from the edge a run ends on (a tick lasts
// 61 us): the wheel's position is then one tick, not "just reached or just left", for the model and the
// RTL alike (whose edges pass a synchronizer first).
constexpr double wheel_ticks_per_s = 16 * 1024.0;
constexpr cycles five_revolutions = 3125 * ms / 10;
constexpr cycles off_edge = 1000;

TEST_CASE("qei driver odometry after N revolutions equals N circumferences", "[qei][driver]") {
  for (const std::uint32_t circumference : {wheel_um, 2000000u}) {
    bench b;
    const fw::qei_config cfg = bench::config(fw::qei_mode_x4, circumference);
    b.model.set_velocity(wheel_ticks_per_s);
    b.cpu.run([&] {
      REQUIRE(fw::qei_init(&b.q, &cfg));
      fw::hal::irq_enable();
      b.idle_until(five_revolutions + off_edge);
    });
    b.model.set_velocity(0.0);
    b.settle();
    REQUIRE(b.model.position() == 5 * 1024);
    std::int64_t mm = 0;
    b.cpu.run([&] {
      mm = fw::qei_distance_mm(&b.q);
      CHECK(fw::qei_read_count(&b.q) == 5 * 1024);
    });
    CHECK(mm == 5 * static_cast<std::int64_t>(circumference) / 1000);  // 9738 and 10000 mm
    CHECK(b.q.revolutions == 5);
    CHECK(b.q.stats.captures >= 31);  // the capture interrupt kept the odometry up to date

    // The same way back: the distance returns to 0.
    b.model.set_velocity(-wheel_ticks_per_s);
    b.host_sync();
    b.cpu.run([&] {
      fw::hal::irq_enable();
      b.idle_until(b.bus.now() + five_revolutions - 2 * off_edge);
    });
    b.model.set_velocity(0.0);
    b.settle();
    REQUIRE(b.model.position() == 0);
    b.cpu.run([&] { mm = fw::qei_distance_mm(&b.q); });
    CHECK(mm == 0);
    CHECK(b.q.revolutions == 0);
  }
}

TEST_CASE("qei driver odometry is wrap-safe across the 32-bit count", "[qei][driver]") {
  bench b;
  const fw::qei_config cfg = bench::config();
  b.cpu.run([&] { REQUIRE(fw::qei_init(&b.q, &cfg)); });
  // A debugger presets COUNT just below the signed wrap; the trip is zeroed there.
  REQUIRE(b.bus.write(fw::board::qei_base + fw::qei_reg_count, 0x7FFFF000u, 4));
  b.model.set_velocity(wheel_ticks_per_s);
  b.host_sync();
  std::int64_t mm = -1;
  std::int32_t count = 0;
  b.cpu.run([&] {
    fw::qei_odometry_reset(&b.q);
    fw::hal::irq_enable();
    b.idle_until(b.bus.now() + five_revolutions + off_edge);
    b.model.set_velocity(0.0);
    b.settle();
    mm = fw::qei_distance_mm(&b.q);
    count = fw::qei_read_count(&b.q);
  });
  CHECK(count < 0);  // wrapped past 0x7FFFFFFF
  CHECK(static_cast<std::uint32_t>(count) == 0x7FFFF000u + 5 * 1024);
  CHECK(mm == 5 * static_cast<std::int64_t>(wheel_um) / 1000);
}

namespace {

struct revolution_log {
  const cpsdrive::board::board_bus* bus = nullptr;
  std::vector<std::int32_t> revolutions;
  std::vector<std::int32_t> directions;
  std::vector<cycles> when;
};

void on_revolution(void* user, std::int32_t revolutions, std::int32_t direction) {
  auto* log = static_cast<revolution_log*>(user);
  log->revolutions.push_back(revolutions);
  log->directions.push_back(direction);
  log->when.push_back(log->bus->now());
}

}  // namespace

TEST_CASE("qei driver calls the revolution callback once per index interrupt", "[qei][driver]") {
  bench b;
  revolution_log log;
  log.bus = &b.bus;
  fw::qei_config cfg = bench::config();
  cfg.on_revolution = on_revolution;
  cfg.user = &log;
  b.model.set_velocity(20480.0);  // 20 revolutions per second: an index every 50 ms
  b.cpu.run([&] {
    REQUIRE(fw::qei_init(&b.q, &cfg));
    fw::hal::irq_enable();
    b.idle_until(375 * ms);
  });
  REQUIRE(log.revolutions.size() == 7);
  for (std::size_t k = 0; k < 7; ++k) {
    CHECK(log.revolutions[k] == static_cast<std::int32_t>(k + 1));
    CHECK(log.directions[k] == 1);
    // Called from the interrupt the index raised: within a few register accesses of it.
    const cycles index_time = (k + 1) * 50 * ms;
    CHECK(log.when[k] >= index_time);
    CHECK(log.when[k] - index_time < 200);
  }
  CHECK(b.q.stats.index_events == 7);

  b.model.set_velocity(-20480.0);  // 7680 -> 4608: leaves the lines at 7168, 6144 and 5120
  b.host_sync();
  b.cpu.run([&] {
    fw::hal::irq_enable();
    b.idle_until(b.bus.now() + 150 * ms);
  });
  REQUIRE(log.revolutions.size() == 10);
  CHECK(log.revolutions[7] == 6);
  CHECK(log.revolutions[9] == 4);
  CHECK(log.directions[8] == -1);
  CHECK(log.directions[9] == -1);
  CHECK(b.q.revolutions == 4);
  CHECK(b.cpu.interrupts_taken() >= 10);
}

TEST_CASE("qei driver reports every revolution when the index interrupt was held off", "[qei][driver]") {
  bench b;
  revolution_log log;
  log.bus = &b.bus;
  fw::qei_config cfg = bench::config();
  cfg.on_revolution = on_revolution;
  cfg.user = &log;
  b.cpu.run([&] {
    REQUIRE(fw::qei_init(&b.q, &cfg));
    b.model.move_to(3 * 1024 + 10);  // three revolutions while interrupts are off
    (void)fw::qei_read_count(&b.q);
    CHECK(log.revolutions.empty());
    fw::hal::irq_enable();  // one interrupt, three reports
  });
  CHECK(b.cpu.interrupts_taken() == 1);
  REQUIRE(log.revolutions.size() == 3);
  CHECK(log.revolutions[0] == 1);
  CHECK(log.revolutions[2] == 3);
  CHECK(log.directions[2] == 1);
}

TEST_CASE("qei driver velocity in counts and mm per second for a known wheel speed", "[qei][driver]") {
  SECTION("12.5 revolutions per second in x4 and x2") {
    for (const fw::qei_mode mode : {fw::qei_mode_x4, fw::qei_mode_x2}) {
      bench b;
      const fw::qei_config cfg = bench::config(mode);
      b.model.set_velocity(12800.0);  // 128 ticks per 10 ms period
      const std::int32_t per_period = mode == fw::qei_mode_x4 ? 128 : 64;
      b.cpu.run([&] {
        REQUIRE(fw::qei_init(&b.q, &cfg));
        fw::hal::irq_enable();
        b.idle_until(35 * ms);
        CHECK(fw::qei_velocity_counts(&b.q) == per_period);
        CHECK(b.q.velocity == per_period);            // what the capture interrupt latched
        CHECK(fw::qei_velocity_mm_s(&b.q) == 24347);  // 12.5 * 1947.787 mm, toward zero
      });
      b.model.set_velocity(-12800.0);
      b.host_sync();
      b.cpu.run([&] {
        fw::hal::irq_enable();
        b.idle_until(b.bus.now() + 25 * ms);
        CHECK(fw::qei_velocity_counts(&b.q) == -per_period);
        CHECK(fw::qei_velocity_mm_s(&b.q) == -24347);
      });
    }
  }
  SECTION("10 m/s: within one count per period") {
    bench b;
    const fw::qei_config cfg = bench::config();
    b.model.set_velocity(10000.0 / 1947.787 * 1024.0);  // 5257.2 ticks/s
    b.cpu.run([&] {
      REQUIRE(fw::qei_init(&b.q, &cfg));
      fw::hal::irq_enable();
      for (int i = 0; i < 10; ++i) {
        b.idle_until(b.bus.now() + 10 * ms);
        const std::int32_t v = fw::qei_velocity_mm_s(&b.q);
        CHECK(v > 10000 - 191);  // one count per 10 ms is 100 counts/s = 190.2 mm/s
        CHECK(v < 10000 + 191);
      }
    });
  }
}

TEST_CASE("qei driver counts and clears phase errors", "[qei][driver]") {
  bench b;
  const fw::qei_config cfg = bench::config();
  b.cpu.run([&] { REQUIRE(fw::qei_init(&b.q, &cfg)); });
  b.model.inject_glitch();
  CHECK(b.model.irq().level());
  b.cpu.run([&] {
    fw::hal::irq_enable();
    (void)fw::qei_read_count(&b.q);  // the interrupt is taken at the first access
  });
  CHECK(b.q.stats.phase_errors == 1);
  CHECK((b.model.read(fw::qei_reg_status, 4) & fw::qei_status_phe) == 0);
  CHECK_FALSE(b.model.irq().level());
}

TEST_CASE("qei driver wheel angle since the index line", "[qei][driver]") {
  bench b;
  const fw::qei_config cfg = bench::config();
  b.cpu.run([&] { REQUIRE(fw::qei_init(&b.q, &cfg)); });
  b.model.move_to(50);
  b.cpu.run([&] { CHECK(fw::qei_wheel_angle_counts(&b.q) == 50); });  // no index yet: since init
  b.model.move_to(3 * 1024 + 100);
  b.cpu.run([&] { CHECK(fw::qei_wheel_angle_counts(&b.q) == 100); });
  b.model.move_to(3 * 1024 - 1);  // back across the line
  b.cpu.run([&] { CHECK(fw::qei_wheel_angle_counts(&b.q) == 1023); });
}

TEST_CASE("qei driver init refuses bad configurations without touching the registers", "[qei][driver]") {
  bench b;
  b.cpu.run([&] {
    fw::qei_config cfg = bench::config();
    cfg.mode = static_cast<fw::qei_mode>(3);
    CHECK_FALSE(fw::qei_init(&b.q, &cfg));
    cfg = bench::config();
    cfg.ticks_per_rev = 1022;  // not 4 x lines
    CHECK_FALSE(fw::qei_init(&b.q, &cfg));
    cfg = bench::config();
    cfg.circumference_um = 0;
    CHECK_FALSE(fw::qei_init(&b.q, &cfg));
    cfg = bench::config();
    cfg.period_cycles = 0;
    CHECK_FALSE(fw::qei_init(&b.q, &cfg));
    cfg.period_cycles = 3000000;  // does not divide 100 MHz
    CHECK_FALSE(fw::qei_init(&b.q, &cfg));
  });
  CHECK(b.cpu.accesses() == 0);
  b.cpu.run([&] {
    const fw::qei_config cfg = bench::config(fw::qei_mode_x1);
    CHECK(fw::qei_init(&b.q, &cfg));
  });
  CHECK(b.q.geo.counts_per_rev == 256);
  CHECK(b.model.read(fw::qei_reg_ctrl, 4) == (fw::qei_ctrl_en | fw::qei_ctrl_mode_x1 | fw::qei_ctrl_ie_idx |
                                              fw::qei_ctrl_ie_cap | fw::qei_ctrl_ie_phe));
  CHECK(b.model.read(fw::qei_reg_capture_period, 4) == 1000000);
}
