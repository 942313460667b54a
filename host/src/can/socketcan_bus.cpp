// cpsdrive::host::can SocketCAN back end (host/include/cpsdrive/host/can/socketcan_bus.hpp).
#include "cpsdrive/host/can/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <system_error>

namespace cpsdrive::host::can {

std::chrono::nanoseconds realtime_now() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

namespace asio = boost::asio;

namespace {

[[noreturn]] void fail(int err, const std::string& iface, const std::string& what) {
  throw std::system_error(err, std::generic_category(), "CAN interface '" + iface + "': " + what);
}

void set_option(int fd, int level, int name, const void* value, socklen_t size, const std::string& iface,
                const char* what) {
  if (::setsockopt(fd, level, name, value, size) != 0) fail(errno, iface, std::string("setsockopt ") + what);
}

void to_kernel(const frame& f, canfd_frame& k, std::size_t& size) {
  std::memset(&k, 0, sizeof k);
  k.can_id = f.id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  if (f.extended) k.can_id |= CAN_EFF_FLAG;
  if (f.remote) k.can_id |= CAN_RTR_FLAG;
  k.len = f.len;
  std::memcpy(k.data, f.data.data(), std::min<std::size_t>(f.len, CANFD_MAX_DLEN));
  if (f.fd) {
    k.flags = static_cast<__u8>((f.brs ? CANFD_BRS : 0) | (f.esi ? CANFD_ESI : 0));
    size = CANFD_MTU;
  } else {
    size = CAN_MTU;  // struct can_frame: the same first 16 bytes (can_dlc == len)
  }
}

frame from_kernel(const canfd_frame& k, bool is_fd) {
  frame f{};
  f.extended = (k.can_id & CAN_EFF_FLAG) != 0;
  f.remote = (k.can_id & CAN_RTR_FLAG) != 0;
  f.error = (k.can_id & CAN_ERR_FLAG) != 0;
  f.id = k.can_id & (f.error ? CAN_ERR_MASK : (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK));
  if (f.error) f.extended = false;
  f.fd = is_fd;
  if (is_fd) {
    f.brs = (k.flags & CANFD_BRS) != 0;
    f.esi = (k.flags & CANFD_ESI) != 0;
  }
  f.len = std::min<std::uint8_t>(k.len, is_fd ? CANFD_MAX_DLEN : CAN_MAX_DLEN);
  std::memcpy(f.data.data(), k.data, f.len);
  return f;
}

}  // namespace

socketcan_syscalls socketcan_syscalls::standard() {
  socketcan_syscalls calls;
  calls.send = [](int fd, const void* buf, unsigned long len) -> long {
    return ::send(fd, buf, len, MSG_DONTWAIT);
  };
  return calls;
}

socketcan_bus::socketcan_bus(asio::io_context& io, socketcan_options options, socketcan_syscalls calls)
    : io_(io), options_(std::move(options)), calls_(std::move(calls)), descriptor_(io), backoff_timer_(io) {
  const std::string& iface = options_.interface;
  if (!calls_.send) calls_ = socketcan_syscalls::standard();
  if (iface.empty() || iface.size() >= IFNAMSIZ) {
    fail(EINVAL, iface, "the name must have 1 to " + std::to_string(IFNAMSIZ - 1) + " characters");
  }
  // A blocking socket: the asynchronous paths pass MSG_DONTWAIT themselves, receive_for blocks in
  // recvmsg with SO_RCVTIMEO (one system call per frame).
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    const int err = errno;
    fail(err, iface,
         err == EAFNOSUPPORT ? "this kernel has no CAN support (socket(PF_CAN, SOCK_RAW, CAN_RAW) failed; "
                               "inside User-Mode Linux load can and can-raw)"
                             : "socket(PF_CAN, SOCK_RAW, CAN_RAW) failed");
  }
  try {
    const unsigned index = ::if_nametoindex(iface.c_str());
    if (index == 0) fail(errno == 0 ? ENODEV : errno, iface, "no such network interface");
    if (options_.fd) {
      ifreq ifr{};
      std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
      if (::ioctl(fd_, SIOCGIFMTU, &ifr) != 0) fail(errno, iface, "cannot read its MTU");
      if (ifr.ifr_mtu != static_cast<int>(CANFD_MTU)) {
        fail(EPROTONOSUPPORT, iface,
             "MTU " + std::to_string(ifr.ifr_mtu) + " is not CAN FD's 72 (ip link set " + iface + " mtu 72)");
      }
      const int on = 1;
      set_option(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on, iface, "CAN_RAW_FD_FRAMES");
    }
    const int own = options_.receive_own ? 1 : 0;
    set_option(fd_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own, iface, "CAN_RAW_RECV_OWN_MSGS");
    const int loop = options_.loopback ? 1 : 0;
    set_option(fd_, SOL_CAN_RAW, CAN_RAW_LOOPBACK, &loop, sizeof loop, iface, "CAN_RAW_LOOPBACK");
    const can_err_mask_t errors = CAN_ERR_MASK;  // every error class: counted, delivered on request
    set_option(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors, iface, "CAN_RAW_ERR_FILTER");
    const int on = 1;
    set_option(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on, iface, "SO_TIMESTAMPNS");
    set_option(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on, iface, "SO_RXQ_OVFL");
    if (options_.receive_buffer_bytes > 0) {
      set_option(fd_, SOL_SOCKET, SO_RCVBUF, &options_.receive_buffer_bytes,
                 sizeof options_.receive_buffer_bytes, iface, "SO_RCVBUF");
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(index);
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0)
      fail(errno, iface, "bind failed");
    descriptor_.assign(fd_);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

socketcan_bus::~socketcan_bus() {
  *alive_ = false;
  boost::system::error_code ignored;
  backoff_timer_.cancel();
  descriptor_.close(ignored);
}

void socketcan_bus::set_filters(std::span<const filter> filters) {
  std::vector<can_filter> k;
  for (const filter& f : filters) {
    can_filter c{};
    c.can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0U) | (f.invert ? CAN_INV_FILTER : 0U);
    c.can_mask = f.mask | (f.match_kind ? CAN_EFF_FLAG : 0U);
    k.push_back(c);
  }
  if (k.empty()) k.push_back(can_filter{0, 0});  // the default: everything
  set_option(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, k.data(),
             static_cast<socklen_t>(k.size() * sizeof(can_filter)), options_.interface, "CAN_RAW_FILTER");
}

void socketcan_bus::cancel() {
  boost::system::error_code ignored;
  descriptor_.cancel(ignored);
  backoff_timer_.cancel();
}

void socketcan_bus::async_send(const frame& f, send_handler h) {
  auto refuse = [&](boost::system::error_code ec) {
    ++stats_.tx_failed;
    asio::post(io_, [h = std::move(h), ec] {
      if (h) h(ec);
    });
  };
  if (frame_problem(f) || (f.fd && !options_.fd)) {
    ++stats_.malformed;
    refuse(make_error_code(bus_errc::malformed_frame));
    return;
  }
  if (bus_off_) {
    refuse(make_error_code(bus_errc::bus_off));
    return;
  }
  send_queue_.push_back(send_op{f, std::move(h), 0, options_.first_backoff});
  if (!sending_) start_send();
}

void socketcan_bus::start_send() {
  sending_ = true;
  try_send();
}

void socketcan_bus::try_send() {
  send_op& op = send_queue_.front();
  canfd_frame k{};
  std::size_t size = 0;
  to_kernel(op.f, k, size);
  const long n = calls_.send(fd_, &k, size);
  if (n == static_cast<long>(size)) {
    ++stats_.sent;
    finish_send({});
    return;
  }
  const int err = n < 0 ? errno : EIO;
  // Both waits below end the same way: try again, or fail the send with the wait's error.
  const auto retry = [this, alive = std::weak_ptr<bool>(alive_)](const boost::system::error_code& ec) {
    if (alive.expired()) return;
    if (ec) {
      ++stats_.tx_failed;
      finish_send(ec);
    } else {
      try_send();
    }
  };
  if (err == EAGAIN || err == EWOULDBLOCK) {
    descriptor_.async_wait(asio::posix::stream_descriptor::wait_write, retry);
    return;
  }
  if (err == ENOBUFS) {
    if (op.retries >= options_.max_send_retries) {
      ++stats_.tx_failed;
      finish_send(make_error_code(bus_errc::queue_full));
      return;
    }
    ++op.retries;
    ++stats_.tx_retries;
    backoff_timer_.expires_after(op.backoff);
    op.backoff = std::min(op.backoff * 2, options_.max_backoff);
    backoff_timer_.async_wait(retry);
    return;
  }
  ++stats_.tx_failed;
  finish_send(boost::system::error_code(err, boost::system::system_category()));
}

void socketcan_bus::finish_send(const boost::system::error_code& ec) {
  send_op op = std::move(send_queue_.front());
  send_queue_.erase(send_queue_.begin());
  if (op.done) asio::post(io_, [done = std::move(op.done), ec] { done(ec); });
  sending_ = false;
  if (!send_queue_.empty()) start_send();
}

void socketcan_bus::async_receive(receive_handler h) {
  waiting_ = std::move(h);
  wait_receive();
}

void socketcan_bus::wait_receive() {
  std::weak_ptr<bool> alive = alive_;
  descriptor_.async_wait(asio::posix::stream_descriptor::wait_read,
                         [this, alive](const boost::system::error_code& ec) {
                           if (alive.expired() || !waiting_) return;
                           receive_handler h = std::move(waiting_);
                           waiting_ = nullptr;
                           if (ec) {
                             h(ec, frame{});
                             return;
                           }
                           for (;;) {
                             boost::system::error_code read_ec;
                             std::optional<frame> got;
                             if (!read_one(read_ec, got, MSG_DONTWAIT))
                               break;  // nothing (more) to read: wait again
                             if (read_ec) {
                               h(read_ec, frame{});
                               return;
                             }
                             if (got) {
                               h({}, *got);
                               return;
                             }
                           }
                           waiting_ = std::move(h);
                           wait_receive();
                         });
}

bool socketcan_bus::read_kernel(boost::system::error_code& ec, void* buffer, kernel_read& info, int flags) {
  canfd_frame& k = *static_cast<canfd_frame*>(buffer);
  iovec iov{&k, sizeof k};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  info = kernel_read{};
  const ssize_t n = ::recvmsg(fd_, &msg, flags);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return false;
    ec = boost::system::error_code(errno, boost::system::system_category());
    return true;
  }
  if (n != static_cast<ssize_t>(CAN_MTU) && n != static_cast<ssize_t>(CANFD_MTU)) {
    ++stats_.malformed;  // not a CAN frame the kernel should deliver: count it, read on
    return true;
  }
  info.fd = n == static_cast<ssize_t>(CANFD_MTU);
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      info.timestamp = std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t drops = 0;
      std::memcpy(&drops, CMSG_DATA(c), sizeof drops);
      if (drops > last_overflow_) stats_.rx_dropped += drops - last_overflow_;
      last_overflow_ = drops;
    }
  }
  if ((k.can_id & CAN_ERR_FLAG) != 0) {
    ++stats_.error_frames;
    if ((k.can_id & CAN_ERR_BUSOFF) != 0) {
      ++stats_.bus_off;
      bus_off_ = true;
    }
    info.deliver = options_.deliver_error_frames;
    return true;
  }
  bus_off_ = false;  // a data frame arrived: the controller is back on the bus
  info.deliver = true;
  return true;
}

