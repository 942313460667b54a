// Range beams against road edges and other cars, their noise, the wheel encoder and the IMU
// (sim/include/cpsdrive/sim/sensors.hpp, docs/sim-sensors.md).
#include "cpsdrive/sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cpsdrive/base/normal_draw.hpp"
#include "fast_trig.hpp"

namespace cpsdrive::sim {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double rad_per_deg = pi / 180.0;

// Ray (ox, oy) + t (dx, dy), t >= 0, with (dx, dy) a unit vector, against a box whose yaw is given as
// (cos, sin). Returns max_range_m on a miss.
double ray_box(double ox, double oy, double dx, double dy, const vehicle_box& box, double cos_yaw,
               double sin_yaw, double max_range_m) noexcept {
  // Into the box frame (rotate by -yaw about the box centre).
  const double rx = ox - box.x_m;
  const double ry = oy - box.y_m;
  const double o[2] = {rx * cos_yaw + ry * sin_yaw, -rx * sin_yaw + ry * cos_yaw};
  const double d[2] = {dx * cos_yaw + dy * sin_yaw, -dx * sin_yaw + dy * cos_yaw};
  const double h[2] = {0.5 * box.length_m, 0.5 * box.width_m};
  double t_enter = 0.0;
  double t_exit = max_range_m;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (o[axis] < -h[axis] || o[axis] > h[axis]) return max_range_m;  // parallel, outside the slab
      continue;
    }
    const double inv = 1.0 / d[axis];
    double t1 = (-h[axis] - o[axis]) * inv;
    double t2 = (h[axis] - o[axis]) * inv;
    if (t1 > t2) std::swap(t1, t2);
    t_enter = std::max(t_enter, t1);
    t_exit = std::min(t_exit, t2);
    if (t_enter > t_exit) return max_range_m;
  }
  return std::min(t_enter, max_range_m);  // 0 when the origin is inside (or on) the box
}

}  // namespace

double cast_ray_to_box(double x_m, double y_m, double angle_rad, const vehicle_box& box,
                       double max_range_m) noexcept {
  return ray_box(x_m, y_m, std::cos(angle_rad), std::sin(angle_rad), box, std::cos(box.yaw_rad),
                 std::sin(box.yaw_rad), max_range_m);
}

std::vector<double> default_beam_angles() {
  constexpr double deg[] = {-90.0, -60.0, -30.0, -10.0, 0.0, 10.0, 30.0, 60.0, 90.0};
  std::vector<double> a;
  a.reserve(std::size(deg));
  for (double v : deg) a.push_back(v * rad_per_deg);
  return a;
}

std::vector<double> scr_default_angles() {
  std::vector<double> a;
  a.reserve(19);
  for (int i = -9; i <= 9; ++i) a.push_back(static_cast<double>(i * 10) * rad_per_deg);
  return a;
}

pose2 sensor_origin(double x_m, double y_m, double yaw_rad, const range_beams& beams) noexcept {
  const detail::sin_cos_pair yaw = detail::fast_sin_cos(yaw_rad);
  return {x_m + beams.mount_forward_m * yaw.cos, y_m + beams.mount_forward_m * yaw.sin, yaw_rad};
}

