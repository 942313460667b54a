// --json of the commands that print figures: stdout is exactly one JSON document (progress and
// status lines go to stderr), with stable keys that carry their unit and values that agree with the
// options (drive's step count is --steps). CPSDRIVE_EXE, HLS_CSIM_EXE and HLS_ESTIMATE_EXE are the
// built programs (tests/host/cli/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_program.hpp"

namespace {

using cpsdrive::test::run_program;
using nlohmann::json;

// The whole of stdout as one document: a second document or a stray text line fails to parse.
json parse_stdout(const cpsdrive::test::program_result& r) {
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  json j;
  REQUIRE_NOTHROW(j = json::parse(r.out));
  REQUIRE(j.is_object());
  return j;
}

}  // namespace

TEST_CASE("drive --json: the summary as JSON, step count equal to --steps, progress on stderr", "[cli]") {
  const std::string dir = cpsdrive::test::make_temp_dir();
  const std::string log = dir + "/demo.csv";
  // 1000 steps without --quiet: the sim reports progress every 500 steps and the progress line always
  // prints the last one (done == total), whatever the machine's speed; it must go to stderr.
  const auto r = run_program(CPSDRIVE_EXE, {"drive", "--steps", "1000", "--seed", "7", "--track", "road",
                                            "--weather", "rain", "--traffic", "3", "--json", "--out", log});
  const json j = parse_stdout(r);
  CHECK(r.err.find("drive: 1000/1000 steps") != std::string::npos);
  for (const char* key : {"command", "track", "seed", "weather", "conditions", "steps_asked", "steps",
                          "simulated_seconds", "distance_m", "total_reward", "lane_changes", "collided",
                          "terminated_early", "log_path", "wall_seconds", "steps_per_second"}) {
    INFO(key);
    CHECK(j.contains(key));
  }
  CHECK(j["command"] == "drive");
  CHECK(j["track"] == "road");
  CHECK(j["seed"] == 7);
  CHECK(j["weather"] == "rain");
  CHECK(j["steps_asked"] == 1000);
  CHECK(j["steps"] == 1000);  // a clean episode runs every asked step (else terminated_early says why)
  CHECK(j["terminated_early"] == false);
  CHECK(j["collided"] == false);
  CHECK(j["simulated_seconds"].get<double>() == Approx(20.0));
  // 20 s of platoon driving: somewhere between a crawl and 180 km/h.
  CHECK(j["distance_m"].get<double>() > 20.0);
  CHECK(j["distance_m"].get<double>() < 1000.0);
  CHECK(j["steps_per_second"].get<double>() > 0.0);
  CHECK(j["log_path"] == log);
  CHECK(std::filesystem::exists(log));

  // Same seed, same figures (the wall-clock ones aside).
  const json again = parse_stdout(
      run_program(CPSDRIVE_EXE, {"drive", "--steps", "1000", "--seed", "7", "--track", "road", "--weather",
                                 "rain", "--traffic", "3", "--json", "--quiet", "--out", log}));
  CHECK(again["distance_m"] == j["distance_m"]);
  CHECK(again["total_reward"] == j["total_reward"]);
  CHECK(again["lane_changes"] == j["lane_changes"]);
  std::filesystem::remove_all(dir);
}

