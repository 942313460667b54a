// The quadrature encoder interface model alone: the register map, counting and direction, the
// index (once per revolution, both ways, latch, reset on index), velocity capture, phase errors
// (a glitch, a wheel faster than the sampling), x1 / x2 / x4, wrap, enable, reset, next_event.
#include <catch2/catch.hpp>
#include <cstdint>

#include "cpsdrive/board/qei_model.hpp"

namespace fw = cpsdrive::fw;
using cpsdrive::board::cycles;
using cpsdrive::board::never;
using cpsdrive::board::qei_model;

namespace {

constexpr cycles second = 100000000;  // fw::board::cpu_hz

struct rig {
  qei_model m{256};  // the vehicle's encoder: 256 lines, 1024 ticks per revolution
  void ctrl(std::uint32_t v) { m.write(fw::qei_reg_ctrl, v, 4); }
  std::uint32_t reg(std::uint32_t off) { return m.read(off, 4); }
  std::int32_t count() { return static_cast<std::int32_t>(reg(fw::qei_reg_count)); }
  std::int32_t revs() { return static_cast<std::int32_t>(reg(fw::qei_reg_index_count)); }
  std::uint32_t status() { return reg(fw::qei_reg_status); }
  void clear(std::uint32_t flags) { m.write(fw::qei_reg_status, flags, 4); }
  void at(cycles t) { m.advance_to(t); }
};

}  // namespace

TEST_CASE("qei model register map and reset values", "[qei][model]") {
  rig r;
  // The documented offsets (docs/firmware-qei-imu.md).
  CHECK(fw::qei_reg_ctrl == 0x00);
  CHECK(fw::qei_reg_status == 0x04);
  CHECK(fw::qei_reg_count == 0x08);
  CHECK(fw::qei_reg_index_count == 0x0C);
  CHECK(fw::qei_reg_index_latch == 0x10);
  CHECK(fw::qei_reg_capture_period == 0x14);
  CHECK(fw::qei_reg_velocity == 0x18);
  for (std::uint32_t off = 0; off < 0x40; off += 4) CHECK(r.reg(off) == 0);
  CHECK(r.m.ticks_per_rev() == 1024);
  CHECK_FALSE(r.m.irq().level());

  r.ctrl(0xFFFFFFFFu);
  CHECK(r.reg(fw::qei_reg_ctrl) == fw::qei_ctrl_writable);  // RST reads 0, reserved bits too
  r.m.write(fw::qei_reg_capture_period, 1234, 4);
  CHECK(r.reg(fw::qei_reg_capture_period) == 1234);
  // Read-only registers ignore writes; narrow writes are ignored and counted.
  r.m.write(fw::qei_reg_index_count, 7, 4);
  r.m.write(fw::qei_reg_velocity, 7, 4);
  CHECK(r.revs() == 0);
  CHECK(r.reg(fw::qei_reg_velocity) == 0);
  r.m.write(fw::qei_reg_count, 0x55, 1);
  CHECK(r.m.ignored_writes() == 1);
  CHECK(r.count() == 0);
  // A narrow read returns the addressed bytes.
  r.m.write(fw::qei_reg_count, 0x12345678u, 4);
  CHECK(r.m.read(fw::qei_reg_count + 1, 1) == 0x56);
  CHECK(r.m.read(fw::qei_reg_count + 2, 2) == 0x1234);

  r.m.reset();
  for (std::uint32_t off = 0; off < 0x20; off += 4) CHECK(r.reg(off) == 0);
}

TEST_CASE("qei model counts forward and backward with the direction bit", "[qei][model]") {
  rig r;
  r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_mode_x4);
  r.m.set_velocity(1024.0);  // one revolution per second
  r.at(second / 2);
  CHECK(r.m.position() == 512);
  CHECK(r.count() == 512);
  CHECK((r.status() & fw::qei_status_dir) != 0);

  r.m.set_velocity(-2048.0);
  r.at(second);
  CHECK(r.m.position() == -512);
  CHECK(r.count() == -512);
  CHECK((r.status() & fw::qei_status_dir) == 0);
  CHECK(r.revs() == -1);  // it left tick 0 (the index line) backward
}

TEST_CASE("qei model raises the index once per revolution", "[qei][model]") {
  rig r;
  r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_ie_idx);
  r.m.set_velocity(1024.0);
  for (int k = 1; k <= 3; ++k) {
    const cycles t = r.m.next_event();
    CHECK(t == static_cast<cycles>(k) * second);  // tick 1024 k is reached at exactly k seconds
    r.at(t - 1);
    CHECK((r.status() & fw::qei_status_idx) == 0);
    CHECK_FALSE(r.m.irq().level());
    r.at(t);
    CHECK((r.status() & fw::qei_status_idx) != 0);
    CHECK(r.m.irq().level());
    CHECK(r.revs() == k);
    // No further event is announced while the flag is pending (the line is already high).
    CHECK(r.m.next_event() == never);
    r.clear(fw::qei_status_idx);
    CHECK_FALSE(r.m.irq().level());
  }
  // Turning backward from 3072: the line is crossed on leaving tick 3072, one cycle later.
  r.m.set_velocity(-1024.0);
  CHECK(r.m.next_event() == 3 * second + 1);
  r.at(3 * second + 1);
  CHECK(r.revs() == 2);
  CHECK(r.m.position() == 3071);
  r.clear(fw::qei_status_idx);
  CHECK(r.m.next_event() == 4 * second + 1);  // leaving 2048
}

