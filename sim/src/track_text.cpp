// The plain-text track format (parser, printer, file loader) and the built-in tracks, which are written
// in that format. See docs/sim-track.md for the format reference.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "cpsdrive/sim/track.hpp"

namespace cpsdrive::sim {
namespace {

constexpr double deg_per_rad = 180.0 / std::numbers::pi;

// Oval: two 500 m straights joined by two left 180-degree arcs of radius 160 m. Lap: 1000 + 320 pi m.
constexpr std::string_view oval_text = R"(# cpsdrive built-in: oval
name oval
lanes 3
lane_width 3.7
straight 500
arc 160 180
straight 500
arc 160 180
)";

// Road course: quarter arcs of both signs and axis-aligned straights, so it closes exactly. Corners,
// from the start (0, 0) heading east: (300,0) -> (400,100) -> (400,200) -> (340,260) -> (300,260)
// -> right -> (250,310) -> (250,370) -> (200,420) -> (0,420) -> (-100,320) -> (-100,100) -> (0,0).
// Lap: 920 + 230 pi m.
constexpr std::string_view road_text = R"(# cpsdrive built-in: road course
name road
lanes 3
lane_width 3.7
straight 300
arc 100 90
straight 100
arc 60 90
straight 40
arc 50 -90   # right-hand kink
straight 60
arc 50 90
straight 200
arc 100 90
straight 220
arc 100 90
)";

struct Builtin {
  std::string_view name;
  std::string_view text;
};
constexpr Builtin builtins[] = {{"oval", oval_text}, {"road", road_text}};

// Concatenation by append: GCC 12 raises a false -Wrestrict on chains of operator+ at -O3.
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(std::string_view(parts)), ...);
  return out;
}

template <class... Parts>
[[noreturn]] void fail(std::size_t line, const Parts&... parts) {
  throw track_error(cat("line ", std::to_string(line), ": ", parts...));
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > b) words.push_back(line.substr(b, i - b));
  }
  return words;
}

double number(std::size_t line, std::string_view keyword, std::string_view what, std::string_view word) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc{} || end != word.data() + word.size() || !std::isfinite(v)) {
    fail(line, "'", keyword, "': ", what, " '", word, "' is not a finite number");
  }
  return v;
}

void expect_args(std::size_t line, const std::vector<std::string_view>& w, std::size_t n, const char* usage) {
  if (w.size() - 1 != n) {
    fail(line, "'", w[0], "' takes ", std::to_string(n), (n == 1 ? " value" : " values"), " (", usage,
         "), got ", std::to_string(w.size() - 1));
  }
}

std::string g17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