TEST_CASE("drive without --json keeps its one human summary line", "[cli]") {
  const std::string dir = cpsdrive::test::make_temp_dir();
  const auto r = run_program(CPSDRIVE_EXE, {"drive", "--steps", "20", "--quiet", "--out", dir + "/d.csv"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.rfind("drive: 20 steps (", 0) == 0);
  CHECK(r.err.empty());
  CHECK_THROWS(json::parse(r.out));
  std::filesystem::remove_all(dir);
}

TEST_CASE("render --json: frames and steps agree with --steps and --every", "[cli]") {
  const std::string dir = cpsdrive::test::make_temp_dir();
  const auto r = run_program(
      CPSDRIVE_EXE, {"render", "--steps", "40", "--every", "10", "--size", "64x48", "--json", "--out", dir});
  const json j = parse_stdout(r);
  CHECK(r.err.find("render: 40/40 steps") != std::string::npos);
  CHECK(j["command"] == "render");
  CHECK(j["steps_asked"] == 40);
  CHECK(j["steps"] == 40);
  CHECK(j["frame_every_steps"] == 10);
  CHECK(j["frames"] == 5);  // after the reset and after steps 10, 20, 30, 40
  CHECK(j["width_px"] == 64);
  CHECK(j["height_px"] == 48);
  CHECK(j["view"] == "follow");
  CHECK(j["collision"] == false);
  CHECK(j["off_road"] == false);
  CHECK(j["out_dir"] == dir);
  CHECK(std::filesystem::exists(j["overview_path"].get<std::string>()));
  CHECK(std::filesystem::exists(dir + "/frame_00004.png"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("cpsdrive-hls-csim --json: every check and figure as one document", "[cli]") {
  const auto r = run_program(HLS_CSIM_EXE, {"--states", "200", "--seed", "11", "--json", "--quiet"});
  const json j = parse_stdout(r);
  CHECK(r.err.find("PASS: 0 check(s) failed") != std::string::npos);  // the human report, on stderr
  CHECK(j["tool"] == "cpsdrive-hls-csim");
  CHECK(j["states"] == 200);
  CHECK(j["seed"] == 11);
  CHECK(j["pass"] == true);
  CHECK(j["failed_checks"] == 0);
  REQUIRE(j["checks"].is_array());
  CHECK(j["checks"].size() >= 10);
  for (const json& c : j["checks"]) {
    INFO(c.dump());
    CHECK(c["pass"] == true);
    CHECK(!c["name"].get<std::string>().empty());
  }
  const json& f = j["forward"];
  CHECK(f["max_abs_q_error"].get<double>() >= 0.0);
  CHECK(f["max_abs_q_error"].get<double>() <= f["q_error_bound"].get<double>());
  CHECK(f["mean_abs_q_error"].get<double>() <= f["max_abs_q_error"].get<double>());
  CHECK(f["argmax_agreement"].get<double>() >= 0.99);
  CHECK(f["argmax_agreement"].get<double>() <= 1.0);
  CHECK(j["train"]["transitions_used"] == j["train"]["batch"]);
  CHECK(j["train"]["loss"].get<double>() == Approx(j["train"]["float_loss"].get<double>()).epsilon(1e-2));
  const json& e = j["estimate"];
  CHECK(e["inference_cycles"].get<double>() > 0);
  CHECK(e["inference_us"].get<double>() ==
        Approx(e["inference_cycles"].get<double>() / e["clock_mhz"].get<double>()));

  // A perturbed golden value fails the run, and the document says so.
  const auto bad =
      run_program(HLS_CSIM_EXE, {"--states", "200", "--perturb-golden", "5:1.0", "--json", "--quiet"});
  CHECK(bad.exit_code == 1);
  const json b = json::parse(bad.out);
  CHECK(b["pass"] == false);
  CHECK(b["failed_checks"].get<int>() >= 1);
}

TEST_CASE("cpsdrive-hls-estimate --json agrees with its table", "[cli]") {
  const json j = parse_stdout(run_program(HLS_ESTIMATE_EXE, {"--json"}));
  CHECK(j["analytic"] == true);
  REQUIRE(j["forward_layers"].is_array());
  CHECK(j["forward_layers"].size() + 1 == j["network"].size());
  const auto table = run_program(HLS_ESTIMATE_EXE, {});
  REQUIRE(table.exit_code == 0);
  const std::string inference_row =
      "| inference (DDQN_OP_INFER) | " + std::to_string(j["inference_cycles"].get<unsigned>()) + " |";
  CHECK(table.out.find(inference_row) != std::string::npos);
  CHECK(table.out.find("| BRAM18 | " + std::to_string(j["bram18"].get<unsigned>()) + " |") !=
        std::string::npos);
  const auto wrong = run_program(HLS_ESTIMATE_EXE, {"--bogus"});
  CHECK(wrong.exit_code == 2);
  CHECK(wrong.err.find("unknown option '--bogus'") != std::string::npos);
}
