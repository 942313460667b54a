#include "scr_test_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace cpsdrive::test {

scr_test_client::scr_test_client() {
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd_);
    throw std::runtime_error(std::string("bind: ") + std::strerror(errno));
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

scr_test_client::~scr_test_client() {
  ::close(fd_);
}

void scr_test_client::send(std::string_view bytes, std::uint16_t port) const {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  const auto n =
      ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  if (n != static_cast<ssize_t>(bytes.size())) {
    throw std::runtime_error(std::string("sendto: ") + std::strerror(errno));
  }
}

std::optional<std::string> scr_test_client::receive(std::chrono::milliseconds timeout) const {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
  std::string buf(65536, '\0');
  const auto n = ::recv(fd_, buf.data(), buf.size(), 0);
  if (n < 0) return std::nullopt;
  buf.resize(static_cast<std::size_t>(n));
  return buf;
}

void scr_test_client::drain() const {
  while (receive(std::chrono::milliseconds(0))) {
  }
}

double parsed_state::get(const std::string& name, std::size_t i) const {
  const auto it = values.find(name);
  if (it == values.end() || i >= it->second.size()) return -12345.0;  // a value no sensor has
  return it->second[i];
}

parsed_state parse_state(std::string_view text) {
  parsed_state out;
  out.ok = true;
  std::size_t pos = 0;
  while (pos < text.size()) {
    if (text[pos] != '(') {
      out.ok = false;
      break;
    }
    const std::size_t close = text.find(')', pos);
    if (close == std::string_view::npos) {
      out.ok = false;
      break;
    }
    std::istringstream group{std::string(text.substr(pos + 1, close - pos - 1))};
    std::string name;
    group >> name;
    std::vector<double> values;
    std::string word;
    while (group >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end != word.c_str() + word.size()) out.ok = false;
      values.push_back(v);
    }
    out.names.push_back(name);
    out.values[name] = values;
    pos = close + 1;
  }
  return out;
}

const std::vector<std::string>& scr_state_groups() {
  static const std::vector<std::string> groups{
      "angle",        "curLapTime", "damage", "distFromStart", "distRaced", "fuel",   "gear",  "lastLapTime",
      "opponents",    "racePos",    "rpm",    "speedX",        "speedY",    "speedZ", "track", "trackPos",
      "wheelSpinVel", "z",          "focus"};
  return groups;
}

}  // namespace cpsdrive::test
