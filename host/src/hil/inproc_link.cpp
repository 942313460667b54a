// cpsdrive::host::hil the lockstep on the in-process bus (inproc_link.hpp).
#include "cpsdrive/host/hil/inproc_link.hpp"

#include <optional>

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

}  // namespace

inproc_link::inproc_link(std::vector<std::uint8_t> weights, const ecu::ecu_devices& devices) {
  medium_ = std::make_unique<can::inproc_medium>(io_);
  host_ = medium_->attach("host");
  ecu_bus_ = medium_->attach("ecu");
  node_ = std::make_unique<ecu::ecu_node>(std::move(weights), nullptr, devices);
  // The board's controller on the ECU's node, frames delivered through the ECU node (its wheel and
  // IMU follow them); the step's last SENSOR frame starts the ECU's turnaround.
  bridge_ = std::make_unique<can::board_can_bridge>(node_->board().can(), *ecu_bus_,
                                                    [this](const fw::can_frame& f) {
                                                      if (f.id == fw::msg_id_sensor_encoder_imu)
                                                        step_in_ = now();
                                                      node_->deliver(f);
                                                    });
  can::receive_each_message(*host_, [this](const fw::can_frame& f, std::chrono::nanoseconds) {
    // Stamped with the ECU's transmit time (board time its last bit left the controller): one frame
    // leaves per 20 us slice at most, and the host takes it in the same slice.
    const std::chrono::nanoseconds at = to_ns(bridge_->stats().last_transmit);
    if (f.id == fw::msg_id_actuation && step_in_) {
      turnaround_ns_.push_back((at - *step_in_).count());
      step_in_.reset();
    }
    host_rx_.emplace_back(f, at);
    return true;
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
  return turnaround_ns_;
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
