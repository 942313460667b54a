// cpsdrive::host::hil the lockstep over SocketCAN (ecu_link.hpp): one CAN_RAW socket, send_now per
// frame and a blocking receive with the deadline (socketcan_bus's lockstep calls: as many system calls
// as a raw ping-pong, docs/can-bench.md). The clock is CLOCK_REALTIME, read once per step before the
// first frame goes out; arrivals carry the kernel's receive timestamp (the same clock). Part of host/.
#pragma once

#include <boost/asio/io_context.hpp>
#include <memory>
#include <string>

#include "cpsdrive/host/can/socketcan_bus.hpp"
#include "cpsdrive/host/hil/ecu_link.hpp"

namespace cpsdrive::host::hil {

class socketcan_link final : public ecu_link {
 public:
  // Opens the interface; throws std::system_error naming it (no CAN in this kernel, no such device).
  explicit socketcan_link(const std::string& interface);
  std::string name() const override { return interface_; }
  std::chrono::nanoseconds now() override;
  exchange_result exchange(std::span<const fw::can_frame> frames, std::chrono::microseconds deadline,
                           const frame_sink& sink) override;
  void listen(std::chrono::microseconds duration, const frame_sink& sink) override;
  void wait_until(std::chrono::nanoseconds t, const frame_sink& sink) override;
  const can::bus_stats stats() const { return bus_->stats(); }
  std::uint64_t send_errors() const noexcept { return send_errors_; }

 private:
  // Receives until `until` (clock) or the sink accepts a frame; true when it did.
  bool receive_until(std::chrono::nanoseconds until, std::chrono::microseconds first_wait,
                     const frame_sink& sink, std::chrono::nanoseconds* accepted_at);

  std::string interface_;
  boost::asio::io_context io_;
  std::unique_ptr<can::socketcan_bus> bus_;
  std::uint64_t send_errors_ = 0;
};

}  // namespace cpsdrive::host::hil
