// cpsdrive::sim vehicle dynamics (see vehicle.hpp and docs/sim-vehicle.md for the formulas).
// Part of sim/: knows nothing of CAN, firmware, the network, hls/ or the track.
#include "cpsdrive/sim/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "fast_trig.hpp"
#include "fast_trig_pair.hpp"

namespace cpsdrive::sim {
namespace {

constexpr double rpm_per_radps = 60.0 / (2.0 * std::numbers::pi);

// Clamp that maps NaN to lo (std::clamp would pass a NaN through).
double clamp_finite(double value, double lo, double hi) noexcept {
  if (!(value >= lo)) return lo;
  if (!(value <= hi)) return hi;
  return value;
}

double gear_ratio(const vehicle_params& params, int gear) noexcept {
  if (gear < 1 || gear > vehicle_forward_gears) return 0.0;
  return params.gear_ratios[static_cast<std::size_t>(gear - 1)];
}

// engine_rpm_at with the wheel speed given (vx / wheel radius, worked out once per substep).
double engine_rpm_of(const vehicle_params& params, int gear, double wheel_radps) noexcept {
  return wheel_radps * gear_ratio(params, gear) * params.final_drive_ratio * rpm_per_radps;
}

int select_gear(const vehicle_params& params, const vehicle_state& state, const vehicle_controls& controls,
                double wheel_radps) noexcept {
  if (controls.shifting == gear_mode::manual)
    return std::clamp(controls.gear_request, 0, vehicle_forward_gears);
  int gear = std::clamp(state.gear, 1, vehicle_forward_gears);
  const double rpm = engine_rpm_of(params, gear, wheel_radps);
  if (rpm > params.upshift_rpm && gear < vehicle_forward_gears) {
    ++gear;
  } else if (rpm < params.downshift_rpm && gear > 1) {
    --gear;
  }
  return gear;
}

}  // namespace

double engine_torque_nm(const vehicle_params& params, double engine_rpm) noexcept {
  const auto& curve = params.torque_curve;
  if (!(engine_rpm > curve.front().rpm)) return curve.front().torque_nm;
  for (std::size_t i = 1; i < curve.size(); ++i) {
    if (engine_rpm <= curve[i].rpm) {
      const double span = curve[i].rpm - curve[i - 1].rpm;
      const double t = span > 0.0 ? (engine_rpm - curve[i - 1].rpm) / span : 1.0;
      return curve[i - 1].torque_nm + t * (curve[i].torque_nm - curve[i - 1].torque_nm);
    }
  }
  return curve.back().torque_nm;
}

double engine_rpm_at(const vehicle_params& params, int gear, double vx_mps) noexcept {
  const double wheel_radps = vx_mps / params.wheel_radius_m;
  return wheel_radps * gear_ratio(params, gear) * params.final_drive_ratio * rpm_per_radps;
}

namespace {

// What a substep needs of the controls and parameters, worked out once per control step: the
// controls are held for all its substeps, so the steering trigonometry is done once, and the
// parameters' reciprocals turn the substep's divisions (long latency, on its critical path) into
// multiplications.
struct held_controls {
  const vehicle_controls* controls;
  double throttle;
  double brake;
  double steer_rad;
  double cos_d;
  double sin_d;
  double tan_d;
  double inv_mass;
  double inv_wheelbase;
  double inv_yaw_inertia;
  double inv_wheel_radius;
  double inv_blend_span;  // 1 / (dynamic_above - kinematic_below)
  double inv_weight;      // 1 / (m g)
};

held_controls hold(const vehicle_params& p, const vehicle_controls& controls) noexcept {
  held_controls h{};
  h.controls = &controls;
  h.throttle = clamp_finite(controls.throttle, 0.0, 1.0);
  h.brake = clamp_finite(controls.brake, 0.0, 1.0);
  h.steer_rad = clamp_finite(controls.steer, -1.0, 1.0) * p.max_steer_rad;
  const detail::sin_cos_pair steer = detail::fast_sin_cos(h.steer_rad);
  h.cos_d = steer.cos;
  h.sin_d = steer.sin;
  h.tan_d = steer.sin / steer.cos;  // tan to a few ulp, without a third library call
  h.inv_mass = 1.0 / p.mass_kg;
  h.inv_wheelbase = 1.0 / (p.cg_to_front_axle_m + p.cg_to_rear_axle_m);
  h.inv_yaw_inertia = 1.0 / p.yaw_inertia_kgm2;
  h.inv_wheel_radius = 1.0 / p.wheel_radius_m;
  h.inv_blend_span = 1.0 / (p.dynamic_above_mps - p.kinematic_below_mps);
  h.inv_weight = 1.0 / (p.mass_kg * standard_gravity_mps2);
  return h;
}

// Powertrain of a substep: sets n.gear and n.engine_rpm and returns the drive force at the front
// axle. rpm from the wheels, clamped to idle..redline for the torque lookup; fuel cut at the redline.
// No engine braking; neutral idles.
inline double powertrain(const vehicle_params& p, const vehicle_state& s, const held_controls& held,
                         double vx, vehicle_state& n) noexcept {
  const double wheel_radps = vx * held.inv_wheel_radius;
  n.gear = select_gear(p, s, *held.controls, wheel_radps);
  const double ratio = gear_ratio(p, n.gear);
  double drive_force_n = 0.0;
  if (ratio > 0.0) {
    const double wheel_rpm_of_engine = engine_rpm_of(p, n.gear, wheel_radps);
    n.engine_rpm = std::clamp(wheel_rpm_of_engine, p.idle_rpm, p.redline_rpm);
    if (wheel_rpm_of_engine < p.redline_rpm) {
      const double engine_nm = held.throttle * engine_torque_nm(p, n.engine_rpm);
      drive_force_n =
          engine_nm * ratio * p.final_drive_ratio * p.driveline_efficiency * held.inv_wheel_radius;
    }
  } else {
    n.engine_rpm = p.idle_rpm;
  }
  return drive_force_n;
}

// Writes the state after one substep into n (every field; n and s are distinct objects, so the
// 100-byte state is not copied per substep).
void substep(const vehicle_params& p, const road_surface& surface, const vehicle_state& s,
             const held_controls& held, double dt_s, double inv_dt, vehicle_state& n) noexcept {
  constexpr double g = standard_gravity_mps2;
  const double m = p.mass_kg;
  const double a = p.cg_to_front_axle_m;
  const double b = p.cg_to_rear_axle_m;
  const double mu = clamp_finite(surface.mu, 0.0, 10.0);
  const double brake = held.brake;
  const double steer_rad = held.steer_rad;
  const double vx = std::max(s.vx_mps, 0.0);
  const double vy = s.vy_mps;
  const double r = s.yaw_rate_radps;

  n.steer_rad = steer_rad;

  const double drive_force_n = powertrain(p, s, held, vx, n);

  // Axle loads with longitudinal load transfer from the last substep's acceleration.
  const double weight_n = m * g;
  const double front_load_n =
      std::clamp(m * (g * b - s.accel_long_mps2 * p.cg_height_m) * held.inv_wheelbase, 0.0, weight_n);
  const double rear_load_n = weight_n - front_load_n;
  const double front_limit_n = mu * front_load_n;
  const double rear_limit_n = mu * rear_load_n;

  // Brakes split in proportion to the axle loads (ideal balance), each axle force limited by friction
  // (a locked axle: no ABS).
  const double brake_n = brake * p.max_brake_force_n;
  const double front_brake_n = weight_n > 0.0 ? brake_n * front_load_n * held.inv_weight : 0.0;
  const double rear_brake_n = brake_n - front_brake_n;
  const double fx_front = std::clamp(drive_force_n - front_brake_n, -front_limit_n, front_limit_n);
  const double fx_rear = std::clamp(-rear_brake_n, -rear_limit_n, rear_limit_n);

  // Lateral tyre forces: linear in the slip angle, saturated at what the friction circle leaves
  // after the longitudinal force (longitudinal force has priority).
  const double slip_front_rad = detail::fast_atan2(vy + a * r, vx) - steer_rad;
  const double slip_rear_rad = detail::fast_atan2(vy - b * r, vx);
  const double fy_front_max = std::sqrt(std::max(0.0, front_limit_n * front_limit_n - fx_front * fx_front));
  const double fy_rear_max = std::sqrt(std::max(0.0, rear_limit_n * rear_limit_n - fx_rear * fx_rear));
  const double fy_front =
      std::clamp(-p.cornering_stiffness_front_npr * slip_front_rad, -fy_front_max, fy_front_max);
  const double fy_rear =
      std::clamp(-p.cornering_stiffness_rear_npr * slip_rear_rad, -fy_rear_max, fy_rear_max);

  const double cos_d = held.cos_d;
  const double sin_d = held.sin_d;
  const double drag_n = 0.5 * p.air_density_kgpm3 * p.drag_area_m2 * vx * vx;
  const double rolling_n = p.rolling_resistance * weight_n;
  const double fy_total = fx_front * sin_d + fy_front * cos_d + fy_rear;
  const double yaw_moment_nm = a * (fx_front * sin_d + fy_front * cos_d) - b * fy_rear;

  // Blend weight: 0 = kinematic bicycle, 1 = dynamic bicycle.
  const double w = std::clamp((vx - p.kinematic_below_mps) * held.inv_blend_span, 0.0, 1.0);

  // Velocities (explicit in the forces). vx >= 0: every resisting force stops the car and cannot
  // reverse it.
  const double dvx = (fx_front * cos_d + fx_rear - drag_n - rolling_n) * held.inv_mass +
                     w * (-fy_front * sin_d * held.inv_mass + vy * r);
  n.vx_mps = std::max(0.0, vx + dt_s * dvx);
  const double vy_dyn = vy + dt_s * (fy_total * held.inv_mass - vx * r);
  const double r_dyn = r + dt_s * yaw_moment_nm * held.inv_yaw_inertia;
  const double tan_d = held.tan_d;
  const double r_kin = n.vx_mps * tan_d * held.inv_wheelbase;
  const double vy_kin = n.vx_mps * b * tan_d * held.inv_wheelbase;
  n.vy_mps = w * vy_dyn + (1.0 - w) * vy_kin;
  n.yaw_rate_radps = w * r_dyn + (1.0 - w) * r_kin;

  // Pose from the new velocities at the mid-substep heading.
  n.yaw_rad = s.yaw_rad + dt_s * n.yaw_rate_radps;
  const double yaw_mid = 0.5 * (s.yaw_rad + n.yaw_rad);
  const detail::sin_cos_pair yaw_trig = detail::fast_sin_cos(yaw_mid);
  const double cos_y = yaw_trig.cos;
  const double sin_y = yaw_trig.sin;
  n.x_m = s.x_m + dt_s * (n.vx_mps * cos_y - n.vy_mps * sin_y);
  n.y_m = s.y_m + dt_s * (n.vx_mps * sin_y + n.vy_mps * cos_y);
  n.odometer_m = s.odometer_m + dt_s * std::sqrt(n.vx_mps * n.vx_mps + n.vy_mps * n.vy_mps);
  n.wheel_rotation_rad = s.wheel_rotation_rad + dt_s * n.vx_mps * held.inv_wheel_radius;

  // IMU: body-frame acceleration of the centre of gravity.
  n.accel_long_mps2 = (n.vx_mps - vx) * inv_dt - w * vy * r;
  n.accel_lat_mps2 = w * fy_total * held.inv_mass + (1.0 - w) * n.vx_mps * n.yaw_rate_radps;
}

#if defined(__SSE2__)
// Two cars' substeps in the two lanes of SSE2 registers: substep() transcribed operation by
// operation (packed IEEE arithmetic is the scalar arithmetic, per lane), so each car gets the same bits
// as from substep(); the powertrain's branches and table look-ups stay scalar per car.
class substep_pair {
 public:
  substep_pair(const vehicle_params& pa, const held_controls& ha, const vehicle_params& pb,
               const held_controls& hb, const road_surface& surface, double dt_s, double inv_dt) noexcept
      : pa_(pa), pb_(pb), ha_(ha), hb_(hb) {
    const auto both = [](double x, double y) { return _mm_set_pd(y, x); };  // lane 0 = car a
    m_ = both(pa.mass_kg, pb.mass_kg);
    a_ = both(pa.cg_to_front_axle_m, pb.cg_to_front_axle_m);
    b_ = both(pa.cg_to_rear_axle_m, pb.cg_to_rear_axle_m);
    h_ = both(pa.cg_height_m, pb.cg_height_m);
    max_brake_ = both(pa.max_brake_force_n, pb.max_brake_force_n);
    neg_cf_ = both(-pa.cornering_stiffness_front_npr, -pb.cornering_stiffness_front_npr);
    neg_cr_ = both(-pa.cornering_stiffness_rear_npr, -pb.cornering_stiffness_rear_npr);
    drag_k_ =
        both(0.5 * pa.air_density_kgpm3 * pa.drag_area_m2, 0.5 * pb.air_density_kgpm3 * pb.drag_area_m2);
    crr_ = both(pa.rolling_resistance, pb.rolling_resistance);
    kin_below_ = both(pa.kinematic_below_mps, pb.kinematic_below_mps);
    brake_ = both(ha.brake, hb.brake);
    steer_ = both(ha.steer_rad, hb.steer_rad);
    cos_d_ = both(ha.cos_d, hb.cos_d);
    sin_d_ = both(ha.sin_d, hb.sin_d);
    tan_d_ = both(ha.tan_d, hb.tan_d);
    inv_mass_ = both(ha.inv_mass, hb.inv_mass);
    inv_wheelbase_ = both(ha.inv_wheelbase, hb.inv_wheelbase);
    inv_inertia_ = both(ha.inv_yaw_inertia, hb.inv_yaw_inertia);
    inv_radius_ = both(ha.inv_wheel_radius, hb.inv_wheel_radius);
    inv_blend_ = both(ha.inv_blend_span, hb.inv_blend_span);
    inv_weight_ = both(ha.inv_weight, hb.inv_weight);
    mu_ = _mm_set1_pd(clamp_finite(surface.mu, 0.0, 10.0));
    dt_ = _mm_set1_pd(dt_s);
    inv_dt_ = _mm_set1_pd(inv_dt);
  }

