// cpsdrive::host::monitor one monitoring run (monitor_run.hpp).
#include "cpsdrive/host/monitor/monitor_run.hpp"

#include <array>
#include <chrono>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cpsdrive/host/monitor/byte_source.hpp"
#include "cpsdrive/host/monitor/csv_log.hpp"
#include "cpsdrive/host/monitor/trajectory_png.hpp"

namespace cpsdrive::host::monitor {

monitor_result run_monitor(const monitor_options& o, const std::function<bool()>& stop_requested) {
  if (o.display != display_mode::quiet && o.display_out == nullptr) {
    throw std::invalid_argument("run_monitor: a display needs display_out");
  }
  // The input first: when it cannot be opened, no output file is created.
  byte_source input(o.input, o.follow);
  // The PNG is written at the end, so an unwritable path is found then; it is checked here too (before
  // the CSV is created), so a run does not record for an hour and then fail to draw (a directory, a
  // missing folder).
  if (!o.png_path.empty()) {
    const std::filesystem::path png(o.png_path);
    std::error_code ec;
    if (std::filesystem::is_directory(png, ec))
      throw std::runtime_error("png '" + o.png_path + "': is a directory");
    const std::filesystem::path folder = png.parent_path().empty() ? "." : png.parent_path();
    if (!std::filesystem::is_directory(folder, ec)) {
      throw std::runtime_error("png '" + o.png_path + "': no such folder '" + folder.string() + "'");
    }
  }

  std::optional<csv_log> csv;
  if (!o.csv_path.empty()) csv.emplace(o.csv_path);

  std::ostream null_out(nullptr);
  live_display display(o.display_out != nullptr ? *o.display_out : null_out, o.display, o.every, o.unicode,
                       o.columns);
  telemetry_stream stream;
  run_tracker tracker;
  monitor_result result;
  result.input_kind = input.describe();

  std::array<std::uint8_t, 4096> buffer{};
  std::exception_ptr failure;
  try {
    for (;;) {
      if (stop_requested && stop_requested()) {
        result.end = end_reason::stopped;
        break;
      }
      const read_result r = input.read(buffer, std::chrono::milliseconds(100));
      if (r.status == read_status::end) break;
      if (r.status == read_status::data) {
        stream.feed(std::span<const std::uint8_t>(buffer.data(), r.n), [&](const fw::telemetry_record& rec) {
          tracker.add(rec);
          if (csv) csv->add(rec, tracker.position());
          display.record(rec, stream.counts());
        });
      }
      display.tick(stream.counts());
    }
  } catch (...) {
    failure = std::current_exception();  // a read or CSV error: keep what was recorded, then report it
  }
  display.finish(stream.counts());
  result.counts = stream.counts();
  result.stats = tracker.stats();
  result.track = tracker.track();
  if (csv) {
    try {
      csv->commit();
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
  }
  if (!o.png_path.empty()) write_trajectory_png(o.png_path, result.track, result.stats);
  if (failure) std::rethrow_exception(failure);
  return result;
}

}  // namespace cpsdrive::host::monitor
