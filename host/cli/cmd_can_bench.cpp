// `cpsdrive can-bench`: what the project's CAN stack costs on a real SocketCAN interface (run it on vcan
// inside User-Mode Linux): round-trip latency raw (plain CAN_RAW) against the project's path
// (socketcan_bus + firmware codec + E2E), interleaved so machine noise hits both alike; lossless
// sustained throughput; and the bus load of one control step (exact, worst case, in-process medium).
// Exit 1 when the project's p50 overhead exceeds --max-overhead or anything was lost or failed E2E.
// See docs/can-bench.md.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/progress.hpp"
#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/host/can/bench/bus_load.hpp"
#include "cpsdrive/host/can/bench/ping_pong.hpp"
#include "cpsdrive/host/can/bench/throughput.hpp"

namespace cpsdrive::cli {
namespace {

namespace bench = host::can::bench;

double overhead_pct(double raw, double project) {
  return raw > 0.0 ? 100.0 * (project - raw) / raw : 0.0;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

nlohmann::json json_latency(const bench::latency_summary& s, const bench::ping_pong_result& r) {
  return {{"count", s.count},           {"p50_us", s.p50_us},
          {"p90_us", s.p90_us},         {"p99_us", s.p99_us},
          {"mean_us", s.mean_us},       {"min_us", s.min_us},
          {"max_us", s.max_us},         {"round_trips_per_s", s.round_trips_per_s},
          {"e2e_errors", r.e2e_errors}, {"decode_errors", r.decode_errors},
          {"mismatches", r.mismatches}, {"error", r.error}};
}

struct bench_options {
  std::string interface = "vcan0";
  std::size_t round_trips = 2000;
  std::size_t warmup = 200;
  std::size_t blocks = 4;
  std::size_t frames = 20000;
  int rcvbuf = 4194304;
  double max_overhead = 10.0;
  bool json = false;
  std::string json_file;
};

int run_can_bench(const bench_options& opt) {
  const std::string& iface = opt.interface;
  const std::size_t round_trips = opt.round_trips;
  const std::size_t warmup = opt.warmup;
  const std::size_t blocks = opt.blocks;
  const std::size_t frames = opt.frames;
  const int rcvbuf = opt.rcvbuf;
  const double max_overhead = opt.max_overhead;
  if (round_trips < blocks) {
    throw usage_error("--round-trips: value " + std::to_string(round_trips) + " is fewer than the " +
                      std::to_string(blocks) + " blocks (--blocks)");
  }

  // 1 + 2: raw and project ping-pong in alternating blocks, ABBA order (raw, project, project, raw,
  // ...) so that a slow drift of the machine (another guest, thermal, the host's page cache) is paid
  // by both kinds equally.
  bench::ping_pong_result raw_total;
  bench::ping_pong_result project_total;
  progress_line progress("can-bench: ping-pong", "blocks", std::chrono::milliseconds(0));
  for (std::size_t b = 0; b < blocks; ++b) {
    bench::ping_pong_options o;
    o.interface = iface;
    o.round_trips = round_trips / blocks + (b < round_trips % blocks ? 1 : 0);
    o.warmup = warmup / blocks + (b < warmup % blocks ? 1 : 0);
    const bool raw_first = b % 2 == 0;
    for (int k = 0; k < 2; ++k) {
      if ((k == 0) == raw_first) {
        bench::accumulate(raw_total, bench::run_raw_ping_pong(o));
      } else {
        bench::accumulate(project_total, bench::run_project_ping_pong(o));
      }
      progress.update(static_cast<std::int64_t>(2 * b + static_cast<std::size_t>(k) + 1),
                      static_cast<std::int64_t>(2 * blocks));
    }
  }
  const bench::latency_summary raw = bench::summarize(raw_total.rtt_us, raw_total.wall_seconds);
  const bench::latency_summary project = bench::summarize(project_total.rtt_us, project_total.wall_seconds);
  const double over_p50 = overhead_pct(raw.p50_us, project.p50_us);
  const double over_mean = overhead_pct(raw.mean_us, project.mean_us);
  const double over_p99 = overhead_pct(raw.p99_us, project.p99_us);

  // 3: throughput.
  std::cerr << "can-bench: throughput, " << frames << " frames" << std::endl;
  bench::throughput_options to;
  to.interface = iface;
  to.frames = frames;
  to.receive_buffer_bytes = rcvbuf;
  const bench::throughput_result tp = bench::run_throughput(to);

  // What the codec and E2E cost per round trip without I/O: separates them from the system calls.
  const double codec_us = bench::codec_cost_us(100'000);

  // 4: bus load of one control step.
  const bench::bus_load_result load = bench::measure_control_step_load(500'000.0, 20.0);

  // ---------------------------------------------------------------- table
  std::ostringstream t;
  t << "can-bench on " << iface << ": " << round_trips << " round trips per kind in " << blocks
    << " alternating blocks (+" << warmup << " warm-up)\n\n";
  t << "round trip [us]   raw CAN_RAW   project (bus+codec+E2E)   overhead\n";
  auto row = [&](const char* name, double a, double b, bool with_overhead) {
    t << std::left << std::setw(16) << name << std::right << std::setw(12) << fixed(a, 1) << std::setw(27)
      << fixed(b, 1);
    if (with_overhead) t << std::setw(10) << (fixed(overhead_pct(a, b), 1) + " %");
    t << "\n";
  };
  row("p50", raw.p50_us, project.p50_us, true);
  row("p90", raw.p90_us, project.p90_us, true);
  row("p99", raw.p99_us, project.p99_us, true);
  row("mean", raw.mean_us, project.mean_us, true);
  row("min", raw.min_us, project.min_us, false);
  row("max", raw.max_us, project.max_us, false);
  row("round trips/s", raw.round_trips_per_s, project.round_trips_per_s, false);
  t << "codec + E2E work of one round trip without I/O: " << fixed(codec_us, 2) << " us\n";
  t << "E2E errors " << project_total.e2e_errors << ", decode errors " << project_total.decode_errors
    << ", mismatched answers " << raw_total.mismatches + project_total.mismatches << "\n\n";

  t << "throughput: " << tp.received << "/" << tp.sent << " frames in " << fixed(tp.seconds, 3)
    << " s = " << fixed(tp.frames_per_s, 0) << " frames/s (sender alone " << fixed(tp.send_frames_per_s, 0)
    << " frames/s); missing " << tp.missing << ", duplicates " << tp.duplicates << ", out of order "
    << tp.out_of_order << ", rx_dropped " << tp.rx_dropped << ", tx_retries " << tp.tx_retries << "\n";
  t << "  receive buffer: asked " << tp.rcvbuf_requested << " B, got " << tp.rcvbuf_effective
    << " B (net.core.rmem_max " << tp.rmem_max << ")";
  if (tp.rcvbuf_capped)
    t << ", capped" << (tp.rcvbuf_forced ? ": SO_RCVBUFFORCE -> " : ": SO_RCVBUFFORCE refused, ran with ")
      << tp.rcvbuf_final << " B";
  t << "\n\n";

  t << "bus load of one control step at " << fixed(load.bitrate_bps / 1000.0, 0) << " kbit/s, "
    << fixed(load.step_ms, 0) << " ms (" << fixed(load.step_bits, 0) << " bit times)\n";
  t << "frame                  id   nominal  exact (stuff)  worst\n";
  for (const bench::frame_bits& f : load.frames) {
    char line[96];
    std::snprintf(line, sizeof line, "%-20s 0x%03X  %7u  %5u (%5u)  %5u\n", f.name.c_str(), f.id, f.nominal,
                  f.exact, f.stuff, f.worst);
    t << line;
  }
  t << "total bits" << std::string(17, ' ') << std::setw(7) << load.nominal_bits << std::setw(7)
    << load.exact_bits << std::setw(16) << load.worst_bits << "\n";
  t << "load: nominal " << fixed(load.nominal_pct, 2) << " %, exact " << fixed(load.exact_pct, 2)
    << " %, worst " << fixed(load.worst_pct, 2) << " %; inproc_medium " << fixed(load.inproc_pct, 2) << " % ("
    << load.inproc_bits << " bits, " << (load.inproc_agrees ? "agrees with" : "DISAGREES with")
    << " the worst case)\n";

  // ---------------------------------------------------------------- verdict
  std::vector<std::string> failures;
  if (!raw_total.error.empty()) failures.push_back("raw ping-pong: " + raw_total.error);
  if (!project_total.error.empty()) failures.push_back("project ping-pong: " + project_total.error);
  if (project_total.e2e_errors != 0)
    failures.push_back(std::to_string(project_total.e2e_errors) + " E2E checks not ok/initial");
  if (raw.count != round_trips || project.count != round_trips)
    failures.push_back("round trips recorded: raw " + std::to_string(raw.count) + ", project " +
                       std::to_string(project.count) + " of " + std::to_string(round_trips));
  if (over_p50 > max_overhead)
    failures.push_back("project p50 overhead " + fixed(over_p50, 1) + " % exceeds --max-overhead " +
                       fixed(max_overhead, 1) + " %");
  if (!tp.lossless() || tp.sent != frames) {
    failures.push_back("throughput not lossless: sent " + std::to_string(tp.sent) + ", received " +
                       std::to_string(tp.received) + ", missing " + std::to_string(tp.missing) +
                       ", duplicates " + std::to_string(tp.duplicates) + ", out of order " +
                       std::to_string(tp.out_of_order) + ", rx_dropped " + std::to_string(tp.rx_dropped) +
                       (tp.error.empty() ? "" : "; " + tp.error));
  }
  if (!load.inproc_agrees) failures.push_back("inproc_medium load disagrees with the worst-case bits");
  t << "\nverdict: " << (failures.empty() ? "PASS" : "FAIL") << " (p50 overhead " << fixed(over_p50, 1)
    << " %, limit " << fixed(max_overhead, 1) << " %)\n";
  if (!opt.json) std::cout << t.str() << std::flush;

  if (opt.json || !opt.json_file.empty()) {
    nlohmann::json frames_bits = nlohmann::json::array();
    for (const bench::frame_bits& f : load.frames) {
      frames_bits.push_back({{"name", f.name},
                             {"id", f.id},
                             {"nominal_bits", f.nominal},
                             {"exact_bits", f.exact},
                             {"stuff_bits", f.stuff},
                             {"worst_bits", f.worst}});
    }
    const nlohmann::json j = {{"command", "can-bench"},
                              {"interface", iface},
                              {"round_trips", round_trips},
                              {"warmup", warmup},
                              {"blocks", blocks},
                              {"raw", json_latency(raw, raw_total)},
                              {"project", json_latency(project, project_total)},
                              {"overhead_pct", {{"p50", over_p50}, {"p99", over_p99}, {"mean", over_mean}}},
                              {"codec_us_per_round_trip", codec_us},
                              {"max_overhead_pct", max_overhead},
                              {"throughput",
                               {{"frames", frames},
                                {"sent", tp.sent},
                                {"received", tp.received},
                                {"missing", tp.missing},
                                {"duplicates", tp.duplicates},
                                {"out_of_order", tp.out_of_order},
                                {"rx_dropped", tp.rx_dropped},
                                {"tx_retries", tp.tx_retries},
                                {"tx_failed", tp.tx_failed},
                                {"seconds", tp.seconds},
                                {"frames_per_s", tp.frames_per_s},
                                {"send_seconds", tp.send_seconds},
                                {"send_frames_per_s", tp.send_frames_per_s},
                                {"rcvbuf_requested", tp.rcvbuf_requested},
                                {"rcvbuf_effective", tp.rcvbuf_effective},
                                {"rmem_max", tp.rmem_max},
                                {"rcvbuf_capped", tp.rcvbuf_capped},
                                {"rcvbuf_forced", tp.rcvbuf_forced},
                                {"rcvbuf_final", tp.rcvbuf_final},
                                {"lossless", tp.lossless()},
                                {"error", tp.error}}},
                              {"bus_load",
                               {{"bitrate_bps", load.bitrate_bps},
                                {"step_ms", load.step_ms},
                                {"frames", frames_bits},
                                {"nominal_bits", load.nominal_bits},
                                {"exact_bits", load.exact_bits},
                                {"worst_bits", load.worst_bits},
                                {"nominal_pct", load.nominal_pct},
                                {"exact_pct", load.exact_pct},
                                {"worst_pct", load.worst_pct},
                                {"inproc_bits", load.inproc_bits},
                                {"inproc_pct", load.inproc_pct},
                                {"inproc_agrees", load.inproc_agrees}}},
                              {"failures", failures},
                              {"pass", failures.empty()}};
    if (opt.json) print_json(j);
    if (!opt.json_file.empty()) base::write_file_atomically(opt.json_file, j.dump(2) + "\n", "can-bench --json-file");
  }

  for (const std::string& f : failures) std::cerr << "can-bench: FAIL: " << f << "\n";
  return failures.empty() ? exit_ok : exit_failure;
}

command_runner setup_can_bench(CLI::App& app) {
  auto o = std::make_shared<bench_options>();
  option_set opts(app);
  opts.footer(
      "Measures the CAN stack on a SocketCAN interface (raw vs project round trips, lossless throughput,\n"
      "control-step bus load). Run it inside UML on vcan. Exit 1 on loss, E2E errors or a p50 overhead\n"
      "above --max-overhead. See docs/can-bench.md.");
  opts.text("--interface", o->interface, "IFACE", "SocketCAN interface");
  opts.integer("--round-trips", o->round_trips, 1, 10'000'000, "N",
               "recorded round trips per kind (raw and project)");
  opts.integer("--warmup", o->warmup, 0, 10'000'000, "N",
               "unrecorded round trips per kind, spread over the blocks");
  opts.integer("--blocks", o->blocks, 1, 1000, "B",
               "alternating raw/project blocks per kind (noise hits both alike)");
  opts.integer("--frames", o->frames, 1, 100'000'000, "M", "frames of the throughput run");
  opts.integer("--rcvbuf", o->rcvbuf, 0, 1 << 30, "BYTES",
               "SO_RCVBUF of the throughput receiver (1 MiB loses frames in UML)");
  opts.real("--max-overhead", o->max_overhead, 0.0, 1e9, "PCT",
            "fail when the project's p50 exceeds raw p50 by more than PCT %");
  opts.flag("--json", o->json, "print all figures as one JSON document on stdout instead of the table");
  opts.text("--json-file", o->json_file, "FILE", "also write all figures as JSON to FILE (atomically)");
  return [o] { return run_can_bench(*o); };
}

const command_registration bench_registration{
    {"can-bench", "measure the CAN stack on vcan: raw vs project round trips, throughput, bus load",
     setup_can_bench}};

}  // namespace
}  // namespace cpsdrive::cli
