// Tests of the track geometry: construction and closure, lap lengths, projection, poses, lanes and ray
// casts against the road edges (sim/include/cpsdrive/sim/track.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "cpsdrive/sim/track.hpp"

using namespace cpsdrive::sim;
using Catch::Matchers::Contains;

namespace {

constexpr double pi = std::numbers::pi;

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * pi);
  return a <= -pi ? a + 2.0 * pi : a;
}

// Distance between two arc lengths on a closed track of the given length.
double s_distance(double a, double b, double length) {
  const double d = std::abs(a - b);
  return std::min(d, length - d);
}

}  // namespace

TEST_CASE("both built-in tracks close and their lap equals the sum of the segment lengths", "[track]") {
  for (const std::string& name : builtin_track_names()) {
    INFO(name);
    const track t = builtin_track(name);
    CHECK(t.name() == name);
    CHECK(t.closure_gap_m() < 1e-9);
    CHECK(t.closure_gap_rad() < 1e-12);
    double sum = 0.0;
    for (const track_segment& seg : t.segments()) sum += seg.length_m;
    CHECK(t.length_m() == Approx(sum).epsilon(1e-15));
    const pose2 start = t.pose_at(0.0);
    CHECK(start.x_m == Approx(0.0).margin(1e-12));
    CHECK(start.y_m == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("the oval's lap is 1000 + 320 pi m and its corners are where the geometry puts them", "[track]") {
  const track t = builtin_track("oval");
  REQUIRE(t.segment_count() == 4);
  CHECK(t.length_m() == Approx(1000.0 + 320.0 * pi).epsilon(1e-14));
  // straight (0,0)->(500,0), left arc about (500,160) -> (500,320), straight -> (0,320), arc about (0,160).
  const pose2 p1 = t.pose_at(500.0);
  CHECK(p1.x_m == Approx(500.0));
  CHECK(p1.y_m == Approx(0.0).margin(1e-9));
  const pose2 p2 = t.pose_at(500.0 + 160.0 * pi);
  CHECK(p2.x_m == Approx(500.0));
  CHECK(p2.y_m == Approx(320.0));
  CHECK(std::abs(p2.heading_rad) == Approx(pi));
  CHECK(t.segments()[1].center_x_m == Approx(500.0));
  CHECK(t.segments()[1].center_y_m == Approx(160.0));
}

TEST_CASE("the road course's lap is 920 + 230 pi m with curves of both signs", "[track]") {
  const track t = builtin_track("road");
  CHECK(t.length_m() == Approx(920.0 + 230.0 * pi).epsilon(1e-14));
  bool left = false, right = false;
  for (const track_segment& seg : t.segments()) {
    left = left || seg.curvature_per_m > 0.0;
    right = right || seg.curvature_per_m < 0.0;
  }
  CHECK(left);
  CHECK(right);
}

TEST_CASE("a track that does not close is rejected with the gap in the message", "[track]") {
  track_spec spec;
  spec.name = "open";
  spec.segments = {straight_segment(100.0), arc_segment(50.0, pi / 2.0)};
  CHECK_THROWS_WITH(track(spec), Contains("track 'open' does not close") && Contains("gap"));
  // A gap just inside the tolerance is accepted.
  track_spec near = spec;
  near.segments = {straight_segment(500.3), arc_segment(160.0, pi), straight_segment(500.0),
                   arc_segment(160.0, pi)};
  const track t(near);
  CHECK(t.closure_gap_m() == Approx(0.3));
}

TEST_CASE("invalid specs are rejected: no segments, zero lanes, arc tighter than the road", "[track]") {
  track_spec empty;
  CHECK_THROWS_WITH(track(empty), Contains("no segments"));
  track_spec zero = empty;
  zero.lanes = 0;
  zero.segments = {arc_segment(100.0, 2.0 * pi)};
  CHECK_THROWS_WITH(track(zero), Contains("lanes must be in [1, 16], got 0"));
  track_spec tight = empty;
  tight.segments = {arc_segment(5.0, 2.0 * pi)};
  CHECK_THROWS_WITH(track(tight), Contains("arc radius 5 m is not larger than the road half-width 5.55 m"));
  track_spec circle = empty;
  circle.segments = {arc_segment(100.0, -2.0 * pi)};
  CHECK(track(circle).length_m() == Approx(200.0 * pi));
}

TEST_CASE("project on a straight gives s along it and the signed lateral offset", "[track][project]") {
  const track t = builtin_track("oval");
  const track_projection a = t.project(100.0, 2.0);
  CHECK(a.s_m == Approx(100.0));
  CHECK(a.offset_m == Approx(2.0));
  CHECK(a.heading_rad == Approx(0.0).margin(1e-15));
  CHECK(a.curvature_per_m == 0.0);
  CHECK(a.segment == 0);
  const track_projection b = t.project(250.0, 317.0);  // top straight, heading west: -y (infield) is its left
  CHECK(b.s_m == Approx(500.0 + 160.0 * pi + 250.0));
  CHECK(b.offset_m == Approx(3.0));
  CHECK(b.segment == 2);
}

TEST_CASE("project on a left arc: radius R+2 from the centre is offset -2, R-2 is +2", "[track][project]") {
  const track t = builtin_track("oval");
  // First arc: centre (500, 160), radius 160; angle 0 from the centre is a quarter of the way round.
  const track_projection out = t.project(500.0 + 162.0, 160.0);
  CHECK(out.s_m == Approx(500.0 + 80.0 * pi));
  CHECK(out.offset_m == Approx(-2.0));
  CHECK(out.heading_rad == Approx(pi / 2.0));
  CHECK(out.curvature_per_m == Approx(1.0 / 160.0));
  CHECK(out.segment == 1);
  const track_projection in = t.project(500.0 + 158.0, 160.0);
  CHECK(in.offset_m == Approx(2.0));
}

TEST_CASE("project on a right arc: radius R+2 from the centre is offset +2", "[track][project]") {
  const track t = builtin_track("road");
  // Segment 5: right quarter arc of radius 50 about (300, 310), from (300, 260) heading west to (250, 310).
  const track_segment& seg = t.segments()[5];
  REQUIRE(seg.curvature_per_m == Approx(-1.0 / 50.0));
  CHECK(seg.center_x_m == Approx(300.0));
  CHECK(seg.center_y_m == Approx(310.0));
  const double c = 52.0 / std::sqrt(2.0);
  const track_projection p = t.project(300.0 - c, 310.0 - c);  // mid-arc, 2 m outside
  CHECK(p.segment == 5);
  CHECK(p.s_m == Approx(440.0 + 80.0 * pi + 12.5 * pi));
  CHECK(p.offset_m == Approx(2.0));
  CHECK(p.heading_rad == Approx(3.0 * pi / 4.0));
}

TEST_CASE("project inverts pose_at within 1e-6 m on both tracks, with and without hints",
          "[track][project]") {
  for (const std::string& name : builtin_track_names()) {
    INFO(name);
    const track t = builtin_track(name);
    const double hw = t.half_width_m();
    std::size_t hint = 0;
    double worst_s = 0.0, worst_offset = 0.0;
    int mismatches = 0;
    const int n = 4001;
    for (int i = 0; i < n; ++i) {
      const double s = t.length_m() * i / n;
      for (const double offset : {-hw, -0.7 * hw, -1.0, 0.0, 0.3, 0.5 * hw, hw}) {
        const pose2 p = t.pose_at(s, offset);
        const track_projection a = t.project(p.x_m, p.y_m);
        const track_projection b = t.project(p.x_m, p.y_m, hint);
        hint = b.segment;
        worst_s = std::max({worst_s, s_distance(a.s_m, s, t.length_m()), s_distance(b.s_m, s, t.length_m())});
        worst_offset = std::max({worst_offset, std::abs(a.offset_m - offset), std::abs(b.offset_m - offset)});
        if (a.segment != b.segment &&
            s_distance(a.s_m, t.segments()[b.segment].start_s_m, t.length_m()) > 1e-6 &&
            s_distance(a.s_m, t.segments()[a.segment].start_s_m, t.length_m()) > 1e-6) {
          ++mismatches;
        }
        if (!(a.s_m >= 0.0 && a.s_m < t.length_m())) ++mismatches;
        if (std::abs(wrap_pi(a.heading_rad - p.heading_rad)) > 1e-9) ++mismatches;
      }
    }
    CHECK(worst_s < 1e-6);
    CHECK(worst_offset < 1e-6);
    CHECK(mismatches == 0);
  }
}

TEST_CASE("a hint on the wrong side of the track still projects to the nearest point", "[track][project]") {
  const track t = builtin_track("oval");
  const track_projection p = t.project(250.0, 321.0, /*hint_segment=*/0);
  CHECK(p.segment == 2);
  CHECK(p.offset_m == Approx(-1.0));
  const track_projection far = t.project(250.0, 40.0, 2);  // off road, nearest to the bottom straight
  CHECK(far.segment == 0);
  CHECK(far.offset_m == Approx(40.0));
  const track_projection walk = t.project(-100.0, 160.0, 1);  // infield, 100 m from the centre of arc 3
  CHECK(walk.segment == 3);
  CHECK(walk.offset_m == Approx(60.0));
}

TEST_CASE("heading is continuous along both tracks and across every joint", "[track]") {
  for (const std::string& name : builtin_track_names()) {
    INFO(name);
    const track t = builtin_track(name);
    double worst = 0.0;
    const double ds = 0.05;
    for (double s = 0.0; s < t.length_m(); s += ds) {
      const double dh = std::abs(wrap_pi(t.heading_at(s + ds) - t.heading_at(s)));
      const double allowed = ds * std::max(std::abs(t.curvature_at(s)), std::abs(t.curvature_at(s + ds)));
      worst = std::max(worst, dh - allowed);
    }
    CHECK(worst < 1e-9);
    for (const track_segment& seg : t.segments()) {
      const pose2 before = t.pose_at(seg.start_s_m - 1e-9);
      const pose2 after = t.pose_at(seg.start_s_m);
      CHECK(std::abs(wrap_pi(before.heading_rad - after.heading_rad)) < 1e-9);
      CHECK(std::hypot(before.x_m - after.x_m, before.y_m - after.y_m) < 1e-6);
    }
  }
}

TEST_CASE("three lanes of 3.7 m: centres at -3.7, 0, +3.7 m, lane 0 rightmost, edges at +-5.55 m",
          "[track][lanes]") {
  const track t = builtin_track("oval");
  REQUIRE(t.lane_count() == 3);
  CHECK(t.lane_width_m() == 3.7);
  CHECK(t.half_width_m() == Approx(5.55));
  CHECK(t.left_edge_offset_m() == Approx(5.55));
  CHECK(t.right_edge_offset_m() == Approx(-5.55));
  CHECK(t.lane_center_offset_m(0) == Approx(-3.7));
  CHECK(t.lane_center_offset_m(1) == Approx(0.0).margin(1e-12));
  CHECK(t.lane_center_offset_m(2) == Approx(3.7));
  CHECK_THROWS_AS(t.lane_center_offset_m(3), std::out_of_range);
  CHECK_THROWS_AS(t.lane_center_offset_m(-1), std::out_of_range);
  CHECK(t.lane_of(-5.5) == 0);
  CHECK(t.lane_of(-1.86) == 0);
  CHECK(t.lane_of(-1.84) == 1);
  CHECK(t.lane_of(0.0) == 1);
  CHECK(t.lane_of(1.86) == 2);
  CHECK(t.lane_of(5.55) == 2);
  CHECK(t.lane_of(5.6) == track::off_road_lane);
  CHECK(t.lane_of(-5.6) == track::off_road_lane);
  CHECK(t.on_road(5.55));
  CHECK_FALSE(t.on_road(-5.56));
  for (int lane = 0; lane < 3; ++lane) CHECK(t.lane_of(t.lane_center_offset_m(lane)) == lane);
}

TEST_CASE("a beam at 90 degrees from the centre of a straight hits the edge at the half-width",
          "[track][ray]") {
  const track t = builtin_track("oval");
  const edge_hit left = t.cast_ray_to_edges_hit(100.0, 0.0, pi / 2.0, 200.0);
  CHECK(left.distance_m == Approx(5.55));
  CHECK(left.edge == track_edge::left);
  CHECK(left.segment == 0);
  const edge_hit right = t.cast_ray_to_edges_hit(100.0, 0.0, -pi / 2.0, 200.0);
  CHECK(right.distance_m == Approx(5.55));
  CHECK(right.edge == track_edge::right);
  CHECK(t.cast_ray_to_edges(100.0, 1.0, pi / 2.0, 200.0) == Approx(4.55));
  CHECK(t.cast_ray_to_edges(100.0, 0.0, pi / 4.0, 200.0) == Approx(5.55 * std::sqrt(2.0)));
}

TEST_CASE("a beam straight ahead on a straight hits the outer edge of the arc it enters", "[track][ray]") {
  const track t = builtin_track("oval");
  // Outer edge of arc 1: circle of radius 165.55 about (500, 160); the beam y = 0 meets it at
  // x = 500 + sqrt(165.55^2 - 160^2).
  const double expected = 100.0 + std::sqrt(165.55 * 165.55 - 160.0 * 160.0);
  const edge_hit h = t.cast_ray_to_edges_hit(400.0, 0.0, 0.0, 500.0);
  CHECK(h.distance_m == Approx(expected));
  CHECK(h.edge == track_edge::right);
  CHECK(h.segment == 1);
}

TEST_CASE("a beam from the infield hits the inner (left) edge of the far straight", "[track][ray]") {
  const track t = builtin_track("oval");
  const edge_hit h = t.cast_ray_to_edges_hit(250.0, 160.0, pi / 2.0, 500.0);
  CHECK(h.distance_m == Approx(160.0 - 5.55));
  CHECK(h.edge == track_edge::left);
  CHECK(h.segment == 2);
}

TEST_CASE("a beam that sees no edge within max range returns max range", "[track][ray]") {
  const track t = builtin_track("oval");
  const edge_hit h = t.cast_ray_to_edges_hit(100.0, 0.0, 0.0, 50.0);
  CHECK(h.distance_m == 50.0);
  CHECK(h.edge == track_edge::none);
  CHECK(t.cast_ray_to_edges(100.0, 0.0, 0.0, 200.0) == 200.0);
  // Pointing away from the track from outside it: nothing at all.
  CHECK(t.cast_ray_to_edges(250.0, -100.0, -pi / 2.0, 1000.0) == 1000.0);
}

TEST_CASE("ray casts on the road course agree with projection: the hit point lies on an edge",
          "[track][ray]") {
  const track t = builtin_track("road");
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    const double s = t.length_m() * i / 200.0;
    const pose2 car = t.pose_at(s, 1.0);
    for (int b = 0; b < 19; ++b) {
      const double a = car.heading_rad + (b - 9) * pi / 18.0;
      const edge_hit h = t.cast_ray_to_edges_hit(car.x_m, car.y_m, a, 200.0);
      if (h.edge == track_edge::none) continue;
      const track_projection p =
          t.project(car.x_m + h.distance_m * std::cos(a), car.y_m + h.distance_m * std::sin(a));
      CHECK(std::abs(p.offset_m) == Approx(t.half_width_m()).margin(1e-6));
      CHECK((p.offset_m > 0.0) == (h.edge == track_edge::left));
      ++checked;
    }
  }
  CHECK(checked > 3000);
}
