// cpsdrive::fw the AXI GPIO driver (portable) for the ECU board's wiring: channel 1 drives 8 LEDs,
// channel 2 reads 8 switches: bit 0 the reset switch (pressed = 1), bits 1-7 DIP switches.
//
// The core raises its interrupt when any channel-2 input changes. gpio_isr reads the switches and
// reports the reset switch's rising edges: each press is one event, taken once by
// gpio_take_reset_press. No debouncing: the driver sees the levels the core saw at each interrupt,
// so a bounce that the core reports as separate changes counts as separate presses, and a press
// and release both completed between two reads are not seen at all.
//
// Concurrency: gpio_isr runs in the trap; gpio_take_reset_press consumes events with interrupts off.
// gpio_set_leds is the task side's (the ISR does not touch the LEDs). Freestanding: C headers only.
#pragma once

#include <stdint.h>

#include "cpsdrive/fw/drivers/gpio_regs.h"

namespace cpsdrive::fw {

inline constexpr uint8_t gpio_reset_switch = 1u << 0;  // channel 2 bit 0

struct gpio {
  uint32_t base;
  uint8_t leds;              // what channel 1 drives
  uint8_t inputs;            // channel 2 as last read (gpio_init, gpio_isr)
  uint32_t reset_presses;    // rising edges of the reset switch seen
  uint32_t presses_pending;  // of those, not yet taken by gpio_take_reset_press
  uint32_t input_events;     // gpio_isr calls that found the channel-2 interrupt set
};

// Channel 1 all outputs, LEDs off; channel 2 all inputs; the current switches as the reference for
// edges (a switch held at boot is not a press); channel-2 interrupt enabled (IER, GIER).
void gpio_init(gpio* g, uint32_t base);

void gpio_set_leds(gpio* g, uint8_t leds);

// Channel 2 as the pins are now (does not update the edge reference).
uint8_t gpio_read_inputs(gpio* g);

// The interrupt service (the intc handler of fw::board::irq_gpio): acknowledges the channel-2
// interrupt, then reads the switches and records the reset switch's rising edge.
void gpio_isr(gpio* g);

// true once per reset-switch press (consumes one recorded press).
bool gpio_take_reset_press(gpio* g);

}  // namespace cpsdrive::fw
