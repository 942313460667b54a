// The bridge between the board's CAN controller model and a host bus: two boards, each running the
// driver on its model, talking through an in-process bus; a host tool on the same bus; frames the
// board's wire cannot carry; the bridge going away. Pumped as board_can_bridge.hpp describes: each
// board runs for a slice, then the io_context carries the frames.
#include <boost/asio/io_context.hpp>
#include <catch2/catch.hpp>
#include <memory>
#include <vector>

#include "cpsdrive/host/can/board_can_bridge.hpp"
#include "cpsdrive/host/can/fw_frame.hpp"
#include "cpsdrive/host/can/inproc_bus.hpp"
#include "sja1000_bench.hpp"
#include "sja1000_board.hpp"

using namespace sja1000_test;
namespace fw = cpsdrive::fw;
namespace hc = cpsdrive::host::can;

namespace {

constexpr cpsdrive::board::cycles slice = 50'000;  // 0.5 ms of board time per turn

struct node {
  can_board board;
  std::unique_ptr<hc::inproc_node> port;
  std::unique_ptr<hc::board_can_bridge> bridge;
  node(hc::inproc_medium& medium, const char* name) : port(medium.attach(name)) {
    bridge = std::make_unique<hc::board_can_bridge>(board.can, *port);
  }
  std::vector<fw::can_frame> drain() {
    std::vector<fw::can_frame> got;
    fw::can_frame f{};
    while (board.receive(&f)) got.push_back(f);
    return got;
  }
};

void pump(boost::asio::io_context& io, std::vector<node*> nodes, int turns) {
  for (int i = 0; i < turns; ++i) {
    for (node* n : nodes) n->board.idle(slice);
    io.restart();
    io.poll();
  }
}

struct two_boards {
  boost::asio::io_context io;
  hc::inproc_medium medium{io};
  node a{medium, "board-a"};
  node b{medium, "board-b"};
  two_boards() {
    REQUIRE(a.board.init());
    REQUIRE(b.board.init());
    pump(io, {&a, &b}, 1);  // past the bus-free time after reset mode
  }
};

}  // namespace

TEST_CASE("two boards exchange frames intact through an in-process bus", "[sja1000][bridge]") {
  two_boards t;
  const std::vector<fw::can_frame> from_a = {make_frame(0x101, {1, 2, 3, 4, 5, 6, 7, 8}),
                                             make_frame(0x102, {}), make_frame(0x7FF, {0xFF, 0x00})};
  const std::vector<fw::can_frame> from_b = {make_frame(0x201, {0xAA}), make_frame(0x000, {9, 8, 7, 6, 5})};
  for (const auto& f : from_a) REQUIRE(t.a.board.send(f));
  for (const auto& f : from_b) REQUIRE(t.b.board.send(f));
  pump(t.io, {&t.a, &t.b}, 10);

  const auto at_b = t.b.drain();
  const auto at_a = t.a.drain();
  REQUIRE(at_b.size() == from_a.size());
  REQUIRE(at_a.size() == from_b.size());
  for (std::size_t i = 0; i < from_a.size(); ++i) CHECK(same_frame(at_b[i], from_a[i]));
  for (std::size_t i = 0; i < from_b.size(); ++i) CHECK(same_frame(at_a[i], from_b[i]));
  CHECK(t.a.bridge->stats().to_bus == 3);
  CHECK(t.a.bridge->stats().sent == 3);
  CHECK(t.a.bridge->stats().to_board == 2);
  CHECK(t.b.bridge->stats().to_board == 3);
  CHECK(t.medium.stats().frames == 5);
}

TEST_CASE("the bridge is deterministic under the alternating pump", "[sja1000][bridge]") {
  std::vector<cpsdrive::board::cycles> times;
  std::vector<std::chrono::nanoseconds> bus_times;
  for (int run = 0; run < 2; ++run) {
    two_boards t;
    for (std::uint32_t i = 0; i < 6; ++i) {
      REQUIRE(t.a.board.send(make_frame(0x300 + i, {static_cast<std::uint8_t>(i)})));
      REQUIRE(t.b.board.send(make_frame(0x400 + i, {static_cast<std::uint8_t>(i), 1})));
    }
    pump(t.io, {&t.a, &t.b}, 10);
    times.push_back(t.a.bridge->stats().last_transmit);
    times.push_back(t.b.bridge->stats().last_transmit);
    bus_times.push_back(t.medium.now());
    CHECK(t.a.drain().size() == 6);
    CHECK(t.b.drain().size() == 6);
  }
  CHECK(times[0] == times[2]);
  CHECK(times[1] == times[3]);
  CHECK(bus_times[0] == bus_times[1]);
}

TEST_CASE("a host tool and a board talk through the bridge", "[sja1000][bridge]") {
  boost::asio::io_context io;
  hc::inproc_medium medium{io};
  node board{medium, "board"};
  auto tool = medium.attach("tool");
  REQUIRE(board.board.init());
  pump(io, {&board}, 1);

  std::vector<hc::frame> heard;
  hc::receive_each(*tool, [&](const hc::frame& f) {
    heard.push_back(f);
    return true;
  });
  tool->async_send(hc::make_frame(0x0A5, {0xCA, 0xFE}), {});
  REQUIRE(board.board.send(make_frame(0x1B0, {1, 2, 3})));
  pump(io, {&board}, 4);

  const auto got = board.drain();
  REQUIRE(got.size() == 1);
  CHECK(same_frame(got[0], make_frame(0x0A5, {0xCA, 0xFE})));
  REQUIRE(heard.size() == 1);
  CHECK(heard[0] == hc::make_frame(0x1B0, {1, 2, 3}));

  // Frames the board's wire type cannot carry are counted, not delivered.
  tool->async_send(hc::make_frame(0x12345, {1}, true), {});
  hc::frame remote = hc::make_frame(0x55, {});
  remote.remote = true;
  remote.len = 2;
  tool->async_send(remote, {});
  pump(io, {&board}, 2);
  CHECK(board.bridge->stats().not_deliverable == 2);
  CHECK(board.drain().empty());
  tool->cancel();
  io.restart();
  io.poll();
}

TEST_CASE("a destroyed bridge leaves the model and the bus alone", "[sja1000][bridge]") {
  boost::asio::io_context io;
  hc::inproc_medium medium{io};
  node board{medium, "board"};
  auto tool = medium.attach("tool");
  REQUIRE(board.board.init());
  pump(io, {&board}, 1);
  board.bridge.reset();  // its receive is cancelled; the aborted handler runs below
  io.restart();
  io.poll();

  std::vector<hc::frame> heard;
  hc::receive_each(*tool, [&](const hc::frame& f) {
    heard.push_back(f);
    return true;
  });
  tool->async_send(hc::make_frame(0x0A5, {1}), {});
  REQUIRE(board.board.send(make_frame(0x1B0, {1})));
  pump(io, {&board}, 4);
  CHECK(heard.empty());                             // the model has no wire any more
  CHECK(board.board.can.stats().frames_sent == 1);  // though it still transmitted
  CHECK(board.drain().empty());
  tool->cancel();
  io.restart();
  io.poll();
}