  void step(const vehicle_state& sa, const vehicle_state& sb, vehicle_state& na,
            vehicle_state& nb) const noexcept;

 private:
  // std::max(x, y) = x < y ? y : x, exactly (NaN and signed zeros included): maxpd(y, x) is
  // y > x ? y : x.
  static __m128d max_of(__m128d x, __m128d y) noexcept { return _mm_max_pd(y, x); }
  // std::clamp(v, lo, hi) = v < lo ? lo : hi < v ? hi : v, exactly. clamp_ordered is the two-instruction
  // form max(lo, min(hi, v)), the same whenever !(hi < lo) (NaN included): the limits below that are
  // +-(a non-negative number). clamp_of keeps the selects for a pair of limits that could cross.
  static __m128d clamp_ordered(__m128d v, __m128d lo, __m128d hi) noexcept {
    return _mm_max_pd(lo, _mm_min_pd(hi, v));
  }
  static __m128d clamp_of(__m128d v, __m128d lo, __m128d hi) noexcept {
    return detail::select_pd(_mm_cmplt_pd(v, lo), lo, detail::select_pd(_mm_cmplt_pd(hi, v), hi, v));
  }
  static __m128d neg(__m128d x) noexcept { return _mm_xor_pd(x, _mm_set1_pd(-0.0)); }
  static void store(__m128d v, double& lane0, double& lane1) noexcept {
    alignas(16) double out[2];
    _mm_store_pd(out, v);
    lane0 = out[0];
    lane1 = out[1];
  }

