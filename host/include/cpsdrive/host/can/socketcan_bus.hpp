// cpsdrive::host::can SocketCAN back end: Linux CAN_RAW through Boost.Asio (a posix stream_descriptor
// on the raw socket: async_wait for readiness, then recvmsg/write ourselves, which gives us the
// ancillary data). Classic and FD frames, kernel acceptance filters, error frames (bus-off included),
// kernel receive timestamps (SO_TIMESTAMPNS), the kernel's receive-overflow counter (SO_RXQ_OVFL), and
// ENOBUFS retries with exponential backoff (a real controller's full transmit queue; vcan never fills).
// Part of host/. See docs/can-bus.md; its tests run on vcan inside User-Mode Linux.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/host/can/bus.hpp"

namespace cpsdrive::host::can {

struct socketcan_options {
  std::string interface = "vcan0";
  bool fd = false;                    // CAN_RAW_FD_FRAMES: send and receive FD frames too
  bool receive_own = false;           // CAN_RAW_RECV_OWN_MSGS
  bool loopback = true;               // CAN_RAW_LOOPBACK: other sockets on this host see our frames
  bool deliver_error_frames = false;  // hand error frames to receive handlers (they are counted anyway)
  int receive_buffer_bytes = 0;       // SO_RCVBUF; 0 = the kernel's default
  int max_send_retries = 8;           // ENOBUFS retries before queue_full
  std::chrono::microseconds first_backoff{100};  // doubles per retry, capped at max_backoff
  std::chrono::microseconds max_backoff{10'000};
};

// The system call the back end sends with, replaceable so the ENOBUFS and EAGAIN paths can be tested
// on vcan (which reports neither). The socket itself is blocking (so that receive_for can block in
// recvmsg alone), so every send must pass MSG_DONTWAIT: a full socket send buffer then yields EAGAIN
// (async_send waits for writability on the event loop, send_now backs off) instead of blocking the
// caller, which for async_send is the event loop. standard() is ::send(fd, buf, len, MSG_DONTWAIT);
// an empty `send` means standard().
struct socketcan_syscalls {
  std::function<long(int fd, const void* buf, unsigned long len)> send;
  static socketcan_syscalls standard();
};

// CLOCK_REALTIME now: the clock of the kernel's receive timestamps (SO_TIMESTAMPNS) and of candump's
// logs, so a time read here and a frame's timestamp can be subtracted.
std::chrono::nanoseconds realtime_now() noexcept;

class socketcan_bus final : public bus {
 public:
  // Opens and binds the socket. Throws std::system_error whose what() names the interface and the
  // reason: no CAN in this kernel (EAFNOSUPPORT), no such interface (ENODEV), a name too long, ...
  socketcan_bus(boost::asio::io_context& io, socketcan_options options, socketcan_syscalls calls = {});
  ~socketcan_bus() override;

  std::string_view name() const override { return options_.interface; }
  void async_send(const frame& f, send_handler h) override;
  void async_receive(receive_handler h) override;
  void set_filters(std::span<const filter> filters) override;
  void cancel() override;
  bus_stats stats() const override { return stats_; }

  // Lockstep use, without the event loop: one system call per frame. The HIL gateway sends a step's
  // frames and waits for the ECU's answer with a deadline; through Boost.Asio's reactor every receive
  // costs an epoll_wait besides the recvmsg, which doubles a round trip where system calls are
  // expensive (User-Mode Linux: docs/can-bench.md). Do not mix with pending async operations.
  // send_now: the frame is checked like async_send's, ENOBUFS is retried with the same backoff
  // (sleeping). receive_for: the next frame that passes the filters (error frames as async_receive
  // treats them), or std::nullopt with ec = timed_out when none arrives within timeout (a zero or
  // negative timeout only looks at what is queued). The deadline applies per read: frames skipped on
  // the way (undelivered error frames) each start it again.
  boost::system::error_code send_now(const frame& f);
  std::optional<frame> receive_for(std::chrono::microseconds timeout, boost::system::error_code& ec);
  // The same with the message set's own frame type, straight from and to the kernel's struct can_frame
  // (no host frame in between): receive_message_for hands out the next classic data frame with an
  // 11-bit id (what fw::receive() checks); other frames that pass the filters (extended ids, FD,
  // remote) are skipped and counted in stats().not_messages.
  boost::system::error_code send_now(const fw::can_frame& f);
  std::optional<fw::can_frame> receive_message_for(std::chrono::microseconds timeout,
                                                   boost::system::error_code& ec);
  // The kernel's receive time (SO_TIMESTAMPNS, CLOCK_REALTIME) of the last frame receive_message_for
  // handed out: the lockstep's latency without a clock read of its own.
  std::chrono::nanoseconds last_message_time() const noexcept { return last_message_time_; }

  // True after an error frame reported bus-off, until a data frame is received again (the
  // controller recovered) or clear_bus_off() is called. Sends fail with bus_errc::bus_off meanwhile.
  bool bus_off() const { return bus_off_; }
  void clear_bus_off() { bus_off_ = false; }
  int native_handle() const { return fd_; }

 private:
  struct send_op {
    frame f;
    send_handler done;
    int retries = 0;
    std::chrono::microseconds backoff{};
  };
  void start_send();
  void try_send();
  void finish_send(const boost::system::error_code& ec);
  void wait_receive();
  // Reads one datagram (recvmsg with `flags`); returns false when the socket had nothing (EAGAIN:
  // with MSG_DONTWAIT, or the receive timeout of a blocking read).
  bool read_one(boost::system::error_code& ec, std::optional<frame>& out, int flags);
  // The datagram layer under read_one: the kernel's frame, its receive time, and whether it is to be
  // handed out (false for error frames not delivered and unreadable datagrams); counts as read_one.
  struct kernel_read {
    bool deliver = false;
    bool fd = false;
    std::chrono::nanoseconds timestamp{};
  };
  bool read_kernel(boost::system::error_code& ec, void* canfd_frame_buffer, kernel_read& info, int flags);
  // Sets SO_RCVTIMEO for a blocking read (only when it changes); false with ec on failure.
  bool set_receive_timeout(std::chrono::microseconds timeout, boost::system::error_code& ec);
  boost::system::error_code send_kernel(const void* k, std::size_t size);

  boost::asio::io_context& io_;
  socketcan_options options_;
  socketcan_syscalls calls_;
  int fd_ = -1;
  boost::asio::posix::stream_descriptor descriptor_;
  boost::asio::steady_timer backoff_timer_;
  std::vector<send_op> send_queue_;  // front = in progress
  bool sending_ = false;
  receive_handler waiting_;
  bus_stats stats_{};
  std::uint32_t last_overflow_ = 0;  // SO_RXQ_OVFL is cumulative per socket
  bool bus_off_ = false;
  std::chrono::nanoseconds last_message_time_{};
  std::chrono::microseconds receive_timeout_{-1};  // SO_RCVTIMEO currently set (-1: never set)
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace cpsdrive::host::can
