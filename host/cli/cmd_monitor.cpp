// `cpsdrive monitor`: the ECU's UART telemetry on the monitoring machine (host/monitor, docs/monitor.md).
// Reads a pseudo-terminal (the ECU emulator's UART), a serial port or a recorded log, decodes the
// records with the firmware's own decoder, shows a live status line (or a plain line every N records),
// records a CSV as it arrives and a trajectory PNG at the end, and prints a summary (or --json).
// SIGINT/SIGTERM end the run cleanly: the CSV is renamed into place, the PNG drawn, the summary printed.
#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cpsdrive/host/monitor/monitor_run.hpp"
#include "cpsdrive/host/monitor/stop_signals.hpp"
#include "cpsdrive/host/monitor/summary.hpp"

namespace cpsdrive::cli {
namespace {

namespace mon = host::monitor;

struct monitor_cli_options {
  std::string input;
  bool follow = false;
  std::size_t every = 50;
  bool quiet = false;
  std::string csv;
  std::string png;
  bool json = false;
  bool ascii = false;
};

// The first of LC_ALL, LC_CTYPE, LANG that is set decides whether the terminal takes UTF-8 symbols.
bool locale_is_utf8() {
  for (const char* name : {"LC_ALL", "LC_CTYPE", "LANG"}) {
    const char* v = std::getenv(name);
    if (v == nullptr || *v == '\0') continue;
    const std::string s = v;
    return s.find("UTF-8") != std::string::npos || s.find("utf8") != std::string::npos ||
           s.find("utf-8") != std::string::npos || s.find("UTF8") != std::string::npos;
  }
  return false;
}

int run_monitor_command(const monitor_cli_options& c) {
  mon::monitor_options o;
  o.input = c.input;
  o.follow = c.follow;
  o.csv_path = c.csv;
  o.png_path = c.png;
  o.every = c.every;
  o.unicode = !c.ascii && locale_is_utf8();
  // stdout holds the summary (or the JSON document alone); the display goes where it may.
  std::ostream& display_out = c.json ? std::cerr : std::cout;
  const int display_fd = c.json ? STDERR_FILENO : STDOUT_FILENO;
  o.display_out = &display_out;
  o.display = c.quiet                     ? mon::display_mode::quiet
              : ::isatty(display_fd) == 1 ? mon::display_mode::live
                                          : mon::display_mode::plain;

  winsize ws{};
  if (o.display == mon::display_mode::live && ::ioctl(display_fd, TIOCGWINSZ, &ws) == 0)
    o.columns = ws.ws_col;

  const mon::stop_signals signals;
  const mon::monitor_result r = mon::run_monitor(o, [&] { return signals.requested(); });
  const bool stopped = r.end == mon::end_reason::stopped;
  if (stopped) std::cerr << "monitor: stopped by signal " << signals.signal_number() << "\n";
  if (c.json) {
    nlohmann::json j = mon::summary_json(r.counts, r.stats);
    j["command"] = "monitor";
    j["input"] = c.input;
    j["input_kind"] = r.input_kind;
    j["end"] = stopped ? "stopped" : "end of input";
    j["csv_path"] = c.csv.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.csv);
    j["png_path"] = c.png.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.png);
    print_json(j);
  } else {
    const std::string text = mon::summary_text(r.counts, r.stats);
    std::size_t at = 0;
    while (at < text.size()) {  // each line prefixed, as the other commands' summaries
      const std::size_t nl = text.find('\n', at);
      std::cout << "monitor: " << text.substr(at, nl - at) << "\n";
      at = nl == std::string::npos ? text.size() : nl + 1;
    }
    if (!c.csv.empty()) std::cout << "monitor: csv " << c.csv << "\n";
    if (!c.png.empty()) std::cout << "monitor: png " << c.png << "\n";
    std::cout.flush();
  }
  return exit_ok;
}

command_runner setup_monitor(CLI::App& app) {
  auto c = std::make_shared<monitor_cli_options>();
  option_set opts(app);
  opts.footer(
      "Decodes the ECU's UART telemetry (one record per wheel revolution: COBS + CRC-16, version 2 with\n"
      "LEDs and speed, version 1 read too) from a pseudo-terminal such as the one cpsdrive-ecu offers,\n"
      "a serial port (put in raw mode, 115200 baud) or a recorded log. Bad records are counted by kind,\n"
      "never fatal. A terminal on stdout gets one status line redrawn in place; otherwise a plain line\n"
      "every --every records. SIGINT/SIGTERM stop cleanly. Exit 1 when the input cannot be opened or\n"
      "read. See docs/monitor.md.");
  opts.text("--input", c->input, "PATH", "pty, serial port, log file of raw UART bytes, or FIFO", true);
  opts.flag("--follow", c->follow,
            "a log file: keep reading as it grows (like tail -f) until SIGINT/SIGTERM");
  opts.integer("--every", c->every, 1, 100'000'000, "N", "without a terminal: a status line every N records");
  opts.flag("--quiet", c->quiet, "no status lines, only the summary");
  opts.text("--csv", c->csv, "FILE",
            "every good record, written as it arrives to FILE.part, renamed at the end");
  opts.text("--png", c->png, "FILE", "the dead-reckoned trajectory as a PNG, written at the end");
  opts.flag("--json", c->json,
            "print the summary as one JSON document on stdout (status lines go to stderr)");
  opts.flag("--ascii", c->ascii, "LEDs as * and . (default: ● and ○ when the locale is UTF-8)");
  return [c] { return run_monitor_command(*c); };
}

const command_registration registration{
    {"monitor", "show and record the ECU's UART telemetry (pty, serial port or log)", setup_monitor}};

}  // namespace
}  // namespace cpsdrive::cli
