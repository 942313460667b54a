// The cpsdrive command line as a user meets it: --help of every subcommand exits 0 and lists the
// options; every kind of bad command line exits 2 with a message on stderr naming the option (and
// the value, where there is one). CPSDRIVE_EXE is the built program (tests/host/cli/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "run_program.hpp"

namespace {

using cpsdrive::test::run_program;

const std::string cpsdrive_exe = CPSDRIVE_EXE;

struct subcommand {
  const char* name;
  std::vector<std::string> listed;  // options its --help must show
};

const std::vector<subcommand>& subcommands() {
  static const std::vector<subcommand> all{
      {"can-bench", {"--interface", "--round-trips", "--max-overhead", "--json", "--json-file"}},
      {"can-dump", {"--interface", "--out", "--count", "--seconds"}},
      {"can-encode", {"--message"}},
      {"can-monitor", {"--interface", "--count", "--max-delta", "--json"}},
      {"can-replay", {"--interface", "--log", "--speed"}},
      {"drive", {"--track", "--seed", "--steps", "--out", "--json"}},
      {"hil",
       {"--bus", "--interface", "--ecu-interface", "--weights", "--deadline-ms", "--realtime", "--log",
        "--ecu-pty", "--json"}},
      {"hil-bench", {"--interface", "--steps", "--round-trips", "--max-ratio", "--json"}},
      {"monitor", {"--input", "--csv", "--png", "--json"}},
      {"eval",
       {"--weights", "--untrained", "--network", "--backend", "--episodes", "--weather", "--json", "--csv"}},
      {"record", {"--steps", "--weather", "--out", "--json"}},
      {"render", {"--steps", "--size", "--view", "--json"}},
      {"scr-server", {"--port", "--max-steps", "--gearbox", "--json"}},
      {"train",
       {"--network", "--backend", "--algo", "--steps", "--demos", "--reward-scale", "--out", "--json"}},
  };
  return all;
}

}  // namespace

TEST_CASE("cpsdrive --help, cpsdrive help and no arguments list every subcommand", "[cli]") {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--help"}, {"-h"}, {"help"}}) {
    const auto r = run_program(cpsdrive_exe, args);
    INFO(args[0] << "\n" << r.out << r.err);
    CHECK(r.exit_code == 0);
    for (const subcommand& s : subcommands()) CHECK(r.out.find(s.name) != std::string::npos);
    CHECK(r.out.find("Exit codes") != std::string::npos);
  }
  // Nothing to do is a usage error; the help then goes to stderr.
  const auto none = run_program(cpsdrive_exe, {});
  CHECK(none.exit_code == 2);
  CHECK(none.out.empty());
  CHECK(none.err.find("drive") != std::string::npos);
}

TEST_CASE("every subcommand's --help exits 0 and lists its options with their defaults", "[cli]") {
  for (const subcommand& s : subcommands()) {
    for (const char* help : {"--help", "-h"}) {
      const auto r = run_program(cpsdrive_exe, {s.name, help});
      INFO(s.name << " " << help << "\n" << r.out << r.err);
      CHECK(r.exit_code == 0);
      CHECK(r.err.empty());
      CHECK(r.out.find(std::string("cpsdrive ") + s.name) != std::string::npos);
      for (const std::string& option : s.listed) CHECK(r.out.find(option) != std::string::npos);
    }
    const auto via_help = run_program(cpsdrive_exe, {"help", s.name});
    CHECK(via_help.exit_code == 0);
    CHECK(via_help.out == run_program(cpsdrive_exe, {s.name, "--help"}).out);
  }
  // Defaults and ranges are part of the help text.
  const auto drive = run_program(cpsdrive_exe, {"drive", "--help"});
  CHECK(drive.out.find("=3000") != std::string::npos);
  CHECK(drive.out.find("[1, 100000000]") != std::string::npos);
  CHECK(drive.out.find("{clear, rain, fog, random}") != std::string::npos);
}

