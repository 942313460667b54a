// The IMU block model alone: WHO_AM_I and the register map, data-ready at the output data rate,
// overrun, block data update, conversion with rounding and saturation, noise off by default.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

#include "cpsdrive/board/imu_model.hpp"

namespace fw = cpsdrive::fw;
using cpsdrive::board::cycles;
using cpsdrive::board::imu_model;
using cpsdrive::board::never;

namespace {

constexpr cycles ms = 100000;  // at fw::board::cpu_hz

struct rig {
  imu_model m;
  void ctrl(std::uint32_t v) { m.write(fw::imu_reg_ctrl, v, 4); }
  std::uint32_t reg(std::uint32_t off) { return m.read(off, 4); }
  std::int32_t out(std::uint32_t off) { return static_cast<std::int32_t>(reg(off)); }
  std::uint32_t status() { return reg(fw::imu_reg_status); }
  void at(cycles t) { m.advance_to(t); }
};

constexpr std::uint32_t odr(std::uint32_t code) {
  return code << fw::imu_ctrl_odr_shift;
}

}  // namespace

TEST_CASE("imu model WHO_AM_I register map and reset values", "[imu][model]") {
  rig r;
  CHECK(fw::imu_reg_who_am_i == 0x00);
  CHECK(fw::imu_reg_ctrl == 0x04);
  CHECK(fw::imu_reg_status == 0x08);
  CHECK(fw::imu_reg_accel_x == 0x0C);
  CHECK(fw::imu_reg_accel_y == 0x10);
  CHECK(fw::imu_reg_gyro_z == 0x14);
  CHECK(fw::imu_reg_sample_count == 0x18);
  CHECK(r.reg(fw::imu_reg_who_am_i) == 0x494D5531u);
  for (std::uint32_t off = 4; off < 0x40; off += 4) CHECK(r.reg(off) == 0);
  r.ctrl(0xFFFFFFFFu);
  CHECK(r.reg(fw::imu_reg_ctrl) == fw::imu_ctrl_writable);
  r.m.write(fw::imu_reg_who_am_i, 0, 4);  // read-only
  CHECK(r.reg(fw::imu_reg_who_am_i) == fw::imu_who_am_i_value);
  r.m.write(fw::imu_reg_ctrl, 0, 1);  // narrow: ignored
  CHECK(r.m.ignored_writes() == 1);
  CHECK(r.reg(fw::imu_reg_ctrl) == fw::imu_ctrl_writable);
  r.m.reset();
  CHECK(r.reg(fw::imu_reg_ctrl) == 0);
}

TEST_CASE("imu model data ready at the output data rate", "[imu][model]") {
  for (std::uint32_t code = 0; code < 8; ++code) {
    rig r;
    r.ctrl(fw::imu_ctrl_en | fw::imu_ctrl_drdy_ie | odr(code));
    const cycles period = 8000000u >> code;  // 12.5 Hz << code
    CHECK(r.m.sample_period() == period);
    CHECK(r.m.next_event() == period);
  }
  rig r;
  r.m.set_sample(1.0, 2.0, 0.5);
  r.ctrl(fw::imu_ctrl_en | fw::imu_ctrl_drdy_ie | odr(3));  // 100 Hz
  r.at(10 * ms - 1);
  CHECK((r.status() & fw::imu_status_drdy) == 0);
  CHECK_FALSE(r.m.irq().level());
  CHECK(r.reg(fw::imu_reg_sample_count) == 0);
  r.at(10 * ms);
  CHECK((r.status() & fw::imu_status_drdy) != 0);
  CHECK(r.m.irq().level());
  CHECK(r.m.next_event() == never);           // the line is already high
  CHECK(r.out(fw::imu_reg_accel_x) == 1000);  // the read that takes the sample clears DRDY
  CHECK((r.status() & fw::imu_status_drdy) == 0);
  CHECK_FALSE(r.m.irq().level());
  CHECK(r.out(fw::imu_reg_accel_y) == 2000);
  CHECK(r.out(fw::imu_reg_gyro_z) == 500);
  CHECK(r.reg(fw::imu_reg_sample_count) == 1);
  CHECK(r.m.next_event() == 20 * ms);
  r.at(1000 * ms);
  CHECK(r.m.samples_taken() == 100);

  // Power-down: no more samples; the outputs keep the last one.
  r.ctrl(odr(3));
  r.at(2000 * ms);
  CHECK(r.m.samples_taken() == 100);
  CHECK(r.out(fw::imu_reg_accel_x) == 1000);
  // Back on: the first sample one period after the write, numbered 1 again.
  r.ctrl(fw::imu_ctrl_en | odr(7));
  r.at(2000 * ms + 62499);
  CHECK(r.m.samples_taken() == 0);
  r.at(2000 * ms + 62500);
  CHECK(r.m.samples_taken() == 1);
  CHECK(r.reg(fw::imu_reg_sample_count) == 1);
  // A new rate while on restarts the period, not the numbering.
  r.ctrl(fw::imu_ctrl_en | odr(6));
  r.at(2000 * ms + 62500 + 124999);
  CHECK(r.m.samples_taken() == 1);
  r.at(2000 * ms + 62500 + 125000);
  CHECK(r.m.samples_taken() == 2);
}

