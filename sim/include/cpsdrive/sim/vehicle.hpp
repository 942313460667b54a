// cpsdrive::sim vehicle dynamics: a front-wheel-drive mid-size car as a dynamic single-track
// (bicycle) model with linear tyres saturated by a per-axle friction circle, an engine with a
// torque curve and a six-speed gearbox, brakes, aerodynamic drag and rolling resistance.
// Part of sim/: knows nothing of CAN, firmware, the network, hls/ or the track (the car moves in
// a flat world frame x, y, yaw).
//
// Conventions (see docs/sim-vehicle.md): SI units, units in the names; world frame x, y with yaw
// counter-clockwise from +x (not wrapped: it accumulates); body frame x forward, y left; steer
// +1 = full left. State, parameters and controls are plain data; vehicle_step is a pure function
// of (params, surface, state, controls, dt): deterministic, no globals, no heap.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace cpsdrive::sim {

inline constexpr double standard_gravity_mps2 = 9.80665;
inline constexpr int vehicle_forward_gears = 6;
// The TORCS robot tick and the physics substep inside it.
inline constexpr double control_step_s = 0.02;
inline constexpr int substeps_per_control_step = 10;

// One point of the engine's full-load torque curve; the curve is interpolated linearly between
// points and held constant beyond the first and the last.
struct torque_point {
  double rpm = 0.0;
  double torque_nm = 0.0;
};

struct vehicle_params {
  double mass_kg = 1500.0;
  double yaw_inertia_kgm2 = 2700.0;
  double cg_to_front_axle_m = 1.2;  // a
  double cg_to_rear_axle_m = 1.5;   // b (wheelbase L = a + b = 2.7 m)
  double cg_height_m = 0.55;        // longitudinal load transfer only
  double drag_area_m2 = 0.66;       // Cd * A = 0.30 * 2.2 m^2
  double air_density_kgpm3 = 1.225;
  double rolling_resistance = 0.012;                // Crr
  double cornering_stiffness_front_npr = 120000.0;  // per axle, N/rad
  double cornering_stiffness_rear_npr = 130000.0;   // per axle, N/rad
  double max_steer_rad = 0.5;                       // road-wheel angle at steer = +-1
  double max_brake_force_n = 18000.0;               // at brake = 1, before the friction limit
  // Engine (drives the front axle).
  std::array<torque_point, 7> torque_curve{{{800.0, 170.0},
                                            {1500.0, 230.0},
                                            {2500.0, 280.0},
                                            {3500.0, 310.0},
                                            {4500.0, 310.0},
                                            {5500.0, 290.0},
                                            {6500.0, 250.0}}};
  double idle_rpm = 800.0;
  double redline_rpm = 6500.0;  // fuel cut at and above
  std::array<double, vehicle_forward_gears> gear_ratios{{3.55, 2.06, 1.38, 1.03, 0.84, 0.69}};
  double final_drive_ratio = 3.9;
  double wheel_radius_m = 0.31;
  double driveline_efficiency = 0.9;
  // Automatic gearbox thresholds (engine rpm).
  double upshift_rpm = 6000.0;
  double downshift_rpm = 2500.0;
  // Low-speed blend: purely kinematic below the first speed, purely dynamic above the second.
  double kinematic_below_mps = 1.5;
  double dynamic_above_mps = 3.0;
};

struct road_surface {
  double mu = 1.0;  // tyre-road friction coefficient
  std::string_view name = "dry";
};
inline constexpr road_surface dry_road{1.0, "dry"};
inline constexpr road_surface wet_road{0.7, "wet"};

struct vehicle_state {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double vx_mps = 0.0;  // body longitudinal, never negative (no reverse gear)
  double vy_mps = 0.0;  // body lateral, + = left
  double yaw_rate_radps = 0.0;
  int gear = 0;                     // 1..6, 0 = neutral
  double engine_rpm = 0.0;          // idle..redline after the first step
  double steer_rad = 0.0;           // applied front road-wheel angle
  double wheel_rotation_rad = 0.0;  // accumulated front-wheel rotation (wheel encoder)
  double odometer_m = 0.0;          // distance travelled by the centre of gravity
  double accel_long_mps2 = 0.0;     // body-frame accelerations of the last substep (IMU)
  double accel_lat_mps2 = 0.0;
};

enum class gear_mode : std::uint8_t {
  manual,     // gear_request is applied (TORCS clients send the gear)
  automatic,  // shifts up/down by the rpm thresholds of vehicle_params
};

struct vehicle_controls {
  double throttle = 0.0;  // 0..1
  double brake = 0.0;     // 0..1
  double steer = 0.0;     // -1..1, +1 = full left
  int gear_request = 0;   // manual mode: 0..6 (negative = neutral: reverse is not modelled)
  gear_mode shifting = gear_mode::automatic;
};

// Full-load engine torque at an engine speed (linear interpolation of params.torque_curve).
double engine_torque_nm(const vehicle_params& params, double engine_rpm) noexcept;

// Engine speed that the wheels impose in a gear (0 in neutral); not clamped.
double engine_rpm_at(const vehicle_params& params, int gear, double vx_mps) noexcept;

// One physics substep (2 ms nominal): semi-implicit Euler (velocities first from the forces at the
// current state, then pose from the new velocities at the mid-substep heading). dt_s <= 0 returns
// the state unchanged. Out-of-range or NaN controls are clamped (NaN -> 0).
vehicle_state vehicle_step(const vehicle_params& params, const road_surface& surface,
                           const vehicle_state& state, const vehicle_controls& controls,
                           double dt_s) noexcept;

// One control step: `substeps` calls of vehicle_step with dt_s / substeps, controls held.
vehicle_state vehicle_control_step(const vehicle_params& params, const road_surface& surface,
                                   const vehicle_state& state, const vehicle_controls& controls,
                                   double dt_s = control_step_s,
                                   int substeps = substeps_per_control_step) noexcept;

// Two cars on the same surface, one default control step each (control_step_s, substeps_per_control_
// step): the same results as two vehicle_control_step calls, faster (their substeps interleave).
void vehicle_control_step_pair(const vehicle_params& params_a, vehicle_state& state_a,
                               const vehicle_controls& controls_a, const vehicle_params& params_b,
                               vehicle_state& state_b, const vehicle_controls& controls_b,
                               const road_surface& surface) noexcept;

}  // namespace cpsdrive::sim