  const vehicle_params& pa_;
  const vehicle_params& pb_;
  const held_controls& ha_;
  const held_controls& hb_;
  __m128d m_, a_, b_, h_, max_brake_, neg_cf_, neg_cr_, drag_k_, crr_, kin_below_;
  __m128d brake_, steer_, cos_d_, sin_d_, tan_d_;
  __m128d inv_mass_, inv_wheelbase_, inv_inertia_, inv_radius_, inv_blend_, inv_weight_;
  __m128d mu_, dt_, inv_dt_;
};

void substep_pair::step(const vehicle_state& sa, const vehicle_state& sb, vehicle_state& na,
                        vehicle_state& nb) const noexcept {
  using namespace detail;
  const __m128d zero = _mm_setzero_pd();
  const __m128d one = _mm_set1_pd(1.0);
  const __m128d g = _mm_set1_pd(standard_gravity_mps2);
  const __m128d vx = max_of(_mm_set_pd(sb.vx_mps, sa.vx_mps), zero);
  const __m128d vy = _mm_set_pd(sb.vy_mps, sa.vy_mps);
  const __m128d r = _mm_set_pd(sb.yaw_rate_radps, sa.yaw_rate_radps);
  na.steer_rad = ha_.steer_rad;
  nb.steer_rad = hb_.steer_rad;
  alignas(16) double vx_lanes[2];
  _mm_store_pd(vx_lanes, vx);
  const __m128d drive =
      _mm_set_pd(powertrain(pb_, sb, hb_, vx_lanes[1], nb), powertrain(pa_, sa, ha_, vx_lanes[0], na));

  const __m128d weight = _mm_mul_pd(m_, g);
  const __m128d accel_long = _mm_set_pd(sb.accel_long_mps2, sa.accel_long_mps2);
  const __m128d front_load = clamp_of(
      _mm_mul_pd(_mm_mul_pd(m_, _mm_sub_pd(_mm_mul_pd(g, b_), _mm_mul_pd(accel_long, h_))), inv_wheelbase_),
      zero, weight);
  const __m128d rear_load = _mm_sub_pd(weight, front_load);
  const __m128d front_limit = _mm_mul_pd(mu_, front_load);
  const __m128d rear_limit = _mm_mul_pd(mu_, rear_load);
  const __m128d brake_n = _mm_mul_pd(brake_, max_brake_);
  const __m128d front_brake =
      select_pd(_mm_cmpgt_pd(weight, zero), _mm_mul_pd(_mm_mul_pd(brake_n, front_load), inv_weight_), zero);
  const __m128d rear_brake = _mm_sub_pd(brake_n, front_brake);
  const __m128d fx_front = clamp_ordered(_mm_sub_pd(drive, front_brake), neg(front_limit), front_limit);
  const __m128d fx_rear = clamp_ordered(neg(rear_brake), neg(rear_limit), rear_limit);

  const __m128d slip_front = _mm_sub_pd(fast_atan2_pd(_mm_add_pd(vy, _mm_mul_pd(a_, r)), vx), steer_);
  const __m128d slip_rear = fast_atan2_pd(_mm_sub_pd(vy, _mm_mul_pd(b_, r)), vx);
  const __m128d fy_front_max = _mm_sqrt_pd(
      max_of(zero, _mm_sub_pd(_mm_mul_pd(front_limit, front_limit), _mm_mul_pd(fx_front, fx_front))));
  const __m128d fy_rear_max =
      _mm_sqrt_pd(max_of(zero, _mm_sub_pd(_mm_mul_pd(rear_limit, rear_limit), _mm_mul_pd(fx_rear, fx_rear))));
  const __m128d fy_front = clamp_ordered(_mm_mul_pd(neg_cf_, slip_front), neg(fy_front_max), fy_front_max);
  const __m128d fy_rear = clamp_ordered(_mm_mul_pd(neg_cr_, slip_rear), neg(fy_rear_max), fy_rear_max);

  const __m128d drag = _mm_mul_pd(_mm_mul_pd(drag_k_, vx), vx);
  const __m128d rolling = _mm_mul_pd(crr_, weight);
  const __m128d front_lateral = _mm_add_pd(_mm_mul_pd(fx_front, sin_d_), _mm_mul_pd(fy_front, cos_d_));
  const __m128d fy_total = _mm_add_pd(front_lateral, fy_rear);
  const __m128d yaw_moment = _mm_sub_pd(_mm_mul_pd(a_, front_lateral), _mm_mul_pd(b_, fy_rear));
  const __m128d w = clamp_ordered(_mm_mul_pd(_mm_sub_pd(vx, kin_below_), inv_blend_), zero, one);

  const __m128d longitudinal =
      _mm_sub_pd(_mm_sub_pd(_mm_add_pd(_mm_mul_pd(fx_front, cos_d_), fx_rear), drag), rolling);
  const __m128d dvx = _mm_add_pd(
      _mm_mul_pd(longitudinal, inv_mass_),
      _mm_mul_pd(w, _mm_add_pd(_mm_mul_pd(_mm_mul_pd(neg(fy_front), sin_d_), inv_mass_), _mm_mul_pd(vy, r))));
  const __m128d vx_new = max_of(zero, _mm_add_pd(vx, _mm_mul_pd(dt_, dvx)));
  const __m128d vy_dyn =
      _mm_add_pd(vy, _mm_mul_pd(dt_, _mm_sub_pd(_mm_mul_pd(fy_total, inv_mass_), _mm_mul_pd(vx, r))));
  const __m128d r_dyn = _mm_add_pd(r, _mm_mul_pd(_mm_mul_pd(dt_, yaw_moment), inv_inertia_));
  const __m128d r_kin = _mm_mul_pd(_mm_mul_pd(vx_new, tan_d_), inv_wheelbase_);
  const __m128d vy_kin = _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(vx_new, b_), tan_d_), inv_wheelbase_);
  const __m128d one_minus_w = _mm_sub_pd(one, w);
  const __m128d vy_new = _mm_add_pd(_mm_mul_pd(w, vy_dyn), _mm_mul_pd(one_minus_w, vy_kin));
  const __m128d r_new = _mm_add_pd(_mm_mul_pd(w, r_dyn), _mm_mul_pd(one_minus_w, r_kin));

