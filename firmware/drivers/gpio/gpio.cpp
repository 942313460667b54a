// cpsdrive::fw the AXI GPIO driver (gpio.h): LEDs out, switches in, reset-switch presses as events.
#include "cpsdrive/fw/drivers/gpio.h"

#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

namespace cpsdrive::fw {

void gpio_init(gpio* g, uint32_t base) {
  g->base = base;
  g->leds = 0;
  g->reset_presses = 0;
  g->presses_pending = 0;
  g->input_events = 0;
  hal::write32(base + gpio_reg_gier, 0);
  hal::write32(base + gpio_reg_data, 0);
  hal::write32(base + gpio_reg_tri, 0);  // all outputs
  hal::write32(base + gpio_reg_tri2, 0xFFFFFFFFu);
  // Drop a change latched before now: ISR toggles on write, so write back exactly what is set.
  hal::write32(base + gpio_reg_ip_isr, hal::read32(base + gpio_reg_ip_isr) & (gpio_int_ch1 | gpio_int_ch2));
  g->inputs = gpio_read_inputs(g);
  hal::write32(base + gpio_reg_ip_ier, gpio_int_ch2);
  hal::write32(base + gpio_reg_gier, gpio_gier_enable);
}

void gpio_set_leds(gpio* g, uint8_t leds) {
  g->leds = leds;
  hal::write32(g->base + gpio_reg_data, leds);
}

uint8_t gpio_read_inputs(gpio* g) {
  return static_cast<uint8_t>(hal::read32(g->base + gpio_reg_data2));
}

void gpio_isr(gpio* g) {
  const uint32_t isr = hal::read32(g->base + gpio_reg_ip_isr) & (gpio_int_ch1 | gpio_int_ch2);
  if (isr == 0) return;
  // Acknowledge before reading the pins: a change after the read raises the interrupt again.
  hal::write32(g->base + gpio_reg_ip_isr, isr);
  if ((isr & gpio_int_ch2) == 0) return;
  ++g->input_events;
  const uint8_t now = gpio_read_inputs(g);
  const uint8_t rising = static_cast<uint8_t>(now & ~g->inputs);
  if (rising & gpio_reset_switch) {
    ++g->reset_presses;
    ++g->presses_pending;
  }
  g->inputs = now;
}

bool gpio_take_reset_press(gpio* g) {
  const uint32_t s = hal::irq_save_disable();
  const bool pressed = g->presses_pending != 0;
  if (pressed) --g->presses_pending;
  hal::irq_restore(s);
  return pressed;
}

}  // namespace cpsdrive::fw
