// cpsdrive::fw the UART telemetry record the ECU sends to the monitoring machine on each wheel
// revolution (the paper: position, direction and wheel orientation each time the encoder turns), and
// its decoder, which the host's monitor uses (one definition for both sides).
//
// Frame on the wire: COBS(payload || CRC-16) followed by one 0x00 delimiter. COBS (consistent overhead
// byte stuffing) removes every 0x00 from the encoded bytes, so a receiver that starts mid-stream or
// loses bytes resynchronises at the next 0x00; the CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, check
// value 0x29B1) over the payload rejects corrupted records. Payload (little-endian, 28 bytes):
//   0 version (1)      1 ecu_state        2 action         3 source
//   4 step (u32)       8 uptime_ms (u32)  12 position_mm (i32: odometry from the encoder)
//   16 heading_mrad (i32: integrated yaw rate, wrapped to +-pi)
//   20 wheel_angle_cdeg (u16: the wheel's rotation within a revolution, 0..35999)
//   22 steer_milli (i16: the commanded steering, the front wheels' orientation)
//   24 revolutions (u16, wrapping)   26 overrides (u16, saturating)
// Freestanding.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace cpsdrive::fw {

inline constexpr uint8_t telemetry_version = 1;
inline constexpr size_t telemetry_payload_bytes = 28;
// COBS adds one byte per 254 (here 1), plus the CRC (2) and the delimiter (1).
inline constexpr size_t telemetry_frame_max = telemetry_payload_bytes + 2 + 1 + 1;

struct telemetry_record {
  uint8_t ecu_state;
  uint8_t action;
  uint8_t source;
  uint32_t step;
  uint32_t uptime_ms;
  int32_t position_mm;
  int32_t heading_mrad;
  uint16_t wheel_angle_cdeg;
  int16_t steer_milli;
  uint16_t revolutions;
  uint16_t overrides;
};

uint16_t crc16_ccitt_false(const uint8_t* data, size_t n);

// Writes the frame (delimiter included) to out; returns its length, 0 when cap is too small.
size_t telemetry_encode(const telemetry_record* r, uint8_t* out, size_t cap);

enum telemetry_feed : int8_t {
  telemetry_more = 0,        // byte taken, no record complete yet
  telemetry_record_ok = 1,   // *out holds a record
  telemetry_bad_frame = -1,  // a delimiter ended a frame that is malformed (COBS, length, version or CRC)
};

struct telemetry_decoder {
  uint8_t buf[telemetry_frame_max];
  size_t len;
  bool overflow;
  uint32_t records, bad_crc, bad_format;
};

void telemetry_decoder_init(telemetry_decoder* d);
telemetry_feed telemetry_decoder_feed(telemetry_decoder* d, uint8_t byte, telemetry_record* out);

}  // namespace cpsdrive::fw