TEST_CASE("qei model index latch and reset on index", "[qei][model]") {
  SECTION("free-running count: the latch holds COUNT at the index line") {
    rig r;
    r.ctrl(fw::qei_ctrl_en);
    r.m.move_to(2500);
    CHECK(r.revs() == 2);
    CHECK(r.reg(fw::qei_reg_index_latch) == 2048);
    CHECK(r.count() == 2500);
    r.m.move_to(2000);  // backward over 2048: latched at the line, one revolution less
    CHECK(r.revs() == 1);
    CHECK(r.reg(fw::qei_reg_index_latch) == 2048);
    CHECK(r.count() == 2000);
  }
  SECTION("reset on index: COUNT is the position since the line, the latch a whole revolution") {
    rig r;
    r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_idxrst);
    r.m.move_to(1024 + 100);
    CHECK(r.count() == 100);
    CHECK(r.reg(fw::qei_reg_index_latch) == 1024);  // from 0 to the first line
    r.m.move_to(2048 + 5);
    CHECK(r.count() == 5);
    CHECK(r.reg(fw::qei_reg_index_latch) == 1024);  // one revolution, no count lost
    r.m.move_to(2047);                              // backward across the line at 2048
    CHECK(r.count() == -1);
    CHECK(r.reg(fw::qei_reg_index_latch) == 0);
    CHECK(r.revs() == 1);
  }
}

TEST_CASE("qei model velocity over a capture period equals the motion", "[qei][model]") {
  rig r;
  r.m.write(fw::qei_reg_capture_period, 1000000, 4);  // 10 ms
  r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_ie_cap);
  r.m.set_velocity(12800.0);  // 128 ticks per 10 ms
  CHECK(r.m.next_event() == 1000000);
  r.at(999999);
  CHECK((r.status() & fw::qei_status_cap) == 0);
  r.at(1000000);
  CHECK((r.status() & fw::qei_status_cap) != 0);
  CHECK(r.m.irq().level());
  CHECK(static_cast<std::int32_t>(r.reg(fw::qei_reg_velocity)) == 128);
  r.clear(fw::qei_status_cap);
  CHECK(r.m.next_event() == 2000000);

  // Latched per period: between captures VELOCITY holds; a software COUNT preset is not motion.
  r.at(2500000);
  CHECK(static_cast<std::int32_t>(r.reg(fw::qei_reg_velocity)) == 128);
  r.m.write(fw::qei_reg_count, 0x40000000u, 4);
  r.m.set_velocity(-6400.0);
  r.at(3000000);  // the period 20-30 ms: 64 forward, then 32 backward
  CHECK(static_cast<std::int32_t>(r.reg(fw::qei_reg_velocity)) == 64 - 32);
  r.at(4000000);
  CHECK(static_cast<std::int32_t>(r.reg(fw::qei_reg_velocity)) == -64);
  // In x2 the same motion is half the counts.
  r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_mode_x2);
  r.at(6000000);
  CHECK(static_cast<std::int32_t>(r.reg(fw::qei_reg_velocity)) == -32);
  // Period 0 stops the capture.
  r.m.write(fw::qei_reg_capture_period, 0, 4);
  r.clear(fw::qei_status_cap);
  r.at(9000000);
  CHECK((r.status() & fw::qei_status_cap) == 0);
}

TEST_CASE("qei model phase error bit from a glitch and its clearing", "[qei][model]") {
  rig r;
  r.m.inject_glitch();  // decoder off: nothing seen
  CHECK((r.status() & fw::qei_status_phe) == 0);
  r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_ie_phe);
  r.m.move_to(10);
  r.m.inject_glitch();
  CHECK((r.status() & fw::qei_status_phe) != 0);
  CHECK(r.m.irq().level());
  CHECK(r.count() == 10);  // a glitch counts nothing
  r.clear(0);              // writing 0 clears nothing
  r.clear(fw::qei_status_idx | fw::qei_status_cap);
  CHECK((r.status() & fw::qei_status_phe) != 0);
  r.clear(fw::qei_status_phe);
  CHECK((r.status() & fw::qei_status_phe) == 0);
  CHECK_FALSE(r.m.irq().level());
}