  const __m128d yaw = _mm_set_pd(sb.yaw_rad, sa.yaw_rad);
  const __m128d yaw_new = _mm_add_pd(yaw, _mm_mul_pd(dt_, r_new));
  const sin_cos_pd yaw_trig = fast_sin_cos_pd(_mm_mul_pd(_mm_set1_pd(0.5), _mm_add_pd(yaw, yaw_new)));
  const __m128d x_new = _mm_add_pd(
      _mm_set_pd(sb.x_m, sa.x_m),
      _mm_mul_pd(dt_, _mm_sub_pd(_mm_mul_pd(vx_new, yaw_trig.cos), _mm_mul_pd(vy_new, yaw_trig.sin))));
  const __m128d y_new = _mm_add_pd(
      _mm_set_pd(sb.y_m, sa.y_m),
      _mm_mul_pd(dt_, _mm_add_pd(_mm_mul_pd(vx_new, yaw_trig.sin), _mm_mul_pd(vy_new, yaw_trig.cos))));
  const __m128d odometer = _mm_add_pd(
      _mm_set_pd(sb.odometer_m, sa.odometer_m),
      _mm_mul_pd(dt_, _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(vx_new, vx_new), _mm_mul_pd(vy_new, vy_new)))));
  const __m128d wheel = _mm_add_pd(_mm_set_pd(sb.wheel_rotation_rad, sa.wheel_rotation_rad),
                                   _mm_mul_pd(_mm_mul_pd(dt_, vx_new), inv_radius_));
  const __m128d accel_long_new =
      _mm_sub_pd(_mm_mul_pd(_mm_sub_pd(vx_new, vx), inv_dt_), _mm_mul_pd(_mm_mul_pd(w, vy), r));
  const __m128d accel_lat_new = _mm_add_pd(_mm_mul_pd(_mm_mul_pd(w, fy_total), inv_mass_),
                                           _mm_mul_pd(_mm_mul_pd(one_minus_w, vx_new), r_new));
  store(vx_new, na.vx_mps, nb.vx_mps);
  store(vy_new, na.vy_mps, nb.vy_mps);
  store(r_new, na.yaw_rate_radps, nb.yaw_rate_radps);
  store(yaw_new, na.yaw_rad, nb.yaw_rad);
  store(x_new, na.x_m, nb.x_m);
  store(y_new, na.y_m, nb.y_m);
  store(odometer, na.odometer_m, nb.odometer_m);
  store(wheel, na.wheel_rotation_rad, nb.wheel_rotation_rad);
  store(accel_long_new, na.accel_long_mps2, nb.accel_long_mps2);
  store(accel_lat_new, na.accel_lat_mps2, nb.accel_lat_mps2);
}
#endif  // __SSE2__

}  // namespace

