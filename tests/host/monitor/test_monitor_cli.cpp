// `cpsdrive monitor` as a program (CPSDRIVE_EXE): the damaged log with --csv, --png and --json, the
// exit codes of a missing input (1) and of bad flags (2), and a live pseudo-terminal: the test plays
// the ECU emulator's side of a pty (the master), writes a recorded log into it in chunks and closes
// it; the monitor must read every record from the slave and end with exit 0.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../cli/run_program.hpp"
#include "damaged_log.hpp"
#include "text_files.hpp"

extern char** environ;

namespace fs = std::filesystem;
using cpsdrive::test::run_program;
using nlohmann::json;
using namespace cpsdrive::test::monitor;

namespace {

const std::string exe = CPSDRIVE_EXE;

using cpsdrive::host::monitor::test::lines_of;
using cpsdrive::host::monitor::test::slurp;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

void write_bytes(const fs::path& p, const bytes& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

TEST_CASE("monitor on a damaged log writes the csv and the png and counts bad records in json", "[monitor]") {
  const damaged_log d = make_damaged_log();
  const std::string dir = cpsdrive::test::make_temp_dir();
  const fs::path log = fs::path(dir) / "damaged.log";
  write_bytes(log, d.log);
  const fs::path csv = fs::path(dir) / "out.csv", png = fs::path(dir) / "out.png";
  const auto r = run_program(
      exe, {"monitor", "--input", log.string(), "--csv", csv.string(), "--png", png.string(), "--json"});
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  json j;
  REQUIRE_NOTHROW(j = json::parse(r.out));  // stdout is the JSON document and nothing else
  CHECK(j["command"] == "monitor");
  CHECK(j["records"] == 7);
  CHECK(j["records_v1"] == 1);
  CHECK(j["bad_crc"] == 1);
  CHECK(j["bad_format"] == 6);
  CHECK(j["bad_cobs"] == 2);
  CHECK(j["bad_length"] == 3);
  CHECK(j["bad_version"] == 1);
  CHECK(j["bytes"] == d.log.size());
  CHECK(j["first_step"] == 100);
  CHECK(j["last_step"] == 232);
  CHECK(j["distance_m"].get<double>() == Approx(21.428).margin(1e-9));
  CHECK(j["overrides"] == 2);
  CHECK(j["max_speed_mps"].get<double>() == Approx(7.801).margin(1e-12));
  CHECK(j["end"] == "end of input");
  CHECK(j["input_kind"] == "file");

  // The CSV: a header with units and one row per surviving record, with its values.
  const std::vector<std::string> rows = lines_of(slurp(csv));
  REQUIRE(rows.size() == 8);
  CHECK(
      rows[0] ==
      "step,uptime_ms,state,action,source,position_m,heading_rad,wheel_angle_deg,steer,revolutions,overrides,"
      "leds,speed_mps,x_m,y_m");
  for (std::size_t i = 0; i < d.expected.size(); ++i) {
    const fw::telemetry_record& e = d.expected[i];
    INFO("row " << i + 1 << ": " << rows[i + 1]);
    const std::vector<std::string> f = split(rows[i + 1]);
    REQUIRE(f.size() == 15);
    CHECK(f[0] == std::to_string(e.step));
    CHECK(f[1] == std::to_string(e.uptime_ms));
    CHECK(f[2] == "RUNNING");
    CHECK(f[3] == std::to_string(e.action));
    CHECK(f[4] == (e.source == 1 ? "SAFETY_OVERRIDE" : "POLICY"));
    CHECK(f[5] == fixed(e.position_mm / 1000.0, 3));
    CHECK(f[6] == fixed(e.heading_mrad / 1000.0, 3));
    CHECK(f[7] == fixed(e.wheel_angle_cdeg / 100.0, 2));
    CHECK(f[9] == std::to_string(e.revolutions));
    CHECK(f[10] == std::to_string(e.overrides));
    if (e.version == 1) {
      CHECK(f[11].empty());
      CHECK(f[12].empty());
    } else {
      CHECK(f[11] == std::to_string(e.leds));
      CHECK(f[12] == fixed(e.speed_mmps / 1000.0, 3));
    }
  }
  CHECK(split(rows[1])[13] == "0.000");  // the first record is the origin
  CHECK(std::stod(split(rows[7])[13]) > 19.0);
  CHECK(std::stod(split(rows[7])[14]) > 3.0);  // turning left
  CHECK_FALSE(fs::exists(fs::path(dir) / "out.csv.part"));
  // The PNG: there, with the PNG signature.
  REQUIRE(fs::exists(png));
  CHECK(slurp(png).substr(0, 8) == "\x89PNG\r\n\x1a\n");
  fs::remove_all(dir);
}

TEST_CASE("monitor without json prints a plain line every n records and the summary", "[monitor]") {
  const damaged_log d = make_damaged_log();
  const std::string dir = cpsdrive::test::make_temp_dir();
  const fs::path log = fs::path(dir) / "damaged.log";
  write_bytes(log, d.log);
  const auto r = run_program(exe, {"monitor", "--input", log.string(), "--every", "3", "--ascii"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> out = lines_of(r.out);
  REQUIRE(out.size() == 4);  // records 3 and 6, then two summary lines
  CHECK(out[0].rfind("step 148 RUNNING", 0) == 0);
  CHECK(out[0].find("ok 3 bad 2") != std::string::npos);  // after R1 (CRC) and R3 (cut short)
  CHECK(out[1].rfind("step 220 RUNNING", 0) == 0);
  CHECK(out[2] == "monitor: 7 records, 7 bad (crc 1, format 6: cobs 2, length 3, version 1), " +
                      std::to_string(d.log.size()) + " bytes, 1 of them version 1");
  CHECK(out[3].rfind("monitor: steps 100..232, distance 21.428 m in 2.8 s, max speed 7.801 m/s", 0) == 0);
  const auto quiet = run_program(exe, {"monitor", "--input", log.string(), "--quiet"});
  CHECK(quiet.exit_code == 0);
  CHECK(lines_of(quiet.out).size() == 2);
  fs::remove_all(dir);
}

TEST_CASE("monitor exits 1 naming the input that cannot be opened", "[monitor]") {
  const std::string dir = cpsdrive::test::make_temp_dir();
  const std::string missing = dir + "/no-such-uart.log";
  const auto r = run_program(exe, {"monitor", "--input", missing, "--csv", dir + "/x.csv"});
  CHECK(r.exit_code == 1);
  CHECK(r.out.empty());
  CHECK(r.err.find("cpsdrive monitor: error: input '" + missing +
                   "': cannot open: No such file or directory") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/x.csv.part"));
  const auto d = run_program(exe, {"monitor", "--input", dir});
  CHECK(d.exit_code == 1);
  CHECK(d.err.find("input '" + dir + "': is a directory") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("monitor exits 2 naming a bad flag", "[monitor]") {
  const auto unknown = run_program(exe, {"monitor", "--input", "x.log", "--bogus"});
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("unknown option '--bogus'") != std::string::npos);
  const auto every = run_program(exe, {"monitor", "--input", "x.log", "--every", "0"});
  CHECK(every.exit_code == 2);
  CHECK(every.err.find("--every: value 0 not in range") != std::string::npos);
  const auto no_input = run_program(exe, {"monitor", "--json"});
  CHECK(no_input.exit_code == 2);
  CHECK(no_input.err.find("--input") != std::string::npos);
}

TEST_CASE("monitor reads every record from a pty in raw mode and ends with exit 0 when it closes",
          "[monitor]") {
  // A recording larger than the pty's buffers: 300 records, about 11 KiB.
  bytes log;
  std::vector<fw::telemetry_record> want;
  for (std::uint32_t k = 0; k < 300; ++k) {
    want.push_back(known_record(k));
    const bytes f = encode(want.back());
    log.insert(log.end(), f.begin(), f.end());
  }
  // The emulator's side: the master, close-on-exec so the monitor does not hold it open too.
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  REQUIRE(master >= 0);
  REQUIRE(::grantpt(master) == 0);
  REQUIRE(::unlockpt(master) == 0);
  const std::string slave = ::ptsname(master);
  termios before{};
  REQUIRE(::tcgetattr(master, &before) == 0);
  REQUIRE((before.c_lflag & ICANON) != 0);  // a fresh pty is in cooked mode: the monitor must change it

  const std::string dir = cpsdrive::test::make_temp_dir();
  const std::string csv = dir + "/pty.csv";
  cpsdrive::test::started_program monitor =
      cpsdrive::test::start_program(exe, {"monitor", "--input", slave, "--csv", csv, "--json", "--quiet"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  const auto wait_for = [&](const auto& condition) {
    while (!condition()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  };

  // The monitor opened the slave and made it raw (no echo, no line processing) before any byte.
  const bool raw = wait_for([&] {
    termios t{};
    return ::tcgetattr(master, &t) == 0 && (t.c_lflag & (ICANON | ECHO | ISIG)) == 0 &&
           (t.c_iflag & ICRNL) == 0;
  });
  CHECK(raw);
  // In chunks, as a UART would deliver them (97 bytes cut records anywhere).
  for (std::size_t at = 0; raw && at < log.size(); at += 97) {
    const std::size_t n = std::min<std::size_t>(97, log.size() - at);
    REQUIRE(::write(master, log.data() + at, n) == static_cast<ssize_t>(n));
  }
  // Closing the master drops what the slave has not read yet (the kernel's hangup), as a real
  // emulator that exits would: wait until the monitor recorded the last record, then close.
  const bool all_read =
      raw && wait_for([&] { return lines_of(slurp(csv + ".part")).size() == want.size() + 1; });
  CHECK(all_read);
  ::close(master);
  const cpsdrive::test::program_result r = cpsdrive::test::finish_program(monitor, std::chrono::seconds(30));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE_FALSE(r.timed_out);
  CHECK(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["input_kind"] == "terminal");
  CHECK(j["end"] == "end of input");
  CHECK(j["records"] == 300);
  CHECK(j["bad_crc"] == 0);
  CHECK(j["bad_format"] == 0);
  CHECK(j["bytes"] == log.size());
  CHECK(j["first_step"] == 100);
  CHECK(j["last_step"] == 100 + 12 * 299);
  const std::vector<std::string> rows = lines_of(slurp(csv));
  REQUIRE(rows.size() == 301);
  for (std::size_t i = 0; i < want.size(); i += 37)
    CHECK(split(rows[i + 1])[0] == std::to_string(want[i].step));
  CHECK_FALSE(fs::exists(csv + ".part"));
  fs::remove_all(dir);
}

TEST_CASE("monitor follows a growing log and finishes cleanly on SIGINT", "[monitor]") {
  const damaged_log d = make_damaged_log();
  const std::string dir = cpsdrive::test::make_temp_dir();
  const std::string log = dir + "/growing.log", csv = dir + "/f.csv";
  const std::size_t first = 3 * fw::telemetry_frame_max;  // R0, R1 (flipped) and R2: every frame is 38 bytes
  write_bytes(log, bytes(d.log.begin(), d.log.begin() + first));
  cpsdrive::test::started_program monitor = cpsdrive::test::start_program(
      exe, {"monitor", "--input", log, "--follow", "--csv", csv, "--json", "--quiet"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  const auto rows_now = [&] { return lines_of(slurp(csv + ".part")).size(); };
  // The first three frames give two rows (R1 is refused); then the rest arrives.
  while (rows_now() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK(rows_now() == 3);
  {
    std::ofstream out(log, std::ios::binary | std::ios::app);
    out.write(reinterpret_cast<const char*>(d.log.data() + first),
              static_cast<std::streamsize>(d.log.size() - first));
  }
  while (rows_now() < d.expected.size() + 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  CHECK(rows_now() == d.expected.size() + 1);
  ::kill(monitor.pid, SIGINT);
  const cpsdrive::test::program_result r = cpsdrive::test::finish_program(monitor, std::chrono::seconds(30));
  REQUIRE_FALSE(r.timed_out);
  CHECK(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["end"] == "stopped");
  CHECK(j["input_kind"] == "file (followed)");
  CHECK(j["records"] == d.expected.size());
  CHECK(j["bad_format"] == d.bad_format());
  CHECK(lines_of(slurp(csv)).size() == d.expected.size() + 1);  // renamed into place, complete
  CHECK_FALSE(fs::exists(csv + ".part"));
  fs::remove_all(dir);
}
