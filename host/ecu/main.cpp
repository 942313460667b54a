// `cpsdrive-ecu`: the ECU board as a process of its own. Runs the firmware on the emulated board
// (host/src/ecu: ecu_node) against a SocketCAN interface in real time (ecu_process.hpp), offers the
// board's UART as a pseudo-terminal and as a log file, loads a checked weight image into the
// accelerator, presses the board's reset switch on SIGUSR1 or the stdin command `reset`, and shuts down
// cleanly on SIGINT/SIGTERM (or `quit`), flushing its logs and writing its figures (--stats-json,
// atomically). Exit codes: 0 ok, 1 failure (the message names it), 2 bad command line.
// The in-process form of the same node is `cpsdrive hil --bus inproc`. See docs/hil.md.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli/args.hpp"
#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/base/nearest_rank.hpp"
#include "cpsdrive/host/ecu/ecu_node.hpp"
#include "cpsdrive/host/monitor/record_format.hpp"
#include "ecu_process.hpp"

namespace {

using namespace cpsdrive;

ecu_app::process_controls* g_controls = nullptr;

extern "C" void on_signal(int sig) {
  if (g_controls == nullptr) return;
  if (sig == SIGUSR1) {
    g_controls->reset_requests.fetch_add(1, std::memory_order_relaxed);
  } else if (sig == SIGUSR2) {
    g_controls->status_request.store(true, std::memory_order_relaxed);
  } else {
    g_controls->stop.store(true, std::memory_order_relaxed);
  }
}

void install_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocked receive returns and the loop sees the request
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGUSR1, SIGUSR2}) sigaction(sig, &sa, nullptr);
}

// Reads commands from stdin: reset, status, quit. End of input is not a quit (stdin may be /dev/null).
void command_thread(ecu_app::process_controls& controls) {
  std::string line;
  while (std::getline(std::cin, line)) {
    line.erase(std::remove_if(line.begin(), line.end(), [](unsigned char c) { return std::isspace(c); }),
               line.end());
    if (line == "reset") {
      controls.reset_requests.fetch_add(1);
    } else if (line == "status") {
      controls.status_request.store(true);
    } else if (line == "quit" || line == "exit") {
      controls.stop.store(true);
      return;
    } else if (!line.empty()) {
      std::cerr << "cpsdrive-ecu: unknown command '" << line << "' (reset, status, quit)" << std::endl;
    }
  }
}

nlohmann::json figures_json(const ecu_app::process_figures& f, const std::string& interface) {
  std::vector<std::int64_t> t = f.turnaround_ns;
  std::sort(t.begin(), t.end());
  const auto pct = [&](double q) {
    return t.empty() ? 0.0 : static_cast<double>(base::nearest_rank(t, q)) / 1000.0;
  };
  nlohmann::json j;
  j["interface"] = interface;
  j["seconds"] = f.seconds;
  j["frames_in"] = f.frames_in;
  j["frames_out"] = f.frames_out;
  j["send_errors"] = f.send_errors;
  j["boots"] = f.boots;
  j["board_boots"] = f.board_boots;
  j["reset_presses"] = f.reset_presses;
  j["steps"] = f.steps;
  j["actuations"] = f.actuations;
  j["deadline_misses"] = f.deadline_misses;
  j["fail_safe_entries"] = f.fail_safe_entries;
  j["recoveries"] = f.recoveries;
  j["e2e"] = {{"wrong_crc", f.e2e_crc},           {"repeated", f.e2e_repeated},
              {"wrong_sequence", f.e2e_sequence}, {"some_lost", f.e2e_some_lost},
              {"decode_errors", f.decode_errors}, {"incomplete_steps", f.incomplete_steps}};
  j["host_heartbeats"] = f.host_heartbeats;
  j["overrides"] = f.overrides;
  j["telemetry_records"] = f.telemetry_records;
  j["telemetry_dropped"] = f.telemetry_dropped;
  j["uart_bytes"] = f.uart_bytes;
  j["pty_dropped_bytes"] = f.pty_dropped;
  j["turnaround_samples"] = t.size();
  j["turnaround_p50_us"] = pct(0.5);
  j["turnaround_p99_us"] = pct(0.99);
  j["turnaround_max_us"] = t.empty() ? 0.0 : static_cast<double>(t.back()) / 1000.0;
  j["final_state"] = host::monitor::ecu_state_name(static_cast<std::uint8_t>(f.final_state));
  return j;
}

