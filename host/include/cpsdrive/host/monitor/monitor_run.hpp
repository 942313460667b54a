// cpsdrive::host::monitor one monitoring run, the body of `cpsdrive monitor`: bytes from the input
// (byte_source.hpp) through the firmware's decoder (telemetry_log.hpp) into the dead reckoning
// (run_tracker.hpp), the live display, the CSV as it arrives and, at the end, the PNG. The caller
// owns the signals (stop_signals.hpp) and prints the summary.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "cpsdrive/host/monitor/live_display.hpp"
#include "cpsdrive/host/monitor/run_tracker.hpp"
#include "cpsdrive/host/monitor/telemetry_log.hpp"

namespace cpsdrive::host::monitor {

struct monitor_options {
  std::string input;     // a terminal, a log file or a FIFO
  bool follow = false;   // a regular file: keep reading as it grows, until stopped
  std::string csv_path;  // empty: no CSV
  std::string png_path;  // empty: no PNG
  display_mode display = display_mode::quiet;
  std::size_t every = 50;               // plain display: a line every `every` records
  bool unicode = true;                  // LED symbols ●○ (else * and .)
  std::size_t columns = 0;              // live display: the terminal's width (0: no limit)
  std::ostream* display_out = nullptr;  // where the display goes (required unless quiet)
};

enum class end_reason {
  end_of_input,  // end of the file, the terminal closed, the writers gone
  stopped,       // stop_requested() said so (SIGINT/SIGTERM)
};

struct monitor_result {
  decode_counts counts;
  run_stats stats;
  std::vector<track_point> track;
  end_reason end = end_reason::end_of_input;
  std::string input_kind;  // byte_source::describe()
};

// Runs until the input ends or stop_requested() returns true (asked between reads, at least every
// 100 ms). The input is opened first: a missing or unreadable input throws before any output file is
// created. A read error mid-run still commits the CSV and writes the PNG, then throws. Errors are
// std::runtime_error naming the file and the reason.
monitor_result run_monitor(const monitor_options& options, const std::function<bool()>& stop_requested);

}  // namespace cpsdrive::host::monitor