bool socketcan_bus::read_one(boost::system::error_code& ec, std::optional<frame>& out, int flags) {
  canfd_frame k{};
  kernel_read info;
  if (!read_kernel(ec, &k, info, flags)) return false;
  if (ec || !info.deliver) return true;
  frame f = from_kernel(k, info.fd);
  f.timestamp = info.timestamp;
  if (!f.error) ++stats_.received;
  out = f;
  return true;
}

bool socketcan_bus::set_receive_timeout(std::chrono::microseconds timeout, boost::system::error_code& ec) {
  if (timeout == receive_timeout_) return true;
  // Only when the deadline changes: a lockstep loop with a fixed deadline pays for it once.
  const timeval tv{static_cast<time_t>(timeout.count() / 1'000'000),
                   static_cast<suseconds_t>(timeout.count() % 1'000'000)};
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) {
    ec = boost::system::error_code(errno, boost::system::system_category());
    return false;
  }
  receive_timeout_ = timeout;
  return true;
}

boost::system::error_code socketcan_bus::send_now(const frame& f) {
  if (frame_problem(f) || (f.fd && !options_.fd)) {
    ++stats_.malformed;
    ++stats_.tx_failed;
    return make_error_code(bus_errc::malformed_frame);
  }
  canfd_frame k{};
  std::size_t size = 0;
  to_kernel(f, k, size);
  return send_kernel(&k, size);
}

