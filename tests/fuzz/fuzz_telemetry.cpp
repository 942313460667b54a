// Fuzz target: bytes from the UART into the telemetry decoder (fw::telemetry_decoder_feed: COBS
// framing, length, version, CRC-16). Properties: no crash or UB; a record the decoder accepts (version
// 2, or 1 with leds and speed 0) encodes back into a version-2 frame that decodes to the same values;
// the counts of accepted and refused frames never exceed the delimiters seen, and the kinds of format
// error add up to bad_format.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "cpsdrive/fw/app/telemetry.h"
#include "fuzz_check.hpp"

namespace fw = cpsdrive::fw;

namespace {
bool same(const fw::telemetry_record& a, const fw::telemetry_record& b) {
  return a.ecu_state == b.ecu_state && a.action == b.action && a.source == b.source && a.step == b.step &&
         a.uptime_ms == b.uptime_ms && a.position_mm == b.position_mm && a.heading_mrad == b.heading_mrad &&
         a.wheel_angle_cdeg == b.wheel_angle_cdeg && a.steer_milli == b.steer_milli &&
         a.revolutions == b.revolutions && a.overrides == b.overrides && a.leds == b.leds &&
         a.speed_mmps == b.speed_mmps;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fw::telemetry_decoder d;
  fw::telemetry_decoder_init(&d);
  std::uint32_t delimiters = 0;
  for (std::size_t i = 0; i < size; ++i) {
    delimiters += data[i] == 0;
    fw::telemetry_record rec{};
    if (fw::telemetry_decoder_feed(&d, data[i], &rec) != fw::telemetry_record_ok) continue;
    std::uint8_t frame[fw::telemetry_frame_max];
    const std::size_t n = fw::telemetry_encode(&rec, frame, sizeof frame);
    FUZZ_CHECK(n > 0 && n <= sizeof frame && frame[n - 1] == 0);
    fw::telemetry_decoder again;
    fw::telemetry_decoder_init(&again);
    fw::telemetry_record back{};
    int ok = 0;
    for (std::size_t k = 0; k < n; ++k)
      ok += fw::telemetry_decoder_feed(&again, frame[k], &back) == fw::telemetry_record_ok;
    FUZZ_CHECK(ok == 1 && same(rec, back) && back.version == fw::telemetry_version);
    FUZZ_CHECK(rec.version == fw::telemetry_version ||
               (rec.version == fw::telemetry_version_1 && rec.leds == 0 && rec.speed_mmps == 0));
  }
  FUZZ_CHECK(d.records + d.bad_crc + d.bad_format <= delimiters);
  FUZZ_CHECK(d.bad_cobs + d.bad_length + d.bad_version == d.bad_format);
  return 0;
}
