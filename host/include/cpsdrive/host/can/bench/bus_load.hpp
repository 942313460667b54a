// cpsdrive::host::can::bench bus load of one control step's frame set (the five SENSOR_* frames and
// ACTUATION), encoded with realistic values: nominal, exact (the real stuff bits of these bytes,
// fw::can_frame_bits_exact) and worst case (fw::can_frame_bits_worst), as a share of one step's bus
// time; and the same frames through inproc_medium, whose load uses the worst-case formula and must
// agree with it. Part of host/. See docs/can-bench.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cpsdrive::host::can::bench {

struct frame_bits {
  std::string name;
  std::uint32_t id = 0;
  std::uint32_t nominal = 0;
  std::uint32_t exact = 0;
  std::uint32_t stuff = 0;  // stuff bits of the exact count
  std::uint32_t worst = 0;
};

struct bus_load_result {
  double bitrate_bps = 0.0;
  double step_ms = 0.0;
  double step_bits = 0.0;  // bit times in one step
  std::vector<frame_bits> frames;
  std::uint32_t nominal_bits = 0;
  std::uint32_t exact_bits = 0;
  std::uint32_t worst_bits = 0;
  double nominal_pct = 0.0;
  double exact_pct = 0.0;
  double worst_pct = 0.0;
  std::uint64_t inproc_bits = 0;  // medium_stats::bits
  double inproc_pct = 0.0;        // medium_stats::load after advance_to(step)
  bool inproc_agrees = false;     // inproc bits == worst bits and the loads match
};

// Throws std::logic_error when a realistic value does not encode (a codec or bench bug).
bus_load_result measure_control_step_load(double bitrate_bps = 500'000.0, double step_ms = 20.0);

}  // namespace cpsdrive::host::can::bench
