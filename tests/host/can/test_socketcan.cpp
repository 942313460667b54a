// Tests of the SocketCAN back end (cpsdrive/host/can/socketcan_bus.hpp) on real vcan interfaces. They
// need a kernel with CAN: CTest runs this program inside User-Mode Linux (label uml, tests/host/can/
// socketcan_in_uml.sh sets up vcan0 (classic), vcan1 (CAN FD, MTU 72) and vcan2 (taken down)).
#include <catch2/catch.hpp>

#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <functional>
#include <system_error>
#include <vector>

#include "cpsdrive/host/can/socketcan_bus.hpp"
#include "run_until.hpp"

using namespace cpsdrive::host::can;
using namespace std::chrono_literals;
namespace asio = boost::asio;

namespace {

socketcan_options on(const char* iface) {
  socketcan_options o;
  o.interface = iface;
  return o;
}

using cpsdrive::test::run_until;

// Send calls whose first `failures` attempts fail with `err` (counting every attempt in *attempts
// when given), then reach the kernel: a controller whose queue is full for a while.
socketcan_syscalls sends_failing_first(int failures, int err, int* attempts = nullptr) {
  socketcan_syscalls calls;
  calls.send = [failures, err, attempts](int fd, const void* buf, unsigned long len) mutable -> long {
    if (attempts != nullptr) ++*attempts;
    if (failures > 0) {
      --failures;
      errno = err;
      return -1;
    }
    return socketcan_syscalls::standard().send(fd, buf, len);
  };
  return calls;
}

// Collects every frame the bus receives into `out`.
void receive_frames(socketcan_bus& bus, std::vector<frame>& out) {
  receive_each(bus, [&out](const frame& f) {
    out.push_back(f);
    return true;
  });
}

std::string open_error(const socketcan_options& o) {
  asio::io_context io;
  try {
    socketcan_bus bus(io, o);
  } catch (const std::system_error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("socketcan: opening a missing interface or a classic one for FD says why", "[uml][socketcan]") {
  CHECK(open_error(on("nosuchcan0")).find("CAN interface 'nosuchcan0': no such network interface") == 0);
  CHECK(open_error(on("")).find("the name must have 1 to 15 characters") != std::string::npos);
  socketcan_options fd = on("vcan0");
  fd.fd = true;
  CHECK(open_error(fd).find("MTU 16 is not CAN FD's 72") != std::string::npos);
}

TEST_CASE("socketcan: classic, extended and remote frames cross vcan0 with kernel timestamps",
          "[uml][socketcan]") {
  asio::io_context io;
  socketcan_bus tx(io, on("vcan0"));
  socketcan_bus rx(io, on("vcan0"));
  std::vector<frame> got;
  receive_frames(rx, got);
  frame remote{};
  remote.id = 0x7FF;
  remote.remote = true;
  remote.len = 2;
  const auto before = std::chrono::system_clock::now().time_since_epoch();
  int sent = 0;
  for (const frame& f :
       {make_frame(0x123, {1, 2, 3, 4, 5, 6, 7, 8}), make_frame(0x1ABCDEF0, {0xAA}, true), remote}) {
    tx.async_send(f, [&](const boost::system::error_code& ec) {
      CHECK_FALSE(ec);
      ++sent;
    });
  }
  run_until(io, [&] { return got.size() == 3 && sent == 3; });
  const auto after = std::chrono::system_clock::now().time_since_epoch();
  CHECK(got[0] == make_frame(0x123, {1, 2, 3, 4, 5, 6, 7, 8}));
  CHECK(got[1] == make_frame(0x1ABCDEF0, {0xAA}, true));
  CHECK(got[2].remote);
  CHECK(got[2].id == 0x7FF);
  for (const frame& f : got) {
    CHECK(f.timestamp >= before - 1ms);
    CHECK(f.timestamp <= after + 1ms);
  }
  CHECK(got[0].timestamp <= got[1].timestamp);
  CHECK(tx.stats().sent == 3);
  CHECK(rx.stats().received == 3);
  CHECK(tx.stats().received == 0);  // own frames are not received by default
}

TEST_CASE("socketcan: CAN FD frames on an FD interface", "[uml][socketcan]") {
  asio::io_context io;
  socketcan_options o = on("vcan1");
  o.fd = true;
  socketcan_bus tx(io, o);
  socketcan_bus rx(io, o);
  std::vector<frame> got;
  receive_frames(rx, got);
  frame f{};
  f.id = 0x321;
  f.fd = true;
  f.brs = true;
  f.len = 64;
  for (std::uint8_t i = 0; i < 64; ++i) f.data[i] = static_cast<std::uint8_t>(i * 3);
  tx.async_send(f, {});
  tx.async_send(make_frame(0x100, {9}), {});  // classic frames still work on an FD socket
  run_until(io, [&] { return got.size() == 2; });
  CHECK(got[0] == f);
  CHECK(got[0].brs);
  CHECK_FALSE(got[1].fd);
  // An FD frame on a classic socket is refused before it reaches the kernel.
  socketcan_bus classic(io, on("vcan0"));
  boost::system::error_code ec;
  bool done = false;
  classic.async_send(f, [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  run_until(io, [&] { return done; });
  CHECK(ec == make_error_code(bus_errc::malformed_frame));
}

TEST_CASE("socketcan: kernel acceptance filters", "[uml][socketcan]") {
  asio::io_context io;
  socketcan_bus tx(io, on("vcan0"));
  socketcan_bus rx(io, on("vcan0"));
  const filter only_0x2xx[] = {filter{0x200, 0x700}};
  rx.set_filters(only_0x2xx);
  std::vector<frame> got;
  receive_frames(rx, got);
  for (std::uint32_t id : {0x100U, 0x200U, 0x2FFU, 0x300U, 0x201U}) tx.async_send(make_frame(id, {}), {});
  tx.async_send(make_frame(0x200, {}, true), {});  // extended 0x200: the kind must match
  run_until(io, [&] { return tx.stats().sent == 6 && got.size() >= 3; });
  io.run_for(50ms);
  REQUIRE(got.size() == 3);
  CHECK(got[0].id == 0x200);
  CHECK(got[1].id == 0x2FF);
  CHECK(got[2].id == 0x201);
}

TEST_CASE("socketcan: an injected bus-off error frame is counted and blocks sending until recovery",
          "[uml][socketcan]") {
  asio::io_context io;
  socketcan_options o = on("vcan0");
  o.deliver_error_frames = true;
  socketcan_bus rx(io, o);
  socketcan_bus peer(io, on("vcan0"));
  // Another process's raw socket writes an error frame, as a controller driver would report one.
  const int raw = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  REQUIRE(raw >= 0);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(::if_nametoindex("vcan0"));
  REQUIRE(::bind(raw, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  can_frame err{};
  err.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  err.can_dlc = CAN_ERR_DLC;
  REQUIRE(::write(raw, &err, sizeof err) == static_cast<ssize_t>(sizeof err));
  ::close(raw);
  std::vector<frame> got;
  receive_frames(rx, got);
  run_until(io, [&] { return !got.empty(); });
  CHECK(got[0].error);
  CHECK((got[0].id & CAN_ERR_BUSOFF) != 0);
  CHECK(rx.stats().error_frames == 1);
  CHECK(rx.stats().bus_off == 1);
  CHECK(rx.bus_off());
  boost::system::error_code ec;
  bool done = false;
  rx.async_send(make_frame(0x10, {}), [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  run_until(io, [&] { return done; });
  CHECK(ec == make_error_code(bus_errc::bus_off));
  // A data frame from the bus means the controller is back.
  peer.async_send(make_frame(0x11, {}), {});
  run_until(io, [&] { return got.size() == 2; });
  CHECK_FALSE(rx.bus_off());
}

TEST_CASE("socketcan: a flood beyond the receive buffer is counted by SO_RXQ_OVFL, frame for frame",
          "[uml][socketcan]") {
  asio::io_context io;
  socketcan_options small = on("vcan0");
  small.receive_buffer_bytes = 4096;
  socketcan_bus rx(io, small);
  socketcan_bus tx(io, on("vcan0"));
  constexpr int flood = 5000;
  for (int i = 0; i < flood; ++i) tx.async_send(make_frame(0x300, {static_cast<std::uint8_t>(i)}), {});
  run_until(
      io, [&] { return tx.stats().sent == flood; }, 5000ms);  // nobody reads rx meanwhile
  std::vector<frame> got;
  receive_frames(rx, got);
  io.restart();
  io.run_for(200ms);
  // The kernel stamps each queued frame with the socket's drop count at that moment: the frames
  // still queued predate the drops, so one more frame after the flood carries the final count.
  const std::size_t before_marker = got.size();
  tx.async_send(make_frame(0x301, {}), {});
  run_until(io, [&] { return got.size() == before_marker + 1; });
  INFO("received " << got.size() << ", dropped " << rx.stats().rx_dropped);
  CHECK(rx.stats().rx_dropped > 0);
  CHECK(got.size() + rx.stats().rx_dropped == static_cast<std::size_t>(flood) + 1);
}

TEST_CASE("socketcan: ENOBUFS is retried with backoff, then gives up with queue_full", "[uml][socketcan]") {
  asio::io_context io;
  socketcan_bus tx(io, on("vcan0"), sends_failing_first(3, ENOBUFS));
  socketcan_bus rx(io, on("vcan0"));
  std::vector<frame> got;
  receive_frames(rx, got);
  boost::system::error_code ec = make_error_code(bus_errc::closed);
  const auto start = std::chrono::steady_clock::now();
  tx.async_send(make_frame(0x42, {1}), [&](const boost::system::error_code& e) { ec = e; });
  run_until(io, [&] { return !got.empty(); });
  const auto took = std::chrono::steady_clock::now() - start;
  CHECK_FALSE(ec);
  CHECK(tx.stats().tx_retries == 3);
  CHECK(took >= 100us + 200us + 400us);  // the backoff doubled each time
  // A controller that stays full: max_send_retries, then queue_full and the next frame still goes.
  socketcan_syscalls always_full;
  always_full.send = [](int, const void*, unsigned long) -> long {
    errno = ENOBUFS;
    return -1;
  };
  socketcan_options quick = on("vcan0");
  quick.max_send_retries = 4;
  socketcan_bus stuck(io, quick, always_full);
  bool done = false;
  stuck.async_send(make_frame(0x43, {}), [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  run_until(io, [&] { return done; });
  CHECK(ec == make_error_code(bus_errc::queue_full));
  CHECK(stuck.stats().tx_retries == 4);
  CHECK(stuck.stats().tx_failed == 1);
}

TEST_CASE("socketcan: a closed interface fails sends with ENETDOWN, never hangs", "[uml][socketcan]") {
  asio::io_context io;
  socketcan_bus down(io, on("vcan2"));  // the harness script took vcan2 down after creating it
  boost::system::error_code ec;
  bool done = false;
  down.async_send(make_frame(0x10, {}), [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  run_until(io, [&] { return done; });
  CHECK(ec == boost::system::error_code(ENETDOWN, boost::system::system_category()));
  CHECK(down.stats().tx_failed == 1);
  frame bad = make_frame(0x10, {});
  bad.len = 9;
  done = false;
  down.async_send(bad, [&](const boost::system::error_code& e) {
    ec = e;
    done = true;
  });
  run_until(io, [&] { return done; });
  CHECK(ec == make_error_code(bus_errc::malformed_frame));
  CHECK(down.stats().malformed == 1);
}

TEST_CASE("socketcan: lockstep send_now and receive_for, with their deadline", "[uml][socketcan]") {
  asio::io_context io;
  socketcan_bus a(io, on("vcan0"));
  socketcan_bus b(io, on("vcan0"));
  boost::system::error_code ec;
  // Nothing on the bus: the deadline passes and says so.
  const auto start = std::chrono::steady_clock::now();
  CHECK_FALSE(b.receive_for(30ms, ec).has_value());
  CHECK(ec == boost::asio::error::timed_out);
  CHECK(std::chrono::steady_clock::now() - start >= 25ms);
  CHECK_FALSE(b.receive_for(0ms, ec).has_value());  // polls, never blocks forever
  CHECK(ec == boost::asio::error::timed_out);
  CHECK_FALSE(a.send_now(make_frame(0x55, {1, 2, 3})));
  const std::optional<frame> got = b.receive_for(500ms, ec);
  REQUIRE(got.has_value());
  CHECK_FALSE(ec);
  CHECK(*got == make_frame(0x55, {1, 2, 3}));
  CHECK(got->timestamp.count() > 0);
  frame bad = make_frame(0x55, {});
  bad.len = 9;
  CHECK(a.send_now(bad) == make_error_code(bus_errc::malformed_frame));
  CHECK(a.stats().sent == 1);
  CHECK(b.stats().received == 1);
}

TEST_CASE("socketcan: a full send buffer (EAGAIN) makes async_send wait on the event loop",
          "[uml][socketcan]") {
  // vcan never fills a socket's send buffer, so the send call reports it, as the kernel does for a
  // non-blocking send on a full buffer. The event loop must keep running meanwhile (a timer fires) and
  // the frame must go out once the socket is writable, without counting ENOBUFS retries.
  asio::io_context io;
  int calls_made = 0;
  socketcan_bus tx(io, on("vcan0"), sends_failing_first(2, EAGAIN, &calls_made));
  socketcan_bus rx(io, on("vcan0"));
  std::vector<frame> got;
  receive_frames(rx, got);
  bool timer_ran = false;
  asio::steady_timer timer(io);
  timer.expires_after(0ms);
  timer.async_wait([&](const boost::system::error_code&) { timer_ran = true; });
  boost::system::error_code ec = make_error_code(bus_errc::closed);
  tx.async_send(make_frame(0x44, {7}), [&](const boost::system::error_code& e) { ec = e; });
  run_until(io, [&] { return !got.empty() && timer_ran; });
  CHECK_FALSE(ec);
  CHECK(calls_made == 3);
  CHECK(tx.stats().tx_retries == 0);
  CHECK(tx.stats().sent == 1);
  CHECK(got.front() == make_frame(0x44, {7}));
}

TEST_CASE("socketcan: the message set's frames go straight to and from the kernel", "[uml][socketcan]") {
  asio::io_context io;
  socketcan_bus a(io, on("vcan0"));
  socketcan_bus b(io, on("vcan0"));
  boost::system::error_code ec;
  // An extended-id frame first: not a frame of the message set, skipped and counted.
  CHECK_FALSE(a.send_now(make_frame(0x1ABCDE, {1}, true)));
  cpsdrive::fw::can_frame out{};
  out.id = 0x110;
  out.dlc = 3;
  out.data[0] = 0xAA;
  out.data[1] = 0x01;
  out.data[2] = 0x7F;
  CHECK_FALSE(a.send_now(out));
  const std::optional<cpsdrive::fw::can_frame> in = b.receive_message_for(500ms, ec);
  REQUIRE(in.has_value());
  CHECK_FALSE(ec);
  CHECK(in->id == 0x110);
  CHECK(in->dlc == 3);
  CHECK(in->data[0] == 0xAA);
  CHECK(in->data[1] == 0x01);
  CHECK(in->data[2] == 0x7F);
  CHECK(b.stats().not_messages == 1);
  CHECK(b.stats().received == 1);
  CHECK_FALSE(b.receive_message_for(20ms, ec).has_value());
  CHECK(ec == boost::asio::error::timed_out);
  cpsdrive::fw::can_frame bad = out;
  bad.dlc = 9;
  CHECK(a.send_now(bad) == make_error_code(bus_errc::malformed_frame));
  bad = out;
  bad.id = 0x800;
  CHECK(a.send_now(bad) == make_error_code(bus_errc::malformed_frame));
}
