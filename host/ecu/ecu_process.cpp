// cpsdrive-ecu: the real-time loop (ecu_process.hpp).
#include "ecu_process.hpp"

#include <algorithm>
#include <boost/asio/error.hpp>
#include <boost/asio/io_context.hpp>
#include <iostream>

#include "cpsdrive/fw/board_map.h"
#include "cpsdrive/fw/can_messages.h"
#include "cpsdrive/host/can/socketcan_bus.hpp"
#include "cpsdrive/host/ecu/ecu_node.hpp"
#include "cpsdrive/host/monitor/record_format.hpp"

namespace cpsdrive::ecu_app {
namespace {

constexpr std::int64_t ns_per_cycle = 1'000'000'000LL / cpsdrive::fw::board::cpu_hz;
constexpr board::cycles slice = 20 * cpsdrive::fw::board::cpu_hz / 1'000'000;  // 20 us
constexpr int max_slices_ahead = 50;                                           // 1 ms
constexpr board::cycles max_lead = 5 * cpsdrive::fw::board::cpu_hz / 1000;     // 5 ms
constexpr std::chrono::microseconds idle_wait{1000};
constexpr board::cycles drain_time = 20 * cpsdrive::fw::board::cpu_hz / 1000;  // 20 ms

using host::can::realtime_now;

// The controller's transmissions go straight to the socket.
struct socket_wire final : board::can_wire {
  host::can::socketcan_bus* bus = nullptr;
  process_figures* fig = nullptr;
  board::cycles last_sensor_in = 0;
  bool step_open = false;
  void transmit(const fw::can_frame& f, board::cycles when) override {
    if (bus->send_now(f)) ++fig->send_errors;
    ++fig->frames_out;
    if (f.id == fw::msg_id_actuation && step_open) {
      fig->turnaround_ns.push_back(static_cast<std::int64_t>(when - last_sensor_in) * ns_per_cycle);
      step_open = false;
    }
  }
};

void print_status(const host::ecu::ecu_node& node, const process_figures& fig) {
  const fw::ecu_app& a = node.app();
  std::cerr << "cpsdrive-ecu: state "
            << host::monitor::ecu_state_name(static_cast<std::uint8_t>(a.core.state)) << ", steps "
            << a.core.stats.steps << ", actuations " << a.core.stats.actuations << ", overrides "
            << a.core.safety.stats.overrides << ", frames in/out " << fig.frames_in << "/" << fig.frames_out
            << ", boots " << a.stats.boots << std::endl;
}

// The application's counters since its last (re)start, added to the run's.
void add_application_counts(const host::ecu::ecu_node& node, process_figures& fig) {
  const fw::ecu_app& a = node.app();
  const fw::ecu_stats& s = a.core.stats;
  fig.steps += s.steps;
  fig.actuations += s.actuations;
  fig.deadline_misses += s.deadline_misses;
  fig.fail_safe_entries += s.fail_safe_entries;
  fig.recoveries += s.recoveries;
  fig.e2e_crc += s.e2e_crc;
  fig.e2e_repeated += s.e2e_repeated;
  fig.e2e_sequence += s.e2e_sequence;
  fig.e2e_some_lost += s.e2e_some_lost;
  fig.decode_errors += s.decode_errors;
  fig.incomplete_steps += s.incomplete_steps;
  fig.host_heartbeats += s.host_heartbeats;
  fig.overrides += a.core.safety.stats.overrides;
  fig.telemetry_records = a.stats.telemetry_records;  // since power-on: survives a restart
  fig.telemetry_dropped = a.stats.telemetry_dropped;
}

}  // namespace

process_figures run_ecu_process(const process_options& options, uart_outputs& uart,
                                process_controls& controls, const std::atomic<bool>& verbose_status) {
  boost::asio::io_context io;
  host::can::socketcan_options so;
  so.interface = options.interface;
  so.receive_buffer_bytes = 1 << 20;
  host::can::socketcan_bus bus(io, so);
  process_figures fig;
  socket_wire wire;
  wire.bus = &bus;
  wire.fig = &fig;
  host::ecu::ecu_node node(options.weights, &wire, options.devices);

  const std::chrono::nanoseconds t0 = realtime_now();
  const auto board_at = [&](std::chrono::nanoseconds t) {
    if (t <= t0) return board::cycles{0};
    if (options.time_scale == 1.0) return static_cast<board::cycles>((t - t0).count() / ns_per_cycle);
    return static_cast<board::cycles>(static_cast<double>((t - t0).count()) * options.time_scale /
                                      static_cast<double>(ns_per_cycle));
  };
  std::vector<std::uint8_t> uart_bytes;
  bool just_received = false;
  while (!controls.stop.load(std::memory_order_relaxed)) {
    for (unsigned r = controls.reset_requests.exchange(0); r > 0; --r) {
      std::cerr << "cpsdrive-ecu: reset switch pressed" << std::endl;
      add_application_counts(node, fig);  // the restart clears the application's counters
      node.press_reset_switch();
    }
    if (controls.status_request.exchange(false) || verbose_status.load(std::memory_order_relaxed)) {
      print_status(node, fig);
    }
    // After a frame the kernel's timestamp said what time it is; only a quiet wait needs the clock
    // (a system call, which inside User-Mode Linux costs as much as a receive).
    const board::cycles wall = just_received ? node.now() : board_at(realtime_now());
    just_received = false;
    if (wall > node.now()) {
      node.run_until(wall);
    } else if (node.can_busy() && node.now() - wall < max_lead) {
      node.run_for(slice);  // still owes the bus frames: run on ahead of the wall, within the lead
    }
    if (node.take_uart(uart_bytes) > 0) {
      uart.write(uart_bytes);
      uart_bytes.clear();
    }
    // A board that still owes the bus frames (a burst of periodic frames and an ACTUATION is more
    // than the 1 ms run-ahead) must not sleep in the receive: the kernel rounds its timeout up to
    // whole ticks (10 ms and more inside User-Mode Linux), and the answer would wait that long.
    // At the lead's cap it may sleep (the board is ahead anyway): a controller that stays busy (bus-off
    // retries, a firmware that stopped reading) must not turn the loop into a spin.
    const bool owes = node.can_busy() && (wall > node.now() || node.now() - wall < max_lead);
    const std::chrono::microseconds wait = owes ? std::chrono::microseconds{0} : idle_wait;
    boost::system::error_code ec;
    const std::optional<fw::can_frame> f = bus.receive_message_for(wait, ec);
    if (!f) {
      if (ec && ec != boost::asio::error::timed_out && ec != boost::asio::error::interrupted) {
        throw boost::system::system_error(ec, "cpsdrive-ecu: receiving on " + options.interface);
      }
      continue;
    }
    ++fig.frames_in;
    just_received = true;
    const board::cycles arrival = board_at(bus.last_message_time());
    if (arrival > node.now()) node.run_until(arrival);
    if (f->id == fw::msg_id_sensor_encoder_imu) {  // the frame that completes a step's set
      wire.last_sensor_in = node.now();
      wire.step_open = true;
    }
    node.deliver(*f);
    for (int i = 0; i < max_slices_ahead && node.can_busy(); ++i) node.run_for(slice);
  }
  // A clean stop lets the UART finish what the firmware queued (a 38-byte record is 3.3 ms at 115200
  // baud), so every record the firmware counts as sent reaches the pty and the log.
  node.run_for(drain_time);
  if (node.take_uart(uart_bytes) > 0) uart.write(uart_bytes);

  add_application_counts(node, fig);
  fig.boots = node.app().stats.boots;  // application starts: power-on, reset switch
  fig.board_boots = node.boots();      // power-on and watchdog resets
  fig.reset_presses = node.stats().reset_presses;
  fig.uart_bytes = uart.bytes();
  fig.pty_dropped = uart.pty_dropped();
  fig.seconds = std::chrono::duration<double>(realtime_now() - t0).count();
  fig.final_state = static_cast<int>(node.app().core.state);
  print_status(node, fig);
  return fig;
}

}  // namespace cpsdrive::ecu_app
