// The AXI GPIO driver on its model through the hosted processor and the INTC: the registers after
// gpio_init, LEDs as written, the reset switch's press reported once per press (not its release,
// not a DIP switch, not a switch already held at boot).
#include <catch2/catch.hpp>

#include "../intc/intc_rig.hpp"
#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/intc_model.hpp"
#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/drivers/gpio.h"
#include "cpsdrive/fw/drivers/intc.h"
#include "cpsdrive/fw/hal/cpu.h"
#include "gpio_target.hpp"

namespace fw = cpsdrive::fw;
using cpsdrive::board::board_bus;
using cpsdrive::board::hosted_cpu;
using cpsdrive::board::intc_model;

namespace {

// Long enough for a switch's change to reach the registers: the RTL debounces its inputs for 1 ms
// (gpio_rtl::input_latency); the model, which has no contacts to bounce, sees it at once.
constexpr cpsdrive::board::cycles switch_settle = 200000;  // 2 ms

struct board : cpsdrive::board::test::intc_rig<gpio_under_test> {
  gpio_under_test& io = model;
  fw::gpio g{};

  board() : intc_rig(fw::board::gpio_base, fw::board::irq_gpio) {}

  void boot() {
    fw::intc_init(&ic, fw::board::intc_base);
    fw::gpio_init(&g, fw::board::gpio_base);
    fw::intc_attach(
        &ic, fw::board::irq_gpio, [](void* p) { fw::gpio_isr(static_cast<fw::gpio*>(p)); }, &g);
    fw::intc_enable(&ic, fw::board::irq_gpio);
    fw::hal::irq_enable();
  }

  // The host flips switches; the firmware notices once the change is through the input's debouncer.
  void switches(std::uint32_t bits) {
    io.set_inputs(bits);
    cpu.spend(switch_settle);
  }
  // A switch set before the board boots, held long enough to be through the debouncer at boot.
  void held_at_boot(std::uint32_t bits) {
    io.set_inputs(bits);
    bus.advance_to(bus.now() + switch_settle);
  }
};

}  // namespace

TEST_CASE("gpio_init configures LEDs as outputs switches as inputs and the channel-2 interrupt",
          "[gpio][driver]") {
  board b;
  b.held_at_boot(0x40);  // a DIP switch already on
  b.cpu.run([&] { fw::gpio_init(&b.g, fw::board::gpio_base); });
  CHECK(b.io.read(fw::gpio_reg_tri, 4) == 0);
  CHECK(b.io.read(fw::gpio_reg_tri2, 4) == 0xFF);
  CHECK(b.io.read(fw::gpio_reg_ip_ier, 4) == fw::gpio_int_ch2);
  CHECK(b.io.read(fw::gpio_reg_gier, 4) == fw::gpio_gier_enable);
  CHECK(b.io.read(fw::gpio_reg_ip_isr, 4) == 0);
  CHECK(b.io.leds() == 0);
  CHECK(b.g.inputs == 0x40);
}

TEST_CASE("gpio LEDs show what gpio_set_leds wrote", "[gpio][driver]") {
  board b;
  b.cpu.run([&] {
    fw::gpio_init(&b.g, fw::board::gpio_base);
    fw::gpio_set_leds(&b.g, 0x5A);
    CHECK(b.io.leds() == 0x5A);
    fw::gpio_set_leds(&b.g, 0x81);
  });
  CHECK(b.io.leds() == 0x81);
  CHECK(b.g.leds == 0x81);
}

TEST_CASE("gpio reports each reset switch press once", "[gpio][driver]") {
  board b;
  b.cpu.run([&] {
    b.boot();
    CHECK_FALSE(fw::gpio_take_reset_press(&b.g));
    b.switches(0x01);  // pressed
    CHECK(fw::gpio_take_reset_press(&b.g));
    CHECK_FALSE(fw::gpio_take_reset_press(&b.g));  // once per press
    b.switches(0x00);                              // released: an interrupt, no press
    CHECK_FALSE(fw::gpio_take_reset_press(&b.g));
    b.switches(0x01);
    b.switches(0x00);
    b.switches(0x01);  // two presses before the application looks
    CHECK(fw::gpio_take_reset_press(&b.g));
    CHECK(fw::gpio_take_reset_press(&b.g));
    CHECK_FALSE(fw::gpio_take_reset_press(&b.g));
    CHECK(fw::gpio_read_inputs(&b.g) == 0x01);
  });
  CHECK(b.g.reset_presses == 3);
  CHECK(b.g.input_events == 5);
  CHECK(b.ic.stats.served[fw::board::irq_gpio] == 5);
  CHECK_FALSE(b.intc.irq().level());
}

TEST_CASE("gpio DIP switch changes and a switch held at boot are not presses", "[gpio][driver]") {
  board b;
  b.held_at_boot(0x01);  // the reset switch held while the board boots
  b.cpu.run([&] {
    b.boot();
    b.switches(0x03);  // a DIP switch flipped, reset switch still held
    b.switches(0xF3);
    CHECK_FALSE(fw::gpio_take_reset_press(&b.g));
    CHECK(fw::gpio_read_inputs(&b.g) == 0xF3);
    b.switches(0xF2);  // released
    b.switches(0xF3);  // pressed: now it counts
    CHECK(fw::gpio_take_reset_press(&b.g));
  });
  CHECK(b.g.reset_presses == 1);
  CHECK(b.g.inputs == 0xF3);
}
