// cpsdrive::fw telemetry record framing (telemetry.h).
#include "cpsdrive/fw/app/telemetry.h"

namespace cpsdrive::fw {
namespace {

void put16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint16_t get16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
uint32_t get32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

constexpr size_t body_max = telemetry_payload_bytes + 2;  // payload and CRC
constexpr size_t body_v1 = telemetry_payload_v1_bytes + 2;

telemetry_feed refuse(telemetry_decoder* d, telemetry_error why) {
  d->last_error = why;
  if (why == telemetry_error_crc) {
    ++d->bad_crc;
    return telemetry_bad_frame;
  }
  ++d->bad_format;
  if (why == telemetry_error_cobs) {
    ++d->bad_cobs;
  } else if (why == telemetry_error_length) {
    ++d->bad_length;
  } else {
    ++d->bad_version;
  }
  return telemetry_bad_frame;
}

}  // namespace

uint16_t crc16_ccitt_false(const uint8_t* data, size_t n) {
  uint16_t crc = 0xFFFF;
  for (size_t i = 0; i < n; ++i) {
    crc = static_cast<uint16_t>(crc ^ (data[i] << 8));
    for (int b = 0; b < 8; ++b) {
      crc = static_cast<uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
    }
  }
  return crc;
}

size_t telemetry_frame(const uint8_t* payload, size_t n, uint8_t* out, size_t cap) {
  if (n == 0 || n > telemetry_payload_bytes || cap < n + 4) return 0;
  uint8_t body[body_max];
  for (size_t i = 0; i < n; ++i) body[i] = payload[i];
  put16(body + n, crc16_ccitt_false(payload, n));
  // COBS: each block is a code byte (1 + the count of non-zero bytes that follow) and those bytes;
  // a zero in the input ends a block. The body is shorter than 254 bytes, so no 0xFF blocks occur.
  size_t o = 0, code_at = o++;
  uint8_t code = 1;
  for (size_t i = 0; i < n + 2; ++i) {
    if (body[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
    } else {
      out[o++] = body[i];
      ++code;
    }
  }
  out[code_at] = code;
  out[o++] = 0x00;
  return o;
}

size_t telemetry_encode(const telemetry_record* r, uint8_t* out, size_t cap) {
  if (cap < telemetry_frame_max) return 0;
  uint8_t p[telemetry_payload_bytes];
  p[0] = telemetry_version;
  p[1] = r->ecu_state;
  p[2] = r->action;
  p[3] = r->source;
  put32(p + 4, r->step);
  put32(p + 8, r->uptime_ms);
  put32(p + 12, static_cast<uint32_t>(r->position_mm));
  put32(p + 16, static_cast<uint32_t>(r->heading_mrad));
  put16(p + 20, r->wheel_angle_cdeg);
  put16(p + 22, static_cast<uint16_t>(r->steer_milli));
  put16(p + 24, r->revolutions);
  put16(p + 26, r->overrides);
  p[28] = r->leds;
  p[29] = 0;  // reserved
  put32(p + 30, static_cast<uint32_t>(r->speed_mmps));
  return telemetry_frame(p, sizeof p, out, cap);
}

void telemetry_decoder_init(telemetry_decoder* d) {
  *d = telemetry_decoder{};
}

telemetry_feed telemetry_decoder_feed(telemetry_decoder* d, uint8_t byte, telemetry_record* out) {
  if (byte != 0x00) {
    if (d->len < sizeof d->buf) {
      d->buf[d->len++] = byte;
    } else {
      d->overflow = true;
    }
    return telemetry_more;
  }
  // A delimiter: decode what came before it.
  const size_t n = d->len;
  const bool overflow = d->overflow;
  d->len = 0;
  d->overflow = false;
  if (n == 0) return telemetry_more;  // back-to-back delimiters: an empty frame is only padding
  if (overflow) return refuse(d, telemetry_error_length);
  uint8_t body[body_max];
  size_t b = 0, i = 0;
  while (i < n) {
    const uint8_t code = d->buf[i++];                              // never 0: zeros end the frame
    if (i + code - 1 > n) return refuse(d, telemetry_error_cobs);  // the block runs past the frame
    if (b + code - 1 > body_max) return refuse(d, telemetry_error_length);
    for (uint8_t k = 1; k < code; ++k) body[b++] = d->buf[i++];
    if (i < n && code != 0xFF) {  // a block shorter than 254 bytes ends in a zero, except the last
      if (b >= body_max) return refuse(d, telemetry_error_length);
      body[b++] = 0;
    }
  }
  if (b != body_max && b != body_v1) return refuse(d, telemetry_error_length);
  const size_t payload = b - 2;
  if (crc16_ccitt_false(body, payload) != get16(body + payload)) return refuse(d, telemetry_error_crc);
  const uint8_t version = b == body_max ? telemetry_version : telemetry_version_1;
  if (body[0] != version) return refuse(d, telemetry_error_version);
  out->version = version;
  out->ecu_state = body[1];
  out->action = body[2];
  out->source = body[3];
  out->step = get32(body + 4);
  out->uptime_ms = get32(body + 8);
  out->position_mm = static_cast<int32_t>(get32(body + 12));
  out->heading_mrad = static_cast<int32_t>(get32(body + 16));
  out->wheel_angle_cdeg = get16(body + 20);
  out->steer_milli = static_cast<int16_t>(get16(body + 22));
  out->revolutions = get16(body + 24);
  out->overrides = get16(body + 26);
  out->leds = version == telemetry_version ? body[28] : 0;
  out->speed_mmps = version == telemetry_version ? static_cast<int32_t>(get32(body + 30)) : 0;
  d->last_error = telemetry_error_none;
  ++d->records;
  return telemetry_record_ok;
}

}  // namespace cpsdrive::fw
