// cpsdrive::fw the IMU block's register map (the project's own AXI-lite IP standing in for the
// vehicle's inertial sensor, docs/firmware-qei-imu.md). It follows the register conventions of
// ST's iNEMO IMUs (LSM6DS family): a fixed WHO_AM_I, an output data rate field in the control
// register with power-down, block data update (BDU), a status register with data-ready, and a
// data-ready interrupt; an overrun flag as InvenSense parts have (FIFO / data overflow). Outputs
// are signed 16-bit values, sign-extended in 32-bit registers at 4-byte offsets from
// fw::board::imu_base. Shared by the portable driver and the board's model. Freestanding.
//
// Units (chosen so the firmware needs no g constant and no floating point):
//   ACCEL_X, ACCEL_Y: 1 LSB = 0.001 m/s^2 (1 mm/s^2), range +-32.767 m/s^2 (about +-3.3 g);
//   GYRO_Z:           1 LSB = 0.001 rad/s (1 mrad/s), range +-32.767 rad/s.
// Axes (vehicle frame, as the CAN message SENSOR_ENCODER_IMU): X forward (accel_long), Y left
// (accel_lat), Z up: GYRO_Z positive is a left (counter-clockwise) turn.
#pragma once

#include <stdint.h>

namespace cpsdrive::fw {

// ---------------------------------------------------------------- register offsets
inline constexpr uint32_t imu_reg_who_am_i = 0x00;      // fixed id (ro)
inline constexpr uint32_t imu_reg_ctrl = 0x04;          // control (rw)
inline constexpr uint32_t imu_reg_status = 0x08;        // data ready (ro), overrun (write 1 to clear)
inline constexpr uint32_t imu_reg_accel_x = 0x0C;       // longitudinal acceleration (ro; first of the block)
inline constexpr uint32_t imu_reg_accel_y = 0x10;       // lateral acceleration (ro)
inline constexpr uint32_t imu_reg_gyro_z = 0x14;        // yaw rate (ro)
inline constexpr uint32_t imu_reg_sample_count = 0x18;  // number of the sample in the outputs (ro)
inline constexpr uint32_t imu_window = 0x20;            // bytes the block decodes

inline constexpr uint32_t imu_who_am_i_value = 0x494D5531u;  // "IMU1"

// ---------------------------------------------------------------- CTRL
inline constexpr uint32_t imu_ctrl_en = 1u << 0;  // measuring (0: power-down, no new samples)
// Block data update: reading ACCEL_X latches ACCEL_Y, GYRO_Z and SAMPLE_COUNT of the same sample
// until the next ACCEL_X read, so a reader never mixes two samples. Without it every register
// shows the newest sample.
inline constexpr uint32_t imu_ctrl_bdu = 1u << 1;
inline constexpr uint32_t imu_ctrl_drdy_ie = 1u << 2;  // interrupt while STATUS.DRDY
inline constexpr uint32_t imu_ctrl_odr_shift = 4;      // output data rate 12.5 Hz << ODR (0 .. 7):
inline constexpr uint32_t imu_ctrl_odr_mask = 7u << imu_ctrl_odr_shift;  // 12.5, 25, ..., 1600 Hz
inline constexpr uint32_t imu_ctrl_writable =
    imu_ctrl_en | imu_ctrl_bdu | imu_ctrl_drdy_ie | imu_ctrl_odr_mask;

// ---------------------------------------------------------------- STATUS
inline constexpr uint32_t imu_status_drdy = 1u << 0;  // a sample not yet read (cleared by reading ACCEL_X)
inline constexpr uint32_t imu_status_ovr = 1u << 1;   // a sample was replaced before being read (W1C)

// The sample period at ODR code `odr` (0 .. 7) in cycles of a clock of `hz` (<= 2 GHz; exact at
// 100 MHz: 8,000,000 >> odr).
inline constexpr uint32_t imu_odr_period(uint32_t hz, uint32_t odr) {
  return hz * 2u / (25u << odr);
}

}  // namespace cpsdrive::fw