track_spec parse_track_spec(std::string_view text) {
  track_spec spec;
  bool seen_name = false, seen_lanes = false, seen_width = false, seen_start = false;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string_view> w = split_words(line);
    if (w.empty()) continue;
    const std::string_view key = w[0];
    auto once = [&](bool& seen) {
      if (seen) fail(line_no, "'", key, "' given twice");
      seen = true;
    };
    if (key == "name") {
      once(seen_name);
      expect_args(line_no, w, 1, "a name without spaces");
      spec.name = std::string(w[1]);
    } else if (key == "lanes") {
      once(seen_lanes);
      expect_args(line_no, w, 1, "a lane count");
      const double v = number(line_no, key, "lane count", w[1]);
      if (v != std::floor(v)) fail(line_no, "'lanes': lane count '", w[1], "' is not an integer");
      if (v < 1.0) fail(line_no, "'lanes': lane count must be at least 1, got ", w[1]);
      if (v > track_max_lanes) {
        fail(line_no, "'lanes': lane count must be at most ", std::to_string(track_max_lanes), ", got ",
             w[1]);
      }
      spec.lanes = static_cast<int>(v);
    } else if (key == "lane_width") {
      once(seen_width);
      expect_args(line_no, w, 1, "a width in metres");
      spec.lane_width_m = number(line_no, key, "width", w[1]);
      if (!(spec.lane_width_m > 0.0)) fail(line_no, "'lane_width': width must be positive, got ", w[1]);
    } else if (key == "start") {
      once(seen_start);
      expect_args(line_no, w, 3, "x_m y_m heading_deg");
      spec.start = {number(line_no, key, "x", w[1]), number(line_no, key, "y", w[2]),
                    number(line_no, key, "heading", w[3]) / deg_per_rad};
    } else if (key == "straight") {
      expect_args(line_no, w, 1, "a length in metres");
      const double len = number(line_no, key, "length", w[1]);
      if (!(len > 0.0)) fail(line_no, "'straight': length must be positive, got ", w[1]);
      spec.segments.push_back(straight_segment(len));
    } else if (key == "arc") {
      expect_args(line_no, w, 2, "radius_m angle_deg");
      const double radius = number(line_no, key, "radius", w[1]);
      const double angle = number(line_no, key, "angle", w[2]);
      if (!(radius > 0.0)) fail(line_no, "'arc': radius must be positive, got ", w[1]);
      if (angle == 0.0 || std::abs(angle) > 360.0) {
        fail(line_no, "'arc': angle must be non-zero and at most 360 degrees in magnitude, got ", w[2]);
      }
      spec.segments.push_back(arc_segment(radius, angle / deg_per_rad));
    } else {
      fail(line_no, "unknown keyword '", key, "' (expected name, lanes, lane_width, start, straight or arc)");
    }
  }
  if (spec.segments.empty())
    fail(std::max<std::size_t>(line_no, 1), "the track has no segments (add 'straight' and 'arc' lines)");
  return spec;
}

track parse_track(std::string_view text) {
  track_spec spec = parse_track_spec(text);
  // Geometric errors (closure, radius vs width) are found when building; name the last line.
  std::size_t lines = 1;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  if (!text.empty() && text.back() == '\n') --lines;
  try {
    return track(std::move(spec));
  } catch (const track_error& e) {
    fail(lines, e.what(), " (at the end of the text)");
  }
}

track load_track_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw track_error("cannot open track file '" + path + "'");
  std::ostringstream buf;
  buf << in.rdbuf();
  try {
    return parse_track(buf.str());
  } catch (const track_error& e) {
    throw track_error(path + ": " + e.what());
  }
}

std::string to_text(const track_spec& spec) {
  std::string out = "# cpsdrive track\n";
  out += "name " + spec.name + "\n";
  out += "lanes " + std::to_string(spec.lanes) + "\n";
  out += "lane_width " + g17(spec.lane_width_m) + "\n";
  if (spec.start.x_m != 0.0 || spec.start.y_m != 0.0 || spec.start.heading_rad != 0.0) {
    out += "start " + g17(spec.start.x_m) + " " + g17(spec.start.y_m) + " " +
           g17(spec.start.heading_rad * deg_per_rad) + "\n";
  }
  for (const segment_spec& seg : spec.segments) {
    if (seg.curvature_per_m == 0.0) {
      out += "straight " + g17(seg.length_m) + "\n";
    } else {
      // A full or near-full turn (360 degrees) can come back 1 ulp over 360 from radians: clamp it,
      // so the text parses again (found by fuzz_track_text).
      const double angle_deg = std::clamp(seg.curvature_per_m * seg.length_m * deg_per_rad, -360.0, 360.0);
      out += "arc " + g17(1.0 / std::abs(seg.curvature_per_m)) + " " + g17(angle_deg) + "\n";
    }
  }
  return out;
}

std::string to_text(const track& t) {
  return to_text(t.spec());
}

std::vector<std::string> builtin_track_names() {
  std::vector<std::string> names;
  for (const Builtin& b : builtins) names.emplace_back(b.name);
  return names;
}

track builtin_track(std::string_view name) {
  std::string available;
  for (const Builtin& b : builtins) {
    if (b.name == name) return parse_track(b.text);
    if (!available.empty()) available += ", ";
    available += b.name;
  }
  throw track_error(cat("unknown built-in track '", name, "'; available: ", available));
}

}  // namespace cpsdrive::sim
