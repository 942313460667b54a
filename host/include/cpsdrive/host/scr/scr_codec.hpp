// cpsdrive::host::scr: the text messages of TORCS' scr_server (the Simulated Car Racing protocol),
// encoded and parsed exactly as scr_server does, so existing clients (gym_torcs' snakeoil, the SCR
// C++ client) work unchanged. No sockets here: the UDP server (`cpsdrive scr-server`) uses this
// codec. Part of sim/ but depends on nothing else in the project (only the standard library).
//
// Formats, defaults and their sources: docs/scr-protocol.md. Values carry TORCS' units (km/h,
// degrees, engine rad/s x 10), not the simulator's SI units: convert at the edge, once.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

namespace cpsdrive::host::scr {

// --- Constants of the protocol ----------------------------------------------------------------
inline constexpr int default_port = 3001;  // robot i listens on default_port + i (gym_torcs: 3101)
inline constexpr std::chrono::milliseconds answer_timeout{10};  // then the last action is reused
inline constexpr std::chrono::milliseconds control_period{20};  // one robot tick, simulated time
// Replies are sent as C strings: the datagram is the text plus its terminating NUL (size() + 1).
inline constexpr std::string_view identified_reply = "***identified***";
inline constexpr std::string_view restart_msg = "***restart***";
inline constexpr std::string_view shutdown_msg = "***shutdown***";
// The SCR C++ client receives into a 1000-byte buffer: a state message with its NUL must fit.
inline constexpr std::size_t max_message_bytes = 1000;

inline constexpr std::size_t track_sensor_count = 19;
inline constexpr std::size_t opponent_sensor_count = 36;  // one per 10 degrees around the car
inline constexpr std::size_t wheel_count = 4;             // FR, FL, RR, RL
inline constexpr std::size_t focus_sensor_count = 5;
inline constexpr double sensor_range_m = 200.0;   // track, opponents and focus (SCR 2010/2011)
inline constexpr double no_reading_m = -1.0;      // track off the road, focus not requested
inline constexpr int no_focus_request_deg = 360;  // scr_server's "focus not requested"

// --- Server to client: the state message ----------------------------------------------------
namespace detail {
template <std::size_t n>
constexpr std::array<double, n> filled(double v) {
  std::array<double, n> a{};
  for (auto& x : a) x = v;
  return a;
}
}  // namespace detail

// Fields in the order they go on the wire. Defaults are a car standing still on the start line
// with nothing around: opponents at range, track and focus without readings.
struct scr_sensors {
  double angle_rad = 0.0;  // track axis minus car heading, -pi..pi (as scr_server computes it)
  double cur_lap_time_s = 0.0;
  double damage = 0.0;  // TORCS damage points
  double dist_from_start_m = 0.0;
  double dist_raced_m = 0.0;
  double fuel_l = 0.0;
  int gear = 0;  // -1 reverse, 0 neutral, 1..6
  double last_lap_time_s = 0.0;
  std::array<double, opponent_sensor_count> opponents_m =
      detail::filled<opponent_sensor_count>(sensor_range_m);
  int race_pos = 1;
  double rpm = 0.0;          // TORCS sends engine speed in rad/s times 10 under this name
  double speed_x_kmh = 0.0;  // car frame: forward
  double speed_y_kmh = 0.0;  // car frame: left
  double speed_z_kmh = 0.0;  // car frame: up
  std::array<double, track_sensor_count> track_m = detail::filled<track_sensor_count>(no_reading_m);
  double track_pos = 0.0;                                  // 0 centre, +1 left edge, -1 right edge
  std::array<double, wheel_count> wheel_spin_vel_radps{};  // FR, FL, RR, RL
  double z_m = 0.0;  // height of the car's centre of gravity above the road
  std::array<double, focus_sensor_count> focus_m = detail::filled<focus_sensor_count>(no_reading_m);
};

// Writes `(angle 0.0123)(curLapTime 1.2)...(focus -1 -1 -1 -1 -1)` plus a terminating NUL into
// buf[0..cap) and returns the text length (without the NUL). No allocation. Each number is
// rounded to float (TORCS' tdble) and printed like printf %g (6 significant digits; ints as %d),
// locale-independent. Should 6 digits not fit in cap (only for pathological values: every
// sensor at something like -1.23457e-05), all numbers are reprinted with 5, then 4, then 3
// digits; with cap >= max_message_bytes 3 digits always fit. Returns 0 (buf = "" if cap > 0)
// only when cap is too small even for that.
std::size_t encode_sensors(const scr_sensors& s, char* buf, std::size_t cap);
// Convenience (allocates): the same text, at most max_message_bytes - 1 characters.
std::string encode_sensors(const scr_sensors& s);

// --- Client to server: the control message --------------------------------------------------
struct scr_controls {
  double accel = 0.0;   // 0..1
  double brake = 0.0;   // 0..1
  int gear = 1;         // -1..6 (missing: 1, as scr_server's CarControl)
  double steer = 0.0;   // -1..1, +1 = full left
  double clutch = 0.0;  // 0..1
  int focus_deg = 0;    // -90..90; anything else is no_focus_request_deg
  int meta = 0;         // 1 = restart the race, anything else 0
  bool valid = false;   // parse_controls: at least one known field carried a readable value
};

// Parses a control datagram with scr_server's rules: groups `(tag value...)` in any order, the
// first group with a tag wins, unknown groups are ignored, the text ends at the first NUL (the
// server reads a C string). Missing or unreadable fields take the defaults above. Numbers:
// accel/brake/steer/clutch as decimals (`.5`, `1e-3`, `+1`); gear/focus/meta as their integer
// prefix (`3.000` is 3, `-1.5` is -1), as `istream >> int` does. Values are clamped to their
// ranges. Never throws, never reads past the view.
scr_controls parse_controls(std::string_view datagram) noexcept;

// --- Client to server: the identification message -------------------------------------------
struct scr_init {
  bool accepted = false;       // the datagram starts with "SCR": reply identified_reply
  bool custom_angles = false;  // a complete `(init a1 ... a19)` was read
  // Range-finder angles in degrees, negative = left; -90..90 step 10 unless custom.
  std::array<double, track_sensor_count> angles_deg = default_angles();

  static constexpr std::array<double, track_sensor_count> default_angles() {
    std::array<double, track_sensor_count> a{};
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = -90.0 + 10.0 * static_cast<double>(i);
    return a;
  }
};

// `SCR(init -90 -75 ...)`, `SCR-VIS(init ...)`: any datagram (up to its first NUL) whose first 3
// bytes are "SCR" is accepted. The first `(init ...)` group must hold at least 19 readable
// numbers (extra ones are ignored); otherwise all 19 angles are the defaults, as scr_server does.
scr_init parse_init(std::string_view datagram) noexcept;

}  // namespace cpsdrive::host::scr
