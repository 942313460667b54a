// cpsdrive::host::hil the raw, step-shaped SocketCAN ping-pong (raw_step_ping_pong.hpp).
#include "cpsdrive/host/hil/raw_step_ping_pong.hpp"

#include "cpsdrive/host/can/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace cpsdrive::host::hil {
namespace {

constexpr canid_t first_sensor_id = 0x110, answer_id = 0x100;
constexpr int frames_per_step = 5;

std::int64_t realtime_ns() {
  return can::realtime_now().count();
}

struct raw_socket {
  int fd = -1;
  raw_socket(const std::string& iface, canid_t id, canid_t mask, bool timestamps) {
    fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) throw std::system_error(errno, std::generic_category(), "raw CAN socket on " + iface);
    const can_filter f{id, mask | CAN_EFF_FLAG | CAN_RTR_FLAG};
    ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &f, sizeof f);
    timeval tv{2, 0};  // a lost echo ends the run instead of hanging it
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    if (timestamps) {
      const int on = 1;
      ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(::if_nametoindex(iface.c_str()));
    if (addr.can_ifindex == 0 || ::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
      const int e = errno;
      ::close(fd);
      throw std::system_error(e, std::generic_category(), "raw CAN socket on " + iface);
    }
  }
  ~raw_socket() { ::close(fd); }
  raw_socket(const raw_socket&) = delete;
  raw_socket& operator=(const raw_socket&) = delete;
};

can_frame make(canid_t id, std::uint32_t n) {
  can_frame f{};
  f.can_id = id;
  f.len = 8;
  std::memcpy(f.data, &n, sizeof n);
  return f;
}

}  // namespace

std::vector<std::int64_t> raw_step_ping_pong(const std::string& interface, int round_trips, int warmup) {
  raw_socket host(interface, answer_id, CAN_SFF_MASK, true);
  const int total = warmup + round_trips;
  // The echo is a process of its own, as the ECU is: under User-Mode Linux a switch between two
  // address spaces costs more than one between two threads, and a HIL step pays it.
  const pid_t echo_pid = ::fork();
  if (echo_pid < 0) throw std::system_error(errno, std::generic_category(), "fork of the echo process");
  if (echo_pid == 0) {
    int rc = 0;
    try {
      raw_socket echo(interface, first_sensor_id, 0x7F8, false);  // 0x110..0x117
      const can_frame ready = make(answer_id, 0xFFFFFFFFu);
      if (::write(echo.fd, &ready, sizeof ready) != static_cast<ssize_t>(sizeof ready)) rc = 1;
      for (int i = 0; i < total && rc == 0; ++i) {
        can_frame in{};
        for (int k = 0; k < frames_per_step; ++k) {
          if (::read(echo.fd, &in, sizeof in) != static_cast<ssize_t>(sizeof in)) rc = 1;
        }
        std::uint32_t n = 0;
        std::memcpy(&n, in.data, sizeof n);
        const can_frame out = make(answer_id, n);
        if (::write(echo.fd, &out, sizeof out) != static_cast<ssize_t>(sizeof out)) rc = 1;
      }
    } catch (...) {
      rc = 1;
    }
    ::_exit(rc);
  }
  {  // the echo says it is listening before the first round trip
    can_frame ready{};
    if (::read(host.fd, &ready, sizeof ready) != static_cast<ssize_t>(sizeof ready)) {
      ::kill(echo_pid, SIGKILL);
      ::waitpid(echo_pid, nullptr, 0);
      throw std::runtime_error("raw step ping-pong on " + interface + ": the echo process did not start");
    }
  }
  std::vector<std::int64_t> samples;
  samples.reserve(static_cast<std::size_t>(round_trips));
  std::string failure;
  for (int i = 0; i < total && failure.empty(); ++i) {
    const std::int64_t t0 = realtime_ns();
    for (int k = 0; k < frames_per_step; ++k) {
      const can_frame out = make(first_sensor_id + static_cast<canid_t>(k), static_cast<std::uint32_t>(i));
      if (::write(host.fd, &out, sizeof out) != static_cast<ssize_t>(sizeof out))
        failure = std::strerror(errno);
    }
    can_frame in{};
    iovec iov{&in, sizeof in};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    if (::recvmsg(host.fd, &msg, 0) != static_cast<ssize_t>(sizeof in)) {
      failure = "no answer from the echo thread";
      break;
    }
    std::int64_t t1 = 0;
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMPNS) {
        timespec ts{};
        std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
        t1 = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
      }
    }
    if (t1 == 0) t1 = realtime_ns();
    if (i >= warmup) samples.push_back(t1 - t0);
  }
  if (!failure.empty()) ::kill(echo_pid, SIGKILL);
  ::waitpid(echo_pid, nullptr, 0);
  if (!failure.empty()) throw std::runtime_error("raw step ping-pong on " + interface + ": " + failure);
  return samples;
}

}  // namespace cpsdrive::host::hil
