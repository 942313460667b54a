// cpsdrive::fw the UART telemetry record the ECU sends to the monitoring machine on each wheel
// revolution (the paper: position, direction and wheel orientation each time the encoder turns), and
// its decoder, which the host's monitor uses (one definition for both sides).
//
// Frame on the wire: COBS(payload || CRC-16) followed by one 0x00 delimiter. COBS (consistent overhead
// byte stuffing) removes every 0x00 from the encoded bytes, so a receiver that starts mid-stream or
// loses bytes resynchronises at the next 0x00; the CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, check
// value 0x29B1, little-endian after the payload) over the payload rejects corrupted records.
//
// Payload of version 2 (what telemetry_encode writes), little-endian, 34 bytes:
//   byte  0     version (2)
//   byte  1     ecu_state (ECU_STATUS.ecu_state: 0 BOOT .. 5 FAULT)
//   byte  2     action (the applied action, 0..8)
//   byte  3     source (ACTUATION.source: 0 POLICY, 1 SAFETY_OVERRIDE, 2 FAIL_SAFE)
//   bytes 4-7   step (u32: the last control step)
//   bytes 8-11  uptime_ms (u32)
//   bytes 12-15 position_mm (i32: odometry from the encoder)
//   bytes 16-19 heading_mrad (i32: integrated yaw rate, wrapped to +-pi)
//   bytes 20-21 wheel_angle_cdeg (u16: the wheel's rotation within a revolution, 0..35999)
//   bytes 22-23 steer_milli (i16: the commanded steering, the front wheels' orientation)
//   bytes 24-25 revolutions (u16, wrapping)
//   bytes 26-27 overrides (u16, saturating)
//   byte  28    leds (the GPIO LED byte the firmware last drove: bit 0 driving, 1 override or
//               fail-safe, 2 fault, 3 waiting for the host, 4 a fault active, 5 CAN bus-off, 6 this
//               boot followed a watchdog reset, 7 alive blink)
//   byte  29    reserved (written 0, ignored when read)
//   bytes 30-33 speed_mmps (i32: the wheel speed from the encoder interface's velocity capture, mm/s,
//               negative backward)
// Version 1 (older logs) is bytes 0-27 alone with version 1; the decoder still accepts it and marks
// leds and speed absent (record.version 1, both 0). A frame of any other length or version is refused.
// Frame sizes: COBS adds one byte per 254 (here 1), then the delimiter: 38 bytes (version 1: 32).
// Freestanding.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace cpsdrive::fw {

inline constexpr uint8_t telemetry_version = 2;
inline constexpr size_t telemetry_payload_bytes = 34;
inline constexpr uint8_t telemetry_version_1 = 1;  // older records, still decoded
inline constexpr size_t telemetry_payload_v1_bytes = 28;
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
  uint8_t leds;
  int32_t speed_mmps;
  // Set by the decoder: the record's version, 2, or 1 for an older record (leds and speed_mmps absent,
  // 0). telemetry_encode ignores it and always writes telemetry_version.
  uint8_t version;
};

uint16_t crc16_ccitt_false(const uint8_t* data, size_t n);

// Writes the frame of the record (version 2, delimiter included) to out; returns its length, 0 when cap
// is too small (telemetry_frame_max always suffices).
size_t telemetry_encode(const telemetry_record* r, uint8_t* out, size_t cap);
// The framing alone: COBS(payload || CRC-16) and the delimiter, for any payload of 1 ..
// telemetry_payload_bytes bytes (telemetry_encode uses it; tests and tools frame older or foreign
// payloads with it). Returns the length, 0 when n is out of range or cap below n + 4.
size_t telemetry_frame(const uint8_t* payload, size_t n, uint8_t* out, size_t cap);

enum telemetry_feed : int8_t {
  telemetry_more = 0,        // byte taken, no record complete yet
  telemetry_record_ok = 1,   // *out holds a record
  telemetry_bad_frame = -1,  // a delimiter ended a frame that is malformed (COBS, length, version or CRC)
};

// Why the last bad frame was refused. The checks run in this order: COBS structure, length (the
// decoded payload and CRC are those of version 1 or 2; a frame longer than the buffer, e.g. two
// records whose delimiter was lost, is a length error), CRC, then the version byte must be the one of
// that length. So a corrupted byte is a CRC error, and a well-formed frame of an unknown version a
// version error.
enum telemetry_error : uint8_t {
  telemetry_error_none = 0,
  telemetry_error_cobs = 1,
  telemetry_error_length = 2,
  telemetry_error_crc = 3,
  telemetry_error_version = 4,
};

struct telemetry_decoder {
  uint8_t buf[telemetry_frame_max];
  size_t len;
  bool overflow;
  uint32_t records, bad_crc, bad_format;  // bad_format = bad_cobs + bad_length + bad_version
  uint32_t bad_cobs, bad_length, bad_version;
  telemetry_error last_error;
};

void telemetry_decoder_init(telemetry_decoder* d);
telemetry_feed telemetry_decoder_feed(telemetry_decoder* d, uint8_t byte, telemetry_record* out);

}  // namespace cpsdrive::fw
