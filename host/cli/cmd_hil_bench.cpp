// `cpsdrive hil-bench`: what the HIL step costs against the floor the kernel sets. In one boot (inside
// User-Mode Linux where this kernel has no CAN), blocks in ABBA order: a raw step-shaped ping-pong
// (raw_step_ping_pong.hpp: five frames out, one back, plain CAN_RAW sockets) and a HIL run (`cpsdrive
// hil` with cpsdrive-ecu, the firmware on the emulated board, over the same vcan), timed the same way.
// Reports both p50/p99, HIL steps per second, and the ratio of the p50s; exit 1 when it exceeds
// --max-ratio (default 1.5). docs/hil.md.
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/uml_rerun.hpp"
#include "cpsdrive/base/atomic_file.hpp"
#include "cpsdrive/host/hil/hil_session.hpp"
#include "cpsdrive/host/hil/raw_step_ping_pong.hpp"

namespace cpsdrive::cli {
namespace {

struct bench_options {
  std::string interface = "vcan0";
  int steps = 1000;
  int round_trips = 1000;
  int pairs = 1;  // ABBA pairs: raw, hil, hil, raw
  double max_ratio = 1.5;
  bool json = false, quiet = false, inside_uml = false, no_uml = false;
  std::string json_file;
  int uml_timeout = 600;
  std::vector<std::string> argv;
};

struct block {
  std::string kind;
  host::hil::latency_summary latency;
  double per_second = 0;
  std::uint64_t misses = 0;
};

block run_raw(const bench_options& o) {
  const std::vector<std::int64_t> s = host::hil::raw_step_ping_pong(o.interface, o.round_trips, 100);
  block b{"raw", host::hil::summarise_ns(s), 0, 0};
  double total = 0;
  for (std::int64_t v : s) total += static_cast<double>(v);
  b.per_second = total > 0 ? static_cast<double>(s.size()) / (total / 1e9) : 0;
  return b;
}

block run_hil_block(const bench_options& o, int index) {
  const std::string report =
      "hil-bench-" + std::to_string(::getpid()) + "-" + std::to_string(index) + ".json";
  const std::string cmd =
      "'" + program_directory() + "/cpsdrive' hil --inside-uml --quiet --interface '" + o.interface +
      "' --max-steps " + std::to_string(o.steps) + " --json-file " + report +
      " --log hil-bench-bus.log --uart-log hil-bench-uart.log --ecu-stats hil-bench-ecu.json > /dev/null";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(report);
  if (rc != 0 || !in) throw std::runtime_error("the HIL block failed (" + cmd + ")");
  const nlohmann::json j = nlohmann::json::parse(in);
  in.close();
  std::remove(report.c_str());
  block b{"hil", {}, j.at("steps_per_second").get<double>(), j.at("deadline_misses").get<std::uint64_t>()};
  b.latency.samples = j.at("answered").get<std::size_t>();
  b.latency.p50_us = j.at("latency_p50_us").get<double>();
  b.latency.p99_us = j.at("latency_p99_us").get<double>();
  b.latency.max_us = j.at("latency_max_us").get<double>();
  b.latency.mean_us = j.at("latency_mean_us").get<double>();
  return b;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

int run_bench(bench_options& o) {
  if (const auto problem = can_interface_problem(o.interface)) {
    if (o.no_uml || o.inside_uml) {
      std::cerr << "hil-bench: " << *problem << std::endl;
      return exit_failure;
    }
    return rerun_in_uml("hil-bench", o.argv, o.uml_timeout, o.quiet, *problem);
  }
  std::vector<block> blocks;
  int hil_index = 0;
  for (int p = 0; p < o.pairs; ++p) {
    for (const char* kind : {"raw", "hil", "hil", "raw"}) {
      if (!o.quiet)
        std::cerr << "hil-bench: block " << blocks.size() + 1 << "/" << 4 * o.pairs << " (" << kind << ")"
                  << std::endl;
      blocks.push_back(std::string(kind) == "raw" ? run_raw(o) : run_hil_block(o, hil_index++));
    }
  }
  std::vector<double> raw_p50, hil_p50, raw_p99, hil_p99, hil_rate, raw_rate;
  std::uint64_t misses = 0;
  nlohmann::json j;
  j["interface"] = o.interface;
  nlohmann::json arr = nlohmann::json::array();
  for (const block& b : blocks) {
    (b.kind == "raw" ? raw_p50 : hil_p50).push_back(b.latency.p50_us);
    (b.kind == "raw" ? raw_p99 : hil_p99).push_back(b.latency.p99_us);
    (b.kind == "raw" ? raw_rate : hil_rate).push_back(b.per_second);
    misses += b.misses;
    arr.push_back({{"kind", b.kind},
                   {"p50_us", b.latency.p50_us},
                   {"p99_us", b.latency.p99_us},
                   {"max_us", b.latency.max_us},
                   {"mean_us", b.latency.mean_us},
                   {"per_second", b.per_second},
                   {"deadline_misses", b.misses}});
  }
  const double ratio = median(raw_p50) > 0 ? median(hil_p50) / median(raw_p50) : 0.0;
  j["blocks"] = arr;
  j["raw_p50_us"] = median(raw_p50);
  j["hil_p50_us"] = median(hil_p50);
  j["raw_p99_us"] = median(raw_p99);
  j["hil_p99_us"] = median(hil_p99);
  j["hil_steps_per_second"] = median(hil_rate);
  j["raw_round_trips_per_second"] = median(raw_rate);
  j["p50_ratio"] = ratio;
  j["max_ratio"] = o.max_ratio;
  j["deadline_misses"] = misses;
  j["pass"] = ratio <= o.max_ratio;
  if (!o.json_file.empty()) base::write_file_atomically(o.json_file, j.dump(2) + "\n", "HIL bench report");
  if (o.json) {
    print_json(j);
  } else {
    std::cout << "kind  p50_us    p99_us    max_us    per_s\n";
    for (const block& b : blocks) {
      std::printf("%-5s %-9.1f %-9.1f %-9.1f %.0f\n", b.kind.c_str(), b.latency.p50_us, b.latency.p99_us,
                  b.latency.max_us, b.per_second);
    }
    std::printf("HIL step p50 %.1f us vs raw step ping-pong p50 %.1f us: ratio %.2f (goal <= %.2f): %s\n",
                median(hil_p50), median(raw_p50), ratio, o.max_ratio, ratio <= o.max_ratio ? "PASS" : "FAIL");
    std::printf("HIL steps/s %.0f, raw round trips/s %.0f, deadline misses %llu\n", median(hil_rate),
                median(raw_rate), static_cast<unsigned long long>(misses));
  }
  return ratio <= o.max_ratio ? exit_ok : exit_failure;
}

command_runner setup_hil_bench(CLI::App& app) {
  auto o = std::make_shared<bench_options>();
  option_set opts(app);
  opts.footer("HIL step latency against a raw step-shaped vcan ping-pong in the same boot. See docs/hil.md.");
  opts.text("--interface", o->interface, "IF", "SocketCAN interface");
  opts.integer("--steps", o->steps, 10, 1'000'000, "N", "HIL control steps per HIL block");
  opts.integer("--round-trips", o->round_trips, 10, 1'000'000, "N", "raw round trips per raw block");
  opts.integer("--pairs", o->pairs, 1, 100, "N", "ABBA repetitions (raw, hil, hil, raw)");
  opts.real("--max-ratio", o->max_ratio, 1.0, 100.0, "R", "pass when HIL p50 / raw p50 <= R");
  opts.flag("--json", o->json, "print the figures as one JSON object");
  opts.text("--json-file", o->json_file, "FILE", "the figures as JSON, written atomically");
  opts.flag("--quiet", o->quiet, "no progress lines");
  opts.flag("--no-uml", o->no_uml,
            "fail instead of running inside User-Mode Linux when the kernel has no CAN");
  opts.flag("--inside-uml", o->inside_uml, "(set by the UML re-run itself)");
  opts.integer("--uml-timeout", o->uml_timeout, 10, 86400, "S", "wall time for the UML run");
  return [o] {
    o->argv = own_arguments("hil-bench");
    return run_bench(*o);
  };
}

const command_registration registration{
    {"hil-bench", "HIL step latency and steps/s against a raw vcan ping-pong of the same shape",
     setup_hil_bench}};

}  // namespace
}  // namespace cpsdrive::cli
