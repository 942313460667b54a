// cpsdrive::sim platoon world: the ego car (full vehicle dynamics, driven by controls that may reach
// it late), the platoon leader (full vehicle dynamics; its speed follows leader_profile, scaled by the
// weather and capped by the curve speed advisory, through a P controller on the pedals, with IDM
// braking for a car that cut in ahead; its steering follows its lane with Stanley plus curvature
// feed-forward) and traffic cars (kinematic along s with IDM, changing lanes by MOBIL and now and then
// suddenly), on a track, under the episode's conditions (conditions.hpp). Detects collisions
// (oriented-box overlap, separating axis) and leaving the road.
// Part of sim/: knows nothing of CAN, firmware, the network or hls/. See docs/sim-env.md.
//
// Conventions: SI units, units in the names; state is plain data; world::step is deterministic for a
// given (config, seed) and does not allocate after reset().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cpsdrive/base/splitmix64.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/curve_speed.hpp"
#include "cpsdrive/sim/idm.hpp"
#include "cpsdrive/sim/lateral_control.hpp"
#include "cpsdrive/sim/leader_profile.hpp"
#include "cpsdrive/sim/mobil.hpp"
#include "cpsdrive/sim/sensors.hpp"
#include "cpsdrive/sim/track.hpp"
#include "cpsdrive/sim/vehicle.hpp"