int run(int argc, char** argv) {
  CLI::App app{"cpsdrive-ecu: the ECU firmware on the emulated FPGA board, on a SocketCAN interface.",
               "cpsdrive-ecu"};
  app.footer(
      "Signals: SIGUSR1 presses the board's reset switch, SIGUSR2 prints the state, SIGINT/SIGTERM stop.\n"
      "stdin commands (--commands): reset, status, quit. See docs/hil.md.\n"
      "Exit codes: 0 ok, 1 failure, 2 bad command line.");
  std::string interface = "vcan0", weights = CPSDRIVE_DEFAULT_WEIGHTS, uart_log, pty_link, stats_json;
  bool pty = false, commands = false;
  std::string rtl = "none";
  double time_scale = 1.0;
  cli::option_set opts(app);
  opts.text("--interface", interface, "IF", "SocketCAN interface (vcan0 or a real one)");
  opts.text("--weights", weights, "FILE",
            "the accelerator's weight image (default: the committed default16.img)");
  opts.text("--uart-log", uart_log, "FILE", "write the UART's raw byte stream here (as it is sent)");
  opts.flag("--pty", pty, "offer the UART as a pseudo-terminal (its path is printed on stderr)");
  opts.text("--pty-link", pty_link, "PATH", "also a symlink to the pty at PATH (implies --pty)");
  opts.text("--stats-json", stats_json, "FILE", "write the ECU's figures as JSON at shutdown (atomically)");
  opts.flag("--commands", commands, "read commands from stdin: reset, status, quit");
  opts.text("--rtl", rtl, "LIST",
            "peripherals as Verilated RTL instead of the C++ models: uart, qei, gpio (comma-separated), all");
  opts.real("--time-scale", time_scale, 0.0001, 1.0, "S",
            "board seconds per wall second (below 1 for a board with RTL, which is slower than real time)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cpsdrive-ecu: " << e.what() << std::endl;
    return 2;
  }
  host::ecu::ecu_devices devices;
  try {
    devices = host::ecu::parse_rtl_devices(rtl);
  } catch (const std::invalid_argument& e) {
    std::cerr << "cpsdrive-ecu: --rtl: " << e.what() << std::endl;
    return 2;
  }
  try {
    ecu_app::process_options options;
    options.interface = interface;
    options.weights = host::ecu::read_checked_weights(weights);
    options.devices = devices;
    options.time_scale = time_scale;
    ecu_app::uart_outputs uart;
    if (!uart_log.empty()) uart.open_log(uart_log);
    if (pty || !pty_link.empty()) {
      const std::string path = uart.open_pty(pty_link);
      std::cerr << "cpsdrive-ecu: UART on " << path << (pty_link.empty() ? "" : " (" + pty_link + ")")
                << std::endl;
    }
    ecu_app::process_controls controls;
    g_controls = &controls;
    install_signals();
    if (commands) std::thread(command_thread, std::ref(controls)).detach();
    std::cerr << "cpsdrive-ecu: board up on " << interface << ", weights " << weights
              << (options.devices.any_rtl() ? ", RTL " + rtl : std::string()) << ", time scale " << time_scale
              << std::endl;
    const std::atomic<bool> verbose{false};
    const ecu_app::process_figures fig = ecu_app::run_ecu_process(options, uart, controls, verbose);
    g_controls = nullptr;
    if (!stats_json.empty()) {
      base::write_file_atomically(stats_json, figures_json(fig, interface).dump(2) + "\n", "ECU figures");
    }
    std::cerr << "cpsdrive-ecu: stopped after " << fig.seconds << " s, " << fig.steps << " steps"
              << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "cpsdrive-ecu: " << e.what() << std::endl;
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  return run(argc, argv);
}
