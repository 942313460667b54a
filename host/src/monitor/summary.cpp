// cpsdrive::host::monitor the run's summary (summary.hpp).
#include "cpsdrive/host/monitor/summary.hpp"

#include <cstdio>

namespace cpsdrive::host::monitor {

std::string summary_text(const decode_counts& c, const run_stats& s) {
  char line1[256];
  std::snprintf(
      line1, sizeof line1,
      "%llu records, %llu bad (crc %llu, format %llu: cobs %llu, length %llu, version %llu), %llu bytes",
      static_cast<unsigned long long>(c.records), static_cast<unsigned long long>(c.bad()),
      static_cast<unsigned long long>(c.bad_crc), static_cast<unsigned long long>(c.bad_format),
      static_cast<unsigned long long>(c.bad_cobs), static_cast<unsigned long long>(c.bad_length),
      static_cast<unsigned long long>(c.bad_version), static_cast<unsigned long long>(c.bytes));
  std::string text = line1;
  if (c.records_v1 != 0) text += ", " + std::to_string(c.records_v1) + " of them version 1";
  text += "\n";
  if (!s.first_step) return text + "no records: no steps, no distance\n";
  char line2[256];
  std::snprintf(line2, sizeof line2, "steps %u..%u, distance %.3f m in %.1f s, ",
                static_cast<unsigned>(*s.first_step), static_cast<unsigned>(*s.last_step), s.distance_m,
                s.duration_s);
  text += line2;
  if (s.max_speed_mps) {
    char speed[64];
    std::snprintf(speed, sizeof speed, "max speed %.3f m/s (%.1f km/h)", *s.max_speed_mps,
                  *s.max_speed_mps * 3.6);
    text += speed;
  } else {
    text += "max speed unknown (version-1 records)";
  }
  text += ", overrides " + std::to_string(s.overrides);
  if (s.restarts != 0) text += ", ECU restarts " + std::to_string(s.restarts);
  return text + "\n";
}

nlohmann::json summary_json(const decode_counts& c, const run_stats& s) {
  nlohmann::json j;
  j["records"] = c.records;
  j["records_v1"] = c.records_v1;
  j["bad"] = c.bad();
  j["bad_crc"] = c.bad_crc;
  j["bad_format"] = c.bad_format;
  j["bad_cobs"] = c.bad_cobs;
  j["bad_length"] = c.bad_length;
  j["bad_version"] = c.bad_version;
  j["bytes"] = c.bytes;
  j["first_step"] = s.first_step ? nlohmann::json(*s.first_step) : nlohmann::json(nullptr);
  j["last_step"] = s.last_step ? nlohmann::json(*s.last_step) : nlohmann::json(nullptr);
  j["distance_m"] = s.distance_m;
  j["duration_s"] = s.duration_s;
  j["max_speed_mps"] = s.max_speed_mps ? nlohmann::json(*s.max_speed_mps) : nlohmann::json(nullptr);
  j["overrides"] = s.overrides;
  j["restarts"] = s.restarts;
  return j;
}

}  // namespace cpsdrive::host::monitor