namespace cpsdrive::sim {

struct world_config {
  std::string track_name = "oval";  // a built-in track (builtin_track)
  int traffic_cars = 6;             // in the lanes other than ego_lane; >= 0
  int ego_lane = 0;                 // lane of the ego and the leader at reset (0 = rightmost)
  double ego_start_s_m = 0.0;       // ego centre along the track at reset
  double leader_gap_m = 40.0;       // bumper-to-bumper gap from the ego's front to the leader's rear, > 0
  std::uint64_t seed = 0;           // used by reset() without an explicit seed
  int max_episode_steps = 3000;     // 60 s of 20 ms steps; the env truncates after this many
  bool terminate_on_collision = true;
  bool terminate_on_off_road = true;
  double car_length_m = default_car_length_m;  // all cars
  double car_width_m = default_car_width_m;
  vehicle_params ego_params{};
  vehicle_params leader_params{};
  conditions_config conditions{};  // weather, noise, delay, sudden lane changes (per episode)
  // Curve speed advisory of the leader, traffic and reference driver: lateral acceleration budget
  // as a fraction of mu g (the episode's friction), braking before curves at approach_decel.
  double curve_lateral_fraction = 0.75;
  double curve_approach_decel_mps2 = 2.0;
  leader_profile_params leader_profile{};
  double leader_speed_gain_per_s = 2.0;        // P gain: desired accel = profile accel + gain (v_ref - v)
  stanley_params lane_keeping{4.0, 1.0, 0.5};  // leader (and reference driver) lane keeping: k 4 /s
  idm_params traffic_idm{};                    // desired speed replaced per car (seeded, see below)
  double traffic_min_speed_mps = 28.0;         // traffic desired speeds are uniform in [min, max)
  double traffic_max_speed_mps = 34.0;
  // Traffic lane changes. Discretionary ones (MOBIL, decided every mobil_interval_s per car at a
  // seeded phase) never enter the platoon lane (ego_lane) and leave it with an extra incentive
  // platoon_lane_exit_bias_mps2; sudden ones (conditions.sudden_lane_change_per_min) go to a random
  // neighbouring lane, the platoon lane included, whenever the car cut in front of would brake no
  // harder than sudden_safe_decel_mps2.
  bool traffic_lane_changes = true;
  mobil_params traffic_mobil{};
  double mobil_interval_s = 1.0;
  double lane_change_duration_s = 3.0;
  double sudden_lane_change_duration_s = 1.2;
  double sudden_safe_decel_mps2 = 6.0;
  double platoon_lane_exit_bias_mps2 = 1.0;
};

// A traffic car: kinematic along the track centre line at a lateral offset, which moves from one
// lane's centre to the next's during a lane change (smoothstep in time).
struct traffic_car {
  double s_m = 0.0;
  int lane = 0;           // the lane it drives in; the target lane during a lane change
  double offset_m = 0.0;  // lateral offset of its centre now
  double speed_mps = 0.0;
  double desired_speed_mps = 0.0;  // its own, before the weather factor and curve advisory
  double accel_mps2 = 0.0;         // IDM acceleration applied in the last step
  // Lane change in progress (from_lane -> lane) when changing.
  bool changing = false;
  bool sudden = false;
  int from_lane = 0;
  double change_elapsed_s = 0.0;
  double change_duration_s = 0.0;
  double next_decision_s = 0.0;  // time of its next MOBIL decision
  int lane_changes = 0;          // since reset
  int sudden_lane_changes = 0;
};

struct world_state {
  int step = 0;  // control steps since reset
  double time_s = 0.0;
  episode_conditions conditions{};  // resolved at reset from config.conditions and the seed
  vehicle_state ego{};
  vehicle_controls ego_controls{};  // the controls applied to the car in the last step
  vehicle_controls ego_command{};   // the controls commanded in the last step (delayed: later)
  vehicle_state leader{};
  vehicle_controls leader_controls{};
  double leader_target_speed_mps = 0.0;  // leader_profile speed at time_s
  std::vector<traffic_car> traffic;
  track_projection ego_projection{};
  track_projection leader_projection{};
  int platoon_lane_cut_ins = 0;  // sudden traffic lane changes into the platoon lane since reset
  bool collision = false;        // the ego's box overlaps another car's box (after the last step)
  int collided_car = -1;         // which: 1 = the platoon leader, 2 + i = traffic car i, -1 = none
  bool off_road = false;         // |ego centre offset| > road half width (after the last step)
};

// Car ahead of a point in a lane (the leader, a traffic car; never the ego itself).
struct lane_neighbor {
  bool present = false;
  double gap_m = 0.0;  // bumper to bumper, >= 0 (overlapping cars read 0)
  double speed_mps = 0.0;
  // Which car: 1 = the platoon leader, 2 + i = traffic car i, -1 = none. Lets a caller tell a cut-in
  // from the same car a step later (finite differences of its speed).
  int car = -1;
};

// The MOBIL view of a neighbour (absent = infinite gap).
mobil_neighbor to_mobil(const lane_neighbor& n) noexcept;

// Lateral offset during a lane change from the centre offset from_m to to_m at progress p in [0, 1]
// (clamped): a smoothstep, so the lateral speed is 0 at both ends and peaks at 1.5 (to - from) / T.
double lane_change_offset_m(double from_m, double to_m, double progress) noexcept;

// Pedals for a desired longitudinal acceleration: the force m a + drag + rolling resistance is asked
// from the engine (throttle = force / full-load drive force in the current gear) or from the brakes
// (brake = -force / max brake force). Throttle and brake are in [0, 1], never both > 0.
void accel_to_pedals(const vehicle_params& params, const vehicle_state& state, double desired_accel_mps2,
                     vehicle_controls& out) noexcept;

// Steer command in [-1, 1] that keeps a car on the line at lateral offset lane_offset_m: Stanley on the
// front-axle cross-track error plus the steady-state feed-forward atan(L kappa) + K v^2 kappa (kappa = the
// lane's curvature, K = m / L (b / C_f - a / C_r) the understeer gradient). hint is updated.
double lane_keeping_steer(const track& road, const vehicle_params& params, const stanley_params& gains,
                          const vehicle_state& state, double lane_offset_m, std::size_t& hint);

// True when two oriented boxes overlap (separating axis theorem on the four edge normals).
bool boxes_overlap(const vehicle_box& a, const vehicle_box& b) noexcept;

class world {
 public:
  // Builds the track; throws track_error for an unknown track name and std::invalid_argument for a
  // config outside the documented ranges (e.g. ego_lane outside the track's lanes).
  explicit world(world_config config);

  // Resolves the episode's conditions (resolve_conditions(config.conditions, seed)), then places the
  // cars: ego in ego_lane at ego_start_s_m, leader leader_gap_m ahead in the same lane, both at the
  // leader's target speed at t = 0 (gear: the highest one above the downshift rpm); traffic cars
  // spread over the lap (car i near ego_s + (i + 1) lap / (n + 1), seeded jitter +-20 m) in seeded
  // lanes other than ego_lane, at their seeded desired speeds. Streams: splitmix64_stream(seed, 1 + i)
  // per traffic car (placement, then its lane-change draws), sensor_stream_id for sensor noise.
  void reset(std::uint64_t seed);
  // One control step (20 ms, 10 x 2 ms substeps). The car gets the command of actuation_delay_steps
  // steps ago (neutral controls before the first ones arrive), held for the whole step.
  void step(const vehicle_controls& ego_command);

