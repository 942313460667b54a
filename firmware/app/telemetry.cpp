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

constexpr size_t body_bytes = telemetry_payload_bytes + 2;  // payload and CRC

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

size_t telemetry_encode(const telemetry_record* r, uint8_t* out, size_t cap) {
  if (cap < telemetry_frame_max) return 0;
  uint8_t body[body_bytes];
  body[0] = telemetry_version;
  body[1] = r->ecu_state;
  body[2] = r->action;
  body[3] = r->source;
  put32(body + 4, r->step);
  put32(body + 8, r->uptime_ms);
  put32(body + 12, static_cast<uint32_t>(r->position_mm));
  put32(body + 16, static_cast<uint32_t>(r->heading_mrad));
  put16(body + 20, r->wheel_angle_cdeg);
  put16(body + 22, static_cast<uint16_t>(r->steer_milli));
  put16(body + 24, r->revolutions);
  put16(body + 26, r->overrides);
  put16(body + telemetry_payload_bytes, crc16_ccitt_false(body, telemetry_payload_bytes));
  // COBS: each block is a code byte (1 + the count of non-zero bytes that follow) and those bytes;
  // a zero in the input ends a block. The body is shorter than 254 bytes, so no 0xFF blocks occur.
  size_t o = 0, code_at = o++;
  uint8_t code = 1;
  for (size_t i = 0; i < body_bytes; ++i) {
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
  uint8_t body[body_bytes];
  size_t b = 0, i = 0;
  bool ok = !overflow;
  while (ok && i < n) {
    const uint8_t code = d->buf[i++];
    if (code == 0 || i + code - 1 > n) {
      ok = false;
      break;
    }
    for (uint8_t k = 1; k < code; ++k) {
      if (b >= body_bytes) {
        ok = false;
        break;
      }
      body[b++] = d->buf[i++];
    }
    if (ok && i < n && code != 0xFF) {  // a block shorter than 254 bytes ends in a zero, except the last
      if (b >= body_bytes) {
        ok = false;
        break;
      }
      body[b++] = 0;
    }
  }
  if (!ok || b != body_bytes || body[0] != telemetry_version) {
    ++d->bad_format;
    return telemetry_bad_frame;
  }
  if (crc16_ccitt_false(body, telemetry_payload_bytes) != get16(body + telemetry_payload_bytes)) {
    ++d->bad_crc;
    return telemetry_bad_frame;
  }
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
  ++d->records;
  return telemetry_record_ok;
}

}  // namespace cpsdrive::fw