TEST_CASE("bad command lines exit 2 with the option and the value named on stderr", "[cli]") {
  struct bad_line {
    std::vector<std::string> args;
    std::string message;  // expected on stderr, after "cpsdrive <command>: "
  };
  const std::vector<bad_line> cases{
      // unknown flags, one per subcommand
      {{"can-bench", "--bogus"}, "cpsdrive can-bench: unknown option '--bogus'"},
      {{"can-dump", "--bogus=3"}, "cpsdrive can-dump: unknown option '--bogus'"},
      {{"can-encode", "--message", "SENSOR_EGO", "--bogus"}, "cpsdrive can-encode: unknown option '--bogus'"},
      {{"can-monitor", "--bogus"}, "cpsdrive can-monitor: unknown option '--bogus'"},
      {{"can-replay", "--log", "x.log", "--bogus"}, "cpsdrive can-replay: unknown option '--bogus'"},
      {{"drive", "--bogus"}, "cpsdrive drive: unknown option '--bogus'"},
      {{"render", "--bogus", "1"}, "cpsdrive render: unknown option '--bogus'"},
      {{"scr-server", "--bogus"}, "cpsdrive scr-server: unknown option '--bogus'"},
      {{"train", "--bogus"}, "cpsdrive train: unknown option '--bogus'"},
      {{"eval", "--bogus"}, "cpsdrive eval: unknown option '--bogus'"},
      {{"record", "--bogus"}, "cpsdrive record: unknown option '--bogus'"},
      {{"hil", "--bogus"}, "cpsdrive hil: unknown option '--bogus'"},
      {{"hil-bench", "--bogus"}, "cpsdrive hil-bench: unknown option '--bogus'"},
      // missing values
      {{"can-bench", "--frames"}, "cpsdrive can-bench: --frames: needs a value"},
      {{"can-dump", "--count"}, "cpsdrive can-dump: --count: needs a value"},
      {{"can-encode", "--message"}, "cpsdrive can-encode: --message: needs a value"},
      {{"can-monitor", "--max-delta"}, "cpsdrive can-monitor: --max-delta: needs a value"},
      {{"can-replay", "--log"}, "cpsdrive can-replay: --log: needs a value"},
      {{"drive", "--steps"}, "cpsdrive drive: --steps: needs a value"},
      {{"render", "--every"}, "cpsdrive render: --every: needs a value"},
      {{"scr-server", "--seed"}, "cpsdrive scr-server: --seed: needs a value"},
      {{"train", "--steps"}, "cpsdrive train: --steps: needs a value"},
      {{"eval", "--episodes"}, "cpsdrive eval: --episodes: needs a value"},
      {{"record", "--out"}, "cpsdrive record: --out: needs a value"},
      {{"hil", "--deadline-ms"}, "cpsdrive hil: --deadline-ms: needs a value"},
      // out-of-range and malformed values
      {{"can-bench", "--blocks", "0"}, "cpsdrive can-bench: --blocks: value 0 not in range [1, 1000]"},
      {{"hil", "--bus", "can"}, "cpsdrive hil: --bus: unknown value 'can' (one of: vcan, inproc)"},
      {{"hil", "--deadline-ms", "0"}, "cpsdrive hil: --deadline-ms: value 0 not in range [0.1, 1000]"},
      {{"hil", "--bus", "inproc", "--kill-ecu-at-step", "5"},
       "cpsdrive hil: --kill-ecu-at-step: needs --bus vcan (the ECU is a process there)"},
      {{"hil-bench", "--max-ratio", "0.5"},
       "cpsdrive hil-bench: --max-ratio: value 0.5 not in range [1, 100]"},
      {{"can-bench", "--round-trips", "3", "--blocks", "4"},
       "--round-trips: value 3 is fewer than the 4 blocks"},
      {{"can-dump", "--seconds", "-1"}, "cpsdrive can-dump: --seconds: value -1 not in range [0, 1000000]"},
      {{"can-dump", "--count", "-5"}, "cpsdrive can-dump: --count: value '-5' is not a non-negative integer"},
      {{"can-encode", "--message", "NOPE"}, "cpsdrive can-encode: --message: unknown value 'NOPE' (one of: "},
      {{"can-monitor", "--max-delta", "15"},
       "cpsdrive can-monitor: --max-delta: value 15 not in range [1, 14]"},
      {{"can-replay", "--log", "x.log", "--speed", "inf"},
       "cpsdrive can-replay: --speed: value 'inf' is not a number"},
      {{"drive", "--steps", "0"}, "cpsdrive drive: --steps: value 0 not in range [1, 100000000]"},
      {{"drive", "--steps", "0x10"}, "cpsdrive drive: --steps: value '0x10' is not an integer"},
      {{"drive", "--steps", "99999999999999999999"},
       "cpsdrive drive: --steps: value 99999999999999999999 not in range [1, 100000000]"},
      {{"drive", "--cut-ins", "nan"}, "cpsdrive drive: --cut-ins: value 'nan' is not a number"},
      {{"drive", "--seed", "-5"}, "cpsdrive drive: --seed: value '-5' is not a non-negative integer"},
      {{"drive", "--out", ""}, "cpsdrive drive: --out: the value must not be empty"},
      {{"render", "--every", "0"}, "cpsdrive render: --every: value 0 not in range [1, 10000000]"},
      {{"render", "--size", "8x8"}, "cpsdrive render: --size: expected WxH with 16..4096 pixels each"},
      {{"render", "--view", "side"},
       "cpsdrive render: --view: unknown value 'side' (one of: follow, north, track)"},
      {{"scr-server", "--port", "70000"}, "cpsdrive scr-server: --port: value 70000 not in range [0, 65535]"},
      {{"scr-server", "--timeout-ms", "0"},
       "cpsdrive scr-server: --timeout-ms: value 0 not in range [1, 60000]"},
      {{"scr-server", "--bind", "999.1.1.1"},
       "cpsdrive scr-server: --bind: '999.1.1.1' is not an IPv4 or IPv6 address"},
      {{"scr-server", "--gearbox", "cvt"},
       "cpsdrive scr-server: --gearbox: unknown value 'cvt' (one of: manual, auto)"},
      {{"train", "--envs", "0"}, "cpsdrive train: --envs: value 0 not in range [1, 1024]"},
      {{"train", "--backend", "gpu"},
       "cpsdrive train: --backend: unknown value 'gpu' (one of: float, fixed)"},
      {{"train", "--demo-fraction", "1"}, "cpsdrive train: --demo-fraction: value 1 not in range [0, 0.99]"},
      {{"train", "--backend", "fixed", "--n-step", "3"},
       "cpsdrive train: --backend fixed takes one discount per batch: use --n-step 1"},
      {{"train", "--backend", "fixed", "--algo", "dqn"},
       "cpsdrive train: --backend fixed computes Double DQN only"},
      {{"eval", "--episodes", "0"}, "cpsdrive eval: --episodes: value 0 not in range [1, 1000000]"},
      {{"eval", "--weather", "clear,snow"},
       "cpsdrive eval: --weather: expected a comma-separated list of clear, rain, fog; got 'snow'"},
      {{"eval", "--weather", "rain,rain"}, "cpsdrive eval: --weather: 'rain' is listed twice"},
      {{"eval"}, "cpsdrive eval: give exactly one of --weights FILE and --untrained"},
      {{"eval", "--untrained", "--weights", "w.img"},
       "cpsdrive eval: give exactly one of --weights FILE and --untrained"},
      {{"record", "--steps", "0"}, "cpsdrive record: --steps: must be at least 1"},
      {{"record", "--steer-level", "0"}, "cpsdrive record: --steer-level: value 0 not in range [0.001, 1]"},
      // repeated options and flags, positionals where none are allowed, missing required options
      {{"drive", "--steps", "5", "--steps=6"}, "cpsdrive drive: --steps: given more than once"},
      {{"render", "--quiet", "--quiet"}, "cpsdrive render: --quiet: given more than once"},
      {{"drive", "fast"}, "cpsdrive drive: unexpected argument 'fast'"},
      {{"scr-server", "3001"}, "cpsdrive scr-server: unexpected argument '3001'"},
      {{"can-replay"}, "cpsdrive can-replay: --log is required"},
      {{"can-encode", "speed=3"}, "cpsdrive can-encode: --message is required"},
      // can-encode's signal assignments: each error names the message and the signal (issue 9)
      {{"can-encode", "--message", "SENSOR_EGO", "speed=300"},
       "cpsdrive can-encode: SENSOR_EGO.speed: 300 is outside its range [0, 100] (OUT_OF_RANGE)"},
      {{"can-encode", "--message", "ACTUATION", "steer=1", "steer=0"},
       "cpsdrive can-encode: ACTUATION.steer is given twice"},
      {{"can-encode", "--message", "ACTUATION", "crc=5"},
       "cpsdrive can-encode: ACTUATION.crc is the E2E CRC, computed from the other signals: leave it out"},
      {{"can-encode", "--message", "ACTUATION", "steer=abc"},
       "cpsdrive can-encode: ACTUATION.steer: 'abc' is not a number"},
      {{"can-encode", "--message", "ACTUATION", "steer"},
       "cpsdrive can-encode: expected signal=value, got 'steer'"},
      // unknown commands
      {{"teleport"}, "cpsdrive: unknown command 'teleport'"},
      {{"--bogus"}, "cpsdrive: unknown option '--bogus' (see cpsdrive --help)"},
      {{"--bogus", "drive"}, "cpsdrive: unknown option '--bogus'"},
      {{"help", "teleport"}, "cpsdrive help: expected at most one known command, got 'teleport'"},
  };
  for (const bad_line& c : cases) {
    const auto r = run_program(cpsdrive_exe, c.args);
    std::string line;
    for (const std::string& a : c.args) line += " " + a;
    INFO("cpsdrive" << line << "\nstdout: " << r.out << "\nstderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(r.out.empty());  // nothing ran
  }
}

TEST_CASE("a failing command exits 1 with the problem on stderr", "[cli]") {
  const std::string dir = cpsdrive::test::make_temp_dir();
  const auto r =
      run_program(cpsdrive_exe, {"drive", "--steps", "5", "--quiet", "--out", dir + "/no/such/x.csv"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("cpsdrive drive: error: ") != std::string::npos);
  CHECK(r.err.find("no/such/x.csv") != std::string::npos);
  const auto replay = run_program(cpsdrive_exe, {"can-replay", "--log", dir + "/missing.log"});
  CHECK(replay.exit_code == 1);
  CHECK(replay.err.find("cannot open the log") != std::string::npos);
}
