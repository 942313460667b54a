// Tests of the plain-text track format, the file loader and the built-in track registry
// (sim/include/cpsdrive/sim/track.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "cpsdrive/sim/track.hpp"

using namespace cpsdrive::sim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {
constexpr double pi = std::numbers::pi;

const char* const square_text = R"(# a 400 m square with rounded corners
name square
lanes 4
lane_width 3.5
start 10 -20 90   # x_m y_m heading_deg
straight 300
arc 50 90
straight 300
arc 50 90
straight 300
arc 50 90
straight 300
arc 50 90
)";
}  // namespace

TEST_CASE("a text track is parsed with its name, lanes, lane width, start pose and segments",
          "[track][text]") {
  const track t = parse_track(square_text);
  CHECK(t.name() == "square");
  CHECK(t.lane_count() == 4);
  CHECK(t.lane_width_m() == 3.5);
  CHECK(t.half_width_m() == Approx(7.0));
  REQUIRE(t.segment_count() == 8);
  CHECK(t.length_m() == Approx(1200.0 + 100.0 * pi));
  const pose2 p = t.pose_at(0.0);
  CHECK(p.x_m == 10.0);
  CHECK(p.y_m == -20.0);
  CHECK(p.heading_rad == Approx(pi / 2.0));
  CHECK(t.segments()[1].curvature_per_m == Approx(1.0 / 50.0));
  CHECK(t.segments()[1].length_m == Approx(25.0 * pi));
}

TEST_CASE("to_text and parse_track round-trip the built-in tracks and a user track", "[track][text]") {
  std::vector<track> tracks{builtin_track("oval"), builtin_track("road"), parse_track(square_text)};
  for (const track& a : tracks) {
    INFO(a.name());
    const std::string text = to_text(a);
    const track b = parse_track(text);
    CHECK(b.name() == a.name());
    CHECK(b.lane_count() == a.lane_count());
    CHECK(b.lane_width_m() == a.lane_width_m());
    CHECK(b.spec().start.x_m == a.spec().start.x_m);
    CHECK(b.spec().start.y_m == a.spec().start.y_m);
    CHECK(b.spec().start.heading_rad == Approx(a.spec().start.heading_rad).margin(1e-15));
    REQUIRE(b.segment_count() == a.segment_count());
    for (std::size_t i = 0; i < a.segment_count(); ++i) {
      CHECK(b.segments()[i].length_m == Approx(a.segments()[i].length_m).epsilon(1e-14));
      CHECK(b.segments()[i].curvature_per_m == Approx(a.segments()[i].curvature_per_m).epsilon(1e-14));
    }
    CHECK(to_text(b) == text);  // a printed track is a fixed point of print(parse(.))
  }
}

TEST_CASE("parse errors name the line and the problem", "[track][text]") {
  auto error_of = [](const std::string& text) -> std::string {
    try {
      parse_track(text);
    } catch (const track_error& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string head = "name t\n# comment\n";  // the line under test is line 3
  CHECK_THAT(error_of(head + "strait 100\n"), StartsWith("line 3: unknown keyword 'strait'"));
  CHECK_THAT(error_of(head + "straight\n"),
             StartsWith("line 3: 'straight' takes 1 value") && Contains("got 0"));
  CHECK_THAT(error_of(head + "arc 100\n"),
             StartsWith("line 3: 'arc' takes 2 values (radius_m angle_deg), got 1"));
  CHECK_THAT(error_of(head + "straight 1 2\n"), StartsWith("line 3: 'straight' takes 1 value"));
  CHECK_THAT(error_of(head + "straight ten\n"),
             StartsWith("line 3: 'straight': length 'ten' is not a finite number"));
  CHECK_THAT(error_of(head + "straight 10m\n"), StartsWith("line 3: 'straight': length '10m' is not"));
  CHECK_THAT(error_of(head + "straight -5\n"),
             StartsWith("line 3: 'straight': length must be positive, got -5"));
  CHECK_THAT(error_of(head + "arc -50 90\n"), StartsWith("line 3: 'arc': radius must be positive, got -50"));
  CHECK_THAT(error_of(head + "arc 50 0\n"), StartsWith("line 3: 'arc': angle must be non-zero"));
  CHECK_THAT(error_of(head + "arc 50 nan\n"),
             StartsWith("line 3: 'arc': angle 'nan' is not a finite number"));
  CHECK_THAT(error_of(head + "lanes 0\n"),
             StartsWith("line 3: 'lanes': lane count must be at least 1, got 0"));
  CHECK_THAT(error_of(head + "lanes 2.5\n"),
             StartsWith("line 3: 'lanes': lane count '2.5' is not an integer"));
  CHECK_THAT(error_of(head + "lane_width 0\n"), StartsWith("line 3: 'lane_width': width must be positive"));
  CHECK_THAT(error_of(head + "name again\n"), StartsWith("line 3: 'name' given twice"));
  CHECK_THAT(error_of(head + "start 1 2\n"),
             StartsWith("line 3: 'start' takes 3 values (x_m y_m heading_deg)"));
  CHECK_THAT(error_of(head), StartsWith("line 2: the track has no segments"));
  CHECK_THAT(error_of(head + "straight 100\narc 50 90\n"),
             StartsWith("line 4: track 't' does not close") && Contains("gap"));
  CHECK_THAT(error_of(head + "arc 4 360\n"), StartsWith("line 3: track 't', segment 0: arc radius 4 m"));
}

TEST_CASE("load_track_file reads a file and prefixes errors with its path", "[track][text]") {
  const std::string path = "sim_track_test_square.track";
  {
    std::ofstream out(path);
    out << square_text;
  }
  CHECK(load_track_file(path).name() == "square");
  {
    std::ofstream out(path);
    out << "name broken\nstraight 100\nbend 3\n";
  }
  CHECK_THROWS_WITH(load_track_file(path), StartsWith(path + ": line 3: unknown keyword 'bend'"));
  std::remove(path.c_str());
  CHECK_THROWS_WITH(load_track_file("no/such/file.track"),
                    Contains("cannot open track file 'no/such/file.track'"));
}

TEST_CASE("builtin_track lists the available names for an unknown one", "[track][text]") {
  CHECK(builtin_track_names() == std::vector<std::string>{"oval", "road"});
  CHECK_THROWS_WITH(builtin_track("monza"),
                    Contains("unknown built-in track 'monza'; available: oval, road"));
}