TEST_CASE("imu model overrun when a sample is replaced unread", "[imu][model]") {
  rig r;
  r.ctrl(fw::imu_ctrl_en | odr(3));
  r.at(10 * ms);
  CHECK(r.status() == fw::imu_status_drdy);
  r.at(20 * ms);  // sample 2 replaces sample 1, never read
  CHECK(r.status() == (fw::imu_status_drdy | fw::imu_status_ovr));
  (void)r.reg(fw::imu_reg_accel_x);
  CHECK(r.status() == fw::imu_status_ovr);                // reading clears DRDY only
  r.m.write(fw::imu_reg_status, fw::imu_status_drdy, 4);  // DRDY is not write-1-to-clear
  CHECK(r.status() == fw::imu_status_ovr);
  r.m.write(fw::imu_reg_status, fw::imu_status_ovr, 4);
  CHECK(r.status() == 0);
  // Read in time: no overrun.
  for (int k = 3; k < 10; ++k) {
    r.at(static_cast<cycles>(k) * 10 * ms);
    (void)r.reg(fw::imu_reg_accel_x);
  }
  CHECK(r.status() == 0);
}

TEST_CASE("imu model block data update never mixes two samples", "[imu][model]") {
  rig r;
  SECTION("BDU: the block is the sample ACCEL_X was read from") {
    r.ctrl(fw::imu_ctrl_en | fw::imu_ctrl_bdu | odr(3));
    r.m.set_sample(1.0, -1.0, 0.1);
    r.at(10 * ms);
    CHECK(r.out(fw::imu_reg_accel_x) == 1000);
    r.m.set_sample(4.0, -4.0, 0.4);
    r.at(20 * ms);  // a new sample arrives mid-block
    CHECK(r.out(fw::imu_reg_accel_y) == -1000);
    CHECK(r.out(fw::imu_reg_gyro_z) == 100);
    CHECK(r.reg(fw::imu_reg_sample_count) == 1);
    CHECK(r.out(fw::imu_reg_accel_x) == 4000);  // the next block
    CHECK(r.out(fw::imu_reg_accel_y) == -4000);
    CHECK(r.reg(fw::imu_reg_sample_count) == 2);
  }
  SECTION("without BDU the same reads mix the samples") {
    r.ctrl(fw::imu_ctrl_en | odr(3));
    r.m.set_sample(1.0, -1.0, 0.1);
    r.at(10 * ms);
    CHECK(r.out(fw::imu_reg_accel_x) == 1000);
    r.m.set_sample(4.0, -4.0, 0.4);
    r.at(20 * ms);
    CHECK(r.out(fw::imu_reg_accel_y) == -4000);
    CHECK(r.reg(fw::imu_reg_sample_count) == 2);
  }
}

TEST_CASE("imu model conversion rounds to the LSB and saturates", "[imu][model]") {
  CHECK(imu_model::accel_raw(1.2346) == 1235);
  CHECK(imu_model::accel_raw(-1.2346) == -1235);
  CHECK(imu_model::accel_raw(1.2344) == 1234);
  CHECK(imu_model::accel_raw(32.767) == 32767);
  CHECK(imu_model::accel_raw(40.0) == 32767);
  CHECK(imu_model::accel_raw(-40.0) == -32768);
  CHECK(imu_model::accel_raw(std::numeric_limits<double>::infinity()) == 32767);
  CHECK(imu_model::accel_raw(std::numeric_limits<double>::quiet_NaN()) == 0);
  CHECK(imu_model::gyro_raw(0.4321) == 432);
  CHECK(imu_model::gyro_raw(-3.9999) == -4000);
  CHECK(imu_model::gyro_raw(100.0) == 32767);

  rig r;
  r.m.set_sample(-50.0, 50.0, -50.0);
  r.ctrl(fw::imu_ctrl_en | odr(7));
  r.at(62500);
  CHECK(r.reg(fw::imu_reg_accel_x) == 0xFFFF8000u);  // -32768, sign-extended
  CHECK(r.reg(fw::imu_reg_accel_y) == 0x00007FFFu);
  CHECK(r.reg(fw::imu_reg_gyro_z) == 0xFFFF8000u);
}

TEST_CASE("imu model noise is off by default and seeded when on", "[imu][model]") {
  rig quiet;
  quiet.m.set_sample(0.5, 0.25, 0.125);
  quiet.ctrl(fw::imu_ctrl_en | odr(7));
  for (int k = 1; k <= 50; ++k) {
    quiet.at(static_cast<cycles>(k) * 62500);
    CHECK(quiet.out(fw::imu_reg_accel_x) == 500);
    CHECK(quiet.out(fw::imu_reg_accel_y) == 250);
    CHECK(quiet.out(fw::imu_reg_gyro_z) == 125);
  }

  auto run = [](std::uint64_t seed, double* mean, double* sd, std::int32_t* first) {
    rig r;
    r.m.set_sample(1.0, 0.0, 0.0);
    r.m.set_noise(0.05, 0.01, seed);
    r.ctrl(fw::imu_ctrl_en | odr(7));
    double sum = 0.0, sum2 = 0.0;
    const int n = 4000;
    for (int k = 1; k <= n; ++k) {
      r.at(static_cast<cycles>(k) * 62500);
      const double x = r.out(fw::imu_reg_accel_x);
      if (k == 1) *first = static_cast<std::int32_t>(x);
      sum += x;
      sum2 += x * x;
    }
    *mean = sum / n;
    *sd = std::sqrt(sum2 / n - *mean * *mean);
  };
  double mean = 0, sd = 0, mean2 = 0, sd2 = 0;
  std::int32_t first = 0, first2 = 0, first3 = 0;
  run(7, &mean, &sd, &first);
  run(7, &mean2, &sd2, &first2);
  CHECK(mean == mean2);  // same seed, same samples
  CHECK(first == first2);
  CHECK(mean == Approx(1000.0).margin(5.0));
  CHECK(sd == Approx(50.0).epsilon(0.1));  // 0.05 m/s^2 = 50 LSB
  double mean3 = 0, sd3 = 0;
  run(8, &mean3, &sd3, &first3);
  CHECK(mean3 != mean);
}
