// cpsdrive::fw the IMU driver (imu.h).
#include "cpsdrive/fw/drivers/imu.h"

#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {
namespace {

uint32_t reg(const imu* m, uint32_t offset) {
  return hal::read32(m->base + offset);
}

// The outputs are signed 16-bit values (sign-extended by the part; the cast keeps the low half
// whatever the upper one holds).
int32_t output(const imu* m, uint32_t offset) {
  return static_cast<int16_t>(static_cast<uint16_t>(reg(m, offset)));
}

// Interrupts off (or in the ISR). ACCEL_X first: it latches the rest of the block (BDU).
bool read_block(imu* m, imu_sample* out) {
  const uint32_t status = reg(m, imu_reg_status);
  out->accel_long_mm_s2 = output(m, imu_reg_accel_x);
  out->accel_lat_mm_s2 = output(m, imu_reg_accel_y);
  out->yaw_rate_mrad_s = output(m, imu_reg_gyro_z);
  out->seq = reg(m, imu_reg_sample_count);
  if (status & imu_status_ovr) {
    hal::write32(m->base + imu_reg_status, imu_status_ovr);
    ++m->stats.overruns;
  }
  // Newness from the sample number, not from DRDY: a sample landing between the STATUS read and
  // the ACCEL_X read is new although STATUS said otherwise.
  if (out->seq == m->last_seq) return false;
  // last_seq starts at 0: the part numbers from 1 after power-up, so samples before the first
  // read count as missed too.
  if (out->seq - m->last_seq > 1) m->stats.missed += out->seq - m->last_seq - 1;
  m->last_seq = out->seq;
  ++m->stats.samples;
  return true;
}

}  // namespace

bool imu_init(imu* m, uint32_t base, imu_odr odr, bool interrupt) {
  if (odr > imu_odr_1600_hz) return false;
  if (hal::read32(base + imu_reg_who_am_i) != imu_who_am_i_value) return false;
  *m = imu{};
  m->base = base;
  hal::write32(base + imu_reg_ctrl, 0);  // power-down first: the new rate starts a clean period
  hal::write32(base + imu_reg_status, imu_status_ovr);
  // Power-up restarts the part's sample numbers at 1: last_seq = 0 is "none read yet".
  const uint32_t ctrl = imu_ctrl_en | imu_ctrl_bdu | (static_cast<uint32_t>(odr) << imu_ctrl_odr_shift) |
                        (interrupt ? imu_ctrl_drdy_ie : 0u);
  hal::write32(base + imu_reg_ctrl, ctrl);
  return true;
}

bool imu_read(imu* m, imu_sample* out) {
  const uint32_t s = hal::irq_save_disable();
  const bool fresh = read_block(m, out);
  hal::irq_restore(s);
  return fresh;
}

void imu_isr(imu* m) {
  ++m->stats.interrupts;
  imu_sample sample;
  if (read_block(m, &sample)) {
    m->latest = sample;
    m->have_latest = true;
  }
}

bool imu_latest(const imu* m, imu_sample* out) {
  const uint32_t s = hal::irq_save_disable();
  const bool have = m->have_latest;
  if (have) *out = m->latest;
  hal::irq_restore(s);
  return have;
}

void imu_get_stats(const imu* m, imu_stats* out) {
  const uint32_t s = hal::irq_save_disable();
  *out = m->stats;
  hal::irq_restore(s);
}

}  // namespace cpsdrive::fw
