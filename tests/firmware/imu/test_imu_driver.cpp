// The IMU driver running on the IMU model through the hosted processor: the set sample through
// the driver within one LSB, the data-ready interrupt at the output data rate, overruns and
// missed samples, whole blocks even when a sample lands mid-read, and init without the part.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/imu_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/imu.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace fw = cpsdrive::fw;
using cpsdrive::board::board_bus;
using cpsdrive::board::cycles;
using cpsdrive::board::hosted_cpu;
using cpsdrive::board::imu_model;

namespace {

constexpr cycles ms = 100000;  // at fw::board::cpu_hz

struct bench {
  board_bus bus;
  imu_model model;
  hosted_cpu cpu;
  fw::imu m{};

  explicit bench(cycles access_cycles = 4) : cpu(bus, access_cycles) {
    bus.map(fw::board::imu_base, fw::board::periph_window, model);
    cpu.connect_irq(&model.irq());
    cpu.set_interrupt_handler([this] { fw::imu_isr(&m); });
  }
  void idle_until(cycles t) {
    while (bus.now() < t) {
      cpu.set_max_sleep(std::min<cycles>(ms, t - bus.now()));
      fw::hal::wait_for_interrupt();
    }
  }
};

bool within_one_lsb(std::int32_t got, double physical) {
  return std::abs(static_cast<double>(got) - physical * 1000.0) <= 1.0;
}

}  // namespace

TEST_CASE("imu driver values equal the set sample within one LSB", "[imu][driver]") {
  bench b;
  const double samples[][3] = {
      {2.5, -1.25, 0.4321}, {9.80665, -3.3, 1.5708}, {-24.9, 24.9, -3.9999}, {0.0004, -0.0006, 0.0}};
  b.cpu.run([&] {
    REQUIRE(fw::imu_init(&b.m, fw::board::imu_base, fw::imu_odr_200_hz, false));
    fw::imu_sample s{};
    for (const auto& v : samples) {
      b.model.set_sample(v[0], v[1], v[2]);
      fw::hal::irq_enable();  // no interrupt configured: the loop polls
      b.cpu.spend(5 * ms);    // one 200 Hz period
      REQUIRE(fw::imu_read(&b.m, &s));
      CHECK(within_one_lsb(s.accel_long_mm_s2, v[0]));
      CHECK(within_one_lsb(s.accel_lat_mm_s2, v[1]));
      CHECK(within_one_lsb(s.yaw_rate_mrad_s, v[2]));
      CHECK_FALSE(fw::imu_read(&b.m, &s));  // the same sample again is not new
    }
    CHECK(s.seq == 4);
  });
  CHECK(b.m.stats.samples == 4);
  CHECK(b.m.stats.overruns == 0);
  CHECK(b.cpu.interrupts_taken() == 0);
  CHECK(b.model.read(fw::imu_reg_ctrl, 4) ==
        (fw::imu_ctrl_en | fw::imu_ctrl_bdu | (fw::imu_odr_200_hz << fw::imu_ctrl_odr_shift)));
}

TEST_CASE("imu driver data-ready interrupt delivers every sample at the ODR", "[imu][driver]") {
  bench b;
  b.model.set_sample(1.0, -2.0, 0.25);
  fw::imu_sample s{};
  bool have = false;
  b.cpu.run([&] {
    REQUIRE(fw::imu_init(&b.m, fw::board::imu_base, fw::imu_odr_100_hz, true));
    fw::hal::irq_enable();
    b.idle_until(1000 * ms + ms / 2);  // 100 samples, at 10 ms, 20 ms, ... 1000 ms
    have = fw::imu_latest(&b.m, &s);
  });
  REQUIRE(have);
  CHECK(b.m.stats.samples == 100);
  CHECK(b.m.stats.interrupts == 100);
  CHECK(b.cpu.interrupts_taken() == 100);
  CHECK(b.m.stats.missed == 0);
  CHECK(b.m.stats.overruns == 0);
  CHECK(s.seq == 100);
  CHECK(s.accel_long_mm_s2 == 1000);
  CHECK(s.accel_lat_mm_s2 == -2000);
  CHECK(s.yaw_rate_mrad_s == 250);
}

