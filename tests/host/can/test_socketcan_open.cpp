// The SocketCAN back end on the build machine itself (host/can/socketcan_bus.hpp): whether or not this
// kernel has CAN, opening an interface that is not there fails with a message naming the interface and
// the reason, never a crash. (The real SocketCAN tests run inside User-Mode Linux: test_socketcan.cpp.)
#include <catch2/catch.hpp>

#include <boost/asio/io_context.hpp>
#include <system_error>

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
