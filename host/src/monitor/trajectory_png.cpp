// cpsdrive::host::monitor the trajectory picture (trajectory_png.hpp).
#include "cpsdrive/host/monitor/trajectory_png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cpsdrive/sim/png_writer.hpp"

namespace cpsdrive::host::monitor {
namespace {

constexpr sim::rgb8 background{250, 250, 250};
constexpr sim::rgb8 grid_colour{222, 222, 222};
constexpr sim::rgb8 axis_colour{150, 150, 150};
constexpr sim::rgb8 path_colour{30, 90, 200};
constexpr sim::rgb8 start_colour{0, 150, 0};
constexpr sim::rgb8 end_colour{200, 0, 0};
constexpr sim::rgb8 text_colour{40, 40, 40};

std::string metres(double v) {
  if (v == 0.0) v = 0.0;  // -0 prints as "-0"
  char buf[32];
  if (std::abs(v) >= 1.0 || v == 0.0) {
    std::snprintf(buf, sizeof buf, "%g M", v);
  } else {
    std::snprintf(buf, sizeof buf, "%g CM", v * 100.0);
  }
  return buf;
}

// World (m) to pixels: a square view (one scale on both axes), y up.
struct view {
  double x0 = 0.0, y0 = 0.0, scale = 1.0;
  int height = 0, margin = 0;
  sim::point2 px(track_point p) const {
    return {margin + (p.x_m - x0) * scale, height - margin - (p.y_m - y0) * scale};
  }
};

}  // namespace

double grid_step_m(double extent_m) {
  if (!(extent_m > 0.0) || !std::isfinite(extent_m)) return 1.0;
  const double raw = extent_m / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) return m * decade;
  }
  return 10.0 * decade;
}

sim::image draw_trajectory(std::span<const track_point> track, const run_stats& stats,
                           const trajectory_style& style) {
  sim::image img(style.width_px, style.height_px, background);
  // The box around the path and the origin, square, padded by 5 % (at least 1 m across).
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  for (const track_point& p : track) {
    xmin = std::min(xmin, p.x_m);
    xmax = std::max(xmax, p.x_m);
    ymin = std::min(ymin, p.y_m);
    ymax = std::max(ymax, p.y_m);
  }
  const double extent = std::max({xmax - xmin, ymax - ymin, 1.0}) * 1.1;
  const double cx = (xmin + xmax) / 2.0, cy = (ymin + ymax) / 2.0;
  const int inner = std::min(style.width_px, style.height_px) - 2 * style.margin_px;
  view v;
  v.scale = inner / extent;
  v.x0 = cx - (style.width_px - 2 * style.margin_px) / v.scale / 2.0;
  v.y0 = cy - (style.height_px - 2 * style.margin_px) / v.scale / 2.0;
  v.height = style.height_px;
  v.margin = style.margin_px;

  // The grid, labelled along the left and bottom edges; the axes through the start in a darker grey.
  const double step = grid_step_m(extent);
  const double wx = (style.width_px - 2 * style.margin_px) / v.scale;
  const double wy = (style.height_px - 2 * style.margin_px) / v.scale;
  const double top = style.margin_px, bottom = style.height_px - style.margin_px;
  const double left = style.margin_px, right = style.width_px - style.margin_px;
  for (double gx = std::ceil(v.x0 / step) * step; gx <= v.x0 + wx; gx += step) {
    const double x = v.px({gx, 0.0}).x;
    const bool axis = std::abs(gx) < step / 2.0;
    sim::draw_thick_line(img, {x, top}, {x, bottom}, axis ? 1.5 : 1.0, axis ? axis_colour : grid_colour);
    sim::draw_text(img, static_cast<int>(x) + 2, static_cast<int>(bottom) + 4,
                   metres(std::round(gx / step) * step), axis_colour);
  }
  for (double gy = std::ceil(v.y0 / step) * step; gy <= v.y0 + wy; gy += step) {
    const double y = v.px({0.0, gy}).y;
    const bool axis = std::abs(gy) < step / 2.0;
    sim::draw_thick_line(img, {left, y}, {right, y}, axis ? 1.5 : 1.0, axis ? axis_colour : grid_colour);
    sim::draw_text(img, 2, static_cast<int>(y) - 10, metres(std::round(gy / step) * step), axis_colour);
  }

  // The path, then its ends.
  for (std::size_t i = 1; i < track.size(); ++i) {
    sim::draw_thick_line(img, v.px(track[i - 1]), v.px(track[i]), 2.5, path_colour);
  }
  if (!track.empty()) {
    const sim::point2 s = v.px(track.front());
    const sim::point2 e = v.px(track.back());
    sim::fill_circle(img, s, 7.0, start_colour);
    sim::fill_circle(img, e, 5.0, end_colour);
    sim::draw_text(img, static_cast<int>(s.x) + 9, static_cast<int>(s.y) - 16, "START", start_colour, 2);
    sim::draw_text(img, static_cast<int>(e.x) + 9, static_cast<int>(e.y) + 4, "END", end_colour, 2);
  }

  // The scale bar (one grid step) in the bottom-right corner, and the caption.
  const double bar = step * v.scale;
  const double bx1 = right - 10.0, bx0 = bx1 - bar, by = bottom - 14.0;
  sim::draw_thick_line(img, {bx0, by}, {bx1, by}, 3.0, text_colour);
  sim::draw_thick_line(img, {bx0, by - 6.0}, {bx0, by + 6.0}, 2.0, text_colour);
  sim::draw_thick_line(img, {bx1, by - 6.0}, {bx1, by + 6.0}, 2.0, text_colour);
  const std::string bar_text = metres(step);
  sim::draw_text(img, static_cast<int>(bx1) - sim::text_width_px(bar_text, 2), static_cast<int>(by) - 24,
                 bar_text, text_colour, 2);
  char caption[160];
  if (stats.first_step) {
    std::snprintf(caption, sizeof caption, "%llu RECORDS  STEPS %u..%u  DISTANCE %.1f M",
                  static_cast<unsigned long long>(stats.records), static_cast<unsigned>(*stats.first_step),
                  static_cast<unsigned>(*stats.last_step), stats.distance_m);
  } else {
    std::snprintf(caption, sizeof caption, "NO RECORDS");
  }
  sim::draw_text(img, style.margin_px, 12, caption, text_colour, 2);
  return img;
}

void write_trajectory_png(const std::string& path, std::span<const track_point> track, const run_stats& stats,
                          const trajectory_style& style) {
  sim::write_png(draw_trajectory(track, stats, style), path, sim::png_sync::none);
}

}  // namespace cpsdrive::host::monitor