TEST_CASE("qei model loses counts when the wheel outruns the input sampling", "[qei][model]") {
  rig r;
  r.ctrl(fw::qei_ctrl_en | (15u << fw::qei_ctrl_sdiv_shift) |
         fw::qei_ctrl_ie_phe);  // one sample per 32768 cycles
  const double limit = r.m.max_ticks_per_second();
  CHECK(limit == Approx(1e8 / 32768.0));
  SECTION("below one tick per sample: every edge counted, no phase error") {
    r.m.set_velocity(0.9 * limit);
    r.at(3052 * 32768);  // a sample instant (between samples COUNT is the last sample's)
    CHECK(r.m.position() > 2700);
    CHECK(r.count() == r.m.position());
    CHECK((r.status() & fw::qei_status_phe) == 0);
  }
  SECTION("2.5 ticks per sample: phase errors and a count that does not follow the wheel") {
    r.m.set_velocity(2.5 * limit);
    CHECK(r.m.next_event() == 32768);  // the next sample may bring the phase error
    r.at(second / 2);
    CHECK((r.status() & fw::qei_status_phe) != 0);
    CHECK(r.m.irq().level());
    CHECK(r.m.position() > 3800);
    CHECK(r.count() < r.m.position() / 2);
    // Its index input still marks the revolutions.
    CHECK(r.revs() == r.m.position() / 1024);
  }
}

TEST_CASE("qei model x1 x2 x4 decoding", "[qei][model]") {
  struct mode_case {
    std::uint32_t bits;
    std::int32_t at_401, at_minus_3;
  };
  const mode_case cases[] = {{fw::qei_ctrl_mode_x4, 401, -3},
                             {fw::qei_ctrl_mode_x2, 201, -1},
                             {fw::qei_ctrl_mode_x1, 101, 0},
                             {3u << fw::qei_ctrl_mode_shift, 401, -3}};  // reserved: as x4
  for (const mode_case& c : cases) {
    rig r;
    r.ctrl(fw::qei_ctrl_en | c.bits);
    r.m.move_to(401);
    CHECK(r.count() == c.at_401);
    r.m.move_to(-3);
    CHECK(r.count() == c.at_minus_3);
  }
  // Edge by edge: x2 counts the A edges only (ticks 0->1 and 2->3 of each line).
  rig r;
  r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_mode_x2);
  const std::int32_t expected[] = {1, 1, 2, 2, 3, 3, 4, 4};
  for (int i = 0; i < 8; ++i) {
    r.m.move_to(i + 1);
    CHECK(r.count() == expected[i]);
  }
  // x1 does not drift when the wheel rocks over its counting edge.
  rig rock;
  rock.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_mode_x1);
  for (int i = 0; i < 5; ++i) {
    rock.m.move_to(1);
    CHECK(rock.count() == 1);
    rock.m.move_to(0);
    CHECK(rock.count() == 0);
  }
}

TEST_CASE("qei model COUNT wraps as a signed 32-bit counter", "[qei][model]") {
  rig r;
  r.ctrl(fw::qei_ctrl_en);
  r.m.write(fw::qei_reg_count, 0x7FFFFFFEu, 4);
  r.m.move_to(3);
  CHECK(r.reg(fw::qei_reg_count) == 0x80000001u);
  CHECK(r.count() == INT32_MIN + 1);
  r.m.move_to(-1);
  CHECK(r.reg(fw::qei_reg_count) == 0x7FFFFFFDu);
}

TEST_CASE("qei model decoder off ignores the wheel and resumes without phantom counts", "[qei][model]") {
  rig r;
  r.m.set_velocity(5000.0);
  r.at(second);  // off: 5000 ticks, 4 revolutions, none counted
  CHECK(r.m.position() == 5000);
  CHECK(r.count() == 0);
  CHECK(r.revs() == 0);
  CHECK(r.m.next_event() == never);
  r.ctrl(fw::qei_ctrl_en);
  CHECK(r.count() == 0);
  r.at(second + second / 100);  // +50 ticks
  CHECK(r.count() == 50);
}

TEST_CASE("qei model reset control clears the counts and reads back 0", "[qei][model]") {
  rig r;
  r.m.write(fw::qei_reg_capture_period, 1000, 4);
  r.ctrl(fw::qei_ctrl_en);
  r.m.move_to(3000);
  r.at(5000);
  REQUIRE(r.count() == 3000);
  REQUIRE(r.revs() == 2);
  r.ctrl(fw::qei_ctrl_en | fw::qei_ctrl_rst);
  CHECK(r.reg(fw::qei_reg_ctrl) == fw::qei_ctrl_en);
  CHECK(r.count() == 0);
  CHECK(r.revs() == 0);
  CHECK(r.reg(fw::qei_reg_index_latch) == 0);
  CHECK(r.reg(fw::qei_reg_velocity) == 0);
  CHECK(r.reg(fw::qei_reg_capture_period) == 1000);  // configuration stays
  r.m.move_to(3010);
  CHECK(r.count() == 10);  // counting goes on from 0 at the wheel's position
}
