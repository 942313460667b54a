// track geometry: construction by integrating heading along the segments, projection, poses, lanes and
// ray casts against the road edges. See docs/sim-track.md for the approach.
#include "cpsdrive/sim/track.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "cpsdrive/base/angle.hpp"
#include "fast_trig.hpp"

namespace cpsdrive::sim {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double two_pi = 2.0 * std::numbers::pi;
// Slack for "inside the segment" tests, so points on a joint are accepted by both neighbours.
constexpr double inside_m = 1e-9;
// Rays ignore hits closer than this (a ray starting on an edge does not hit that edge).
constexpr double ray_min_m = 1e-9;

double cross(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

// Pose at distance u along a segment, on its centre line shifted by offset.
pose2 segment_pose(const track_segment& seg, double u_m, double offset_m) {
  if (!seg.is_arc()) {
    const double c = std::cos(seg.start.heading_rad);
    const double s = std::sin(seg.start.heading_rad);
    return {seg.start.x_m + c * u_m - s * offset_m, seg.start.y_m + s * u_m + c * offset_m,
            seg.start.heading_rad};
  }
  const double k = seg.curvature_per_m;
  const double phi = seg.start_angle_rad + k * u_m;
  const double r = seg.radius_m - std::copysign(1.0, k) * offset_m;
  const detail::sin_cos_pair t = detail::fast_sin_cos(phi);
  return {seg.center_x_m + r * t.cos, seg.center_y_m + r * t.sin, seg.start.heading_rad + k * u_m};
}

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0, double e = 0.0,
                double f = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c, d, e, f);
  return buf;
}

}  // namespace

segment_spec straight_segment(double length_m) {
  return {length_m, 0.0};
}

segment_spec arc_segment(double radius_m, double angle_rad) {
  return {radius_m * std::abs(angle_rad), angle_rad >= 0.0 ? 1.0 / radius_m : -1.0 / radius_m};
}

track::track(track_spec spec) : spec_(std::move(spec)) {
  const std::string who = "track '" + spec_.name + "'";
  if (spec_.segments.empty()) throw track_error(who + " has no segments");
  if (spec_.lanes < 1 || spec_.lanes > track_max_lanes) {
    throw track_error(who + ": lanes must be in [1, " + std::to_string(track_max_lanes) + "], got " +
                      std::to_string(spec_.lanes));
  }
  if (!(spec_.lane_width_m > 0.0) || !std::isfinite(spec_.lane_width_m)) {
    throw track_error(who + fmt(": lane width must be positive, got %g m", spec_.lane_width_m));
  }
  half_width_m_ = 0.5 * spec_.lanes * spec_.lane_width_m;

  segments_.reserve(spec_.segments.size());
  pose2 pose = spec_.start;
  double s = 0.0;
  for (std::size_t i = 0; i < spec_.segments.size(); ++i) {
    const segment_spec& in = spec_.segments[i];
    const std::string where = who + ", segment " + std::to_string(i);
    if (!(in.length_m > 0.0) || !std::isfinite(in.length_m)) {
      throw track_error(where + fmt(": length must be positive, got %g m", in.length_m));
    }
    if (!std::isfinite(in.curvature_per_m)) throw track_error(where + ": curvature is not finite");
    track_segment seg;
    seg.length_m = in.length_m;
    seg.curvature_per_m = in.curvature_per_m;
    seg.start_s_m = s;
    seg.start = pose;
    seg.dir_x = std::cos(pose.heading_rad);
    seg.dir_y = std::sin(pose.heading_rad);
    if (seg.is_arc()) {
      const double k = in.curvature_per_m;
      seg.radius_m = 1.0 / std::abs(k);
      if (seg.radius_m <= half_width_m_) {
        throw track_error(where + fmt(": arc radius %g m is not larger than the road half-width %g m",
                                      seg.radius_m, half_width_m_));
      }
      if (std::abs(k) * in.length_m > two_pi + 1e-9) {
        throw track_error(where +
                          fmt(": arc turns %g rad, more than one full turn", std::abs(k) * in.length_m));
      }
      // Centre is one radius to the left (k > 0) or right (k < 0) of the start point.
      const double nx = -std::sin(pose.heading_rad);
      const double ny = std::cos(pose.heading_rad);
      seg.center_x_m = pose.x_m + nx / k;
      seg.center_y_m = pose.y_m + ny / k;
      seg.start_angle_rad = pose.heading_rad - std::copysign(0.5 * pi, k);
      seg.mid_angle_rad = seg.start_angle_rad + 0.5 * k * in.length_m;
      seg.mid_dir_x = std::cos(seg.mid_angle_rad);
      seg.mid_dir_y = std::sin(seg.mid_angle_rad);
      seg.cos_half_sweep = std::cos(0.5 * std::abs(k) * in.length_m);
    }
    pose = segment_pose(seg, seg.length_m, 0.0);
    seg.end = pose;
    s += seg.length_m;
    segments_.push_back(seg);
  }
  length_m_ = s;

  closure_gap_m_ = std::hypot(pose.x_m - spec_.start.x_m, pose.y_m - spec_.start.y_m);
  closure_gap_rad_ = std::abs(base::wrap_pi(pose.heading_rad - spec_.start.heading_rad));
  if (!(closure_gap_m_ <= track_closure_tolerance_m) || !(closure_gap_rad_ <= track_closure_tolerance_rad)) {
    throw track_error(
        who +
        fmt(" does not close: it ends at (%.3f m, %.3f m, %.5f rad), the start is (%.3f m, %.3f m, "
            "%.5f rad)",
            pose.x_m, pose.y_m, base::wrap_pi(pose.heading_rad), spec_.start.x_m, spec_.start.y_m,
            base::wrap_pi(spec_.start.heading_rad)) +
        fmt(": gap %.3f m and %.5f rad (tolerance %g m, %g rad)", closure_gap_m_, closure_gap_rad_,
            track_closure_tolerance_m, track_closure_tolerance_rad));
  }
}

