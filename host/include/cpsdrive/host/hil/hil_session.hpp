// cpsdrive::host::hil the host's half of a hardware-in-the-loop run: per control step it reads the
// ego's sensors, sends the five SENSOR frames (and every fifth step the HOST_HEARTBEAT), waits for the
// ECU's ACTUATION of that step until the deadline, and returns the controls to apply: the ECU's
// command, or the fail-safe (actuation.hpp) when no valid answer came in time (a deadline miss). Every
// frame the host receives goes through the message set's checked receive (E2E CRC and alive counter,
// length, ranges); ECU_STATUS and FAULT_CODES keep the ECU's own view (state, overrides, inference
// time). Counts what the paper says it examined: latency, activation period, availability and
// downtime, E2E errors by kind, safety overrides, and the bus load. With a log stream, every frame
// sent and received is written in candump -L format as it happens (flushed per line).
// Part of host/.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cpsdrive/fw/can_rx.h"
#include "cpsdrive/host/can/candump_log.hpp"
#include "cpsdrive/host/hil/ecu_link.hpp"
#include "cpsdrive/host/hil/step_frames.hpp"
#include "cpsdrive/sim/platoon_env.hpp"

namespace cpsdrive::host::hil {

struct session_options {
  std::chrono::microseconds deadline{
      20'000};            // one control period: the answer must come before the next step
  bool realtime = false;  // pace steps at 50 Hz of the link's clock
  std::chrono::milliseconds period{20};
  // Board seconds per wall second of an ECU that runs slower than the wall clock (cpsdrive-ecu
  // --time-scale, for a board with Verilated RTL): the steps are paced at period / time_scale of wall
  // time. The caller scales the deadline (a wall-clock wait) the same way.
  double time_scale = 1.0;
  int heartbeat_every_steps = 5;        // HOST_HEARTBEAT every 100 ms of control time
  std::string log_interface = "vcan0";  // the interface name in the candump log
};

// One control step as the host saw it.
struct step_record {
  std::uint64_t step = 0;
  bool answered = false;
  int policy_action = -1;  // the network's action the ECU reported (-1 when not answered)
  int source = -1;         // fw::actuation_source, or -1 (not answered: the host's fail-safe)
  std::int16_t steer_milli = 0, throttle_milli = 0, brake_milli = 0;  // what was applied
  std::int64_t latency_ns = -1;  // first SENSOR frame out to ACTUATION in; -1 when not answered
};

// Percentiles by nearest rank, in microseconds.
struct latency_summary {
  std::size_t samples = 0;
  double p50_us = 0, p99_us = 0, max_us = 0, mean_us = 0;
};
latency_summary summarise_ns(std::vector<std::int64_t> samples_ns);

struct session_figures {
  std::uint64_t steps = 0, answered = 0, deadline_misses = 0;
  std::uint64_t late_answers = 0;  // ACTUATION frames of an earlier step (arrived after its deadline)
  std::uint64_t longest_outage_steps = 0;
  // E2E and frame errors of the frames the host received, by kind.
  std::uint64_t e2e_wrong_crc = 0, e2e_repeated = 0, e2e_wrong_sequence = 0, e2e_some_lost = 0;
  std::uint64_t wrong_dlc = 0, bad_value = 0, unknown_id = 0;
  std::uint64_t foreign_host_frames =
      0;  // frames with the HOST's ids that the host did not send (an injector)
  std::uint64_t frames_sent = 0, frames_received = 0, bus_bits = 0;
  std::array<std::uint64_t, 3> by_source{};  // answered steps per actuation_source
  std::uint64_t ecu_status_frames = 0, ecu_fault_frames = 0, ecu_heartbeats = 0;
  int ecu_state = -1;  // last ECU_STATUS.ecu_state
  std::uint64_t ecu_override_count = 0, ecu_deadline_misses = 0, ecu_active_faults = 0, ecu_fault_count = 0;
  std::uint64_t ecu_inference_us_max = 0;
  std::vector<std::int64_t> latency_ns, activation_interval_ns;
  std::chrono::nanoseconds first_sent{}, last_answer{};
};

class hil_session {
 public:
  hil_session(ecu_link& link, session_options options, std::ostream* candump_log = nullptr);

  // Sends heartbeats and listens until the ECU is heard (ECU_HEARTBEAT or ECU_STATUS) or `timeout`
  // passes; false when it stayed silent.
  bool wait_for_ecu(std::chrono::milliseconds timeout);
  // One control step of env (its current state): the controls to apply.
  sim::vehicle_controls step(const sim::platoon_env& env);

  const session_figures& figures() const noexcept { return fig_; }
  const std::vector<step_record>& records() const noexcept { return records_; }
  double availability() const;                // answered / steps
  std::chrono::nanoseconds downtime() const;  // control time without an ECU command: misses x period
  // Bits of every frame the host sent or received over the control time (steps x period) at 500 kbit/s.
  double bus_load() const;

 private:
  bool on_frame(const fw::can_frame& f, std::chrono::nanoseconds t, std::uint8_t awaited_counter,
                bool awaiting, fw::actuation_raw* answer);
  void log(const fw::can_frame& f, std::chrono::nanoseconds t);
  void send_frames(std::span<const fw::can_frame> frames);

  ecu_link& link_;
  session_options options_;
  std::optional<can::log_writer> log_;
  fw::message_rx rx_{};
  session_figures fig_;
  std::vector<step_record> records_;
  std::uint64_t step_ = 0;
  std::uint64_t outage_ = 0;
  double held_lateral_offset_ = 0.0;  // the fail-safe's lane during an outage
  std::chrono::nanoseconds start_{};
  std::chrono::nanoseconds previous_answer_{};
  bool have_previous_answer_ = false;
};

}  // namespace cpsdrive::host::hil
