// cpsdrive::host::monitor the dead-reckoned trajectory as a PNG: the path on a metric grid with a
// scale bar, the start (green) and the end (red) marked, the records and distance in a caption; x to
// the right, y up (the car starts at the origin, heading 0 along +x). Drawn with sim/'s raster and
// written atomically by its PNG writer (temp file + rename).
#pragma once

#include <span>
#include <string>

#include "cpsdrive/host/monitor/run_tracker.hpp"
#include "cpsdrive/sim/raster.hpp"

namespace cpsdrive::host::monitor {

struct trajectory_style {
  int width_px = 800;
  int height_px = 800;
  int margin_px = 40;
};

// The picture (a track of 0 or 1 points gives the empty grid and its caption).
sim::image draw_trajectory(std::span<const track_point> track, const run_stats& stats,
                           const trajectory_style& style = {});
// draw_trajectory, written to path; throws std::runtime_error naming the path.
void write_trajectory_png(const std::string& path, std::span<const track_point> track, const run_stats& stats,
                          const trajectory_style& style = {});

// The grid step for a span of `extent_m`: 1, 2 or 5 times a power of ten giving about 4 to 10 lines.
double grid_step_m(double extent_m);

}  // namespace cpsdrive::host::monitor
