// Tests of candump-log replay and recording on the in-process bus (cpsdrive/host/can/log_replay.hpp).
#include <catch2/catch.hpp>

#include <boost/asio/io_context.hpp>
#include <sstream>

#include "cpsdrive/host/can/inproc_bus.hpp"
#include "cpsdrive/host/can/log_replay.hpp"
#include "run_until.hpp"

using namespace cpsdrive::host::can;
using namespace std::chrono_literals;
using cpsdrive::test::run_until;

TEST_CASE("a recorded log replays onto a bus frame for frame", "[can][log]") {
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto sender = wire.attach("sender");
  auto tap = wire.attach("tap");
  std::ostringstream text;
  log_writer writer(text);
  bus_recorder recorder(*tap, writer, "vcan0");
  recorder.start();
  frame fd{};
  fd.id = 0x155;
  fd.fd = true;
  fd.len = 12;
  fd.data[11] = 0x5A;
  const std::vector<frame> sent{make_frame(0x100, {1, 2}), make_frame(0x1FFFF, {3}, true), fd};
  for (const frame& f : sent) sender->async_send(f, {});
  run_until(io, [&] { return recorder.recorded() == 3; });

  std::istringstream in(text.str());
  const parsed_log log = read_log(in);
  REQUIRE_FALSE(log.error.has_value());
  REQUIRE(log.entries.size() == 3);
  CHECK(log.entries[0].interface == "vcan0");

  boost::asio::io_context io2;
  inproc_medium wire2(io2);
  auto player = wire2.attach("player");
  auto rx = wire2.attach("rx");
  std::vector<frame> got;
  receive_each(*rx, [&](const frame& f) {
    got.push_back(f);
    return true;
  });
  log_replayer replay(io2, *player, log.entries, replay_options{0.0, "vcan0"});
  std::size_t replayed = 0;
  replay.start([&](const boost::system::error_code& ec, std::size_t n) {
    CHECK_FALSE(ec);
    replayed = n;
  });
  run_until(io2, [&] { return replayed == 3 && got.size() == 3; });
  REQUIRE(got.size() == 3);
  // Recorded in arbitration order: the extended id's base (0x1FFFF >> 18 = 0) beats 0x100.
  CHECK(log.entries[0].f == sent[1]);
  CHECK(log.entries[1].f == sent[0]);
  CHECK(log.entries[2].f == sent[2]);
  for (std::size_t i = 0; i < 3; ++i) {
    INFO(format_frame(got[i]) << " vs " << format_frame(log.entries[i].f));
    CHECK(got[i] == log.entries[i].f);
  }
}

TEST_CASE("replay keeps the log's timing scaled by the speed and filters by interface", "[can][log]") {
  std::istringstream in(
      "(0000000010.000000) vcan0 100#01\n(0000000010.040000) vcan1 200#02\n(0000000010.080000) vcan0 "
      "101#03\n");
  const parsed_log log = read_log(in);
  REQUIRE(log.entries.size() == 3);
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto player = wire.attach("player");
  std::size_t replayed = 0;
  log_replayer replay(io, *player, log.entries, replay_options{2.0, "vcan0"});  // 80 ms of log in 40 ms
  const auto start = std::chrono::steady_clock::now();
  replay.start([&](const boost::system::error_code&, std::size_t n) { replayed = n; });
  io.run();
  const auto took = std::chrono::steady_clock::now() - start;
  CHECK(replayed == 2);
  CHECK(took >= 40ms);
  CHECK_THROWS_AS(log_replayer(io, *player, {}, replay_options{-1.0, ""}), std::invalid_argument);
}