double track::wrap_s(double s_m) const {
  // |s| < length (the usual case): fmod would return s itself, so skip it; same result.
  if (s_m >= 0.0 && s_m < length_m_) return s_m;
  double s = s_m > -length_m_ && s_m < 0.0 ? s_m : std::fmod(s_m, length_m_);
  if (s < 0.0) s += length_m_;
  if (s >= length_m_) s = 0.0;  // fmod of a tiny negative number plus length can round up to length
  return s;
}

std::size_t track::segment_at(double s_m) const {
  const double s = wrap_s(s_m);
  // Last segment whose start_s <= s (segments are few; binary search keeps it O(log n) anyway).
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](double value, const track_segment& seg) { return value < seg.start_s_m; });
  return static_cast<std::size_t>(it - segments_.begin()) - 1;
}

pose2 track::pose_at(double s_m, double offset_m) const {
  const double s = wrap_s(s_m);
  const std::size_t i = segment_at(s);
  pose2 p = segment_pose(segments_[i], s - segments_[i].start_s_m, offset_m);
  p.heading_rad = base::wrap_pi(p.heading_rad);
  return p;
}

double track::heading_at(double s_m) const {
  return pose_at(s_m, 0.0).heading_rad;
}

double track::curvature_at(double s_m) const {
  return segments_[segment_at(s_m)].curvature_per_m;
}

int track::lane_of(double offset_m) const {
  if (!on_road(offset_m)) return off_road_lane;
  const int lane = static_cast<int>(std::floor((offset_m + half_width_m_) / spec_.lane_width_m));
  return std::clamp(lane, 0, spec_.lanes - 1);
}

double track::lane_center_offset_m(int lane) const {
  if (lane < 0 || lane >= spec_.lanes) {
    throw std::out_of_range("lane " + std::to_string(lane) + " outside [0, " + std::to_string(spec_.lanes) +
                            ")");
  }
  return -half_width_m_ + (lane + 0.5) * spec_.lane_width_m;
}

// Analytic projection onto one segment. Straight: coordinates in the frame of the start pose. Arc: polar
// angle seen from the centre, measured from the arc's mid angle and wrapped to (-pi, pi] so that points
// before the start give u < 0 and points past the end give u > length.
track::Local track::local_of(const track_segment& seg, double x_m, double y_m) const {
  if (!seg.is_arc()) {
    const double c = seg.dir_x;
    const double s = seg.dir_y;
    const double dx = x_m - seg.start.x_m;
    const double dy = y_m - seg.start.y_m;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  const double dx = x_m - seg.center_x_m;
  const double dy = y_m - seg.center_y_m;
  const double k = seg.curvature_per_m;
  // Angle from the mid direction to (dx, dy), in [-pi, pi], without wrapping.
  const double delta = detail::fast_atan2(cross(seg.mid_dir_x, seg.mid_dir_y, dx, dy),
                                          seg.mid_dir_x * dx + seg.mid_dir_y * dy);
  const double r = std::sqrt(dx * dx + dy * dy);
  return {0.5 * seg.length_m + delta / k, std::copysign(1.0, k) * (seg.radius_m - r)};
}

track_projection track::make_projection(std::size_t index, double u_m, double offset_m) const {
  const track_segment& seg = segments_[index];
  const double u = std::clamp(u_m, 0.0, seg.length_m);
  track_projection p;
  p.s_m = seg.start_s_m + u;
  p.segment = index;
  if (p.s_m >= length_m_) {
    p.s_m -= length_m_;
    p.segment = 0;
  }
  p.offset_m = offset_m;
  p.heading_rad = base::wrap_pi(seg.start.heading_rad + seg.curvature_per_m * u);
  p.curvature_per_m = segments_[p.segment].curvature_per_m;
  return p;
}

track_projection track::project_scan(double x_m, double y_m) const {
  std::size_t best = 0;
  double best_u = 0.0;
  double best_offset = 0.0;
  double best_dist = INFINITY;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const track_segment& seg = segments_[i];
    const Local l = local_of(seg, x_m, y_m);
    double dist;
    double u = l.u_m;
    double offset = l.offset_m;
    if (u >= -inside_m && u <= seg.length_m + inside_m) {
      dist = std::abs(offset);
    } else {
      // Beyond both ends: distance to the nearer end point of the centre line, offset along its normal.
      u = u < 0.0 ? 0.0 : seg.length_m;
      const pose2& end = u == 0.0 ? seg.start : seg.end;
      const double dx = x_m - end.x_m;
      const double dy = y_m - end.y_m;
      dist = std::sqrt(dx * dx + dy * dy);
      const detail::sin_cos_pair h = detail::fast_sin_cos(end.heading_rad);  // off the road, beyond the ends
      offset = -h.sin * dx + h.cos * dy;
    }
    if (dist < best_dist) {
      best_dist = dist;
      best = i;
      best_u = u;
      best_offset = offset;
    }
  }
  return make_projection(best, best_u, best_offset);
}

