// The emulated board's core: address decoding and bus errors, memories, board time and events, and
// the hosted processor's interrupt delivery (between register accesses, never while disabled or
// inside the handler, on re-enable, on wait for interrupt).
#include <catch2/catch.hpp>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/hosted_cpu.hpp"
#include "cpsdrive/board/memory_region.hpp"
#include "cpsdrive/fw/hal/cpu.h"
#include "cpsdrive/fw/hal/mmio.h"

using namespace cpsdrive::board;
namespace hal = cpsdrive::fw::hal;

namespace {

// A register block whose interrupt line rises at a set time and falls when register 0 is read.
class alarm_block final : public peripheral {
 public:
  const char* name() const override { return "alarm"; }
  std::uint32_t read(std::uint32_t offset, unsigned) override {
    ++reads;
    if (offset == 0) line.set(false);
    return offset == 4 ? static_cast<std::uint32_t>(now_) : 0x5A;
  }
  void write(std::uint32_t offset, std::uint32_t value, unsigned) override {
    if (offset == 0) at = now_ + value;
  }
  void advance_to(cycles now) override {
    now_ = now;
    if (at != never && now_ >= at) {
      line.set(true);
      at = never;
    }
  }
  cycles next_event() const override { return at; }
  irq_line line;
  cycles at = never;
  int reads = 0;
};

}  // namespace

TEST_CASE("board bus decodes addresses and records bus errors", "[firmware][board]") {
  board_bus bus;
  memory_region ram("ram", 256, false);
  memory_region rom("rom", 256, true);
  bus.map(0x1000, 256, ram);
  bus.map(0x2000, 256, rom);
  CHECK_THROWS_WITH(bus.map(0x10F0, 32, rom), Catch::Contains("overlaps ram"));
  CHECK_THROWS_AS(bus.map(0xFFFFFF00u, 0x200, rom), std::invalid_argument);
  REQUIRE(bus.write(0x1004, 0xA1B2C3D4u, 4));
  std::uint32_t v = 0;
  REQUIRE(bus.read(0x1005, 2, &v));
  CHECK(v == 0xB2C3);              // little-endian
  CHECK(bus.write(0x2000, 1, 4));  // ROM: the write is refused by the memory, not the bus
  CHECK(bus.errors().empty());
  CHECK(rom.refused_writes() == 1);
  CHECK_FALSE(bus.read(0x3000, 4, &v));  // nothing mapped
  CHECK(v == 0);
  CHECK_FALSE(bus.read(0x10FE, 4, &v));  // crosses the end of the RAM window
  REQUIRE(bus.errors().size() == 2);
  CHECK(bus.errors()[0].addr == 0x3000);
  CHECK_FALSE(bus.errors()[0].write);
  const std::vector<std::uint8_t> big(300, 1);
  CHECK_THROWS_WITH(ram.load(0, big), Catch::Contains("do not fit"));
}

TEST_CASE("board time advances models and reports the next event", "[firmware][board]") {
  board_bus bus;
  alarm_block a;
  bus.map(0x4000, 16, a);
  CHECK(bus.next_event() == never);
  REQUIRE(bus.write(0x4000, 500, 4));
  CHECK(bus.next_event() == 500);
  bus.advance_to(499);
  CHECK_FALSE(a.line.level());
  bus.advance_to(500);
  CHECK(a.line.level());
  CHECK(bus.next_event() == never);
  std::uint32_t t = 0;
  REQUIRE(bus.read(0x4004, 4, &t));
  CHECK(t == 500);
}

TEST_CASE("hosted processor takes interrupts between accesses only when enabled", "[firmware][board]") {
  board_bus bus;
  alarm_block a;
  bus.map(0x4000, 16, a);
  hosted_cpu cpu(bus, 4);
  cpu.connect_irq(&a.line);
  int handled = 0;
  bool nested = false, inside = false;
  cpu.set_interrupt_handler([&] {
    if (inside) nested = true;
    inside = true;
    ++handled;
    (void)hal::read32(0x4000);  // clears the source; no nested entry while inside
    inside = false;
  });
  cpu.run([&] {
    hal::write32(0x4000, 10);  // alarm_block in 10 cycles
    CHECK_FALSE(cpu.interrupts_enabled());
    for (int i = 0; i < 5; ++i) (void)hal::read32(0x4004);  // 20 cycles: line high, interrupts off
    CHECK(a.line.level());
    CHECK(handled == 0);
    const std::uint32_t s = hal::irq_save_disable();
    hal::irq_restore(s | 8u);  // enabling with the line high takes the interrupt at once
    CHECK(handled == 1);
    CHECK_FALSE(a.line.level());
    // A critical section defers it to the restore.
    hal::write32(0x4000, 8);
    const std::uint32_t s2 = hal::irq_save_disable();
    for (int i = 0; i < 4; ++i) (void)hal::read32(0x4004);
    CHECK(handled == 1);
    hal::irq_restore(s2);
    CHECK(handled == 2);
    // Wait for interrupt sleeps until the model's event.
    hal::write32(0x4000, 100000);
    const cycles before = bus.now();
    while (handled < 3) hal::wait_for_interrupt();
    CHECK(bus.now() - before >= 100000);
    CHECK(bus.now() - before <= 100000 + 8);
  });
  CHECK_FALSE(nested);
  CHECK(cpu.interrupts_taken() == 3);
  CHECK(cpu.bus_errors() == 0);
}

TEST_CASE("hosted processor counts firmware accesses to unmapped addresses", "[firmware][board]") {
  board_bus bus;
  hosted_cpu cpu(bus);
  cpu.run([&] {
    CHECK(hal::read32(0x12345678u) == 0);
    hal::write8(0x12345678u, 1);
  });
  CHECK(cpu.bus_errors() == 2);
  CHECK(bus.errors().size() == 2);
  CHECK(bus.errors()[1].write);
}
