// `cpsdrive hil`: the hardware-in-the-loop run. The host (the simulator and the CAN gateway,
// hil_session) and the ECU (cpsdrive-ecu, the firmware on the emulated board) as two processes over
// SocketCAN, in lockstep with a deadline per control step and the fail-safe on a miss; or, with
// --bus inproc, the same ECU node in this process on the in-process bus (deterministic: the reference
// a SocketCAN run is compared with). Where the kernel has no CAN (these build machines), the command
// runs itself inside User-Mode Linux (scripts/uml/run-in-uml.sh) with vcan0 there, unasked.
// Prints the paper's metrics and the HIL figures; --json prints one JSON object. docs/hil.md.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/progress.hpp"
#include "cli/rl_options.hpp"
#include "cli/uml_rerun.hpp"
#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/host/ecu/ecu_node.hpp"
#include "cpsdrive/host/hil/ecu_child.hpp"
#include "cpsdrive/host/hil/hil_session.hpp"
#include "cpsdrive/host/hil/inproc_link.hpp"
#include "cpsdrive/host/hil/socketcan_link.hpp"
#include "cpsdrive/host/monitor/record_format.hpp"
#include "cpsdrive/sim/evaluation.hpp"

namespace cpsdrive::cli {
namespace {

namespace hil = cpsdrive::host::hil;

struct hil_options {
  std::string bus = "vcan";
  std::string interface = "vcan0";
  std::string ecu_interface;  // default: the host's (one bus); another one behind a gateway (cangw)
  std::string ecu;            // default: cpsdrive-ecu beside this program
  std::string weights = CPSDRIVE_SOURCE_DIR "/host/weights/default16.img";
  int episodes = 1;
  std::uint64_t seed_base = 5000;
  std::string weather = "clear";
  std::string track = "oval";
  int traffic = 6;
  double cut_ins = 0.5;
  int max_steps = 3000;
  double deadline_ms = 20.0;
  bool realtime = false;
  std::string ecu_rtl = "none";  // the ECU board's peripherals as Verilated RTL (uart, qei, gpio)
  double time_scale = 1.0;       // board seconds per wall second of the ECU process (--bus vcan)
  std::string log = "hil-bus.log";
  std::string uart_log = "hil-uart.log";
  std::string ecu_stats = "hil-ecu.json";
  std::string ecu_pty;  // a symlink to the ECU's UART pty (for picocom, screen, cpsdrive monitor)
  std::string actions_csv;
  std::string json_file;
  bool json = false;
  bool quiet = false;
  bool no_uml = false;
  bool inside_uml = false;
  int uml_timeout = 900;
  std::uint64_t kill_ecu_at = 0;  // 0 = never (steps count from 1 here)
  std::uint64_t reset_ecu_at = 0;
  int startup_timeout_ms = 10000;
  std::vector<std::string> argv;  // this command's own arguments, for the UML re-run
};

nlohmann::json latency_json(const hil::latency_summary& s, const std::string& prefix, nlohmann::json& j) {
  j[prefix + "_p50_us"] = s.p50_us;
  j[prefix + "_p99_us"] = s.p99_us;
  j[prefix + "_max_us"] = s.max_us;
  j[prefix + "_mean_us"] = s.mean_us;
  return j;
}

std::string one_decimal(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

void write_actions_csv(const std::string& path, const std::vector<hil::step_record>& records) {
  std::ostringstream out;
  out << "step,answered,policy_action,source,steer_milli,throttle_milli,brake_milli\n";
  for (const hil::step_record& r : records) {
    out << r.step << ',' << (r.answered ? 1 : 0) << ',' << r.policy_action << ',' << r.source << ','
        << r.steer_milli << ',' << r.throttle_milli << ',' << r.brake_milli << '\n';
  }
  base::write_file_atomically(path, out.str(), "actions CSV");
}

int run_hil(hil_options& o) {
  const bool vcan = o.bus == "vcan";
  if (!vcan && (o.kill_ecu_at != 0))
    throw usage_error("--kill-ecu-at-step: needs --bus vcan (the ECU is a process there)");
  if (o.max_steps < 1) throw usage_error("--max-steps: must be at least 1");
  host::ecu::ecu_devices devices;
  try {
    devices = host::ecu::parse_rtl_devices(o.ecu_rtl);
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("--ecu-rtl: ") + e.what());
  }
  if (devices.any_rtl() && !host::ecu::rtl_available())
    throw usage_error("--ecu-rtl: this build has no RTL co-simulation (configured with CPSDRIVE_RTL=OFF)");
  if (!vcan && o.time_scale != 1.0)
    throw usage_error("--time-scale: the in-process ECU runs in board time already; it is for --bus vcan");
  if (vcan) {
    if (o.ecu_interface.empty()) o.ecu_interface = o.interface;
    std::optional<std::string> problem = can_interface_problem(o.interface);
    if (!problem && o.ecu_interface != o.interface) problem = can_interface_problem(o.ecu_interface);
    if (problem) {
      if (o.no_uml || o.inside_uml) {
        std::cerr << "hil: " << *problem << (o.inside_uml ? "" : " (and --no-uml was given)") << std::endl;
        return exit_failure;
      }
      return rerun_in_uml("hil", o.argv, o.uml_timeout, o.quiet, *problem,
                          o.ecu_interface != o.interface ? 2 : 1);
    }
  }
  // The weights are checked here too, so a bad file is named before anything starts.
  std::vector<std::uint8_t> weights = host::ecu::read_checked_weights(o.weights);

  std::unique_ptr<hil::ecu_link> link;
  std::unique_ptr<hil::ecu_child> child;
  hil::inproc_link* inproc = nullptr;
  if (vcan) {
    link = std::make_unique<hil::socketcan_link>(o.interface);
    const std::string program = o.ecu.empty() ? program_directory() + "/cpsdrive-ecu" : o.ecu;
    std::vector<std::string> args{
        "--interface", o.ecu_interface, "--weights",    o.weights,
        "--rtl",       o.ecu_rtl,       "--time-scale", std::to_string(o.time_scale)};
    if (!o.uart_log.empty()) args.insert(args.end(), {"--uart-log", o.uart_log});
    if (!o.ecu_pty.empty()) args.insert(args.end(), {"--pty-link", o.ecu_pty});
    if (!o.ecu_stats.empty()) {
      std::error_code ec;
      std::filesystem::remove(o.ecu_stats, ec);  // a stale file must not pass for this run's
      args.insert(args.end(), {"--stats-json", o.ecu_stats});
    }
    child = std::make_unique<hil::ecu_child>(program, args);
  } else {
    auto l = std::make_unique<hil::inproc_link>(std::move(weights), devices);
    inproc = l.get();
    link = std::move(l);
  }

  std::ofstream bus_log;
  if (!o.log.empty()) {
    bus_log.open(o.log, std::ios::trunc);
    if (!bus_log) throw std::runtime_error("bus log '" + o.log + "': cannot be written");
  }
  hil::session_options so;
  // The deadline is a wait on the wall clock: an ECU slowed to time_scale gets it stretched alike.
  so.deadline = std::chrono::microseconds(static_cast<std::int64_t>(o.deadline_ms * 1000.0 / o.time_scale));
  so.time_scale = o.time_scale;
  // Board time costs nothing while idle, so the in-process run always keeps the car's 50 Hz: the ECU's
  // timers and periodic frames see the control period they would see in a car.
  so.realtime = o.realtime || !vcan;
  so.log_interface = vcan ? o.interface : "inproc";
  hil::hil_session session(*link, so, o.log.empty() ? nullptr : &bus_log);
  if (!session.wait_for_ecu(std::chrono::milliseconds(o.startup_timeout_ms))) {
    std::cerr << "hil: the ECU did not come up on " << link->name() << " within " << o.startup_timeout_ms
              << " ms" << std::endl;
    return exit_failure;
  }

  const std::vector<sim::weather> skies = parse_weather_list(o.weather);
  driving_task_options task;
  task.track = o.track;
  task.traffic = o.traffic;
  task.cut_ins = o.cut_ins;
  task.max_steps = o.max_steps;
  const std::int64_t total_steps = static_cast<std::int64_t>(skies.size()) * o.episodes * o.max_steps;
  progress_line progress("hil", "steps (at most)");
  std::uint64_t global_step = 0;
  std::optional<std::uint64_t> killed_at;
  const auto start = std::chrono::steady_clock::now();
  const sim::controls_policy policy = [&](const sim::platoon_env& env) {
    ++global_step;
    if (child && o.kill_ecu_at == global_step) {
      std::cerr << "hil: killing the ECU (SIGKILL) before step " << global_step << std::endl;
      child->kill_now();
      killed_at = global_step;
    }
    if (o.reset_ecu_at == global_step) {
      std::cerr << "hil: pressing the ECU's reset switch before step " << global_step << std::endl;
      if (child) child->press_reset();
      if (inproc != nullptr) inproc->ecu().press_reset_switch();
    }
    if (!o.quiet && global_step % 250 == 0)
      progress.update(static_cast<std::int64_t>(global_step), total_steps);
    // In-process, board time keeps the 50 Hz by itself; --realtime also holds the wall clock to it.
    if (inproc != nullptr && o.realtime) std::this_thread::sleep_until(start + (global_step - 1) * so.period);
    return session.step(env);
  };
  sim::evaluation_result all;
  sim::episode_aggregate aggregate;
  for (sim::weather sky : skies) {
    sim::platoon_env env(task.env_config(sky));
    std::vector<std::uint64_t> seeds;
    for (int i = 0; i < o.episodes; ++i) seeds.push_back(o.seed_base + static_cast<std::uint64_t>(i));
    sim::evaluation_result r = sim::evaluate_policy(env, policy, sim::reference_driver_params{}, seeds);
    for (const sim::evaluated_episode& e : r.episodes) {
      aggregate.add_episode(e.summary);
      all.episodes.push_back(e);
    }
  }
  all.aggregate = aggregate.summary();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.log.empty() && !bus_log.flush()) {
    throw std::runtime_error("bus log '" + o.log + "': write failed (disk full?)");
  }

