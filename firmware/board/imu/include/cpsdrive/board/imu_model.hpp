// cpsdrive::board the IMU block model (register map in cpsdrive/fw/drivers/imu_regs.h,
// docs/firmware-qei-imu.md): at the output data rate it converts the host's physical values
// (longitudinal and lateral acceleration, yaw rate) to signed 16-bit outputs, rounded to the
// nearest LSB and saturated, optionally with Gaussian noise (off by default).
//
// Timing: with CTRL.EN set, a sample is taken every ODR period from the write that set EN (or
// changed the ODR), with the host values set at that moment; SAMPLE_COUNT numbers them from 1
// after each power-up (EN rising). Each sample sets STATUS.DRDY; one that
// arrives while DRDY is still set (the previous one never read) also sets STATUS.OVR. Reading
// ACCEL_X clears DRDY and, under BDU, latches the rest of the block. The interrupt output is high
// while DRDY and CTRL.DRDY_IE. Board time is CPU cycles (fw::board::cpu_hz). Host-only.
#pragma once

#include <cstdint>
#include <random>

#include "cpsdrive/board/peripheral.hpp"
#include "cpsdrive/fw/drivers/imu_regs.h"

namespace cpsdrive::board {

class imu_model final : public peripheral {
 public:
  imu_model() = default;

  const char* name() const override { return "imu"; }
  std::uint32_t read(std::uint32_t offset, unsigned bytes) override;
  void write(std::uint32_t offset, std::uint32_t value, unsigned bytes) override;
  void advance_to(cycles now) override;
  cycles next_event() const override;
  // Registers and outputs to their reset values (the host's values and the noise settings stay).
  void reset() override;

  const irq_line& irq() const noexcept { return irq_; }
  std::uint32_t window_size() const noexcept { return fw::imu_window; }

  // ------------------------------------------------------------ the vehicle's motion (host side)
  // Physical values the next samples take (from the model's current time on).
  void set_sample(double accel_long_mps2, double accel_lat_mps2, double yaw_rate_radps);
  // Gaussian noise of these standard deviations added before conversion; 0 and 0 turn it off.
  void set_noise(double accel_sigma_mps2, double gyro_sigma_radps, std::uint64_t seed);

  // The conversions: round to nearest (ties away from zero), saturate to int16; NaN reads 0.
  static std::int16_t accel_raw(double mps2);
  static std::int16_t gyro_raw(double radps);

  // Samples taken since the last power-up (the newest one's SAMPLE_COUNT).
  std::uint32_t samples_taken() const noexcept { return sample_count_; }
  cycles sample_period() const noexcept;
  // Narrow or unaligned writes (ignored: the block decodes 32-bit words only).
  std::uint64_t ignored_writes() const noexcept { return ignored_writes_; }

 private:
  struct block {
    std::int16_t ax = 0, ay = 0, gz = 0;
    std::uint32_t n = 0;
  };
  bool enabled() const noexcept { return (ctrl_ & fw::imu_ctrl_en) != 0; }
  void take_sample();
  void update_irq();
  std::uint32_t register_value(std::uint32_t word);

  irq_line irq_;
  std::uint32_t ctrl_ = 0;
  bool drdy_ = false;
  bool ovr_ = false;
  block current_;  // the newest sample
  block latched_;  // what ACCEL_Y, GYRO_Z and SAMPLE_COUNT show under BDU
  std::uint32_t sample_count_ = 0;
  cycles next_sample_ = never;

  double accel_long_ = 0.0, accel_lat_ = 0.0, yaw_rate_ = 0.0;
  double accel_sigma_ = 0.0, gyro_sigma_ = 0.0;
  std::mt19937_64 rng_;
  std::uint64_t ignored_writes_ = 0;
};

}  // namespace cpsdrive::board