track_projection track::project(double x_m, double y_m, std::size_t hint_segment) const {
  if (hint_segment >= segments_.size()) return project_scan(x_m, y_m);
  const std::size_t n = segments_.size();
  std::size_t i = hint_segment;
  int came_from = 0;  // +1: reached i by stepping forward, -1: backward
  for (std::size_t step = 0; step < n; ++step) {
    const track_segment& seg = segments_[i];
    const Local l = local_of(seg, x_m, y_m);
    double u = l.u_m;
    if (u < -inside_m) {
      if (came_from == +1)
        u = 0.0;  // outside a joint, between two segments: take the joint
      else {
        i = (i + n - 1) % n;
        came_from = -1;
        continue;
      }
    } else if (u > seg.length_m + inside_m) {
      if (came_from == -1)
        u = seg.length_m;
      else {
        i = (i + 1) % n;
        came_from = +1;
        continue;
      }
    }
    if (!on_road(l.offset_m)) break;  // off the road: let the full scan confirm
    return make_projection(i, u, l.offset_m);
  }
  return project_scan(x_m, y_m);
}

edge_hit track::cast_ray_to_edges_hit(double x_m, double y_m, double angle_rad, double max_range_m) const {
  return cast_ray_dir_to_edges_hit(x_m, y_m, std::cos(angle_rad), std::sin(angle_rad), max_range_m);
}

edge_hit track::cast_ray_dir_to_edges_hit(double x_m, double y_m, double dx, double dy,
                                          double max_range_m) const {
  edge_hit hit{max_range_m, track_edge::none, 0};
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const track_segment& seg = segments_[i];
    for (int side = 0; side < 2; ++side) {
      const double off = side == 0 ? half_width_m_ : -half_width_m_;
      const track_edge edge = side == 0 ? track_edge::left : track_edge::right;
      if (!seg.is_arc()) {
        // Ray o + t d against the edge segment a + sigma e, sigma in [0, 1].
        const double c = seg.dir_x;
        const double s = seg.dir_y;
        const double ax = seg.start.x_m - s * off;
        const double ay = seg.start.y_m + c * off;
        const double ex = c * seg.length_m;
        const double ey = s * seg.length_m;
        const double denom = cross(dx, dy, ex, ey);
        if (std::abs(denom) < 1e-12 * seg.length_m) continue;  // parallel
        const double wx = ax - x_m;
        const double wy = ay - y_m;
        // sigma in [0, 1] tested on its numerator (sign-adjusted), so most misses need no division.
        const double sigma_num = cross(wx, wy, dx, dy);
        if (denom > 0.0 ? (sigma_num < 0.0 || sigma_num > denom) : (sigma_num > 0.0 || sigma_num < denom)) {
          continue;
        }
        const double t = cross(wx, wy, ex, ey) / denom;
        if (t > ray_min_m && t < hit.distance_m) hit = {t, edge, i};
        continue;
      }
      // Ray against the edge circle (centre c, radius re), then keep roots whose polar angle is on the arc.
      const double k = seg.curvature_per_m;
      const double re = seg.radius_m - std::copysign(1.0, k) * off;
      const double fx = x_m - seg.center_x_m;
      const double fy = y_m - seg.center_y_m;
      const double b = fx * dx + fy * dy;
      const double cc = fx * fx + fy * fy - re * re;
      const double disc = b * b - cc;
      if (disc < 0.0) continue;
      const double root = std::sqrt(disc);
      // A root is on the arc when its angle from the mid direction is at most half the sweep.
      const double min_dot = re * seg.cos_half_sweep - 1e-9;
      for (const double t : {-b - root, -b + root}) {
        if (!(t > ray_min_m) || t >= hit.distance_m) continue;
        const double px = fx + t * dx;
        const double py = fy + t * dy;
        if (px * seg.mid_dir_x + py * seg.mid_dir_y >= min_dot) {
          hit = {t, edge, i};
          break;  // the smaller root is tried first
        }
      }
    }
  }
  return hit;
}

double track::cast_ray_to_edges(double x_m, double y_m, double angle_rad, double max_range_m) const {
  return cast_ray_to_edges_hit(x_m, y_m, angle_rad, max_range_m).distance_m;
}

}  // namespace cpsdrive::sim
