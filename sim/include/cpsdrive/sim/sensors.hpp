// cpsdrive::sim sensors: the lidar-like range beams (against the road edges and other cars), their
// noise model, and the car's own sensors (wheel encoder, IMU).
// Part of sim/: depends only on the track, vehicle and rng headers of sim/; knows nothing of CAN,
// firmware, the network or hls/.
//
// Conventions (see docs/sim-sensors.md): SI units, units in the names; world frame x, y with angles
// counter-clockwise from +x; beam angles are relative to the car heading, + = left. The beams start
// at the sensor origin, mounted on the car's centre line mount_forward_m ahead of the pose (x, y):
// by default 2.25 m, the front centre of a 4.5 m car whose pose is the centre of its box.
// Geometry (cast_ray_to_box, sense_ranges) is exact and noise-free; noise is applied afterwards by
// apply_range_noise, a separate function of (ranges, noise, seeded stream). No heap in the queries.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/sim/track.hpp"
#include "cpsdrive/sim/vehicle.hpp"

namespace cpsdrive::sim {

// SCR's range-finder reach.
inline constexpr double default_max_range_m = 200.0;
inline constexpr double default_car_length_m = 4.5;
inline constexpr double default_car_width_m = 1.8;

// Another car as an oriented rectangle: centre (x, y), heading yaw, full length and width.
struct vehicle_box {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double length_m = default_car_length_m;
  double width_m = default_car_width_m;
};

// Distance along the ray from (x, y) in direction angle_rad to the first point of the box's boundary
// (slab intersection in the box frame), or max_range_m when the ray misses it within range. A ray
// starting inside the box (or on its boundary) returns 0.
double cast_ray_to_box(double x_m, double y_m, double angle_rad, const vehicle_box& box,
                       double max_range_m = default_max_range_m) noexcept;

// The nine beams used by default, in degrees relative to the heading: -90 -60 -30 -10 0 10 30 60 90
// (returned in radians, right to left).
std::vector<double> default_beam_angles();
// SCR's nineteen track sensors: -90..90 degrees in steps of 10 (radians, right to left).
std::vector<double> scr_default_angles();

struct range_beams {
  std::vector<double> angles_rad = default_beam_angles();  // relative to the car heading, + = left
  double max_range_m = default_max_range_m;
  double mount_forward_m = default_car_length_m / 2.0;  // sensor origin ahead of the pose, on the centre line
};

// World position of the sensor origin of a car at (x, y, yaw).
pose2 sensor_origin(double x_m, double y_m, double yaw_rad, const range_beams& beams) noexcept;

// One exact range per beam: min(road-edge hit from track.cast_ray_to_edges, nearest box hit), each
// capped at beams.max_range_m. `boxes` are the other cars (never the ego's own box: its front lies on
// the sensor origin). Throws std::invalid_argument when out.size() != beams.angles_rad.size().
void sense_ranges(const track& road, double x_m, double y_m, double yaw_rad, const range_beams& beams,
                  std::span<const vehicle_box> boxes, std::span<double> out);

// Noise of the range beams, as plain data. The defaults are noise-free.
struct sensor_noise {
  double range_sigma_m = 0.0;        // additive Gaussian noise per reading
  double dropout_probability = 0.0;  // chance that a beam returns nothing (reads the effective max)
  double range_scale = 1.0;          // (0, 1]: fog shortens the max range to range_scale * max_range
};

// Applies the noise in place: effective max = max_range_m * clamp(range_scale, 0, 1); every beam then
// draws, in this order, one uniform for dropout and two uniforms for a Box-Muller normal z (always,
// so the stream advances by three draws per beam whatever happens). A dropped beam reads the
// effective max; otherwise reading = clamp(min(range, effective max) + range_sigma_m * z, 0,
// effective max). With the default (noise-free) sensor_noise the ranges are returned unchanged.
void apply_range_noise(std::span<double> ranges, const sensor_noise& noise, base::splitmix64& rng,
                       double max_range_m = default_max_range_m) noexcept;

// Wheel encoder on the front wheel: a quadrature encoder's counts per revolution.
struct wheel_encoder {
  std::uint32_t ticks_per_rev = 1024;
};

// Counter value: floor(wheel_rotation_rad / (2 pi) * ticks_per_rev) modulo 2^32, as a 32-bit hardware
// counter would wrap.
std::uint32_t encoder_ticks(const vehicle_state& state, const wheel_encoder& encoder = {}) noexcept;
// Signed ticks from `before` to `after` across a wrap (valid while |delta| < 2^31).
std::int32_t encoder_delta_ticks(std::uint32_t before, std::uint32_t after) noexcept;

struct imu_reading {
  double yaw_rate_radps = 0.0;
  double accel_long_mps2 = 0.0;  // body x, + = forward
  double accel_lat_mps2 = 0.0;   // body y, + = left
};

// The IMU reads the state's yaw rate and body-frame accelerations of the last substep (noise-free).
imu_reading read_imu(const vehicle_state& state) noexcept;

}  // namespace cpsdrive::sim
