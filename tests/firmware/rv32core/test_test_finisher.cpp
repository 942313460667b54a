// tests/firmware/rv32core: the SiFive test finisher with QEMU virt's semantics.
#include <catch2/catch.hpp>

#include "cpsdrive/board/board_bus.hpp"
#include "cpsdrive/board/test_finisher.hpp"

using namespace cpsdrive::board;

TEST_CASE("test finisher passes on 0x5555 and fails with the code of code << 16 | 0x3333", "[finisher]") {
  board_bus bus;
  test_finisher f;
  bus.map(test_finisher::qemu_virt_base, test_finisher::window, f);
  int calls = 0;
  f.on_finish([&](const test_finisher&) { ++calls; });
  CHECK(f.state() == test_finisher::status::running);
  std::uint32_t v = 1;
  REQUIRE(bus.read(test_finisher::qemu_virt_base, 4, &v));
  CHECK(v == 0u);
  bus.write(test_finisher::qemu_virt_base, 0x1234, 4);  // not a command: ignored, as QEMU does
  CHECK_FALSE(f.finished());
  CHECK(f.ignored_writes() == 1u);
  bus.advance_to(77);
  bus.write(test_finisher::qemu_virt_base, (42u << 16) | 0x3333u, 4);
  CHECK(f.state() == test_finisher::status::failed);
  CHECK(f.exit_code() == 42);
  CHECK_FALSE(f.passed());
  CHECK(f.when() == 77u);
  CHECK(calls == 1);
  bus.write(test_finisher::qemu_virt_base, 0x5555, 4);  // the machine has ended: later writes change nothing
  CHECK(f.state() == test_finisher::status::failed);
  f.reset();
  bus.write(test_finisher::qemu_virt_base, 0x5555, 4);
  CHECK(f.passed());
  CHECK(f.exit_code() == 0);
  CHECK(calls == 2);
}

TEST_CASE("test finisher records a reset request", "[finisher]") {
  test_finisher f;
  f.write(0, 0x7777, 4);
  CHECK(f.state() == test_finisher::status::reset_requested);
  CHECK(f.finished());
}
