// cpsdrive::host::can::bench round-trip latency on a CAN interface, two ways in one process:
// - raw: two threads, each with a plain blocking CAN_RAW socket (no Boost, no codec); the floor that
//   the kernel (inside User-Mode Linux: its system calls) sets;
// - project: the same shape through the project's stack: host encodes SENSOR_EGO with the firmware
//   codec and E2E protection, sends it through socketcan_bus (Boost.Asio, its own io_context); the
//   "ECU" thread receives it as the message set's frame (socketcan_bus::receive_message_for) and runs
//   the checked receive (fw::receive: id, length, E2E, ranges), answers with an E2E-protected
//   ACTUATION carrying the same alive counter; the host runs the checked receive on that.
// The difference of the two is what the project's layers cost per round trip. Part of host/.
// See docs/can-bench.md.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cpsdrive::host::can::bench {

// Identifiers of the raw ping-pong: outside the vehicle message set, so a candump of the bench is
// not mistaken for traffic of the ECU.
inline constexpr std::uint32_t raw_ping_id = 0x7A0;
inline constexpr std::uint32_t raw_pong_id = 0x7A1;

struct ping_pong_options {
  std::string interface = "vcan0";
  std::size_t round_trips = 500;  // recorded
  std::size_t warmup = 50;        // done first and not recorded (caches, page faults, scheduler)
  // A lost frame ends the block with an error after this long instead of hanging the bench.
  std::chrono::milliseconds timeout{5000};
};

struct ping_pong_result {
  std::vector<double> rtt_us;    // one per recorded round trip
  double wall_seconds = 0.0;     // wall time of the recorded round trips
  std::uint64_t e2e_errors = 0;  // project: receiver statuses other than initial/ok (both sides)
  std::uint64_t decode_errors = 0;
  std::uint64_t mismatches = 0;  // a reply that does not answer its request (sequence / counter)
  std::string error;             // the first problem, empty when none
};

// Both throw std::system_error when a socket cannot be opened (no CAN, no such interface).
ping_pong_result run_raw_ping_pong(const ping_pong_options& options);
ping_pong_result run_project_ping_pong(const ping_pong_options& options);

// The codec and E2E work of one project round trip (encode + protect SENSOR_EGO, check + decode it,
// encode + protect ACTUATION, check + decode it) without any I/O, averaged over `iterations`, in
// microseconds: what the project adds that is not system calls.
double codec_cost_us(std::size_t iterations);

// Appends a block's samples and counters (keeps the first error).
void accumulate(ping_pong_result& total, const ping_pong_result& block);

struct latency_summary {
  std::size_t count = 0;
  double p50_us = 0.0;
  double p90_us = 0.0;
  double p99_us = 0.0;
  double mean_us = 0.0;
  double min_us = 0.0;
  double max_us = 0.0;
  double round_trips_per_s = 0.0;  // count / wall time of the recorded round trips
};
// Percentiles by nearest rank on the sorted samples (no interpolation: every figure is a measured RTT).
latency_summary summarize(std::vector<double> rtt_us, double wall_seconds);

}  // namespace cpsdrive::host::can::bench
