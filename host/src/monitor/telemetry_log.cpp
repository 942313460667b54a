// cpsdrive::host::monitor decoding of the UART telemetry (telemetry_log.hpp).
#include "cpsdrive/host/monitor/telemetry_log.hpp"

#include <stdexcept>
#include <string>

#include "cpsdrive/base/read_file.hpp"

namespace cpsdrive::host::monitor {

telemetry_stream::telemetry_stream() {
  fw::telemetry_decoder_init(&decoder_);
}

void telemetry_stream::feed(std::span<const std::uint8_t> bytes, std::vector<fw::telemetry_record>& out) {
  feed(bytes, [&out](const fw::telemetry_record& r) { out.push_back(r); });
}

void telemetry_stream::feed(std::span<const std::uint8_t> bytes,
                            const std::function<void(const fw::telemetry_record&)>& on_record) {
  for (const std::uint8_t b : bytes) {
    ++counts_.bytes;
    fw::telemetry_record r{};
    switch (fw::telemetry_decoder_feed(&decoder_, b, &r)) {
      case fw::telemetry_more:
        break;
      case fw::telemetry_record_ok:
        ++counts_.records;
        if (r.version == fw::telemetry_version_1) ++counts_.records_v1;
        on_record(r);
        break;
      case fw::telemetry_bad_frame:
        // The firmware's counters are 32-bit; the kind of this frame is counted here in 64.
        switch (decoder_.last_error) {
          case fw::telemetry_error_crc:
            ++counts_.bad_crc;
            break;
          case fw::telemetry_error_cobs:
            ++counts_.bad_format;
            ++counts_.bad_cobs;
            break;
          case fw::telemetry_error_length:
            ++counts_.bad_format;
            ++counts_.bad_length;
            break;
          case fw::telemetry_error_version:
          case fw::telemetry_error_none:
            ++counts_.bad_format;
            ++counts_.bad_version;
            break;
        }
        break;
    }
  }
}

telemetry_log decode_telemetry(std::span<const std::uint8_t> bytes) {
  telemetry_log log;
  telemetry_stream stream;
  stream.feed(bytes, log.records);
  log.counts = stream.counts();
  run_tracker tracker;
  for (const fw::telemetry_record& r : log.records) tracker.add(r);
  log.stats = tracker.stats();
  log.track = tracker.track();
  return log;
}

telemetry_log read_telemetry_log(const std::filesystem::path& path) {
  const std::string bytes = base::read_file(path, "telemetry log '" + path.string() + "'");
  return decode_telemetry(
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

}  // namespace cpsdrive::host::monitor
