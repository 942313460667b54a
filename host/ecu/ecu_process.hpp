// cpsdrive-ecu: the board as a process of its own on a SocketCAN interface, in real time.
//
// Board time follows the wall clock (CLOCK_REALTIME, the clock of the kernel's receive timestamps):
// while idle the board runs up to now, a frame is delivered at its kernel arrival time, and then the
// board runs ahead in 20 us slices for as long as its CAN controller holds work (a frame the firmware
// has not read, a transmission not finished), 1 ms per frame and 5 ms in all: the answer goes out as
// soon as the emulation has computed it instead of waiting for the wall clock to catch up with the
// emulated wire time. While the controller is busy the loop never sleeps in a receive (the kernel
// rounds a receive timeout up to its tick: 10 ms and more in User-Mode Linux, which once held an
// ACTUATION queued behind a burst of periodic frames past its 20 ms deadline). Board time therefore
// leads the wall by at most 5 ms; it falls behind by at most one receive wait when the bus is quiet. One
// socket, blocking receives with a 1 ms timeout, send_now for each frame the controller transmits: no event
// loop in the path (docs/can-bench.md). Reset of the board's switch and shutdown are requested from signal
// handlers or the stdin command thread through atomics.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "cpsdrive/host/ecu/ecu_node.hpp"
#include "uart_outputs.hpp"

namespace cpsdrive::ecu_app {

struct process_options {
  std::string interface = "vcan0";
  std::vector<std::uint8_t> weights;
  host::ecu::ecu_devices devices;  // --rtl: peripherals as Verilated RTL
  // --time-scale: board seconds per wall second. A board with Verilated RTL cannot keep up with the
  // wall clock (docs/rtl.md has the rates); below 1 its time follows the wall clock slowed down.
  double time_scale = 1.0;
};

struct process_controls {
  std::atomic<bool> stop{false};
  std::atomic<unsigned> reset_requests{0};
  std::atomic<bool> status_request{false};
};

struct process_figures {
  std::uint64_t frames_in = 0, frames_out = 0, send_errors = 0;
  std::uint64_t boots = 0, board_boots = 0, reset_presses = 0;
  std::uint64_t steps = 0, actuations = 0, deadline_misses = 0, fail_safe_entries = 0, recoveries = 0;
  std::uint64_t e2e_crc = 0, e2e_repeated = 0, e2e_sequence = 0, e2e_some_lost = 0, decode_errors = 0;
  std::uint64_t incomplete_steps = 0, host_heartbeats = 0, overrides = 0;
  std::uint64_t telemetry_records = 0, telemetry_dropped = 0, uart_bytes = 0, pty_dropped = 0;
  std::vector<std::int64_t> turnaround_ns;  // board time: the step's last SENSOR frame in -> ACTUATION out
  double seconds = 0;
  int final_state = 0;
};

// Runs until controls.stop; throws std::system_error when the interface cannot be opened.
process_figures run_ecu_process(const process_options& options, uart_outputs& uart,
                                process_controls& controls, const std::atomic<bool>& verbose_status);

}  // namespace cpsdrive::ecu_app
