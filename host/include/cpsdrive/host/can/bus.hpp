// cpsdrive::host::can the bus interface the host talks through: asynchronous send and receive of
// frames on a Boost.Asio io_context, acceptance filters, and counters. Two back ends implement it:
// socketcan_bus (Linux CAN_RAW: vcan0 or a real interface) and inproc_bus (deterministic, in one
// process, modelling bus time at a bit rate). The HIL gateway and the tools see only this interface.
// Part of host/.
#pragma once

#include <boost/system/error_code.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/host/can/can_frame.hpp"

namespace cpsdrive::host::can {

// CAN_RAW_FILTER semantics: a frame passes when (frame id & mask) == (filter id & mask), the
// standard/extended kind must match when match_kind is set, and invert turns the test around.
struct filter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;
  bool match_kind = true;
  bool invert = false;
};
bool passes(const filter& f, const frame& fr) noexcept;
// Any filter passes it (an empty list passes everything).
bool passes_any(std::span<const filter> filters, const frame& fr) noexcept;

struct bus_stats {
  std::uint64_t sent = 0;          // frames the bus accepted
  std::uint64_t received = 0;      // frames handed to receive handlers
  std::uint64_t rx_dropped = 0;    // lost to a full receive queue (SocketCAN: SO_RXQ_OVFL)
  std::uint64_t tx_retries = 0;    // sends retried after the controller's queue was full (ENOBUFS)
  std::uint64_t tx_failed = 0;     // sends that ended in an error
  std::uint64_t error_frames = 0;  // controller error frames received
  std::uint64_t bus_off = 0;       // error frames reporting bus-off
  std::uint64_t malformed = 0;     // frames refused before sending (frame_problem) or unreadable
  std::uint64_t not_messages = 0;  // received frames skipped by a message-set receive (FD, extended, remote)
};

// The project's own error codes, next to the system's (errno) ones.
enum class bus_errc {
  malformed_frame = 1,  // frame_problem() found something
  bus_off,              // the controller went bus-off
  queue_full,           // transmit retries exhausted
  closed,               // the bus was closed
};
const boost::system::error_category& bus_category() noexcept;
boost::system::error_code make_error_code(bus_errc e) noexcept;

using send_handler = std::function<void(const boost::system::error_code&)>;
using receive_handler = std::function<void(const boost::system::error_code&, const frame&)>;

class bus {
 public:
  virtual ~bus() = default;
  virtual std::string_view name() const = 0;
  // Queues f for transmission; h runs (on the io_context) once the frame is on the bus or failed.
  virtual void async_send(const frame& f, send_handler h) = 0;
  // h runs with the next received frame that passes the filters (one receive pending at a time).
  virtual void async_receive(receive_handler h) = 0;
  // Replaces the acceptance filters (empty = everything).
  virtual void set_filters(std::span<const filter> filters) = 0;
  // Pending operations complete with operation_aborted.
  virtual void cancel() = 0;
  virtual bus_stats stats() const = 0;
};

// Keeps one receive pending on `b` and hands every frame to on_frame until on_frame returns false
// (then done({})) or a receive fails (then done(error), e.g. operation_aborted after cancel()). The
// loop every consumer of a bus needs: recorders, monitors, tools.
void receive_each(bus& b, std::function<bool(const frame&)> on_frame,
                  std::function<void(const boost::system::error_code&)> done = {});

// The same loop handing out the message set's own frame type: classic data frames with an 11-bit id go
// to on_message as fw::can_frame (ready for fw::receive() / fw::message_rx_check()) with their receive
// time; any other frame goes to on_other with the reason it is not a message frame (skipped when
// on_other is empty). Either handler returns false to stop.
using message_handler = std::function<bool(const fw::can_frame&, std::chrono::nanoseconds timestamp)>;
using other_frame_handler = std::function<bool(const frame&, const std::string& why)>;
void receive_each_message(bus& b, message_handler on_message, other_frame_handler on_other = {},
                          std::function<void(const boost::system::error_code&)> done = {});

}  // namespace cpsdrive::host::can

namespace boost::system {
template <>
struct is_error_code_enum<cpsdrive::host::can::bus_errc> : std::true_type {};
}  // namespace boost::system
