// What the monitor writes and shows (host/monitor): CSV rows, the .part protocol of the recording, the
// trajectory picture, the status line, and whole runs of run_monitor on a log file, read to its end or
// followed while it grows.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cpsdrive/host/monitor/csv_log.hpp"
#include "cpsdrive/host/monitor/live_display.hpp"
#include "cpsdrive/host/monitor/monitor_run.hpp"
#include "cpsdrive/host/monitor/part_file.hpp"
#include "cpsdrive/host/monitor/record_format.hpp"
#include "cpsdrive/host/monitor/summary.hpp"
#include "cpsdrive/host/monitor/trajectory_png.hpp"
#include "cpsdrive/sim/png_writer.hpp"
#include "damaged_log.hpp"
#include "text_files.hpp"

namespace fs = std::filesystem;
namespace fw = cpsdrive::fw;
namespace mon = cpsdrive::host::monitor;
using namespace cpsdrive::test::monitor;

namespace {

struct temp_dir {
  fs::path path;
  temp_dir() {
    std::string pattern = (fs::temp_directory_path() / "cpsdrive-monitor-test-XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~temp_dir() { fs::remove_all(path); }
};

using cpsdrive::host::monitor::test::lines_of;
using cpsdrive::host::monitor::test::slurp;

void write_bytes(const fs::path& p, const bytes& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

}  // namespace

TEST_CASE("a csv row holds the record's integers exactly in SI units", "[monitor]") {
  fw::telemetry_record r = known_record(7);
  r.heading_mrad = -1571;
  r.speed_mmps = -250;
  r.leds = 0x89;
  CHECK(
      mon::csv_header() ==
      "step,uptime_ms,state,action,source,position_m,heading_rad,wheel_angle_deg,steer,revolutions,overrides,"
      "leds,speed_mps,x_m,y_m");
  // R7: step 184, uptime 3750, action 7, position 13636 mm, wheel 149 cdeg, steer 0, 8 revolutions.
  CHECK(mon::csv_row(r, {1.5, -0.0001}) ==
        "184,3750,RUNNING,7,POLICY,13.636,-1.571,1.49,0.000,8,1,137,-0.250,1.500,0.000");
  r.version = fw::telemetry_version_1;
  CHECK(mon::csv_row(r, {0.0, 0.0}) ==
        "184,3750,RUNNING,7,POLICY,13.636,-1.571,1.49,0.000,8,1,,,0.000,0.000");
}

TEST_CASE("names and the led row follow the firmware's tables", "[monitor]") {
  CHECK(mon::ecu_state_name(0) == "BOOT");
  CHECK(mon::ecu_state_name(4) == "FAIL_SAFE");
  CHECK(mon::ecu_state_name(9) == "STATE_9");
  CHECK(mon::source_name(1) == "SAFETY_OVERRIDE");
  CHECK(mon::action_name(4) == "STRAIGHT_HOLD");
  fw::telemetry_record r = known_record(0);
  r.leds = 0x89;  // LED 0, 3 and 7
  CHECK(mon::led_row(r, false) == "*..*...*");
  CHECK(mon::led_row(r, true) == "\u25CF\u25CB\u25CB\u25CF\u25CB\u25CB\u25CB\u25CF");
  r.version = 1;
  CHECK(mon::led_row(r, false) == "--------");
}

TEST_CASE("a part file is written beside the target and renamed onto it at commit", "[monitor]") {
  temp_dir t;
  const fs::path target = t.path / "rec.csv";
  std::ofstream(target) << "old\n";
  ::chmod(target.c_str(), 0640);
  {
    mon::part_file f(target, "csv");
    CHECK(f.written_path() == t.path / "rec.csv.part");
    f.write_line("a,b");
    f.write_line("1,2");
    // Flushed per line: the .part file holds both while the target is still the old file.
    CHECK(slurp(t.path / "rec.csv.part") == "a,b\n1,2\n");
    CHECK(slurp(target) == "old\n");
    f.commit();
  }
  CHECK(slurp(target) == "a,b\n1,2\n");
  CHECK_FALSE(fs::exists(t.path / "rec.csv.part"));
  struct stat st {};
  REQUIRE(::stat(target.c_str(), &st) == 0);
  CHECK((st.st_mode & 07777) == 0640);
}

TEST_CASE("a part file abandoned before commit keeps its lines and leaves the target alone", "[monitor]") {
  temp_dir t;
  const fs::path target = t.path / "rec.csv";
  {
    mon::part_file f(target, "csv");
    f.write_line("kept");
  }  // no commit: a crash would leave the same
  CHECK_FALSE(fs::exists(target));
  CHECK(slurp(t.path / "rec.csv.part") == "kept\n");
  // The next run refuses to overwrite that recording and says where it is.
  CHECK_THROWS_WITH(mon::part_file(target, "csv"), Catch::Contains("rec.csv.part' exists"));
  CHECK(slurp(t.path / "rec.csv.part") == "kept\n");
}

TEST_CASE("a part file refuses a directory and writes a device in place", "[monitor]") {
  temp_dir t;
  CHECK_THROWS_WITH(mon::part_file(t.path, "csv"), Catch::Contains("is a directory"));
  mon::part_file null_out("/dev/null", "csv");
  CHECK(null_out.written_path() == "/dev/null");
  null_out.write_line("x");
  null_out.commit();
  CHECK(null_out.committed());
  // /dev/stdout on a pipe is a link to "pipe:[...]", which is no path: written in place too.
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  {
    mon::part_file piped("/dev/fd/" + std::to_string(fds[1]), "csv");
    piped.write_line("through");
    piped.commit();
  }
  ::close(fds[1]);
  char buf[16] = {};
  CHECK(::read(fds[0], buf, sizeof buf) == 8);
  CHECK(std::string(buf) == "through\n");
  ::close(fds[0]);
}

TEST_CASE("the trajectory picture marks the start and the end on a scaled grid", "[monitor]") {
  CHECK(mon::grid_step_m(10.0) == 2.0);
  CHECK(mon::grid_step_m(100.0) == 20.0);
  CHECK(mon::grid_step_m(0.5) == Approx(0.1));
  CHECK(mon::grid_step_m(0.0) == 1.0);
  const damaged_log d = make_damaged_log();
  temp_dir t;
  const fs::path log = t.path / "uart.log";
  write_bytes(log, d.log);
  const mon::telemetry_log decoded = mon::read_telemetry_log(log);
  const cpsdrive::sim::image img = mon::draw_trajectory(decoded.track, decoded.stats);
  REQUIRE(img.width() == 800);
  REQUIRE(img.height() == 800);
  int green = 0, red = 0, blue = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      const auto c = img.get(x, y);
      green += c.g > 120 && c.r < 60 && c.b < 60;
      red += c.r > 160 && c.g < 60 && c.b < 60;
      blue += c.b > 170 && c.r < 80 && c.g < 130;
    }
  }
  CHECK(green > 100);  // the start disc (radius 7) and its label
  CHECK(red > 50);     // the end disc (radius 5) and its label
  CHECK(blue > 200);   // the path, 21 m long
  const fs::path png = t.path / "track.png";
  mon::write_trajectory_png(png.string(), decoded.track, decoded.stats);
  const cpsdrive::sim::image back = cpsdrive::sim::read_png(png.string());
  CHECK(back.width() == 800);
  CHECK(back.bytes() == img.bytes());
}

TEST_CASE("the status line shows step state position heading speed source leds and counts", "[monitor]") {
  fw::telemetry_record r = known_record(4);  // a safety override
  r.heading_mrad = 1571;
  mon::decode_counts c;
  c.records = 5;
  c.bad_crc = 1;
  c.bad_format = 2;
  const std::string line = mon::status_line(r, c, false);
  CHECK(line ==
        "step 148 RUNNING  28.1 km/h  LED **.....*  ok 5 bad 3  pos 7.792 m  hdg 90.0 deg  wheel 1.28 deg  "
        "SAFETY_OVERRIDE ov 1");
  r.version = 1;
  CHECK(mon::status_line(r, c, false).find("-- km/h") != std::string::npos);
}

namespace {

// The live display's clock in the test: moved by hand.
std::chrono::steady_clock::time_point fake_now{};
std::chrono::steady_clock::time_point fake_clock() {
  return fake_now;
}

}  // namespace

TEST_CASE("the live display redraws one line in place at most ten times a second", "[monitor]") {
  mon::decode_counts c;
  std::ostringstream out;
  fake_now = std::chrono::steady_clock::time_point{} + std::chrono::hours(1);
  mon::live_display live(out, mon::display_mode::live, 50, false, 0, &fake_clock);
  // 100 records 20 ms apart (2 s): a redraw at the first, then one per 100 ms, 20 in all.
  for (std::uint32_t k = 0; k < 100; ++k) {
    ++c.records;
    live.record(known_record(k), c);
    live.tick(c);
    fake_now += std::chrono::milliseconds(20);
  }
  const std::string running = out.str();
  CHECK(std::count(running.begin(), running.end(), '\r') == 20);
  CHECK(running.find('\n') == std::string::npos);  // never a new line while running
  // Records 96..99 came within 100 ms of the last redraw: shown at the next tick after the limit.
  fake_now += std::chrono::milliseconds(100);
  live.tick(c);
  const std::string caught_up = out.str();
  CHECK(std::count(caught_up.begin(), caught_up.end(), '\r') == 21);
  CHECK(caught_up.rfind("\rstep 1288 RUNNING") != std::string::npos);
  // Nothing new: no redraw however long it waits.
  fake_now += std::chrono::seconds(5);
  live.tick(c);
  CHECK(out.str() == caught_up);
  // A bad frame changes the counts: redrawn.
  ++c.bad_crc;
  live.tick(c);
  CHECK(out.str().size() > caught_up.size());
  live.finish(c);
  const std::string l = out.str();
  CHECK(l.front() == '\r');
  CHECK(l.find('\n') == l.size() - 1);
  CHECK(l.find("step 100 ") != std::string::npos);
  CHECK(l.rfind("\rstep 1288 RUNNING") != std::string::npos);  // the final line shows the last record
  CHECK(l.find("ok 100 bad 1") != std::string::npos);
}

TEST_CASE("the plain display prints a line every n records and quiet prints nothing", "[monitor]") {
  mon::decode_counts c;
  std::ostringstream plain_out, quiet_out;
  mon::live_display plain(plain_out, mon::display_mode::plain, 3, false);
  mon::live_display quiet(quiet_out, mon::display_mode::quiet, 1, false);
  for (std::uint32_t k = 0; k < 10; ++k) {
    ++c.records;
    for (auto* d : {&plain, &quiet}) {
      d->record(known_record(k), c);
      d->tick(c);
    }
  }
  plain.finish(c);
  quiet.finish(c);
  // Records 3, 6 and 9 (steps 124, 160, 196), one line each.
  const std::vector<std::string> p = lines_of(plain_out.str());
  REQUIRE(p.size() == 3);
  CHECK(p[0].rfind("step 124 ", 0) == 0);
  CHECK(p[0].find("ok 3 bad 0") != std::string::npos);
  CHECK(p[2].rfind("step 196 ", 0) == 0);
  CHECK(quiet_out.str().empty());
}

TEST_CASE("the live line is cut to the terminal width so it never wraps", "[monitor]") {
  CHECK(mon::cut_to_columns("abcdef", 4) == "abcd");
  CHECK(mon::cut_to_columns("ab", 4) == "ab");
  CHECK(mon::cut_to_columns("LED \u25CF\u25CB\u25CF", 6) == "LED \u25CF\u25CB");  // symbols are one column
  mon::decode_counts c;
  c.records = 1;
  std::ostringstream out;
  mon::live_display live(out, mon::display_mode::live, 1, true, 40);
  live.record(known_record(0), c);
  live.finish(c);
  std::string expected = "\r";  // appended: g++ 12 warns falsely (-Wrestrict) about "\r" + string
  expected += mon::cut_to_columns(mon::status_line(known_record(0), c, true), 39);
  expected += "\x1b[K\n";
  CHECK(out.str() == expected);
}

TEST_CASE("run_monitor reads a log file to its end and writes the csv and the png", "[monitor]") {
  const damaged_log d = make_damaged_log();
  temp_dir t;
  const fs::path log = t.path / "uart.log";
  write_bytes(log, d.log);
  mon::monitor_options o;
  o.input = log.string();
  o.csv_path = (t.path / "out.csv").string();
  o.png_path = (t.path / "out.png").string();
  const mon::monitor_result r = mon::run_monitor(o, [] { return false; });
  CHECK(r.end == mon::end_reason::end_of_input);
  CHECK(r.input_kind == "file");
  CHECK(r.counts.records == d.expected.size());
  CHECK(r.counts.bad_crc == d.bad_crc);
  CHECK(r.counts.bad_format == d.bad_format());
  const std::vector<std::string> rows = lines_of(slurp(t.path / "out.csv"));
  REQUIRE(rows.size() == d.expected.size() + 1);
  for (std::size_t i = 0; i < d.expected.size(); ++i) {
    CHECK(rows[i + 1] == mon::csv_row(d.expected[i], r.track[i]));
  }
  CHECK_FALSE(fs::exists(t.path / "out.csv.part"));
  CHECK(slurp(t.path / "out.png").substr(0, 8) == "\x89PNG\r\n\x1a\n");
  const nlohmann::json j = mon::summary_json(r.counts, r.stats);
  CHECK(j["records"] == 7);
  CHECK(j["bad_version"] == 1);
  CHECK(j["first_step"] == 100);
}

TEST_CASE("run_monitor follows a growing log file until it is asked to stop", "[monitor]") {
  const damaged_log d = make_damaged_log();
  temp_dir t;
  const fs::path log = t.path / "growing.log";
  write_bytes(log, {});
  std::atomic<bool> written{false};
  std::thread writer([&] {
    std::ofstream out(log, std::ios::binary | std::ios::app);
    for (std::size_t at = 0; at < d.log.size(); at += 50) {
      const std::size_t n = std::min<std::size_t>(50, d.log.size() - at);
      out.write(reinterpret_cast<const char*>(d.log.data() + at), static_cast<std::streamsize>(n));
      out.flush();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    written = true;
  });
  mon::monitor_options o;
  o.input = log.string();
  o.follow = true;
  o.csv_path = (t.path / "live.csv").string();
  bool saw_part_file = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);  // a hang fails, no more
  const mon::monitor_result r = mon::run_monitor(o, [&] {
    const fs::path part = t.path / "live.csv.part";
    saw_part_file = saw_part_file || fs::exists(part);
    if (std::chrono::steady_clock::now() > deadline) return true;
    return written && lines_of(slurp(part)).size() == d.expected.size() + 1;  // every row recorded
  });
  writer.join();
  CHECK(r.end == mon::end_reason::stopped);
  CHECK(r.input_kind == "file (followed)");
  CHECK(saw_part_file);
  CHECK(r.counts.records == d.expected.size());
  CHECK(r.counts.bad() == d.bad());
  CHECK(r.counts.bytes <= d.log.size());  // the padding and the unfinished tail may still be unread
  CHECK(lines_of(slurp(t.path / "live.csv")).size() == d.expected.size() + 1);
  CHECK_FALSE(fs::exists(t.path / "live.csv.part"));
}

TEST_CASE("run_monitor with a missing input names it and creates no output", "[monitor]") {
  temp_dir t;
  mon::monitor_options o;
  o.input = (t.path / "no-such.log").string();
  o.csv_path = (t.path / "out.csv").string();
  CHECK_THROWS_WITH(mon::run_monitor(o, {}),
                    Catch::Contains("no-such.log") && Catch::Contains("No such file or directory"));
  CHECK_FALSE(fs::exists(t.path / "out.csv.part"));
  CHECK_FALSE(fs::exists(t.path / "out.csv"));
  // A PNG that could not be written at the end is refused at the start, before the CSV exists.
  const fs::path log = t.path / "uart.log";
  write_bytes(log, make_damaged_log().log);
  o.input = log.string();
  o.png_path = (t.path / "no-such-folder" / "x.png").string();
  CHECK_THROWS_WITH(mon::run_monitor(o, {}), Catch::Contains("no such folder"));
  CHECK_FALSE(fs::exists(t.path / "out.csv.part"));
}
