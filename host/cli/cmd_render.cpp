// `cpsdrive render`: an episode of the platoon world, driven by the reference driver, drawn from above
// as a PNG frame sequence plus a whole-track overview (sim/ render_episode, docs/sim-render.md).
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "cli/progress.hpp"
#include "cpsdrive/sim/conditions.hpp"
#include "cpsdrive/sim/render_episode.hpp"
#include "cpsdrive/sim/track.hpp"

namespace cpsdrive::cli {
namespace {

constexpr int min_side_px = 16;
constexpr int max_side_px = 4096;

// "800x600" -> (800, 600), or false.
bool parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  const auto dimension = [&](const std::string& part) {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 4)
      return -1;
    return std::stoi(part);
  };
  width = x == std::string::npos ? -1 : dimension(text.substr(0, x));
  height = x == std::string::npos ? -1 : dimension(text.substr(x + 1));
  return width >= min_side_px && width <= max_side_px && height >= min_side_px && height <= max_side_px;
}

// Why `text` is not a frame size, or "".
std::string frame_size_problem(const std::string& text) {
  int w = 0, h = 0;
  if (parse_size(text, w, h)) return {};
  return "expected WxH with " + std::to_string(min_side_px) + ".." + std::to_string(max_side_px) +
         " pixels each (e.g. 800x600), got '" + text + "'";
}

struct render_options {
  sim::render_episode_options episode;
  std::string weather = "clear";
  std::string out_dir = "render-out";
  std::string size = "800x600";
  std::string view = "follow";
  bool no_stop = false;
  bool quiet = false;
  bool json = false;
};

int run_render(render_options& ro) {
  sim::render_episode_options& o = ro.episode;
  o.sky = *sim::parse_weather(ro.weather);
  o.out_dir = ro.out_dir;
  parse_size(ro.size, o.width_px, o.height_px);  // checked by frame_size()
  o.view = ro.view == "follow"  ? sim::render_view::follow_heading_up
           : ro.view == "north" ? sim::render_view::follow_north_up
                                : sim::render_view::whole_track;
  o.stop_on_termination = !ro.no_stop;

  progress_line progress("render:", "steps");
  const auto started = std::chrono::steady_clock::now();
  const sim::render_episode_result r = sim::render_episode(o, [&](const sim::render_progress& s) {
    if (!ro.quiet) progress.update(s.step, s.steps);
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (ro.json) {
    print_json({{"command", "render"},
                {"track", o.track_name},
                {"seed", o.seed},
                {"weather", ro.weather},
                {"view", ro.view},
                {"width_px", o.width_px},
                {"height_px", o.height_px},
                {"steps_asked", o.steps},
                {"steps", r.steps_run},
                {"frame_every_steps", o.every},
                {"frames", r.frames},
                {"out_dir", o.out_dir.string()},
                {"overview_path", r.overview_path.string()},
                {"collision", r.collision},
                {"off_road", r.off_road},
                {"wall_seconds", wall_s},
                {"frames_per_second", wall_s > 0.0 ? static_cast<double>(r.frames) / wall_s : 0.0}});
  } else {
    std::cout << "render: " << r.steps_run << " steps, " << r.frames << " frames in " << o.out_dir.string()
              << ", overview " << r.overview_path.string() << (r.collision ? ", ended by a collision" : "")
              << (r.off_road ? ", ended off the road" : "") << std::endl;
  }
  return exit_ok;
}

command_runner setup_render(CLI::App& app) {
  auto o = std::make_shared<render_options>();
  sim::render_episode_options& e = o->episode;  // its defaults are the options' defaults
  option_set opts(app);
  opts.footer(
      "Drives an episode with the reference driver and draws it from above: <out>/frame_00000.png ...\n"
      "and <out>/overview.png. See docs/sim-render.md.");
  opts.choice("--track", e.track_name, sim::builtin_track_names(), "NAME", "built-in track");
  opts.whole_number("--seed", e.seed, "N", "world seed");
  opts.choice("--weather", o->weather, {"clear", "rain", "fog"}, "W", "sky");
  opts.integer("--traffic", e.traffic_cars, 0, 64, "N", "traffic cars");
  opts.integer("--steps", e.steps, 1, 10'000'000, "N", "control steps of 20 ms");
  opts.integer("--every", e.every, 1, 10'000'000, "K", "a frame every K steps");
  opts.text("--out", o->out_dir, "DIR", "output folder, created if missing");
  opts.checked_text("--size", o->size, "WxH", "frame size in pixels, 16..4096 each", frame_size_problem);
  opts.choice("--view", o->view, {"follow", "north", "track"}, "V",
              "follow (heading up), north (north up) or track (whole track)");
  opts.real("--mpp", e.metres_per_pixel, 0.01, 100.0, "M", "metres per pixel of the follow views");
  opts.flag("--no-stop", o->no_stop, "keep driving after a collision or leaving the road");
  opts.flag("--quiet", o->quiet, "no progress lines (on stderr)");
  opts.flag("--json", o->json, "print the summary as one JSON document on stdout");
  return [o] { return run_render(*o); };
}

const command_registration registration{
    {"render", "draw an episode from above as PNG frames and a track overview", setup_render}};

}  // namespace
}  // namespace cpsdrive::cli