  // The ego's range beams with the episode's beam noise (dropout, sigma, fog range) applied, drawn
  // from the world's sensor stream: deterministic per seed and call order. Throws like sense_ranges.
  void sense_ego_ranges(const range_beams& beams, std::span<double> out);
  // The ego's speed as its speed sensor reads it (episode speed_sensor_sigma_mps), >= 0.
  double sense_ego_speed_mps();
  // The curve speed advisory of this episode's friction (one per weather, built at construction).
  const curve_speed_limit& speed_advisory() const {
    return advisories_[static_cast<std::size_t>(state_.conditions.sky)];
  }
  // The platoon leader's target speed now: profile x weather factor, capped by the advisory ahead.
  double leader_target_speed_mps() const;

  const world_state& state() const { return state_; }
  const world_config& config() const { return config_; }
  const track& road() const { return road_; }
  std::uint64_t seed() const { return seed_; }

  // Boxes of every car but the ego (leader first, then traffic), as of the last step or reset.
  const std::vector<vehicle_box>& other_boxes() const { return boxes_; }
  vehicle_box ego_box() const;
  // Lane of the ego's centre (track::off_road_lane when off the road).
  int ego_lane() const { return road_.lane_of(state_.ego_projection.offset_m); }
  // A car is "in" every lane its box's lateral extent touches (a car changing lanes is in both).
  // Nearest car other than the ego whose centre is ahead of the centre at s_m (within half a lap)
  // in `lane`.
  lane_neighbor car_ahead(int lane, double s_m) const;
  // Nearest car other than the ego whose centre is behind s_m in `lane` (gap from its front to the
  // rear of a car at s_m).
  lane_neighbor car_behind(int lane, double s_m) const;

  static constexpr std::uint64_t sensor_stream_id = 0x5E45'0000ULL;

 private:
  // profile_mps x weather factor, capped by the advisory at look_s: the one leader-target formula.
  double leader_target_mps(double profile_mps, double look_s) const;
  // A car's place among the others: index 0 = ego, 1 = leader, 2 + i = traffic car i.
  struct car_slot {
    double s_m = 0.0;
    double speed_mps = 0.0;
    int lane_lo = 0;  // lanes its box touches (lane_lo > lane_hi: none, off the road)
    int lane_hi = -1;
  };
  void refresh_derived();
  double signed_ds(double from_s_m, double to_s_m) const;
  // Nearest car ahead (direction +1) or behind (-1) of s_m in `lane`, skipping index `skip` and,
  // when skip_ego, the ego.
  lane_neighbor nearest_in_lane(int lane, double s_m, double direction, std::size_t skip,
                                bool skip_ego) const;
  double traffic_desired_speed_mps(const traffic_car& t) const;
  idm_params traffic_idm_for(const traffic_car& t) const;
  void plan_traffic_lane_changes();
  bool try_lane_change(std::size_t i, int target_lane, bool sudden);
  void move_traffic(std::size_t i, double accel_mps2);

  world_config config_;
  track road_;
  std::uint64_t seed_ = 0;
  world_state state_{};
  std::array<curve_speed_limit, weather_count> advisories_{};
  std::size_t leader_front_hint_ = track::no_hint;
  // leader_speed_mps at next_profile_time_s_ (the next step's time), computed by step() for its
  // feed-forward and reused by the target speed after it.
  double next_profile_time_s_ = -1.0;
  double next_profile_mps_ = 0.0;
  std::vector<vehicle_box> boxes_;
  std::vector<car_slot> slots_;
  std::vector<double> traffic_accel_;          // scratch, sized at reset
  std::vector<base::splitmix64> traffic_rng_;  // per traffic car: its lane-change draws
  base::splitmix64 sensor_rng_{0};
  std::vector<vehicle_controls> command_queue_;  // ring of the last delay + 1 commands
  std::size_t command_head_ = 0;
};

}  // namespace cpsdrive::sim
