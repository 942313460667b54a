// `cpsdrive scr-server`: the simulator behind TORCS' scr_server UDP protocol (host/scr/).
// Prints "listening on <addr>:<port>" on stdout (flushed: with --port 0 it is how a caller learns
// the port), a status line on stderr every few seconds, and exits 0 after ***shutdown*** (max
// steps, crash with --end-on-crash, SIGINT, SIGTERM).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/track.hpp"
#include "cpsdrive/host/scr/scr_server.hpp"

namespace cpsdrive::cli {
namespace {

std::atomic<host::scr_server*> running_server{nullptr};

extern "C" void on_stop_signal(int /*signal*/) {
  // Only atomic loads and stores: async-signal-safe. The loop then sends ***shutdown***.
  if (host::scr_server* s = running_server.load()) s->stop();
}

constexpr auto status_period = std::chrono::seconds(3);

void print_status(const host::scr_server& server, const char* what, double steps_per_s) {
  const host::scr_server_stats s = server.stats();
  std::cerr << "scr-server: " << what << ", steps " << s.steps << " (" << static_cast<long>(steps_per_s)
            << "/s), timeouts " << s.timeouts << ", ignored datagrams " << s.garbage << ", restarts "
            << s.restarts << "\n";
}

int run_scr_server(std::span<const std::string_view> args) {
  arg_parser p("cpsdrive scr-server",
               "Serve the cpsdrive world over TORCS' scr_server UDP protocol (SCR championship clients,\n"
               "gym_torcs' snakeoil). See docs/scr-protocol.md, section \"UDP server\".");
  p.add_option("port", "N", "UDP port; 0 = any free port (printed on stdout)", "3001");
  p.add_option("bind", "ADDR", "local address to bind", "0.0.0.0");
  p.add_option("track", "NAME", "built-in track", "oval");
  p.add_option("seed", "N", "world seed (traffic, leader profile, random conditions)", "0");
  p.add_option("weather", "W", "clear, rain, fog or random (per race, from the seed)", "clear");
  p.add_option("delay", "STEPS", "actuation delay in 20 ms ticks, 0..50", "0");
  p.add_option("cut-ins", "PER_MIN", "sudden lane changes per traffic car per minute", "0.5");
  p.add_option("max-steps", "N", "send ***shutdown*** and exit after N ticks in total; 0 = never", "0");
  p.add_option("timeout-ms", "MS", "wait for a control reply per tick, then reuse the last one", "10");
  p.add_option("gearbox", "MODE", "manual (the client's gear, as TORCS) or auto (simulator shifts)",
               "manual");
  p.add_option("restart-seed", "MODE", "world seed after (meta 1): same or next (seed + 1)", "same");
  p.add_flag("end-on-crash", "send ***shutdown*** and exit when the car collides or leaves the road");
  p.add_flag("realtime", "pace ticks to 20 ms of wall time");
  p.add_flag("quiet", "no status lines on stderr");
  p.parse(args);
  if (p.help_requested()) {
    std::cout << p.help_text();
    return exit_ok;
  }

  host::scr_server_options o;
  o.port = static_cast<std::uint16_t>(p.integer("port", 0, 65535));
  o.bind_address = p.value("bind");
  o.track = p.choice("track", sim::builtin_track_names());
  o.seed = p.unsigned_integer("seed");
  const std::vector<std::string> skies{"clear", "rain", "fog", "random"};
  const std::string sky = p.choice("weather", skies);
  o.conditions.random_weather = sky == "random";
  if (sky != "random") o.conditions.fixed_weather = *sim::parse_weather(sky);
  o.conditions.actuation_delay_steps =
      static_cast<int>(p.integer("delay", 0, sim::max_actuation_delay_steps));
  o.conditions.sudden_lane_change_per_min = p.real("cut-ins", 0.0, 60.0);
  o.max_steps = p.unsigned_integer("max-steps");
  o.answer_timeout = std::chrono::milliseconds(p.integer("timeout-ms", 0, 60000));
  const std::vector<std::string> gearboxes{"manual", "auto"};
  o.gearbox = p.choice("gearbox", gearboxes) == "auto" ? host::scr::scr_gearbox::automatic
                                                       : host::scr::scr_gearbox::manual;
  const std::vector<std::string> seeds{"same", "next"};
  o.on_restart =
      p.choice("restart-seed", seeds) == "next" ? host::restart_seed::next : host::restart_seed::same;
  o.end_on_crash = p.flag("end-on-crash");
  o.realtime = p.flag("realtime");
  const bool quiet = p.flag("quiet");

  host::scr_server server(o);
  std::cout << "listening on " << server.bound_address() << ":" << server.port() << std::endl;

  running_server.store(&server);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);

  using clock = std::chrono::steady_clock;
  const auto started = clock::now();
  auto last_print = started;
  std::uint64_t last_steps = 0;
  while (server.step() != host::step_outcome::finished) {
    if (quiet) continue;
    const auto now = clock::now();
    if (now - last_print >= status_period) {
      const std::uint64_t steps = server.stats().steps;
      const double dt = std::chrono::duration<double>(now - last_print).count();
      print_status(server, server.client_identified() ? "client identified" : "waiting for a client",
                   static_cast<double>(steps - last_steps) / dt);
      last_print = now;
      last_steps = steps;
    }
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  running_server.store(nullptr);
  if (!quiet) {
    const double s = std::chrono::duration<double>(clock::now() - started).count();
    print_status(server, "shut down", static_cast<double>(server.stats().steps) / std::max(s, 1e-9));
  }
  return exit_ok;
}

const command_registration registration{
    {"scr-server", "serve the simulator over TORCS' scr_server UDP protocol", run_scr_server}};

}  // namespace
}  // namespace cpsdrive::cli
