// cpsdrive::host::hil the lockstep on the in-process bus (ecu_link.hpp): the ECU (ecu::ecu_node, the
// firmware on the emulated board) runs in this process, its CAN controller attached through
// board_can_bridge to one inproc_medium at 500 kbit/s with the host. Time is board time: a step's
// frames go out one frame time apart, the board runs in 20 us slices until the answer is on the bus or
// the deadline has passed. No wall clock is read anywhere, so a run is the same, frame for frame,
// every time: the reference the SocketCAN run is compared with.
// Part of host/.
#pragma once

#include <boost/asio/io_context.hpp>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "cpsdrive/host/can/board_can_bridge.hpp"
#include "cpsdrive/host/can/inproc_bus.hpp"
#include "cpsdrive/host/ecu/ecu_node.hpp"
#include "cpsdrive/host/hil/ecu_link.hpp"

namespace cpsdrive::host::hil {

class inproc_link final : public ecu_link {
 public:
  // devices: which of the board's peripherals are the Verilated RTL (none by default).
  explicit inproc_link(std::vector<std::uint8_t> weights, const ecu::ecu_devices& devices = {});
  ~inproc_link() override;
  std::string name() const override { return "inproc"; }
  std::chrono::nanoseconds now() override;
  exchange_result exchange(std::span<const fw::can_frame> frames, std::chrono::microseconds deadline,
                           const frame_sink& sink) override;
  void listen(std::chrono::microseconds duration, const frame_sink& sink) override;
  void wait_until(std::chrono::nanoseconds t, const frame_sink& sink) override;

  ecu::ecu_node& ecu() noexcept { return *node_; }
  can::medium_stats medium() const { return medium_->stats(); }
  // The ECU's turnaround per answered step: its last SENSOR frame delivered to its ACTUATION's last bit
  // (board time, ns).
  const std::vector<std::int64_t>& turnaround_ns() const noexcept;
  // The ECU's UART bytes so far (telemetry).
  std::vector<std::uint8_t>& uart() noexcept { return uart_; }

 private:
  // Moves bus time to board time and runs the bus's handlers: frames move between the nodes.
  void pump();
  // Hands the host's received frames to sink; true (and *at) when it accepted one.
  bool drain(const frame_sink& sink, std::chrono::nanoseconds* at);
  void run_board(std::chrono::nanoseconds until, const frame_sink& sink, bool* accepted,
                 std::chrono::nanoseconds* at, bool stop_on_accept);

  boost::asio::io_context io_;
  std::unique_ptr<can::inproc_medium> medium_;
  std::unique_ptr<can::inproc_node> host_, ecu_bus_;
  std::unique_ptr<ecu::ecu_node> node_;
  std::unique_ptr<can::board_can_bridge> bridge_;  // after node_: destroyed before it
  std::optional<std::chrono::nanoseconds> step_in_;
  std::vector<std::int64_t> turnaround_ns_;
  std::deque<std::pair<fw::can_frame, std::chrono::nanoseconds>> host_rx_;
  std::vector<std::uint8_t> uart_;
};

}  // namespace cpsdrive::host::hil
