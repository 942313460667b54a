// Tests of the in-process bus (cpsdrive/host/can/inproc_bus.hpp): bus time, arbitration, filters,
// overflow, and the receive loop that hands out the message set's frames.
#include <catch2/catch.hpp>

#include <boost/asio/io_context.hpp>
#include <string>
#include <vector>

#include "cpsdrive/host/can/inproc_bus.hpp"

using namespace cpsdrive::host::can;
using namespace std::chrono_literals;

TEST_CASE("worst-case frame lengths match the CAN arithmetic", "[can][inproc]") {
  // Classic standard frame, 8 data bytes: 111 bits nominal, 135 with worst-case stuffing (RECIPES).
  CHECK(worst_case_frame_bits(make_frame(0x100, {0, 0, 0, 0, 0, 0, 0, 0})).nominal_bits == 135);
  CHECK(worst_case_frame_bits(make_frame(0x100, {})).nominal_bits == 47 + 8);  // 34 + 13 + floor(33/4)
  CHECK(worst_case_frame_bits(make_frame(0x100, {0, 0, 0, 0, 0, 0, 0, 0}, true)).nominal_bits ==
        54 + 64 + 13 + (54 + 64 - 1) / 4);
  frame fd{};
  fd.fd = true;
  fd.brs = true;
  fd.len = 64;
  const frame_bit_counts c = worst_case_frame_bits(fd);
  CHECK(c.nominal_bits > 0);
  CHECK(c.data_bits > 512);
}

TEST_CASE("one 8-byte frame takes 270 us at 500 kbit/s and is stamped when it ends", "[can][inproc]") {
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto a = wire.attach("host");
  auto b = wire.attach("ecu");
  frame got{};
  bool sent = false;
  b->async_receive([&](const boost::system::error_code& ec, const frame& f) {
    REQUIRE_FALSE(ec);
    got = f;
  });
  a->async_send(make_frame(0x123, {1, 2, 3, 4, 5, 6, 7, 8}), [&](const boost::system::error_code& ec) {
    REQUIRE_FALSE(ec);
    sent = true;
  });
  io.run();
  CHECK(sent);
  CHECK(got.id == 0x123);
  CHECK(got.timestamp == 270us);
  CHECK(wire.now() == 270us);
  CHECK(a->stats().sent == 1);
  CHECK(b->stats().received == 1);
  CHECK(a->stats().received == 0);  // own frames are not received by default
}

TEST_CASE("frames queued together arbitrate by id, lowest first", "[can][inproc]") {
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto a = wire.attach("a");
  auto c = wire.attach("c");
  auto rx = wire.attach("rx");
  std::vector<std::uint32_t> order;
  std::vector<std::chrono::nanoseconds> stamps;
  receive_each(*rx, [&](const frame& f) {
    order.push_back(f.id);
    stamps.push_back(f.timestamp);
    return true;
  });
  a->async_send(make_frame(0x300, {}), {});
  c->async_send(make_frame(0x100, {}), {});
  a->async_send(make_frame(0x200, {}), {});
  io.run();
  REQUIRE(order == std::vector<std::uint32_t>{0x100, 0x200, 0x300});
  // 0-byte frames: 55 bits = 110 us each, back to back.
  CHECK(stamps[0] == 110us);
  CHECK(stamps[1] == 220us);
  CHECK(stamps[2] == 330us);
}

TEST_CASE("bus load of a frame set over a 20 ms window", "[can][inproc]") {
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto host = wire.attach("host");
  auto ecu = wire.attach("ecu");
  wire.reset_load();
  for (std::uint32_t id = 0x100; id < 0x106; ++id)
    host->async_send(make_frame(id, {0, 0, 0, 0, 0, 0, 0, 0}), {});
  ecu->async_send(make_frame(0x080, {0, 0, 0, 0, 0, 0, 0, 0}), {});
  io.run();
  wire.advance_to(20ms);
  const medium_stats s = wire.stats();
  CHECK(s.frames == 7);
  CHECK(s.bits == 7 * 135);
  CHECK(s.busy == 7 * 270us);
  CHECK(s.load == Approx(7 * 270e-6 / 20e-3));  // 9.45%
  wire.advance_to(10ms);                        // never backwards
  CHECK(wire.now() == 20ms);
}