boost::system::error_code socketcan_bus::send_now(const fw::can_frame& f) {
  if (f.id > fw::can_max_std_id || f.dlc > fw::can_max_dlc) {
    ++stats_.malformed;
    ++stats_.tx_failed;
    return make_error_code(bus_errc::malformed_frame);
  }
  ::can_frame k{};  // the message set's frame is a classic frame: straight into the kernel's struct
  k.can_id = f.id;
  k.len = f.dlc;
  std::memcpy(k.data, f.data, f.dlc);
  return send_kernel(&k, sizeof k);
}

boost::system::error_code socketcan_bus::send_kernel(const void* k, std::size_t size) {
  if (bus_off_) {
    ++stats_.tx_failed;
    return make_error_code(bus_errc::bus_off);
  }
  std::chrono::microseconds backoff = options_.first_backoff;
  for (int retries = 0;; ++retries) {
    const long n = calls_.send(fd_, k, size);
    if (n == static_cast<long>(size)) {
      ++stats_.sent;
      return {};
    }
    const int err = n < 0 ? errno : EIO;
    if (err != ENOBUFS && err != EAGAIN && err != EWOULDBLOCK) {
      ++stats_.tx_failed;
      return boost::system::error_code(err, boost::system::system_category());
    }
    if (retries >= options_.max_send_retries) {
      ++stats_.tx_failed;
      return make_error_code(bus_errc::queue_full);
    }
    ++stats_.tx_retries;
    const timespec pause{0, static_cast<long>(backoff.count()) * 1000};
    ::nanosleep(&pause, nullptr);
    backoff = std::min(backoff * 2, options_.max_backoff);
  }
}

