// cpsdrive::sim track geometry: closed TORCS-like circuits made of straight and constant-curvature
// arc segments, with lanes, projection of world points onto the track, poses along it and ray casts
// against the road edges (for the lidar-like range beams).
// Part of sim/: knows nothing of CAN, firmware, the network or hls/.
//
// Conventions (see docs/sim-track.md): SI units; world frame x east, y north, headings counter-clockwise
// from +x; curvature + = left turn; lateral offset + = left of the centre line; lane 0 is the rightmost
// lane. Queries (project, pose_at, lane_of, cast_ray_to_edges) never allocate.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cpsdrive::sim {

// Any problem building, parsing or loading a track. The message names the problem (and, for the text
// format, the line number).
class track_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

// One segment as the user describes it: a length along the centre line and a constant curvature
// (0 for a straight; + = left turn).
struct segment_spec {
  double length_m = 0.0;
  double curvature_per_m = 0.0;
};

segment_spec straight_segment(double length_m);
// radius_m > 0; angle_rad + = left turn, - = right turn.
segment_spec arc_segment(double radius_m, double angle_rad);

// Closure tolerances: a closed track's end pose must match its start pose within these.
inline constexpr double track_closure_tolerance_m = 0.5;
inline constexpr double track_closure_tolerance_rad = 1e-3;
inline constexpr int track_max_lanes = 16;

struct track_spec {
  std::string name = "track";
  int lanes = 3;
  double lane_width_m = 3.7;
  pose2 start{};
  std::vector<segment_spec> segments;
};

// A built segment: the spec plus its integrated start pose and, for arcs, its circle.
struct track_segment {
  double length_m = 0.0;
  double curvature_per_m = 0.0;
  double start_s_m = 0.0;
  pose2 start{};  // heading unwrapped (integrated)
  // Arcs only (curvature != 0):
  double radius_m = 0.0;    // 1 / |curvature|
  double center_x_m = 0.0;  // centre of the arc's circle
  double center_y_m = 0.0;
  double start_angle_rad = 0.0;  // polar angle of the start point seen from the centre
  double mid_angle_rad = 0.0;    // polar angle of the mid point seen from the centre
  // Precomputed for the queries (no trigonometry on straights, one atan2 per arc):
  double dir_x = 1.0, dir_y = 0.0;          // unit tangent at the start (straights: everywhere)
  double mid_dir_x = 1.0, mid_dir_y = 0.0;  // arcs: unit vector from the centre to the mid point
  double cos_half_sweep = 1.0;              // arcs: cos(half the turned angle)
  pose2 end{};                              // end pose (heading unwrapped)
  bool is_arc() const { return curvature_per_m != 0.0; }
};

struct track_projection {
  double s_m = 0.0;              // along the centre line, in [0, length)
  double offset_m = 0.0;         // lateral, + = left of the centre line
  double heading_rad = 0.0;      // track heading at s, in (-pi, pi]
  double curvature_per_m = 0.0;  // track curvature at s
  std::size_t segment = 0;       // index of the segment holding s
};

enum class track_edge { none, left, right };

struct edge_hit {
  double distance_m = 0.0;  // max_range_m when nothing was hit
  track_edge edge = track_edge::none;
  std::size_t segment = 0;  // segment whose edge was hit (meaningless for none)
};

class track {
 public:
  static constexpr std::size_t no_hint = static_cast<std::size_t>(-1);
  static constexpr int off_road_lane = -1;

  // Integrates the segments from spec.start. Throws track_error when the spec is invalid (no segments,
  // non-positive length, lanes outside [1, track_max_lanes], non-positive lane width, an arc tighter than
  // the road half-width) or when the track does not close (the message names the gap).
  explicit track(track_spec spec);

  const std::string& name() const { return spec_.name; }
  const track_spec& spec() const { return spec_; }
  const std::vector<track_segment>& segments() const { return segments_; }
  std::size_t segment_count() const { return segments_.size(); }
  double length_m() const { return length_m_; }
  int lane_count() const { return spec_.lanes; }
  double lane_width_m() const { return spec_.lane_width_m; }
  double half_width_m() const { return half_width_m_; }
  double left_edge_offset_m() const { return half_width_m_; }
  double right_edge_offset_m() const { return -half_width_m_; }
  // The closure gap that construction accepted (distance and wrapped heading difference).
  double closure_gap_m() const { return closure_gap_m_; }
  double closure_gap_rad() const { return closure_gap_rad_; }

  // s wrapped into [0, length).
  double wrap_s(double s_m) const;
  // Index of the segment holding s (s is wrapped first).
  std::size_t segment_at(double s_m) const;

  // Nearest centre-line point of the world point (x, y). Without a hint: every segment is tried and the
  // one with the smallest |offset| wins. With a hint (e.g. the segment of the previous call): a walk from
  // that segment to its neighbours; a result off the road is confirmed by the full scan.
  track_projection project(double x_m, double y_m, std::size_t hint_segment = no_hint) const;

  // World pose of the point at arc length s (wrapped) and lateral offset; heading is the track heading
  // at s, in (-pi, pi].
  pose2 pose_at(double s_m, double offset_m = 0.0) const;
  double heading_at(double s_m) const;
  double curvature_at(double s_m) const;

  // Lane holding the lateral offset (0 = rightmost), or off_road_lane when |offset| > half width.
  int lane_of(double offset_m) const;
  // Offset of a lane's centre line; throws std::out_of_range for a lane outside [0, lanes).
  double lane_center_offset_m(int lane) const;
  bool on_road(double offset_m) const { return offset_m >= -half_width_m_ && offset_m <= half_width_m_; }

  // Distance along the ray from (x, y) in direction angle_rad to the first left or right road edge
  // (edges are the curves at offset +-half width), or max_range_m when none is hit within range.
  double cast_ray_to_edges(double x_m, double y_m, double angle_rad, double max_range_m) const;
  edge_hit cast_ray_to_edges_hit(double x_m, double y_m, double angle_rad, double max_range_m) const;
  // The same cast for a ray given by its unit direction (dx, dy) = (cos angle, sin angle), for callers
  // that already hold the direction (the range beams): no trigonometry.
  edge_hit cast_ray_dir_to_edges_hit(double x_m, double y_m, double dx, double dy, double max_range_m) const;

 private:
  struct Local {
    double u_m;       // along the segment (may be outside [0, length] for points beyond its ends)
    double offset_m;  // lateral, + = left
  };
  Local local_of(const track_segment& seg, double x_m, double y_m) const;
  track_projection make_projection(std::size_t index, double u_m, double offset_m) const;
  track_projection project_scan(double x_m, double y_m) const;

  track_spec spec_;
  std::vector<track_segment> segments_;
  double length_m_ = 0.0;
  double half_width_m_ = 0.0;
  double closure_gap_m_ = 0.0;
  double closure_gap_rad_ = 0.0;
};

// Built-in tracks: "oval" (two 500 m straights, two 180-degree arcs of radius 160 m; lap 1000 + 320 pi m)
// and "road" (a road course with left and right curves; lap 920 + 230 pi m).
std::vector<std::string> builtin_track_names();
// Throws track_error listing the available names for an unknown name.
track builtin_track(std::string_view name);

// The plain-text track format (docs/sim-track.md). Errors name the line and the problem.
track_spec parse_track_spec(std::string_view text);
track parse_track(std::string_view text);
track load_track_file(const std::string& path);
// Text that parse_track() turns back into the same track (numbers printed with 17 significant digits).
std::string to_text(const track& t);
std::string to_text(const track_spec& spec);

}  // namespace cpsdrive::sim
