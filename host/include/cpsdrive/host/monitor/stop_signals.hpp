// cpsdrive::host::monitor SIGINT and SIGTERM as a request to stop: while a stop_signals object lives,
// the signals set a flag (and interrupt a blocking wait) instead of ending the process, so a long
// recording can finish cleanly (rename its files, print its summary). The previous actions come back
// when it is destroyed. One object at a time per process.
#pragma once

namespace cpsdrive::host::monitor {

class stop_signals {
 public:
  stop_signals();
  ~stop_signals();
  stop_signals(const stop_signals&) = delete;
  stop_signals& operator=(const stop_signals&) = delete;

  bool requested() const;
  int signal_number() const;  // the first signal caught, 0 when none
};

}  // namespace cpsdrive::host::monitor
