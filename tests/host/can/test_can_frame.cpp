// Tests of host CAN frames (cpsdrive/host/can/can_frame.hpp) and filters (bus.hpp).
#include <catch2/catch.hpp>

#include "cpsdrive/host/can/bus.hpp"
#include "cpsdrive/host/can/can_frame.hpp"

using namespace cpsdrive::host::can;

TEST_CASE("frame_problem names what makes a frame unsendable", "[can][frame]") {
  CHECK_FALSE(frame_problem(make_frame(0x7FF, {1, 2, 3})).has_value());
  CHECK(frame_problem(make_frame(0x800, {})).value() == "id 0x800 does not fit 11 bits");
  CHECK_FALSE(frame_problem(make_frame(0x1FFFFFFF, {}, true)).has_value());
  CHECK(frame_problem(make_frame(0x20000000, {}, true)).value() == "id 0x20000000 does not fit 29 bits");
  frame f = make_frame(0x10, {1, 2, 3, 4, 5, 6, 7, 8});
  f.len = 9;
  CHECK(frame_problem(f).value() == "classic CAN length 9 > 8");
  f.fd = true;
  CHECK(frame_problem(f).value().find("CAN FD length 9 is not one of") == 0);
  f.len = 12;
  CHECK_FALSE(frame_problem(f).has_value());
  f.remote = true;
  CHECK(frame_problem(f).value() == "CAN FD has no remote frames");
  frame e{};
  e.error = true;
  CHECK(frame_problem(e).has_value());
}

TEST_CASE("FD lengths and their DLC codes", "[can][frame]") {
  CHECK(is_valid_fd_len(0));
  CHECK(is_valid_fd_len(8));
  CHECK_FALSE(is_valid_fd_len(9));
  CHECK(is_valid_fd_len(48));
  CHECK_FALSE(is_valid_fd_len(63));
  CHECK(dlc_of_len(8) == 8);
  CHECK(dlc_of_len(12) == 9);
  CHECK(dlc_of_len(32) == 13);
  CHECK(dlc_of_len(64) == 15);
}

TEST_CASE("filters follow CAN_RAW_FILTER semantics", "[can][frame]") {
  const filter exact{0x123, 0x7FF};
  CHECK(passes(exact, make_frame(0x123, {})));
  CHECK_FALSE(passes(exact, make_frame(0x124, {})));
  CHECK_FALSE(passes(exact, make_frame(0x123, {}, true)));  // kind must match
  const filter range{0x100, 0x700};                         // 0x100..0x1FF
  CHECK(passes(range, make_frame(0x1AB, {})));
  CHECK_FALSE(passes(range, make_frame(0x2AB, {})));
  filter not_123 = exact;
  not_123.invert = true;
  CHECK(passes(not_123, make_frame(0x124, {})));
  const filter both[] = {exact, filter{0x200, 0x7FF}};
  CHECK(passes_any(both, make_frame(0x200, {})));
  CHECK_FALSE(passes_any(both, make_frame(0x201, {})));
  CHECK(passes_any({}, make_frame(0x201, {})));
}
