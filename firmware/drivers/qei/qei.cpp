// cpsdrive::fw the quadrature encoder interface driver (qei.h).
#include "cpsdrive/fw/drivers/qei.h"

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {
namespace {

uint32_t reg(const qei* q, uint32_t offset) {
  return hal::read32(q->cfg.base + offset);
}
void set_reg(const qei* q, uint32_t offset, uint32_t v) {
  hal::write32(q->cfg.base + offset, v);
}

// Callers hold interrupts off (or are the ISR).
void odometry_update_locked(qei* q) {
  const uint32_t now = reg(q, qei_reg_count);
  // The difference of two wrapping 32-bit counts, read as signed: exact while fewer than 2^31
  // counts pass between updates (the capture interrupt updates every period).
  const int32_t delta = static_cast<int32_t>(now - q->odo_count);
  q->odo_count = now;
  qei_distance_add(&q->odo, &q->geo, delta);
}

void handle_index(qei* q) {
  // Clear first, then read: an index after the read raises the flag again, none is lost.
  set_reg(q, qei_reg_status, qei_status_idx);
  const uint32_t now = reg(q, qei_reg_index_count);
  // INDEX_COUNT may have moved by more than one if the interrupt was held off: report each
  // revolution of the net change (a forward and a backward one in between cancel).
  const int32_t pending = static_cast<int32_t>(now - static_cast<uint32_t>(q->revolutions));
  const int32_t direction = pending > 0 ? 1 : -1;
  for (int32_t i = 0; i != pending; i += direction) {
    q->revolutions =
        static_cast<int32_t>(static_cast<uint32_t>(q->revolutions) + static_cast<uint32_t>(direction));
    ++q->stats.index_events;
    if (q->cfg.on_revolution) q->cfg.on_revolution(q->cfg.user, q->revolutions, direction);
  }
}

}  // namespace

bool qei_init(qei* q, const qei_config* cfg) {
  if (cfg->mode > qei_mode_x1 || cfg->ticks_per_rev == 0 || cfg->ticks_per_rev % 4u != 0) return false;
  const qei_geometry geo = {cfg->ticks_per_rev >> cfg->mode, cfg->circumference_um};
  if (!qei_geometry_valid(&geo)) return false;
  if (cfg->period_cycles == 0 || board::cpu_hz % cfg->period_cycles != 0) return false;

  *q = qei{};
  q->cfg = *cfg;
  q->geo = geo;
  q->periods_per_second = board::cpu_hz / cfg->period_cycles;

  // Disabled, nothing moves: clear the counts and flags, then start counting from zero.
  set_reg(q, qei_reg_ctrl, 0);
  set_reg(q, qei_reg_ctrl, qei_ctrl_rst);
  set_reg(q, qei_reg_capture_period, cfg->period_cycles);
  set_reg(q, qei_reg_status, qei_status_flags);
  const uint32_t mode_bits = static_cast<uint32_t>(cfg->mode) << qei_ctrl_mode_shift;
  set_reg(q, qei_reg_ctrl, qei_ctrl_en | mode_bits | qei_ctrl_ie_idx | qei_ctrl_ie_cap | qei_ctrl_ie_phe);
  return true;
}

int32_t qei_read_count(const qei* q) {
  return static_cast<int32_t>(reg(q, qei_reg_count));
}

int32_t qei_velocity_counts(const qei* q) {
  return static_cast<int32_t>(reg(q, qei_reg_velocity));
}

int32_t qei_velocity_mm_s(const qei* q) {
  const int64_t counts_per_s = static_cast<int64_t>(qei_velocity_counts(q)) * q->periods_per_second;
  return qei_counts_per_s_to_mm_s(&q->geo, counts_per_s);
}

uint32_t qei_wheel_angle_counts(const qei* q) {
  // COUNT and INDEX_LATCH are two reads: an index between them moves the latch. Index events are
  // a revolution apart, so a second pass is consistent.
  for (;;) {
    const uint32_t latch = reg(q, qei_reg_index_latch);
    const uint32_t count = reg(q, qei_reg_count);
    if (reg(q, qei_reg_index_latch) != latch) continue;
    const int32_t since = static_cast<int32_t>(count - latch);
    const int32_t cpr = static_cast<int32_t>(q->geo.counts_per_rev);
    int32_t angle = since % cpr;
    if (angle < 0) angle += cpr;
    return static_cast<uint32_t>(angle);
  }
}

void qei_odometry_update(qei* q) {
  const uint32_t s = hal::irq_save_disable();
  odometry_update_locked(q);
  hal::irq_restore(s);
}

int64_t qei_distance_mm(qei* q) {
  const uint32_t s = hal::irq_save_disable();
  odometry_update_locked(q);
  const int64_t mm = q->odo.mm;
  hal::irq_restore(s);
  return mm;
}

void qei_odometry_reset(qei* q) {
  const uint32_t s = hal::irq_save_disable();
  q->odo_count = reg(q, qei_reg_count);
  q->odo.mm = 0;
  q->odo.rem = 0;
  hal::irq_restore(s);
}

void qei_isr(qei* q) {
  ++q->stats.interrupts;
  const uint32_t status = reg(q, qei_reg_status);
  if (status & qei_status_idx) handle_index(q);
  if (status & qei_status_cap) {
    set_reg(q, qei_reg_status, qei_status_cap);
    q->velocity = qei_velocity_counts(q);
    ++q->stats.captures;
    odometry_update_locked(q);
  }
  if (status & qei_status_phe) {
    set_reg(q, qei_reg_status, qei_status_phe);
    ++q->stats.phase_errors;
  }
}

void qei_get_stats(const qei* q, qei_stats* out) {
  const uint32_t s = hal::irq_save_disable();
  *out = q->stats;
  hal::irq_restore(s);
}

}  // namespace cpsdrive::fw
