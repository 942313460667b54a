// cpsdrive::sim lateral controllers of the reference driver: pure pursuit (Coulter 1992) and the
// Stanley controller (Hoffmann, Tomlin, Montemerlo, Thrun 2007). Part of sim/: pure functions of
// plain numbers (car-frame points, path errors); knows nothing of the track, the vehicle
// dynamics, CAN, firmware or the network. See docs/sim-traffic.md.
//
// Sign conventions: car frame x forward, y left; every angle is positive counter-clockwise, so a
// positive road-wheel steer angle turns the car LEFT. Outputs are road-wheel angles in radians,
// clamped to [-max_steer_rad, +max_steer_rad] (divide by max_steer_rad for a [-1, 1] command).
#pragma once

namespace cpsdrive::sim {

struct pure_pursuit_params {
  double wheelbase_m = 2.7;       // W, rear axle to front axle (vehicle_params default a + b)
  double lookahead_gain_s = 0.1;  // L = lookahead_gain_s * v + min_lookahead_m
  double min_lookahead_m = 2.0;
  double max_steer_rad = 0.5;  // > 0
};

// L = lookahead_gain_s * max(v, 0) + min_lookahead_m: how far ahead the caller should pick the
// point on the path.
double pure_pursuit_lookahead_m(const pure_pursuit_params& params, double speed_mps);

// Steering towards a point (x forward, y left) in the frame of the REAR axle centre:
// alpha = atan2(y, x), l = hypot(x, y), delta = atan(2 W sin(alpha) / l) (= atan(2 W y / l^2)),
// clamped. l is the point's own distance, which equals pure_pursuit_lookahead_m when the caller
// picked the point at that distance. A point at the origin gives 0. Throws
// std::invalid_argument when wheelbase_m <= 0 or max_steer_rad <= 0.
double pure_pursuit_steer_rad(const pure_pursuit_params& params, double target_x_m, double target_y_m);

struct stanley_params {
  double gain_k = 1.0;               // k, 1/s: how fast the cross-track error is closed (tune)
  double softening_speed_mps = 1.0;  // eps > 0: keeps the gain finite at standstill
  double max_steer_rad = 0.5;        // > 0
};

// delta = heading_error + atan(k e / (max(v, 0) + eps)), clamped, where
// - heading_error_rad = path heading - car heading, wrapped to [-pi, pi] (> 0: the path points to
//   the left of the car's nose);
// - cross_track_error_m = e, the distance from the FRONT axle centre to the nearest path point,
//   > 0 when the path lies to the car's left (the car is right of the path).
// Both positive ask for a left (positive) steer. Throws std::invalid_argument when
// softening_speed_mps <= 0, gain_k < 0 or max_steer_rad <= 0.
double stanley_steer_rad(const stanley_params& params, double heading_error_rad, double cross_track_error_m,
                         double speed_mps);

}  // namespace cpsdrive::sim
