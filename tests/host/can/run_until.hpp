// Test helper: runs an io_context until a condition holds. The wall-clock limit only turns a hang into
// a failure; it is far beyond what any machine needs, so no verdict depends on the machine's speed.
#pragma once

#include <catch2/catch.hpp>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <functional>

namespace cpsdrive::test {

inline void run_until(boost::asio::io_context& io, const std::function<bool()>& done,
                      std::chrono::milliseconds limit = std::chrono::seconds(30)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  io.restart();
  while (!done() && std::chrono::steady_clock::now() < end) {
    io.run_for(std::chrono::milliseconds(5));
    io.restart();
  }
  REQUIRE(done());
}

}  // namespace cpsdrive::test
