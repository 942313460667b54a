// The SocketCAN back end on the build machine itself (cpsdrive/host/can/socketcan_bus.hpp): whether or
// not this kernel has CAN, opening an interface that is not there fails with a message naming the
// interface and the reason, never a crash; and the send call the back end uses by default never blocks.
// (The real SocketCAN tests run inside User-Mode Linux: test_socketcan.cpp.)
#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio/io_context.hpp>
#include <cerrno>
#include <chrono>
#include <future>
#include <system_error>
#include <utility>

#include "cpsdrive/host/can/socketcan_bus.hpp"

using namespace cpsdrive::host::can;

TEST_CASE("socketcan on this machine: a missing interface is named with the reason", "[can][socketcan]") {
  boost::asio::io_context io;
  socketcan_options o;
  o.interface = "nosuchcan0";
  std::string message;
  try {
    socketcan_bus bus(io, o);
  } catch (const std::system_error& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(message.find("CAN interface 'nosuchcan0': ") == 0);
  const bool no_can = message.find("this kernel has no CAN support") != std::string::npos;
  const bool no_iface = message.find("no such network interface") != std::string::npos;
  CHECK((no_can || no_iface));
}

TEST_CASE("socketcan: the default send returns EAGAIN on a full buffer instead of blocking",
          "[can][socketcan]") {
  // The bus's CAN socket is blocking (receive_for blocks in recvmsg), so its sends must say MSG_DONTWAIT
  // themselves, or async_send would block the event loop and its EAGAIN path would never run. Shown on
  // a blocking AF_UNIX datagram socket whose peer's queue is full (no CAN needed): a plain ::write
  // would block here for good.
  int sv[2];
  REQUIRE(::socketpair(AF_UNIX, SOCK_DGRAM, 0, sv) == 0);
  const char payload[16] = {};
  int queued = 0;
  while (::send(sv[0], payload, sizeof payload, MSG_DONTWAIT) == static_cast<ssize_t>(sizeof payload))
    ++queued;
  REQUIRE(errno == EAGAIN);
  REQUIRE(queued > 0);
  const socketcan_syscalls calls = socketcan_syscalls::standard();
  auto attempt = std::async(std::launch::async, [&] {
    const long n = calls.send(sv[0], payload, sizeof payload);
    return std::make_pair(n, errno);
  });
  // A generous bound, only so that a regression fails instead of hanging: a non-blocking call returns
  // at once on any machine.
  const bool returned = attempt.wait_for(std::chrono::seconds(30)) == std::future_status::ready;
  if (!returned) {
    char sink[16];
    while (attempt.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
      (void)::recv(sv[1], sink, sizeof sink, MSG_DONTWAIT);  // unblock the stuck send
    }
  }
  const auto [n, err] = attempt.get();
  ::close(sv[0]);
  ::close(sv[1]);
  REQUIRE(returned);
  CHECK(n == -1);
  CHECK(err == EAGAIN);
}
