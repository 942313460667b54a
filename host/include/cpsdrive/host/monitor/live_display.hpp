// cpsdrive::host::monitor what the monitor shows while records arrive:
// - live (a terminal): one status line redrawn in place (carriage return and erase to the end of the
//   line, never a new line) at most every 100 ms, and once more at the end;
// - plain (a file or pipe): the same line as a line of its own every `every` records, so a log stays
//   readable;
// - quiet: nothing (the summary alone, printed by the caller).
// The line: step, state, speed (km/h), the eight LEDs, records ok / bad, position (m), heading (deg),
// wheel angle (deg), source and overrides.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>

#include "cpsdrive/fw/app/telemetry.h"
#include "cpsdrive/host/monitor/run_tracker.hpp"
#include "cpsdrive/host/monitor/telemetry_log.hpp"

namespace cpsdrive::host::monitor {

enum class display_mode { live, plain, quiet };

// "step 412 RUNNING  28.0 km/h  LED ●○○●○○○●  ok 120 bad 3  pos 803.412 m  hdg -12.3 deg
//  wheel 123.45 deg  POLICY ov 0" (one line, the essentials first; "-- km/h" without speed).
std::string status_line(const fw::telemetry_record& r, const decode_counts& counts, bool unicode);
// Before the first record: "waiting for records  ok 0 bad 3".
std::string waiting_line(const decode_counts& counts);
// The first `columns` characters of a UTF-8 line (each code point one column).
std::string cut_to_columns(const std::string& line, std::size_t columns);

class live_display {
 public:
  using clock_fn = std::chrono::steady_clock::time_point (*)();
  // columns: the terminal's width (live mode cuts the line to one column less, so it never wraps and
  // the carriage return always goes back to its start); 0 = no limit. now: the clock of the redraw
  // limit (tests give their own).
  live_display(std::ostream& out, display_mode mode, std::size_t every, bool unicode, std::size_t columns = 0,
               clock_fn now = &std::chrono::steady_clock::now);
  // A good record (and the counts including it).
  void record(const fw::telemetry_record& r, const decode_counts& counts);
  // After each chunk of input: the live line is redrawn when it changed and 100 ms have passed.
  void tick(const decode_counts& counts);
  // The final state: the live line redrawn and ended with a newline (nothing in the other modes).
  void finish(const decode_counts& counts);

 private:
  void draw(const decode_counts& counts);

  std::ostream& out_;
  display_mode mode_;
  std::size_t every_;
  bool unicode_;
  std::size_t columns_;
  clock_fn now_;
  std::optional<fw::telemetry_record> latest_;
  std::uint64_t since_line_ = 0;  // plain: records since the last line
  bool dirty_ = false;
  bool drawn_ = false;
  std::uint64_t drawn_bad_ = 0;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace cpsdrive::host::monitor