  // The ECU: stopped cleanly (it writes its figures), unless it was killed.
  nlohmann::json ecu_json = nullptr;
  int ecu_exit = 0;
  if (child) {
    ecu_exit = child->stop();
    std::ifstream in(o.ecu_stats);
    if (in) {
      try {
        ecu_json = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception& e) {
        std::cerr << "hil: the ECU's figures '" << o.ecu_stats << "' are unreadable: " << e.what()
                  << std::endl;
      }
    }
  }

  const hil::session_figures& f = session.figures();
  const hil::latency_summary lat = hil::summarise_ns(f.latency_ns);
  const hil::latency_summary act = hil::summarise_ns(f.activation_interval_ns);
  const sim::aggregate_summary& a = all.aggregate;
  nlohmann::json j;
  j["bus"] = vcan ? o.interface : "inproc";
  j["ecu_rtl"] = o.ecu_rtl;
  j["time_scale"] = o.time_scale;
  j["clock"] = vcan ? "wall (CLOCK_REALTIME, kernel receive timestamps)" : "board time (deterministic)";
  j["episodes"] = a.episodes;
  j["seed_base"] = o.seed_base;
  j["steps"] = f.steps;
  j["answered"] = f.answered;
  j["deadline_misses"] = f.deadline_misses;
  j["deadline_us"] = static_cast<double>(so.deadline.count());
  j["late_answers"] = f.late_answers;
  latency_json(lat, "latency", j);
  j["activation_period_mean_us"] = act.mean_us;
  j["activation_period_p99_us"] = act.p99_us;
  j["bus_load"] = session.bus_load();
  if (inproc != nullptr) j["bus_load_medium"] = inproc->medium().load;
  j["e2e_errors"] = {{"wrong_crc", f.e2e_wrong_crc},
                     {"repeated", f.e2e_repeated},
                     {"wrong_sequence", f.e2e_wrong_sequence},
                     {"some_lost", f.e2e_some_lost},
                     {"wrong_dlc", f.wrong_dlc},
                     {"bad_value", f.bad_value},
                     {"unknown_id", f.unknown_id},
                     {"foreign_host_frames", f.foreign_host_frames}};
  j["overrides"] = f.by_source[1];
  j["fail_safe_answers"] = f.by_source[2];
  j["availability"] = session.availability();
  j["downtime_s"] = std::chrono::duration<double>(session.downtime()).count();
  j["longest_outage_s"] = static_cast<double>(f.longest_outage_steps) * 0.020;
  j["frames_sent"] = f.frames_sent;
  j["frames_received"] = f.frames_received;
  j["ecu_last_state"] = f.ecu_state < 0
                            ? std::string("unknown")
                            : host::monitor::ecu_state_name(static_cast<std::uint8_t>(f.ecu_state));
  j["ecu_inference_us_max"] = f.ecu_inference_us_max;
  j["collision_rate"] = a.collision_rate;
  j["behaviour_similarity"] = a.behaviour_similarity.mean;
  j["distance_m"] = a.distance_m.mean;
  j["speed_std_mps"] = a.speed_std_mps.mean;
  j["speed_ratio"] = a.speed_ratio.mean;
  j["total_reward"] = a.total_reward.mean;
  j["timesteps"] = a.timesteps.mean;
  nlohmann::json ends = nlohmann::json::array();
  for (const sim::evaluated_episode& e : all.episodes)
    ends.push_back({{"seed", e.seed}, {"end", e.end}, {"conditions", e.conditions}});
  j["episode_ends"] = ends;
  j["wall_seconds"] = wall_s;
  j["steps_per_second"] = wall_s > 0 ? static_cast<double>(f.steps) / wall_s : 0.0;
  if (killed_at) j["ecu_killed_before_step"] = *killed_at;
  if (child) j["ecu_exit_status"] = ecu_exit;
  if (inproc != nullptr) {
    const host::ecu::ecu_node& n = inproc->ecu();
    const fw::ecu_app& app = n.app();
    const hil::latency_summary turn = hil::summarise_ns(inproc->turnaround_ns());
    ecu_json = {{"steps", app.core.stats.steps},
                {"actuations", app.core.stats.actuations},
                {"turnaround_samples", turn.samples},
                {"turnaround_p50_us", turn.p50_us},
                {"turnaround_p99_us", turn.p99_us},
                {"turnaround_max_us", turn.max_us},
                {"boots", app.stats.boots},
                {"overrides", app.core.safety.stats.overrides},
                {"telemetry_records", app.stats.telemetry_records},
                {"uart_bytes", inproc->uart().size()}};
    if (!o.uart_log.empty()) {
      const std::vector<std::uint8_t>& u = inproc->uart();
      base::write_file_atomically(o.uart_log, std::string(u.begin(), u.end()), "UART log");
    }
  }
  j["ecu"] = ecu_json;
  if (!o.log.empty()) j["bus_log"] = o.log;
  if (!o.actions_csv.empty()) write_actions_csv(o.actions_csv, session.records());
  if (!o.json_file.empty()) base::write_file_atomically(o.json_file, j.dump(2) + "\n", "HIL report");
  if (o.json) {
    print_json(j);
  } else {
    std::cout << "HIL run on " << j["bus"].get<std::string>() << ": " << f.steps << " control steps, "
              << a.episodes << " episode(s), " << f.deadline_misses << " deadline misses (deadline "
              << o.deadline_ms << " ms)\n"
              << "  sensor-to-actuation latency p50 " << lat.p50_us << " us, p99 " << lat.p99_us
              << " us, max " << lat.max_us << " us; activation period mean " << act.mean_us << " us\n"
              << "  bus load " << 100.0 * session.bus_load() << " % of 500 kbit/s at 50 Hz; availability "
              << 100.0 * session.availability() << " %, downtime " << j["downtime_s"].get<double>() << " s\n"
              << "  E2E errors: " << j["e2e_errors"].dump() << "\n"
              << "  safety overrides " << f.by_source[1] << ", ECU fail-safe answers " << f.by_source[2]
              << "; ECU turnaround (last SENSOR frame in to ACTUATION out, board time) "
              << (ecu_json.is_object() && ecu_json.contains("turnaround_p50_us")
                      ? "p50 " + one_decimal(ecu_json["turnaround_p50_us"].get<double>()) + " us, p99 " +
                            one_decimal(ecu_json["turnaround_p99_us"].get<double>()) + " us"
                      : std::string("not reported (the ECU did not stop cleanly)"))
              << "\n"
              << "  collision rate " << a.collision_rate << ", behaviour similarity "
              << a.behaviour_similarity.mean << ", distance " << a.distance_m.mean << " m, speed ratio "
              << a.speed_ratio.mean << ", total reward " << a.total_reward.mean << ", timesteps "
              << a.timesteps.mean << "\n"
              << "  " << static_cast<int>(j["steps_per_second"].get<double>()) << " steps/s; bus log "
              << o.log << std::endl;
  }
  return exit_ok;
}

command_runner setup_hil(CLI::App& app) {
  auto o = std::make_shared<hil_options>();
  option_set opts(app);
  opts.footer(
      "Runs the DDQN ECU in the loop: the simulator and CAN gateway here, the firmware on the emulated board "
      "in\n"
      "cpsdrive-ecu, over SocketCAN (inside User-Mode Linux where this kernel has no CAN). See docs/hil.md.");
  opts.choice("--bus", o->bus, {"vcan", "inproc"}, "BUS",
              "vcan: two processes over SocketCAN; inproc: the ECU in this process on the in-process bus");
  opts.text("--interface", o->interface, "IF", "SocketCAN interface");
  opts.text("--ecu-interface", o->ecu_interface, "IF",
            "the ECU's interface when it sits behind a gateway (cangw); default: --interface");
  opts.text("--ecu", o->ecu, "PATH", "the cpsdrive-ecu program (default: beside cpsdrive)");
  opts.text("--weights", o->weights, "FILE",
            "the accelerator's weight image (default: the committed default16.img)");
  opts.integer("--episodes", o->episodes, 1, 100000, "N", "episodes per weather");
  opts.whole_number("--seed-base", o->seed_base, "N", "first episode seed");
  weather_list_option(opts, o->weather);
  opts.choice("--track", o->track, sim::builtin_track_names(), "NAME", "built-in track");
  opts.integer("--traffic", o->traffic, 0, 64, "N", "traffic cars");
  opts.real("--cut-ins", o->cut_ins, 0.0, 60.0, "PER_MIN", "sudden lane changes per traffic car per minute");
  opts.integer("--max-steps", o->max_steps, 1, 10'000'000, "N", "episode length limit in 20 ms steps");
  opts.real("--deadline-ms", o->deadline_ms, 0.1, 1000.0, "MS",
            "per step: SENSOR frames out to ACTUATION in");
  opts.flag("--realtime", o->realtime, "pace the steps at 50 Hz of wall time, as a car would");
  opts.text(
      "--ecu-rtl", o->ecu_rtl, "LIST",
      "the ECU board's peripherals as Verilated RTL: uart, qei, gpio (comma-separated), all (docs/rtl.md)");
  opts.real("--time-scale", o->time_scale, 0.0001, 1.0, "S",
            "board seconds per wall second of the ECU process (--bus vcan): below 1 for an RTL board");
  opts.text("--log", o->log, "FILE", "the bus traffic as a candump -L log (default hil-bus.log)");
  opts.text("--uart-log", o->uart_log, "FILE", "the ECU's UART byte stream (default hil-uart.log)");
  opts.text("--ecu-pty", o->ecu_pty, "PATH",
            "the ECU offers its UART as a pty, linked at PATH (cpsdrive monitor --input PATH)");
  opts.text("--ecu-stats", o->ecu_stats, "FILE",
            "where cpsdrive-ecu writes its figures (default hil-ecu.json)");
  opts.text("--actions-csv", o->actions_csv, "FILE", "one row per step: the ECU's decision (atomically)");
  opts.text("--json-file", o->json_file, "FILE", "the report as JSON, written atomically");
  opts.flag("--json", o->json, "print the report as one JSON object on stdout");
  opts.flag("--quiet", o->quiet, "no progress lines");
  opts.flag("--no-uml", o->no_uml,
            "fail instead of running inside User-Mode Linux when the kernel has no CAN");
  opts.flag("--inside-uml", o->inside_uml, "(set by the UML re-run itself)");
  opts.integer("--uml-timeout", o->uml_timeout, 10, 86400, "S", "wall time for the UML run");
  opts.whole_number("--kill-ecu-at-step", o->kill_ecu_at, "N",
                    "fault test: SIGKILL the ECU before step N (1-based)");
  opts.whole_number("--reset-ecu-at-step", o->reset_ecu_at, "N",
                    "fault test: press the ECU's reset switch before step N");
  opts.integer("--startup-timeout-ms", o->startup_timeout_ms, 100, 600000, "MS",
               "how long to wait for the ECU");
  return [o] {
    o->argv = own_arguments("hil");
    return run_hil(*o);
  };
}

const command_registration registration{
    {"hil",
     "the hardware-in-the-loop run: host and ECU over SocketCAN (vcan, in UML if needed) or in-process",
     setup_hil}};

}  // namespace
}  // namespace cpsdrive::cli
