// cpsdrive::host::hil the lockstep on the in-process bus (inproc_link.hpp).
#include "cpsdrive/host/hil/inproc_link.hpp"

#include <optional>
#include <variant>

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/host/can/fw_frame.hpp"

namespace cpsdrive::host::hil {
namespace {

constexpr std::int64_t ns_per_cycle = 1'000'000'000LL / fw::board::cpu_hz;  // 10 ns at 100 MHz
constexpr board::cycles slice = 20 * fw::board::cpu_hz / 1'000'000;         // 20 us

board::cycles to_cycles(std::chrono::nanoseconds t) {
  return static_cast<board::cycles>(t.count() / ns_per_cycle);
}
std::chrono::nanoseconds to_ns(board::cycles c) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(c) * ns_per_cycle);
}

// Keeps one receive pending on a node and hands each frame of the message set to on_frame.
void keep_receiving(can::bus& b,
                    std::function<void(const fw::can_frame&, std::chrono::nanoseconds)> on_frame) {
  can::receive_each(b, [on_frame](const can::frame& f) {
    const auto m = can::to_fw_frame(f);
    if (const auto* fw_frame = std::get_if<fw::can_frame>(&m)) on_frame(*fw_frame, f.timestamp);
    return true;
  });
}

}  // namespace

// The ECU's CAN controller transmits onto its inproc node.
// The ECU's turnaround: from the delivery of a step's last SENSOR frame (ENCODER_IMU) to the end of
// the ACTUATION's transmission, board time.
struct inproc_link::wire final : board::can_wire {
  can::bus* bus = nullptr;
  std::chrono::nanoseconds last_transmit{};
  std::optional<std::chrono::nanoseconds> step_in;
  std::vector<std::int64_t> turnaround_ns;
  void transmit(const fw::can_frame& f, board::cycles when) override {
    last_transmit = to_ns(when);
    if (f.id == fw::msg_id_actuation && step_in) {
      turnaround_ns.push_back((last_transmit - *step_in).count());
      step_in.reset();
    }
    bus->async_send(can::from_fw_frame(f), [](const boost::system::error_code&) {});
  }
};

inproc_link::inproc_link(std::vector<std::uint8_t> weights) {
  medium_ = std::make_unique<can::inproc_medium>(io_);
  host_ = medium_->attach("host");
  ecu_bus_ = medium_->attach("ecu");
  wire_ = std::make_unique<wire>();
  wire_->bus = ecu_bus_.get();
  node_ = std::make_unique<ecu::ecu_node>(std::move(weights), *wire_);
  keep_receiving(*host_, [this](const fw::can_frame& f, std::chrono::nanoseconds) {
    // Stamped with the ECU's transmit time (board time its last bit left the controller).
    host_rx_.emplace_back(f, wire_->last_transmit);
  });
  keep_receiving(*ecu_bus_, [this](const fw::can_frame& f, std::chrono::nanoseconds) {
    if (f.id == fw::msg_id_sensor_encoder_imu) wire_->step_in = to_ns(node_->now());
    node_->deliver(f);
  });
  medium_->reset_load();
}

inproc_link::~inproc_link() {
  host_->cancel();
  ecu_bus_->cancel();
  io_.poll();
}

std::chrono::nanoseconds inproc_link::now() {
  return to_ns(node_->now());
}

const std::vector<std::int64_t>& inproc_link::turnaround_ns() const noexcept {
  return wire_->turnaround_ns;
}

void inproc_link::pump() {
  medium_->advance_to(now());
  io_.poll();
  io_.restart();
  node_->take_uart(uart_);
}

bool inproc_link::drain(const frame_sink& sink, std::chrono::nanoseconds* at) {
  while (!host_rx_.empty()) {
    const auto [f, t] = host_rx_.front();
    host_rx_.pop_front();
    if (sink(f, t)) {
      if (at != nullptr) *at = t;
      return true;
    }
  }
  return false;
}

void inproc_link::run_board(std::chrono::nanoseconds until, const frame_sink& sink, bool* accepted,
                            std::chrono::nanoseconds* at, bool stop_on_accept) {
  for (;;) {
    pump();
    if (drain(sink, at)) {
      if (accepted != nullptr) *accepted = true;
      if (stop_on_accept) return;
    }
    if (now() >= until) return;
    node_->run_until(std::min(node_->now() + slice, to_cycles(until)));
  }
}

exchange_result inproc_link::exchange(std::span<const fw::can_frame> frames,
                                      std::chrono::microseconds deadline, const frame_sink& sink) {
  exchange_result r;
  r.sent_at = now();
  for (const fw::can_frame& f : frames) {
    const can::frame hf = can::from_fw_frame(f);
    host_->async_send(hf, [](const boost::system::error_code&) {});
    // The frame is on the wire for its frame time; the ECU has it when its last bit has passed.
    node_->run_for(to_cycles(medium_->frame_time(hf)));
    pump();
  }
  run_board(r.sent_at + deadline, sink, &r.answered, &r.answered_at, true);
  return r;
}

void inproc_link::listen(std::chrono::microseconds duration, const frame_sink& sink) {
  run_board(now() + duration, sink, nullptr, nullptr, true);
}

void inproc_link::wait_until(std::chrono::nanoseconds t, const frame_sink& sink) {
  run_board(t, sink, nullptr, nullptr, false);
}

}  // namespace cpsdrive::host::hil
