// cpsdrive::host::can the board's CAN controller on a host bus
// (host/include/cpsdrive/host/can/board_can_bridge.hpp).
#include "cpsdrive/host/can/board_can_bridge.hpp"

#include <string>

#include "cpsdrive/host/can/fw_frame.hpp"

namespace cpsdrive::host::can {

board_can_bridge::board_can_bridge(board::sja1000_model& model, bus& host_bus, delivery deliver)
    : model_(model), bus_(host_bus), state_(std::make_shared<shared>()) {
  state_->model = &model_;
  state_->host_bus = &bus_;
  state_->deliver = std::move(deliver);
  model_.attach_wire(this);
  std::shared_ptr<shared> s = state_;
  receive_each_message(
      bus_,
      [s](const fw::can_frame& f, std::chrono::nanoseconds) {
        if (s->model == nullptr) return false;
        if (s->deliver) {
          s->deliver(f);
        } else {
          s->model->deliver(f);
        }
        ++s->stats.to_board;
        return true;
      },
      [s](const frame&, const std::string&) {
        if (s->model == nullptr) return false;
        ++s->stats.not_deliverable;
        return true;
      });
}

board_can_bridge::~board_can_bridge() {
  model_.attach_wire(nullptr);
  state_->model = nullptr;
  state_->deliver = nullptr;
  state_->host_bus = nullptr;
  bus_.cancel();
}

void board_can_bridge::transmit(const fw::can_frame& f, board::cycles when) {
  state_->stats.last_transmit = when;
  state_->outbox.push_back(f);
  if (!state_->sending) send_next(state_);
}

void board_can_bridge::send_next(const std::shared_ptr<shared>& s) {
  if (s->host_bus == nullptr || s->outbox.empty()) return;
  const fw::can_frame f = s->outbox.front();
  s->outbox.pop_front();
  s->sending = true;
  ++s->stats.to_bus;
  s->host_bus->async_send(from_fw_frame(f), [s](const boost::system::error_code& ec) {
    if (ec) {
      ++s->stats.send_failed;
    } else {
      ++s->stats.sent;
    }
    s->sending = false;
    send_next(s);
  });
}

const board_bridge_stats& board_can_bridge::stats() const noexcept {
  return state_->stats;
}

}  // namespace cpsdrive::host::can
