// cpsdrive::host::monitor decoding of the ECU's UART telemetry (fw/app/telemetry.h) on the host: the
// firmware's own decoder (fw::telemetry_decoder_feed) fed from a byte stream, with every refused frame
// counted by kind in 64 bits, and the whole-log entry point (decode_telemetry, read_telemetry_log) that
// turns a recorded UART byte stream into its records, counts and run figures in one call.
// Depends on the firmware's telemetry record only; no I/O but read_telemetry_log's file read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <vector>

#include "cpsdrive/fw/app/telemetry.h"
#include "cpsdrive/host/monitor/run_tracker.hpp"

namespace cpsdrive::host::monitor {

// What came out of a byte stream. A bad frame is one a delimiter ended and the decoder refused; the
// decoding picks up again at the next delimiter, so a bad frame costs that frame only.
struct decode_counts {
  std::uint64_t bytes = 0;        // bytes fed
  std::uint64_t records = 0;      // good records (any version)
  std::uint64_t records_v1 = 0;   // of which version 1 (older logs: no leds, no speed)
  std::uint64_t bad_crc = 0;      // a well-formed frame whose CRC-16 does not match (corruption)
  std::uint64_t bad_format = 0;   // bad_cobs + bad_length + bad_version
  std::uint64_t bad_cobs = 0;     // the COBS structure is broken
  std::uint64_t bad_length = 0;   // a payload neither version has, or a frame longer than any record
  std::uint64_t bad_version = 0;  // CRC good, but the version byte is not the one of that length
  std::uint64_t bad() const { return bad_crc + bad_format; }
  friend bool operator==(const decode_counts&, const decode_counts&) = default;
};

// Incremental decoding: bytes in, records out, as they arrive (a record split across two feed calls
// is fine).
class telemetry_stream {
 public:
  telemetry_stream();
  // Calls on_record for every record completed by `bytes`, in order; counts() is up to date at each
  // call (that record included, later bytes not yet).
  void feed(std::span<const std::uint8_t> bytes,
            const std::function<void(const fw::telemetry_record&)>& on_record);
  // Appends every record completed by `bytes` to `out`, in order.
  void feed(std::span<const std::uint8_t> bytes, std::vector<fw::telemetry_record>& out);
  const decode_counts& counts() const { return counts_; }

 private:
  fw::telemetry_decoder decoder_{};
  decode_counts counts_;
};

// A whole recorded log, decoded.
struct telemetry_log {
  std::vector<fw::telemetry_record> records;  // the good ones, in order
  decode_counts counts;
  run_stats stats;                 // steps, distance, duration, speed, overrides (run_tracker.hpp)
  std::vector<track_point> track;  // the dead-reckoned position at each record
};

// Decodes a UART byte stream (e.g. what the ECU emulator's log file holds, or a board's
// uart().transmitted_bytes()). Bytes after the last delimiter are an unfinished frame: not counted.
telemetry_log decode_telemetry(std::span<const std::uint8_t> bytes);
// The same for a file; throws std::runtime_error "telemetry log '<path>': <reason>".
telemetry_log read_telemetry_log(const std::filesystem::path& path);

}  // namespace cpsdrive::host::monitor