vehicle_state vehicle_step(const vehicle_params& p, const road_surface& surface, const vehicle_state& s,
                           const vehicle_controls& controls, double dt_s) noexcept {
  if (!(dt_s > 0.0)) return s;
  vehicle_state n{};
  substep(p, surface, s, hold(p, controls), dt_s, 1.0 / dt_s, n);
  return n;
}

vehicle_state vehicle_control_step(const vehicle_params& params, const road_surface& surface,
                                   const vehicle_state& state, const vehicle_controls& controls, double dt_s,
                                   int substeps) noexcept {
  if (substeps < 1) return state;
  const double substep_s = dt_s / static_cast<double>(substeps);
  if (!(substep_s > 0.0)) return state;  // as vehicle_step does for each substep
  const held_controls held = hold(params, controls);
  const double inv_substep = 1.0 / substep_s;
  // Ping-pong between two states: substep i reads states[i % 2] and writes the other.
  vehicle_state states[2] = {state, vehicle_state{}};
  for (int i = 0; i < substeps; ++i) {
    substep(params, surface, states[i % 2], held, substep_s, inv_substep, states[(i + 1) % 2]);
  }
  return states[substeps % 2];
}

void vehicle_control_step_pair(const vehicle_params& params_a, vehicle_state& state_a,
                               const vehicle_controls& controls_a, const vehicle_params& params_b,
                               vehicle_state& state_b, const vehicle_controls& controls_b,
                               const road_surface& surface) noexcept {
  constexpr double substep_s = control_step_s / static_cast<double>(substeps_per_control_step);
  const double inv_substep = 1.0 / substep_s;
  const held_controls held_a = hold(params_a, controls_a);
  const held_controls held_b = hold(params_b, controls_b);
  // The two cars' substeps side by side: in the two lanes of SSE2 registers where there is SSE2
  // (substep_pair), else alternating in one loop. Same arithmetic as two calls either way.
  vehicle_state a[2] = {state_a, vehicle_state{}};
  vehicle_state b[2] = {state_b, vehicle_state{}};
#if defined(__SSE2__)
  const substep_pair pair(params_a, held_a, params_b, held_b, surface, substep_s, inv_substep);
  for (int i = 0; i < substeps_per_control_step; ++i)
    pair.step(a[i % 2], b[i % 2], a[(i + 1) % 2], b[(i + 1) % 2]);
#else
  for (int i = 0; i < substeps_per_control_step; ++i) {
    substep(params_a, surface, a[i % 2], held_a, substep_s, inv_substep, a[(i + 1) % 2]);
    substep(params_b, surface, b[i % 2], held_b, substep_s, inv_substep, b[(i + 1) % 2]);
  }
#endif
  state_a = a[substeps_per_control_step % 2];
  state_b = b[substeps_per_control_step % 2];
}

}  // namespace cpsdrive::sim
