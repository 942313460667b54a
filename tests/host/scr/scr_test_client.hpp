// A minimal SCR client for the tests: a plain POSIX UDP socket on 127.0.0.1 (independent of the
// server's Boost.Asio code), and a state-message parser written from the protocol description
// (independent of the codec, which has no state parser).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cpsdrive::test {

class scr_test_client {
 public:
  scr_test_client();  // binds 127.0.0.1 on an ephemeral port; throws std::runtime_error on failure
  ~scr_test_client();
  scr_test_client(const scr_test_client&) = delete;
  scr_test_client& operator=(const scr_test_client&) = delete;

  // Sends exactly these bytes (no NUL added) to 127.0.0.1:port.
  void send(std::string_view bytes, std::uint16_t port) const;
  // The next datagram (all its bytes, including a NUL), or nothing within the timeout.
  std::optional<std::string> receive(std::chrono::milliseconds timeout) const;
  // Drops every datagram already queued.
  void drain() const;
  std::uint16_t port() const { return port_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

// `(name v1 v2 ...)(name ...)...`: group names in order and their values as numbers.
struct parsed_state {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> values;
  bool ok = false;  // every group was well formed and every value a number
  double get(const std::string& name, std::size_t i = 0) const;
};
parsed_state parse_state(std::string_view text);

// The 19 group names of a state message, in wire order.
const std::vector<std::string>& scr_state_groups();

}  // namespace cpsdrive::test
