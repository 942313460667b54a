// cpsdrive::host::can::bench sustained throughput without loss: one socketcan_bus sends frames carrying
// a sequence number as fast as the bus takes them (async_send chained on completion), another
// socketcan_bus receives and checks that every number arrives exactly once and in order, and that
// the kernel dropped nothing (SO_RXQ_OVFL). Part of host/. See docs/can-bench.md.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace cpsdrive::host::can::bench {

inline constexpr std::uint32_t throughput_id = 0x7B0;

struct throughput_options {
  std::string interface = "vcan0";
  std::size_t frames = 20'000;
  int receive_buffer_bytes = 4 << 20;  // SO_RCVBUF asked for (1 MiB loses frames in UML)
  // The receiver gives up when the sender has finished and nothing arrived for this long.
  std::chrono::milliseconds idle_timeout{1000};
};

struct throughput_result {
  std::size_t sent = 0;
  std::size_t received = 0;
  std::uint64_t rx_dropped = 0;  // the kernel's count (SO_RXQ_OVFL)
  std::uint64_t missing = 0;     // sequence numbers never received
  std::uint64_t duplicates = 0;
  std::uint64_t out_of_order = 0;  // frames whose number was not the previous one + 1
  std::uint64_t tx_retries = 0;
  std::uint64_t tx_failed = 0;
  double seconds = 0.0;  // first send to last receive
  double frames_per_s = 0.0;
  // The sender's own rate: above frames_per_s when the receiver lags and the socket buffer absorbs
  // the backlog (then the run is lossless only because the buffer holds the burst).
  double send_seconds = 0.0;
  double send_frames_per_s = 0.0;
  // The receive buffer: Linux doubles the value set (bookkeeping overhead) and caps a plain SO_RCVBUF
  // at net.core.rmem_max; root may exceed that with SO_RCVBUFFORCE, which the bench then uses.
  int rcvbuf_requested = 0;
  int rcvbuf_effective = 0;    // getsockopt(SO_RCVBUF) after socketcan_options.receive_buffer_bytes
  long rmem_max = -1;          // /proc/sys/net/core/rmem_max, -1 when unreadable
  bool rcvbuf_capped = false;  // the kernel gave less than asked for
  bool rcvbuf_forced = false;  // SO_RCVBUFFORCE was used to get past the cap
  int rcvbuf_final = 0;        // getsockopt(SO_RCVBUF) the run used
  std::string error;           // the first problem, empty when none

  bool lossless() const {
    return error.empty() && received == sent && missing == 0 && duplicates == 0 && out_of_order == 0 &&
           rx_dropped == 0 && tx_failed == 0;
  }
};

throughput_result run_throughput(const throughput_options& options);

}  // namespace cpsdrive::host::can::bench