TEST_CASE("filters, receive-own, overflow drops and malformed frames", "[can][inproc]") {
  boost::asio::io_context io;
  inproc_config cfg{};
  cfg.rx_queue_frames = 4;
  cfg.receive_own = true;
  inproc_medium wire(io, cfg);
  auto tx = wire.attach("tx");
  auto rx = wire.attach("rx");
  const filter only_0x2xx[] = {filter{0x200, 0x700}};
  rx->set_filters(only_0x2xx);
  for (std::uint32_t i = 0; i < 10; ++i) tx->async_send(make_frame(0x200 + i, {}), {});
  tx->async_send(make_frame(0x100, {}), {});
  boost::system::error_code bad_ec;
  frame bad = make_frame(0x100, {});
  bad.len = 9;
  tx->async_send(bad, [&](const boost::system::error_code& ec) { bad_ec = ec; });
  io.run();
  CHECK(rx->queued() == 4);  // the queue held 4 of the 10 that passed the filter
  CHECK(rx->stats().rx_dropped == 6);
  CHECK(tx->queued() == 4);  // receive_own: the sender got its own frames too (queue full)
  CHECK(bad_ec == make_error_code(bus_errc::malformed_frame));
  CHECK(tx->stats().malformed == 1);
  CHECK(tx->stats().sent == 11);
  io.restart();
  frame first{};
  rx->async_receive([&](const boost::system::error_code&, const frame& f) { first = f; });
  io.run();
  CHECK(first.id == 0x200);
}

TEST_CASE("cancel aborts a pending receive; a detached node stops receiving", "[can][inproc]") {
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto a = wire.attach("a");
  auto b = wire.attach("b");
  boost::system::error_code ec_seen;
  b->async_receive([&](const boost::system::error_code& ec, const frame&) { ec_seen = ec; });
  b->cancel();
  io.run();
  CHECK(ec_seen == boost::asio::error::operation_aborted);
  b.reset();
  io.restart();
  bool sent = false;
  a->async_send(make_frame(0x10, {}), [&](const boost::system::error_code& ec) { sent = !ec; });
  io.run();
  CHECK(sent);
}

TEST_CASE("receive_each hands frames on until told to stop, then reports done", "[can][inproc]") {
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto tx = wire.attach("tx");
  auto rx = wire.attach("rx");
  std::vector<std::uint32_t> ids;
  bool done = false;
  boost::system::error_code done_ec = make_error_code(bus_errc::closed);
  receive_each(
      *rx,
      [&](const frame& f) {
        ids.push_back(f.id);
        return ids.size() < 2;  // stop after the second frame
      },
      [&](const boost::system::error_code& ec) {
        done = true;
        done_ec = ec;
      });
  for (std::uint32_t id : {0x10U, 0x11U, 0x12U}) tx->async_send(make_frame(id, {}), {});
  io.run();
  CHECK(ids == std::vector<std::uint32_t>{0x10, 0x11});
  CHECK(done);
  CHECK_FALSE(done_ec);
  CHECK(rx->queued() == 1);  // the third frame waits for the next receiver
  // A cancelled loop reports operation_aborted.
  done = false;
  receive_each(
      *rx, [](const frame&) { return true; },
      [&](const boost::system::error_code& ec) {
        done = true;
        done_ec = ec;
      });
  io.restart();
  io.run();  // takes the queued frame, then waits
  rx->cancel();
  io.restart();
  io.run();
  CHECK(done);
  CHECK(done_ec == boost::asio::error::operation_aborted);
}

TEST_CASE("receive_each_message hands out the message set's frames and names the others", "[can][inproc]") {
  boost::asio::io_context io;
  inproc_medium wire(io);
  auto host = wire.attach("host");
  auto ecu = wire.attach("ecu");
  std::vector<cpsdrive::fw::can_frame> messages;
  std::vector<std::chrono::nanoseconds> stamps;
  std::vector<std::string> others;
  receive_each_message(
      *ecu,
      [&](const cpsdrive::fw::can_frame& f, std::chrono::nanoseconds t) {
        messages.push_back(f);
        stamps.push_back(t);
        return messages.size() + others.size() < 3;
      },
      [&](const frame&, const std::string& why) {
        others.push_back(why);
        return messages.size() + others.size() < 3;
      });
  host->async_send(make_frame(0x1ABCDE, {9}, true), {});  // extended id: not a message frame
  host->async_send(make_frame(0x110, {0xAA, 0x01, 0x7F}), {});
  frame fd{};
  fd.id = 0x111;
  fd.fd = true;
  fd.len = 12;
  host->async_send(fd, {});
  io.run();
  REQUIRE(messages.size() == 1);
  CHECK(messages[0].id == 0x110);
  CHECK(messages[0].dlc == 3);
  CHECK(messages[0].data[0] == 0xAA);
  CHECK(messages[0].data[2] == 0x7F);
  CHECK(stamps[0] > 0ns);  // the bus time its last bit left the wire
  REQUIRE(others.size() == 2);
  // (In arbitration order: the extended id's base 0x006 wins over 0x111.)
  CHECK(others[0] == "an extended-id frame");
  CHECK(others[1] == "a CAN FD frame");
}
