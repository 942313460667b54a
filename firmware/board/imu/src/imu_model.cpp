// cpsdrive::board the IMU block model (imu_model.hpp).
#include "cpsdrive/board/imu_model.hpp"

#include <algorithm>
#include <cmath>

#include "cpsdrive/fw/board_map.h"

namespace cpsdrive::board {
namespace {

std::int16_t to_raw(double value, double lsb) {
  if (std::isnan(value)) return 0;
  const double lsbs = std::clamp(value / lsb, -32768.0, 32767.0);
  return static_cast<std::int16_t>(std::lround(lsbs));
}

std::uint32_t sign_extend(std::int16_t v) {
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(v));
}

}  // namespace

std::int16_t imu_model::accel_raw(double mps2) {
  return to_raw(mps2, 0.001);
}

std::int16_t imu_model::gyro_raw(double radps) {
  return to_raw(radps, 0.001);
}

cycles imu_model::sample_period() const noexcept {
  return fw::imu_odr_period(fw::board::cpu_hz, (ctrl_ & fw::imu_ctrl_odr_mask) >> fw::imu_ctrl_odr_shift);
}

void imu_model::take_sample() {
  double ax = accel_long_, ay = accel_lat_, gz = yaw_rate_;
  if (accel_sigma_ > 0.0 || gyro_sigma_ > 0.0) {
    std::normal_distribution<double> unit(0.0, 1.0);
    ax += accel_sigma_ * unit(rng_);
    ay += accel_sigma_ * unit(rng_);
    gz += gyro_sigma_ * unit(rng_);
  }
  if (drdy_) ovr_ = true;  // the previous sample was never read
  ++sample_count_;
  current_ = {accel_raw(ax), accel_raw(ay), gyro_raw(gz), sample_count_};
  drdy_ = true;
}

void imu_model::advance_to(cycles now) {
  if (now < now_) return;
  while (next_sample_ <= now) {
    take_sample();
    next_sample_ += sample_period();
  }
  now_ = now;
  update_irq();
}

cycles imu_model::next_event() const {
  // Only a sample that raises the line needs announcing; the rest is caught up by advance_to.
  if (!(ctrl_ & fw::imu_ctrl_drdy_ie) || drdy_) return never;
  return next_sample_;
}

void imu_model::update_irq() {
  irq_.set(drdy_ && (ctrl_ & fw::imu_ctrl_drdy_ie));
}

std::uint32_t imu_model::register_value(std::uint32_t word) {
  const bool bdu = (ctrl_ & fw::imu_ctrl_bdu) != 0;
  const block& rest = bdu ? latched_ : current_;
  switch (word) {
    case fw::imu_reg_who_am_i:
      return fw::imu_who_am_i_value;
    case fw::imu_reg_ctrl:
      return ctrl_;
    case fw::imu_reg_status:
      return (drdy_ ? fw::imu_status_drdy : 0u) | (ovr_ ? fw::imu_status_ovr : 0u);
    case fw::imu_reg_accel_x:
      // The first register of the block: the read that takes the sample.
      drdy_ = false;
      latched_ = current_;
      return sign_extend(current_.ax);
    case fw::imu_reg_accel_y:
      return sign_extend(rest.ay);
    case fw::imu_reg_gyro_z:
      return sign_extend(rest.gz);
    case fw::imu_reg_sample_count:
      return rest.n;
    default:
      return 0;  // reserved
  }
}

std::uint32_t imu_model::read(std::uint32_t offset, unsigned bytes) {
  // Any read touching ACCEL_X has its side effects (the bus does not say which bytes matter).
  const std::uint32_t v = register_value(offset & ~3u);
  update_irq();
  if (bytes >= 4) return v;
  const std::uint32_t mask = bytes == 1 ? 0xFFu : 0xFFFFu;
  return (v >> (8u * (offset & 3u))) & mask;
}

void imu_model::write(std::uint32_t offset, std::uint32_t value, unsigned bytes) {
  if (bytes != 4 || (offset & 3u) != 0) {
    ++ignored_writes_;
    return;
  }
  if (offset == fw::imu_reg_ctrl) {
    const std::uint32_t old = ctrl_;
    ctrl_ = value & fw::imu_ctrl_writable;
    const bool odr_changed = ((old ^ ctrl_) & fw::imu_ctrl_odr_mask) != 0;
    if (!enabled()) {
      next_sample_ = never;  // power-down: the outputs keep the last sample
    } else if (!(old & fw::imu_ctrl_en) || odr_changed) {
      next_sample_ = now_ + sample_period();
      if (!(old & fw::imu_ctrl_en)) sample_count_ = 0;  // power-up numbers the samples from 1
    }
    if (!(old & fw::imu_ctrl_bdu) && (ctrl_ & fw::imu_ctrl_bdu)) latched_ = current_;
  } else if (offset == fw::imu_reg_status) {
    if (value & fw::imu_status_ovr) ovr_ = false;
  }
  update_irq();
}

void imu_model::reset() {
  ctrl_ = 0;
  drdy_ = ovr_ = false;
  current_ = latched_ = block{};
  sample_count_ = 0;
  next_sample_ = never;
  ignored_writes_ = 0;
  update_irq();
}

void imu_model::set_sample(double accel_long_mps2, double accel_lat_mps2, double yaw_rate_radps) {
  accel_long_ = accel_long_mps2;
  accel_lat_ = accel_lat_mps2;
  yaw_rate_ = yaw_rate_radps;
}

void imu_model::set_noise(double accel_sigma_mps2, double gyro_sigma_radps, std::uint64_t seed) {
  accel_sigma_ = std::max(0.0, accel_sigma_mps2);
  gyro_sigma_ = std::max(0.0, gyro_sigma_radps);
  rng_.seed(seed);
}

}  // namespace cpsdrive::board
