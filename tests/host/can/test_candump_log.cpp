// Tests of candump -L logs (cpsdrive/host/can/candump_log.hpp).
#include <catch2/catch.hpp>

#include <sstream>
#include <variant>

#include "cpsdrive/host/can/candump_log.hpp"

using namespace cpsdrive::host::can;

namespace {

frame parse_ok(std::string_view text) {
  auto r = parse_frame(text);
  INFO(text);
  REQUIRE(std::holds_alternative<frame>(r));
  return std::get<frame>(r);
}

std::string parse_error(std::string_view text) {
  auto r = parse_frame(text);
  INFO(text);
  REQUIRE(std::holds_alternative<log_error>(r));
  return std::get<log_error>(r).message;
}

}  // namespace

TEST_CASE("cansend frame syntax parses as can-utils does", "[can][log]") {
  const frame a = parse_ok("123#DEADBEEF");
  CHECK(a.id == 0x123);
  CHECK_FALSE(a.extended);
  CHECK(a.len == 4);
  CHECK(a.data[0] == 0xDE);
  CHECK(a.data[3] == 0xEF);
  const frame b = parse_ok("1ABCDEF0#00.11.22");
  CHECK(b.extended);
  CHECK(b.id == 0x1ABCDEF0);
  CHECK(b.len == 3);
  CHECK(b.data[2] == 0x22);
  const frame r = parse_ok("7FF#R");
  CHECK(r.remote);
  CHECK(r.len == 0);
  CHECK(parse_ok("010#R4").len == 4);
  const frame fd = parse_ok("123##1" + std::string(24, 'A'));
  CHECK(fd.fd);
  CHECK(fd.brs);
  CHECK_FALSE(fd.esi);
  CHECK(fd.len == 12);
  const frame e = parse_ok("20000004#0004000000000000");
  CHECK(e.error);
  CHECK(e.id == 0x4);
  CHECK(parse_ok("5A1#").len == 0);
}

TEST_CASE("bad frame text is refused with the reason", "[can][log]") {
  CHECK(parse_error("123DEADBEEF").find("no '#'") == 0);
  CHECK(parse_error("12#00").find("must have 3 (standard) or 8 (extended) hex digits") != std::string::npos);
  CHECK(parse_error("G23#00").find("not hexadecimal") != std::string::npos);
  CHECK(parse_error("800#00").find("exceeds 0x7FF") != std::string::npos);
  CHECK(parse_error("123#ABC").find("odd number of hex digits") == 0);
  CHECK(parse_error("123#00112233445566778899").find("more than 8 data bytes") == 0);
  CHECK(parse_error("123##1001122334455667788").find("CAN FD length 9") == 0);
  CHECK(parse_error("123#R9").find("remote frame DLC") == 0);
  CHECK(parse_error("123##").find("without its flags digit") != std::string::npos);
}

TEST_CASE("an error quotes at most 48 characters of a huge bad line and says how long it was", "[can][log]") {
  const std::string huge = "123#" + std::string(10'000'000, 'Z');
  const std::string e = parse_error(huge);
  CHECK(e.size() < 200);
  CHECK(
      e ==
      "data 'ZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZ...' (10000000 characters) is not hexadecimal");
  const auto line = parse_log_line("(" + std::string(5'000'000, '1') + ".000000) vcan0 123#00");
  REQUIRE(std::holds_alternative<log_error>(line));
  CHECK(std::get<log_error>(line).message.size() < 200);
}

TEST_CASE("log lines round-trip in candump -L format", "[can][log]") {
  log_entry e{};
  e.time = std::chrono::seconds(1700000000) + std::chrono::microseconds(123456);
  e.interface = "vcan0";
  e.f = make_frame(0x0A5, {0x01, 0xFF});
  CHECK(format_log_line(e) == "(1700000000.123456) vcan0 0A5#01FF");
  e.f = make_frame(0x1F, {}, true);
  CHECK(format_log_line(e) == "(1700000000.123456) vcan0 0000001F#");
  frame fd{};
  fd.id = 0x321;
  fd.fd = true;
  fd.esi = true;
  fd.len = 16;
  for (std::uint8_t i = 0; i < 16; ++i) fd.data[i] = i;
  e.f = fd;
  const std::string line = format_log_line(e);
  CHECK(line == "(1700000000.123456) vcan0 321##2000102030405060708090A0B0C0D0E0F");
  auto back = parse_log_line(line);
  REQUIRE(std::holds_alternative<log_entry>(back));
  CHECK(std::get<log_entry>(back).f == fd);
  CHECK(std::get<log_entry>(back).time == e.time);
  CHECK(std::get<log_entry>(back).interface == "vcan0");
  frame rtr{};
  rtr.id = 0x7;
  rtr.remote = true;
  rtr.len = 2;
  CHECK(format_frame(rtr) == "007#R2");
}

TEST_CASE("read_log skips comments and names the first bad line", "[can][log]") {
  std::istringstream good(
      "# a comment\n(0000000001.000001) vcan0 123#01\n\n(0000000001.000500) can1 1FFFFFFF#0203\r\n");
  const parsed_log a = read_log(good);
  REQUIRE_FALSE(a.error.has_value());
  REQUIRE(a.entries.size() == 2);
  CHECK(a.entries[1].interface == "can1");
  CHECK(a.entries[1].f.extended);
  CHECK((a.entries[1].time - a.entries[0].time) == std::chrono::microseconds(499));
  std::istringstream bad("(0000000001.000001) vcan0 123#01\n(1.5) vcan0 123#01\n");
  const parsed_log b = read_log(bad);
  REQUIRE(b.error.has_value());
  CHECK(b.error->line == 2);
  CHECK(b.error->message.find("is not seconds.microseconds") != std::string::npos);
  CHECK(b.entries.size() == 1);
  std::istringstream missing("(0000000001.000001) vcan0\n");
  CHECK(read_log(missing).error->message.find("expected '<interface> <frame>'") == 0);
}

TEST_CASE("log_writer writes one flushed line per frame", "[can][log]") {
  std::ostringstream out;
  log_writer w(out);
  log_entry e{};
  e.interface = "vcan0";
  e.f = make_frame(0x100, {0xAA});
  w.write(e);
  w.write(e);
  CHECK(w.written() == 2);
  CHECK(out.str() == "(0000000000.000000) vcan0 100#AA\n(0000000000.000000) vcan0 100#AA\n");
}