void sense_ranges(const track& road, double x_m, double y_m, double yaw_rad, const range_beams& beams,
                  std::span<const vehicle_box> boxes, std::span<double> out) {
  if (out.size() != beams.angles_rad.size()) {
    throw std::invalid_argument("sense_ranges: out has " + std::to_string(out.size()) + " slots for " +
                                std::to_string(beams.angles_rad.size()) + " beams");
  }
  const pose2 origin = sensor_origin(x_m, y_m, yaw_rad, beams);
  const double max_range = beams.max_range_m;
  // Per box, once for all beams: its centre relative to the origin and its circumscribed radius (the
  // same expressions the per-beam test used, so the same values). The boxes are the world's few cars;
  // those whose circle lies wholly beyond the beams' reach (with a metre to spare over rounding) are
  // left out: no beam could come nearer than its range to them, so they change no reading.
  constexpr std::size_t cached_boxes = 32;
  struct box_ref {
    double cx, cy, radius;
    const vehicle_box* box;
  };
  box_ref refs[cached_boxes];
  std::size_t n_refs = 0;
  const bool cached = boxes.size() <= cached_boxes;
  if (cached) {
    for (const vehicle_box& box : boxes) {
      const box_ref ref{box.x_m - origin.x_m, box.y_m - origin.y_m,
                        0.5 * std::sqrt(box.length_m * box.length_m + box.width_m * box.width_m), &box};
      const double reach = beams.max_range_m + ref.radius + 1.0;
      if (ref.cx * ref.cx + ref.cy * ref.cy > reach * reach) continue;
      refs[n_refs++] = ref;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double angle = yaw_rad + beams.angles_rad[i];
    const detail::sin_cos_pair dir = detail::fast_sin_cos(angle);
    const double dx = dir.cos;
    const double dy = dir.sin;
    double r = std::min(road.cast_ray_dir_to_edges_hit(origin.x_m, origin.y_m, dx, dy, max_range).distance_m,
                        max_range);
    const std::size_t n = cached ? n_refs : boxes.size();
    for (std::size_t k = 0; k < n; ++k) {
      const vehicle_box& box = cached ? *refs[k].box : boxes[k];
      // Cheap reject: the box's circumscribed circle is behind the origin or beyond the current best.
      const box_ref ref =
          cached ? refs[k]
                 : box_ref{box.x_m - origin.x_m, box.y_m - origin.y_m,
                           0.5 * std::sqrt(box.length_m * box.length_m + box.width_m * box.width_m), &box};
      const double along = ref.cx * dx + ref.cy * dy;
      const double across = ref.cx * dy - ref.cy * dx;
      if (along + ref.radius < 0.0 || along - ref.radius > r || std::abs(across) > ref.radius) continue;
      const detail::sin_cos_pair yaw = detail::fast_sin_cos(box.yaw_rad);
      r = std::min(r, ray_box(origin.x_m, origin.y_m, dx, dy, box, yaw.cos, yaw.sin, r));
    }
    out[i] = r;
  }
}

void apply_range_noise(std::span<double> ranges, const sensor_noise& noise, base::splitmix64& rng,
                       double max_range_m) noexcept {
  const double effective_max = max_range_m * std::clamp(noise.range_scale, 0.0, 1.0);
  for (double& r : ranges) {
    // Three uniforms per beam whatever happens to it, so the stream's position never depends on values.
    const double u_drop = rng.next_unit();
    const double u1 = 1.0 - rng.next_unit();  // (0, 1]: log is finite
    const double u2 = rng.next_unit();
    if (u_drop < noise.dropout_probability) {
      r = effective_max;
      continue;
    }
    const double z = base::box_muller(u1, u2, detail::fast_cosine{});
    r = std::clamp(std::min(r, effective_max) + noise.range_sigma_m * z, 0.0, effective_max);
  }
}

std::uint32_t encoder_ticks(const vehicle_state& state, const wheel_encoder& encoder) noexcept {
  constexpr double counter_modulus = 4294967296.0;  // 2^32
  const double counts =
      std::floor(state.wheel_rotation_rad / (2.0 * pi) * static_cast<double>(encoder.ticks_per_rev));
  if (!std::isfinite(counts)) return 0;
  double wrapped = std::fmod(counts, counter_modulus);  // exact for integers
  if (wrapped < 0.0) wrapped += counter_modulus;
  return static_cast<std::uint32_t>(wrapped);
}

std::int32_t encoder_delta_ticks(std::uint32_t before, std::uint32_t after) noexcept {
  const std::uint32_t diff = after - before;  // modulo 2^32
  return diff >= 0x80000000u ? -static_cast<std::int32_t>(~diff) - 1 : static_cast<std::int32_t>(diff);
}

imu_reading read_imu(const vehicle_state& state) noexcept {
  return {state.yaw_rate_radps, state.accel_long_mps2, state.accel_lat_mps2};
}

}  // namespace cpsdrive::sim
