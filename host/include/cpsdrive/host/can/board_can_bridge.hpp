// cpsdrive::host::can the bridge between the emulated board's CAN controller (board::sja1000_model)
// and a host bus (bus.hpp: inproc_bus, socketcan_bus): every frame the model transmits is sent on the
// bus, every classic standard data frame received from the bus is delivered to the model (which
// filters it into its RX FIFO like a frame off the wire). Other frames (extended, remote, FD, error)
// cannot be carried by the board's wire type and are counted.
//
// Two clocks meet here. Board time (CPU cycles) moves when the board runs (hosted_cpu, board_bus);
// host time moves when the io_context runs the bus's handlers (inproc_bus: its own bus time). The
// bridge does not synchronise them; the caller alternates, deterministically:
//
//   loop:
//     run each board for a slice (cpu.run: driver code, cpu.spend / wait_for_interrupt);
//         the model's transmissions finish in that slice and are handed to the bus (async_send)
//     io.poll();   // the bus carries them; received frames are delivered to the models now,
//                  // at each model's current board time
//
// The bridge hands the bus one frame at a time (the next when the bus has completed the previous),
// as the controller has one TX buffer: frames one board sent in the same slice keep their order
// instead of arbitrating against each other on inproc_bus as if queued at the same moment.
//
// With inproc_bus and a fixed slice this is repeatable run after run. A frame reaches the other board
// at most one slice after it left the sender's wire; the wire time itself was charged once, by the
// sending model (inproc_bus keeps its own bus time, which is not added to board time). Part of
// host/; links the board's model.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>

#include "cpsdrive/board/sja1000_model.hpp"
#include "cpsdrive/fw/can_frame.h"
#include "cpsdrive/host/can/bus.hpp"

namespace cpsdrive::host::can {

struct board_bridge_stats {
  std::uint64_t to_bus = 0;           // frames the model transmitted, handed to the bus (in order)
  std::uint64_t sent = 0;             // of those, completed by the bus without error
  std::uint64_t send_failed = 0;      // completed with an error (closed bus, malformed, ...)
  std::uint64_t to_board = 0;         // frames from the bus delivered to the model
  std::uint64_t not_deliverable = 0;  // bus frames the board's wire type cannot carry
  board::cycles last_transmit = 0;    // board time the model's last frame left its wire
};

class board_can_bridge final : public board::can_wire {
 public:
  // Attaches to the model (as its wire) and starts receiving from the bus. Both must outlive the
  // bridge; the bus's io_context runs the receive handlers. A frame from the bus goes to `deliver`
  // when given (a caller that delivers it to the model itself, with work of its own: the ECU node
  // drives the wheel from it), else straight to model.deliver().
  using delivery = std::function<void(const fw::can_frame&)>;
  board_can_bridge(board::sja1000_model& model, bus& host_bus, delivery deliver = {});
  // Detaches from the model and cancels the pending receive (its handler may run later, harmlessly).
  ~board_can_bridge() override;
  board_can_bridge(const board_can_bridge&) = delete;
  board_can_bridge& operator=(const board_can_bridge&) = delete;

  // The model's wire: called from inside the board's time advance.
  void transmit(const fw::can_frame& frame, board::cycles when) override;

  const board_bridge_stats& stats() const noexcept;

 private:
  // What the bus's pending handlers share with the bridge, so they may outlive it.
  struct shared {
    board::sja1000_model* model = nullptr;  // nullptr once the bridge is gone
    delivery deliver;
    bus* host_bus = nullptr;
    std::deque<fw::can_frame> outbox;  // transmitted by the model, not yet handed to the bus
    bool sending = false;
    board_bridge_stats stats;
  };
  static void send_next(const std::shared_ptr<shared>& s);

  board::sja1000_model& model_;
  bus& bus_;
  std::shared_ptr<shared> state_;
};

}  // namespace cpsdrive::host::can