std::optional<frame> socketcan_bus::receive_for(std::chrono::microseconds timeout,
                                                boost::system::error_code& ec) {
  ec = {};
  // SO_RCVTIMEO 0 would mean "wait forever": a zero or negative deadline polls once instead.
  const bool poll_only = timeout.count() <= 0;
  if (!poll_only && !set_receive_timeout(timeout, ec)) return std::nullopt;
  for (;;) {
    std::optional<frame> got;
    if (!read_one(ec, got, poll_only ? MSG_DONTWAIT : 0)) {
      ec = boost::asio::error::timed_out;
      return std::nullopt;
    }
    if (ec) return std::nullopt;
    if (got) return got;  // else an error frame that is not delivered, or an unreadable one: read on
  }
}

std::optional<fw::can_frame> socketcan_bus::receive_message_for(std::chrono::microseconds timeout,
                                                                boost::system::error_code& ec) {
  ec = {};
  const bool poll_only = timeout.count() <= 0;
  if (!poll_only && !set_receive_timeout(timeout, ec)) return std::nullopt;
  for (;;) {
    canfd_frame k{};
    kernel_read info;
    if (!read_kernel(ec, &k, info, poll_only ? MSG_DONTWAIT : 0)) {
      ec = boost::asio::error::timed_out;
      return std::nullopt;
    }
    if (ec) return std::nullopt;
    if (!info.deliver) continue;
    if (info.fd || (k.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0 || k.len > CAN_MAX_DLEN) {
      ++stats_.not_messages;  // not a frame of the message set: read on
      continue;
    }
    ++stats_.received;
    last_message_time_ = info.timestamp;
    fw::can_frame out{};
    out.id = k.can_id & CAN_SFF_MASK;
    out.dlc = k.len;
    std::memcpy(out.data, k.data, k.len);
    return out;
  }
}

}  // namespace cpsdrive::host::can