TEST_CASE("imu driver counts overruns and missed samples", "[imu][driver]") {
  bench b;
  b.cpu.run([&] {
    REQUIRE(fw::imu_init(&b.m, fw::board::imu_base, fw::imu_odr_1600_hz, false));
    fw::imu_sample s{};
    b.cpu.spend(5 * 62500 + 100);  // five samples, only the last will be read
    REQUIRE(fw::imu_read(&b.m, &s));
    CHECK(s.seq == 5);
  });
  CHECK(b.m.stats.overruns == 1);
  CHECK(b.m.stats.missed == 4);
  CHECK((b.model.read(fw::imu_reg_status, 4) & fw::imu_status_ovr) == 0);  // the driver cleared it
}

namespace {

// A test fixture on the bus, not a part of the board: whenever the bus brings time forward it sets
// the IMU's values to n, -n and 2n LSB for the sample period n it is in, so any register of a sample
// tells which sample it came from, and a block mixing two samples shows.
class sample_stamper final : public cpsdrive::board::peripheral {
 public:
  explicit sample_stamper(imu_model& imu) : imu_(imu) {}
  const char* name() const override { return "sample stamper"; }
  std::uint32_t read(std::uint32_t, unsigned) override { return 0; }
  void write(std::uint32_t, std::uint32_t, unsigned) override {}
  void advance_to(cycles now) override {
    now_ = now;
    const double n = static_cast<double>((now / 62500) % 10000);
    imu_.set_sample(n * 0.001, -n * 0.001, 2.0 * n * 0.001);
  }

 private:
  imu_model& imu_;
};

}  // namespace

TEST_CASE("imu driver reads whole samples when one lands mid-read", "[imu][driver]") {
  // 20000 cycles per register access: a five-register read spans more than a 1600 Hz period.
  for (const bool bdu : {true, false}) {
    bench b(20000);
    sample_stamper stamper(b.model);
    b.bus.map(0x10000000u, 0x1000u, stamper);  // below the IMU: advanced first
    int mixed = 0, landed_mid_read = 0;
    b.cpu.run([&] {
      REQUIRE(fw::imu_init(&b.m, fw::board::imu_base, fw::imu_odr_1600_hz, false));
      if (!bdu) {
        fw::hal::write32(fw::board::imu_base + fw::imu_reg_ctrl,
                         fw::imu_ctrl_en | (fw::imu_odr_1600_hz << fw::imu_ctrl_odr_shift));
      }
      for (int i = 0; i < 50; ++i) {
        fw::imu_sample s{};
        const std::uint32_t before = b.model.samples_taken();  // host side: no bus access
        (void)fw::imu_read(&b.m, &s);
        if (b.model.samples_taken() != before) ++landed_mid_read;
        if (s.accel_lat_mm_s2 != -s.accel_long_mm_s2 || s.yaw_rate_mrad_s != 2 * s.accel_long_mm_s2) ++mixed;
      }
    });
    INFO("BDU " << bdu << ": " << landed_mid_read << " reads saw a new sample land, " << mixed << " mixed");
    REQUIRE(landed_mid_read >= 5);  // the situation block data update is for did arise
    if (bdu) {
      CHECK(mixed == 0);
    } else {
      CHECK(mixed >= 5);  // what block data update prevents
    }
  }
}

TEST_CASE("imu driver init fails without the part and for a bad rate", "[imu][driver]") {
  board_bus bus;
  hosted_cpu cpu(bus);
  fw::imu m{};
  cpu.run([&] {
    CHECK_FALSE(fw::imu_init(&m, fw::board::imu_base, fw::imu_odr_100_hz, true));  // nothing mapped
  });
  CHECK(cpu.bus_errors() == 1);  // one WHO_AM_I read, nothing written

  bench b;
  b.cpu.run([&] { CHECK_FALSE(fw::imu_init(&b.m, fw::board::imu_base, static_cast<fw::imu_odr>(8), true)); });
  CHECK(b.cpu.accesses() == 0);
  CHECK(b.model.read(fw::imu_reg_ctrl, 4) == 0);
}
