// cpsdrive::host::hil the lockstep over SocketCAN (socketcan_link.hpp).
#include "cpsdrive/host/hil/socketcan_link.hpp"

#include <thread>

namespace cpsdrive::host::hil {
using can::realtime_now;

socketcan_link::socketcan_link(const std::string& interface) : interface_(interface) {
  can::socketcan_options options;
  options.interface = interface;
  options.receive_buffer_bytes = 1 << 20;
  bus_ = std::make_unique<can::socketcan_bus>(io_, options);
}

std::chrono::nanoseconds socketcan_link::now() {
  return realtime_now();
}

bool socketcan_link::receive_until(std::chrono::nanoseconds until, std::chrono::microseconds first_wait,
                                   const frame_sink& sink, std::chrono::nanoseconds* accepted_at) {
  std::chrono::microseconds wait = first_wait;
  for (;;) {
    boost::system::error_code ec;
    const std::optional<fw::can_frame> f = bus_->receive_message_for(wait, ec);
    if (f) {
      const std::chrono::nanoseconds t = bus_->last_message_time();
      if (sink(*f, t)) {
        if (accepted_at != nullptr) *accepted_at = t;
        return true;
      }
    } else if (ec && ec != boost::asio::error::timed_out) {
      throw boost::system::system_error(ec, "receiving on " + interface_);
    }
    // Time is read again only when the first wait did not settle it (a frame that was not the answer,
    // or the deadline): the common step costs no clock read here.
    const std::chrono::nanoseconds left = until - realtime_now();
    if (left <= std::chrono::nanoseconds::zero()) return false;
    wait =
        std::max(std::chrono::duration_cast<std::chrono::microseconds>(left), std::chrono::microseconds{1});
  }
}

exchange_result socketcan_link::exchange(std::span<const fw::can_frame> frames,
                                         std::chrono::microseconds deadline, const frame_sink& sink) {
  exchange_result r;
  r.sent_at = realtime_now();
  for (const fw::can_frame& f : frames) {
    if (bus_->send_now(f)) ++send_errors_;
  }
  r.answered = receive_until(r.sent_at + deadline, deadline, sink, &r.answered_at);
  return r;
}

void socketcan_link::listen(std::chrono::microseconds duration, const frame_sink& sink) {
  receive_until(realtime_now() + duration, duration, sink, nullptr);
}

void socketcan_link::wait_until(std::chrono::nanoseconds t, const frame_sink& sink) {
  const std::chrono::nanoseconds left = t - realtime_now();
  if (left <= std::chrono::nanoseconds::zero()) return;
  const auto wait = std::chrono::duration_cast<std::chrono::microseconds>(left);
  // Frames that arrive meanwhile are handed on; an accepted one does not end the pacing.
  receive_until(
      t, std::max(wait, std::chrono::microseconds{1}),
      [&](const fw::can_frame& f, std::chrono::nanoseconds at) {
        sink(f, at);
        return false;
      },
      nullptr);
}

}  // namespace cpsdrive::host::hil
