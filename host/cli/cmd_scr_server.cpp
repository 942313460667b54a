// `cpsdrive scr-server`: the simulator behind TORCS' scr_server UDP protocol (host/scr/).
// Prints "listening on <addr>:<port>" (flushed: with --port 0 it is how a caller learns the port) on
// stdout, or on stderr with --json, a status line on stderr every few seconds, and exits 0 after
// ***shutdown*** (max steps, crash with --end-on-crash, SIGINT, SIGTERM); with --json the end-of-run
// counters are then one JSON document on stdout.
#include <algorithm>
#include <atomic>
#include <boost/asio/ip/address.hpp>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cpsdrive/host/scr/scr_server.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/track.hpp"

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
            << s.restarts << ", clients taken over " << s.takeovers << "\n";
}

struct scr_server_cli {
  host::scr_server_options server;  // its defaults are the options' defaults
  int port = 3001;
  std::string weather = "clear";
  int delay = 0;
  double cut_ins = 0.5;
  int timeout_ms = 10;
  std::string gearbox = "manual";
  std::string restart_seed = "same";
  bool quiet = false;
  bool json = false;
};

int run_scr_server(scr_server_cli& c) {
  host::scr_server_options& o = c.server;
  o.port = static_cast<std::uint16_t>(c.port);
  o.conditions.random_weather = c.weather == "random";
  if (c.weather != "random") o.conditions.fixed_weather = *sim::parse_weather(c.weather);
  o.conditions.actuation_delay_steps = c.delay;
  o.conditions.sudden_lane_change_per_min = c.cut_ins;
  o.answer_timeout = std::chrono::milliseconds(c.timeout_ms);
  o.gearbox = c.gearbox == "auto" ? host::scr::scr_gearbox::automatic : host::scr::scr_gearbox::manual;
  o.on_restart = c.restart_seed == "next" ? host::restart_seed::next : host::restart_seed::same;

  host::scr_server server(o);
  (c.json ? std::cerr : std::cout) << "listening on " << server.bound_address() << ":" << server.port()
                                   << std::endl;

  running_server.store(&server);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);

  using clock = std::chrono::steady_clock;
  const auto started = clock::now();
  auto last_print = started;
  std::uint64_t last_steps = 0;
  while (server.step() != host::step_outcome::finished) {
    if (c.quiet) continue;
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
  const double wall_s = std::max(std::chrono::duration<double>(clock::now() - started).count(), 1e-9);
  const host::scr_server_stats s = server.stats();
  if (!c.quiet) print_status(server, "shut down", static_cast<double>(s.steps) / wall_s);
  if (c.json) {
    print_json({{"command", "scr-server"},
                {"bind_address", server.bound_address()},
                {"port", server.port()},
                {"track", o.track},
                {"seed", o.seed},
                {"steps", s.steps},
                {"episode_steps", s.episode_steps},
                {"timeouts", s.timeouts},
                {"ignored_datagrams", s.garbage},
                {"identifications", s.identifications},
                {"restarts", s.restarts},
                {"controls_received", s.controls_received},
                {"takeovers", s.takeovers},
                {"wall_seconds", wall_s},
                {"steps_per_second", static_cast<double>(s.steps) / wall_s}});
  }
  return exit_ok;
}

command_runner setup_scr_server(CLI::App& app) {
  auto c = std::make_shared<scr_server_cli>();
  host::scr_server_options& o = c->server;
  c->port = o.port;
  option_set opts(app);
  opts.footer(
      "Serves the cpsdrive world over TORCS' scr_server UDP protocol (SCR championship clients,\n"
      "gym_torcs' snakeoil). See docs/scr-protocol.md, section \"UDP server\".");
  opts.integer("--port", c->port, 0, 65535, "N", "UDP port; 0 = any free port (printed)");
  // A malformed address is a bad command line (exit 2), checked before anything starts; an address
  // that parses but cannot be bound (not this machine's, the port taken) is a runtime failure (exit 1).
  opts.checked_text("--bind", o.bind_address, "ADDR", "local IPv4 or IPv6 address to bind",
                    [](const std::string& text) -> std::string {
                      boost::system::error_code ec;
                      boost::asio::ip::make_address(text, ec);
                      return ec ? "'" + text + "' is not an IPv4 or IPv6 address" : std::string();
                    });
  opts.choice("--track", o.track, sim::builtin_track_names(), "NAME", "built-in track");
  opts.whole_number("--seed", o.seed, "N", "world seed (traffic, leader profile, random conditions)");
  opts.choice("--weather", c->weather, {"clear", "rain", "fog", "random"}, "W",
              "sky; random = per race, from the seed");
  opts.integer("--delay", c->delay, 0, sim::max_actuation_delay_steps, "STEPS",
               "actuation delay in 20 ms ticks");
  opts.real("--cut-ins", c->cut_ins, 0.0, 60.0, "PER_MIN", "sudden lane changes per traffic car per minute");
  opts.whole_number("--max-steps", o.max_steps, "N",
                    "send ***shutdown*** and exit after N ticks in total; 0 = never");
  // At least 1 ms: with 0 the server would never read the socket and no control would ever apply.
  opts.integer("--timeout-ms", c->timeout_ms, 1, 60000, "MS",
               "wait for a control reply per tick, then reuse the last one");
  opts.whole_number("--lost-after", o.lost_after_ticks, "TICKS",
                    "the client counts as lost after TICKS ticks without a reply; another client's init "
                    "then starts a new race; 0 = never");
  opts.choice("--gearbox", c->gearbox, {"manual", "auto"}, "MODE",
              "manual (the client's gear, as TORCS) or auto (simulator shifts)");
  opts.choice("--restart-seed", c->restart_seed, {"same", "next"}, "MODE",
              "world seed after (meta 1): same or next (seed + 1)");
  opts.flag("--end-on-crash", o.end_on_crash,
            "send ***shutdown*** and exit when the car collides or leaves the road");
  opts.flag("--realtime", o.realtime, "pace ticks to 20 ms of wall time");
  opts.flag("--quiet", c->quiet, "no status lines on stderr");
  opts.flag(
      "--json", c->json,
      "print the end-of-run counters as one JSON document on stdout (the listening line goes to stderr)");
  return [c] { return run_scr_server(*c); };
}

const command_registration registration{
    {"scr-server", "serve the simulator over TORCS' scr_server UDP protocol", setup_scr_server}};

}  // namespace
}  // namespace cpsdrive::cli
