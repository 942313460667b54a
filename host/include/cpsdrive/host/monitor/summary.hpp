// cpsdrive::host::monitor the end-of-run summary of the telemetry, as text and as JSON: records, bad
// frames by kind, bytes, steps first..last, distance, duration, top speed, overrides.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "cpsdrive/host/monitor/run_tracker.hpp"
#include "cpsdrive/host/monitor/telemetry_log.hpp"

namespace cpsdrive::host::monitor {

// Two lines, e.g.
//   "120 records, 5 bad (crc 1, format 4: cobs 0, length 3, version 1), 4560 bytes"
//   "steps 3..122, distance 233.734 m in 29.9 s, max speed 7.798 m/s (28.1 km/h), overrides 0"
std::string summary_text(const decode_counts& counts, const run_stats& stats);
// Keys: records, records_v1, bad, bad_crc, bad_format, bad_cobs, bad_length, bad_version, bytes,
// first_step, last_step (null without records), distance_m, duration_s, max_speed_mps (null when no
// record carried a speed), overrides, restarts.
nlohmann::json summary_json(const decode_counts& counts, const run_stats& stats);

}  // namespace cpsdrive::host::monitor
