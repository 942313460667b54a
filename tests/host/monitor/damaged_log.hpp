// The test logs of the monitor: known telemetry records through the firmware's own encoder
// (fw::telemetry_encode, fw::telemetry_frame), and a log of them damaged on purpose in every way a
// UART line or a recording goes wrong, with what the decoder must make of it: which records survive
// (exact values) and how many frames are refused, by kind.
#pragma once

#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "cpsdrive/fw/app/telemetry.h"

namespace cpsdrive::test::monitor {

namespace fw = cpsdrive::fw;
using bytes = std::vector<std::uint8_t>;

// Record k of a steady drive: a revolution (1947.787 mm) every 250 ms, turning left 40 mrad per
// record, speed 7.791 m/s; every field differs from record to record.
inline fw::telemetry_record known_record(std::uint32_t k) {
  fw::telemetry_record r{};
  r.ecu_state = 2;  // RUNNING
  r.action = static_cast<std::uint8_t>(k % 9);
  r.source = k % 5 == 4 ? 1 : 0;  // every fifth a safety override
  r.step = 100 + 12 * k;
  r.uptime_ms = 2000 + 250 * k;
  r.position_mm = static_cast<std::int32_t>(1948 * k);
  r.heading_mrad = static_cast<std::int32_t>(40 * k);
  r.wheel_angle_cdeg = static_cast<std::uint16_t>(100 + 7 * k);
  r.steer_milli = static_cast<std::int16_t>(k % 3 == 0 ? -120 : (k % 3 == 1 ? 0 : 120));
  r.revolutions = static_cast<std::uint16_t>(k + 1);
  r.overrides = static_cast<std::uint16_t>((k + 1) / 5);
  r.leds = static_cast<std::uint8_t>(0x01 | (r.source == 1 ? 0x02 : 0) | (k % 2 == 0 ? 0x80 : 0));
  r.speed_mmps = 7791 + static_cast<std::int32_t>(k);
  r.version = fw::telemetry_version;
  return r;
}

inline bytes encode(const fw::telemetry_record& r) {
  std::uint8_t frame[fw::telemetry_frame_max];
  const std::size_t n = fw::telemetry_encode(&r, frame, sizeof frame);
  return bytes(frame, frame + n);
}

inline bytes frame_payload(const bytes& payload) {
  std::uint8_t frame[fw::telemetry_frame_max];
  const std::size_t n = fw::telemetry_frame(payload.data(), payload.size(), frame, sizeof frame);
  return bytes(frame, frame + n);
}

// The record as an older (version 1) firmware sent it: the first 28 bytes of the layout, version 1.
inline bytes encode_v1(const fw::telemetry_record& r) {
  bytes p(fw::telemetry_payload_v1_bytes, 0);
  const auto put = [&](std::size_t at, std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i) p[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  p[0] = 1;
  p[1] = r.ecu_state;
  p[2] = r.action;
  p[3] = r.source;
  put(4, r.step, 4);
  put(8, r.uptime_ms, 4);
  put(12, static_cast<std::uint32_t>(r.position_mm), 4);
  put(16, static_cast<std::uint32_t>(r.heading_mrad), 4);
  put(20, r.wheel_angle_cdeg, 2);
  put(22, static_cast<std::uint16_t>(r.steer_milli), 2);
  put(24, r.revolutions, 2);
  put(26, r.overrides, 2);
  return frame_payload(p);
}

// The positions of the COBS code bytes of a good frame (delimiter excluded): 0, then each code byte
// says where the next one is.
inline std::set<std::size_t> code_positions(const bytes& frame) {
  std::set<std::size_t> at;
  for (std::size_t p = 0; p + 1 < frame.size(); p += frame[p]) at.insert(p);
  return at;
}

// The first position at or after `from` that holds a data byte (not a COBS code byte), skipping the
// version byte (position 1).
inline std::size_t data_position(const bytes& frame, std::size_t from) {
  const std::set<std::size_t> codes = code_positions(frame);
  std::size_t p = std::max<std::size_t>(from, 2);
  while (codes.count(p) != 0) ++p;
  return p;
}

struct damaged_log {
  bytes log;
  std::vector<fw::telemetry_record> expected;  // the records that must come out, in order, exactly
  std::uint64_t bad_crc = 0, bad_cobs = 0, bad_length = 0, bad_version = 0;
  std::uint64_t bad_format() const { return bad_cobs + bad_length + bad_version; }
  std::uint64_t bad() const { return bad_crc + bad_format(); }
};

// Twelve records R0..R11 and the damage, in stream order:
//   R0                      good
//   R1 one bit flipped       CRC error (a data byte in the middle, kept non-zero)
//   R2                      good
//   R3 cut short            the first 15 bytes of its frame and the delimiter: COBS error (the cut
//                           is inside a block)
//   R4                      good
//   R5 R6 run together      R5's delimiter lost: one 74-byte frame, longer than any record: length
//   R7                      good
//   garbage 13 37 C0 DE 00  noise ending in a zero: COBS error (its "block" runs past its end)
//   R8                      good
//   garbage FF FF FF + R9   noise glued to the front of R9: 40 bytes, a length error; R9 is lost
//   R10                     good
//   a 20-byte payload       well framed, good CRC, a length no version has: length error
//   a version-99 payload    34 bytes, good CRC, version 99: version error
//   R11 as version 1        good, leds and speed absent
//   00 00                   padding: empty frames are not counted
//   the first 10 bytes of a frame, no delimiter: an unfinished frame, not counted
inline damaged_log make_damaged_log() {
  damaged_log d;
  std::vector<fw::telemetry_record> r;
  std::vector<bytes> f;
  for (std::uint32_t k = 0; k < 12; ++k) {
    r.push_back(known_record(k));
    f.push_back(encode(r.back()));
  }
  const auto append = [&](const bytes& b) { d.log.insert(d.log.end(), b.begin(), b.end()); };

  append(f[0]);
  d.expected.push_back(r[0]);

  bytes flipped = f[1];
  const std::size_t at = data_position(flipped, flipped.size() / 2);
  const std::uint8_t bit = flipped[at] == 0x01 ? 0x02 : 0x01;  // a single bit; never a zero
  flipped[at] = static_cast<std::uint8_t>(flipped[at] ^ bit);
  append(flipped);
  ++d.bad_crc;

  append(f[2]);
  d.expected.push_back(r[2]);

  std::size_t cut = 15;
  while (code_positions(f[3]).count(cut) != 0) ++cut;  // a cut at a block boundary would be well formed
  bytes short_frame(f[3].begin(), f[3].begin() + static_cast<std::ptrdiff_t>(cut));
  short_frame.push_back(0x00);
  append(short_frame);
  ++d.bad_cobs;

  append(f[4]);
  d.expected.push_back(r[4]);

  append(bytes(f[5].begin(), f[5].end() - 1));  // the delimiter lost
  append(f[6]);
  ++d.bad_length;

  append(f[7]);
  d.expected.push_back(r[7]);

  append({0x13, 0x37, 0xC0, 0xDE, 0x00});
  ++d.bad_cobs;

  append(f[8]);
  d.expected.push_back(r[8]);

  append({0xFF, 0xFF, 0xFF});
  append(f[9]);
  ++d.bad_length;

  append(f[10]);
  d.expected.push_back(r[10]);

  bytes foreign(20, 0x5A);
  foreign[0] = 2;
  append(frame_payload(foreign));
  ++d.bad_length;

  bytes v99(fw::telemetry_payload_bytes, 0x11);
  v99[0] = 99;
  append(frame_payload(v99));
  ++d.bad_version;

  append(encode_v1(r[11]));
  fw::telemetry_record old = r[11];
  old.version = fw::telemetry_version_1;
  old.leds = 0;
  old.speed_mmps = 0;
  d.expected.push_back(old);

  append({0x00, 0x00});
  append(bytes(f[0].begin(), f[0].begin() + 10));
  return d;
}

// Every field, the version included.
inline bool same_record(const fw::telemetry_record& a, const fw::telemetry_record& b) {
  return a.version == b.version && a.ecu_state == b.ecu_state && a.action == b.action &&
         a.source == b.source && a.step == b.step && a.uptime_ms == b.uptime_ms &&
         a.position_mm == b.position_mm && a.heading_mrad == b.heading_mrad &&
         a.wheel_angle_cdeg == b.wheel_angle_cdeg && a.steer_milli == b.steer_milli &&
         a.revolutions == b.revolutions && a.overrides == b.overrides && a.leds == b.leds &&
         a.speed_mmps == b.speed_mmps;
}

}  // namespace cpsdrive::test::monitor
